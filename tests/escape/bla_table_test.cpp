// The BLA tables a preview builds at the shared locations, pinned bit for
// bit: the hash of each table's layout and entries is the one the scalar
// merges gave before the cubic radii were vectorised (2026-12-25), so a
// change of how the entries are computed that changes any bit shows here,
// whatever the pictures still look like.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include <hwy/targets.h>

#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

#include "../../src/escape/escape_internal.h"
#include "../../src/escape/reference.h"
#include "support/image_compare.h"

namespace glint::escape {
namespace {

// The table a 64 x 48 view at the location builds against its own orbit.
std::uint64_t preview_table_hash(const std::string& name, bool extended) {
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/" + name);
  EXPECT_TRUE(location.ok()) << name;
  if (!location.ok()) return 0;
  EscapeParams view;
  view.view = location->view;
  view.max_iterations = location->iterations;
  view.width = 64;
  view.height = 48;
  view.threads = 2;
  view.wide_precision = WidePrecision::off;
  view.restart_series = false;
  auto geometry = detail::decode_view(view);
  EXPECT_TRUE(geometry.ok());
  if (!geometry.ok()) return 0;
  EXPECT_EQ(detail::renders_extended(*geometry), extended);
  detail::BlaCache cache;
  EXPECT_TRUE(detail::render_view(view, nullptr, {}, 0, -1, &cache).ok());
  return detail::bla_table_hash(cache);
}

// Each table's hash as the scalar merges made it.
constexpr std::uint64_t hash_1e50 = 8540278367027926980u, hash_5e113 = 17561372368011204824u,
                        hash_4e533 = 5854512096572131133u;

// The doubles' tables, merged a block at a time, take their cubic radii
// from the vectorised bisection, on every instruction set this CPU has and
// the scalar one.
TEST(BlaTable, DoubleTablesKeepTheirBitsOnEveryInstructionSet) {
  for (std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(preview_table_hash("1e50.txt", false), hash_1e50) << hwy::TargetName(target);
    EXPECT_EQ(preview_table_hash("5e113.txt", false), hash_5e113) << hwy::TargetName(target);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(BlaTable, ExtendedTableKeepsItsBits) { EXPECT_EQ(preview_table_hash("4e533.txt", true), hash_4e533); }

}  // namespace
}  // namespace glint::escape
