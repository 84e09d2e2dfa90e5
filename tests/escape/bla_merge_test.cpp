// A BLA table merged a block at a time (src/escape/bla_merge.h) is the
// table merge<double> or merge<FloatExp> makes one entry at a time, entry
// for entry and bit for bit, at the shared 1e14, 1e50 and 5e113 locations
// (doubles) and 4e533 and 1e1086 (FloatExp), for the Mandelbrot set and a
// Julia set, on every instruction set this CPU runs (Highway's targets, the
// scalar one too), and so are the counts drawn with it.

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
                                                bool extended, const detail::Reference& orbit,
                                                detail::BlaCache& table) {
  EscapeField field = test::blank_field(view);
  EXPECT_TRUE(detail::render_perturbation(view, geometry, extended, field, {}, &orbit, &table).ok());
  return field.counts;
}

void expect_block_merges_are_scalar_merges(const std::string& name, std::uint32_t iterations, bool extended,
                                           SetKind kind = SetKind::mandelbrot) {
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/" + name);
  ASSERT_TRUE(location.ok()) << name;
  EscapeParams view;
  view.view = location->view;
  view.kind = kind;
  if (kind == SetKind::julia) {  // c at the centre: J_c there looks like the set there
    view.julia_re = std::stod(location->view.re);
    view.julia_im = std::stod(location->view.im);
  }
  view.max_iterations = std::min(location->iterations, iterations);
  view.width = 48;
  view.height = 36;
  view.threads = 2;
  view.restart_series = false;
  view.vector_perturbation = false;
  auto geometry = detail::decode_view(view);
  ASSERT_TRUE(geometry.ok());
  ASSERT_EQ(detail::renders_extended(*geometry), extended) << name;
  detail::Reference orbit;
  ASSERT_TRUE(detail::compute_reference(view, *geometry, extended, false, {}, orbit).ok());
  detail::BlaCache scalar;
  detail::set_scalar_merges(true);
  const std::vector<std::uint32_t> scalar_counts = render_keeping_table(view, *geometry, extended, orbit, scalar);
  detail::set_scalar_merges(false);
  ASSERT_NE(scalar.table, nullptr);
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    detail::BlaCache blocks;
    const std::vector<std::uint32_t> counts = render_keeping_table(view, *geometry, extended, orbit, blocks);
    hwy::SetSupportedTargetsForTest(0);
    EXPECT_TRUE(detail::same_bla_table(blocks, scalar)) << name << " on " << hwy::TargetName(target);
    EXPECT_EQ(counts, scalar_counts) << name << " on " << hwy::TargetName(target);
  }
}

TEST(DoubleMerges, AreMergeOfDoubleAtTheLocation1e14) {
  expect_block_merges_are_scalar_merges("1e14.txt", 100000, false);
}
TEST(DoubleMerges, AreMergeOfDoubleAtTheLocation1e50) {
  expect_block_merges_are_scalar_merges("1e50.txt", 300000, false);
}
TEST(DoubleMerges, AreMergeOfDoubleAtTheLocation5e113) {
  expect_block_merges_are_scalar_merges("5e113.txt", 100000, false);
}
// The Julia set of the location's centre, at its zoom: b = 0 throughout.
TEST(DoubleMerges, AreMergeOfDoubleForAJuliaSet) {
  expect_block_merges_are_scalar_merges("1e14.txt", 100000, false, SetKind::julia);
}

TEST(ExtendedMerges, AreMergeOfFloatExpAtTheLocation4e533) {
  expect_block_merges_are_scalar_merges("4e533.txt", 120000, true);
}
// The first 200,000 of its iterations.
TEST(ExtendedMerges, AreMergeOfFloatExpAtTheLocation1e1086) {
  expect_block_merges_are_scalar_merges("1e1086.txt", 200000, true);
}

}  // namespace
}  // namespace glint::escape
