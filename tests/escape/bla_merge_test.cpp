// A FloatExp BLA table merged a block at a time (src/escape/bla_merge.h) is
// the table merge<FloatExp> makes one entry at a time, entry for entry and
// bit for bit, at the shared 4e533 and 1e1086 locations, on every
// instruction set this CPU runs (Highway's targets, the scalar one too),
// and so are the counts drawn with it.

#include <gtest/gtest.h>

#include <hwy/targets.h>

#include <cstdint>
#include <string>
#include <vector>

#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

#include "../../src/escape/escape_internal.h"
#include "../../src/escape/reference.h"
#include "blank_field.h"
#include "support/image_compare.h"

namespace glint::escape {
namespace {

// The view's table built by its render against `orbit`, and the counts.
std::vector<std::uint32_t> render_keeping_table(const EscapeParams& view, const detail::ViewGeometry& geometry,
                                                const detail::Reference& orbit, detail::BlaCache& table) {
  EscapeField field = test::blank_field(view);
  EXPECT_TRUE(detail::render_perturbation(view, geometry, true, field, {}, &orbit, &table).ok());
  return field.counts;
}

void expect_block_merges_are_scalar_merges(const std::string& name, std::uint32_t iterations) {
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/" + name);
  ASSERT_TRUE(location.ok()) << name;
  EscapeParams view;
  view.view = location->view;
  view.max_iterations = std::min(location->iterations, iterations);
  view.width = 48;
  view.height = 36;
  view.threads = 2;
  view.restart_series = false;
  view.vector_perturbation = false;
  auto geometry = detail::decode_view(view);
  ASSERT_TRUE(geometry.ok());
  ASSERT_TRUE(detail::renders_extended(*geometry)) << name;
  detail::Reference orbit;
  ASSERT_TRUE(detail::compute_reference(view, *geometry, true, false, {}, orbit).ok());
  detail::BlaCache scalar;
  detail::set_scalar_extended_merges(true);
  const std::vector<std::uint32_t> scalar_counts = render_keeping_table(view, *geometry, orbit, scalar);
  detail::set_scalar_extended_merges(false);
  ASSERT_NE(scalar.table, nullptr);
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    detail::BlaCache blocks;
    const std::vector<std::uint32_t> counts = render_keeping_table(view, *geometry, orbit, blocks);
    hwy::SetSupportedTargetsForTest(0);
    EXPECT_TRUE(detail::same_bla_table(blocks, scalar)) << name << " on " << hwy::TargetName(target);
    EXPECT_EQ(counts, scalar_counts) << name << " on " << hwy::TargetName(target);
  }
}

TEST(ExtendedMerges, AreMergeOfFloatExpAtTheLocation4e533) {
  expect_block_merges_are_scalar_merges("4e533.txt", 120000);
}
// The first 200,000 of its iterations.
TEST(ExtendedMerges, AreMergeOfFloatExpAtTheLocation1e1086) {
  expect_block_merges_are_scalar_merges("1e1086.txt", 200000);
}

}  // namespace
}  // namespace glint::escape
