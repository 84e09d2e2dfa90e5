// The reference orbit with a preview's BLA table built alongside it, on
// another thread as the orbit's values come (the explorer's first view of a
// location): the orbit is the plain serial MPFR loop's, value for value, and
// the table is the one the preview's render builds after the orbit, entry
// for entry and bit for bit, at the shared 1e50 (doubles) and 4e533
// (FloatExp) locations, whose orbits escape before their iterations, and for
// an orbit that runs to them.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>
#include <glint/escape/reference_orbit.h>

#include "../../src/escape/escape_internal.h"
#include "../../src/escape/reference.h"
#include "blank_field.h"
#include "support/image_compare.h"

namespace glint::escape {
namespace {

// A 512 x 384 view and its preview, an eighth of its size (as the explorer draws it).
struct ViewAndPreview {
  EscapeParams view, preview;
};

ViewAndPreview at_location(const std::string& name) {
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/" + name);
  EXPECT_TRUE(location.ok()) << name;
  ViewAndPreview out;
  if (!location.ok()) return out;
  out.view.view = location->view;
  out.view.max_iterations = location->iterations;
  out.view.width = 512;
  out.view.height = 384;
  out.view.smooth = true;
  out.view.threads = 2;
  out.preview = out.view;
  out.preview.width = 64;
  out.preview.height = 48;
  out.preview.wide_precision = WidePrecision::off;
  out.preview.restart_series = false;
  out.preview.vector_perturbation = false;
  return out;
}

template <class T>
bool same_values(const detail::LargeTable<T>& a, const detail::LargeTable<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// The orbit computed with the table alongside against the plain loop's, and
// that table against the one the preview's render builds after the orbit.
void expect_same_orbit_and_table(const ViewAndPreview& views, bool extended) {
  auto geometry = detail::decode_view(views.view);
  ASSERT_TRUE(geometry.ok());
  ASSERT_EQ(detail::renders_extended(*geometry), extended);
  const bool wide = detail::wide_reference_wanted(views.view);
  detail::Reference plain, alongside;
  ASSERT_TRUE(detail::compute_reference(views.view, *geometry, extended, wide, {}, plain).ok());
  detail::BlaCache built_alongside;
  ASSERT_TRUE(detail::compute_reference_with_table(views.view, *geometry, extended, wide, views.preview, {}, alongside,
                                                   built_alongside)
                  .ok());
  EXPECT_EQ(alongside.length, plain.length);
  EXPECT_TRUE(same_values(alongside.z, plain.z));
  EXPECT_TRUE(same_values(alongside.z_ext, plain.z_ext));
  EXPECT_TRUE(same_values(alongside.z_wide, plain.z_wide));
  EXPECT_EQ(alongside.z_ext.size(), extended ? plain.length + 1 : 0u);
  ASSERT_NE(built_alongside.table, nullptr);
  EXPECT_EQ(built_alongside.extended, extended);

  // The preview's render against the plain orbit builds its table after it.
  auto preview_geometry = detail::decode_view(views.preview);
  ASSERT_TRUE(preview_geometry.ok());
  detail::BlaCache built_after;
  EscapeField field = test::blank_field(views.preview);
  ASSERT_TRUE(
      detail::render_perturbation(views.preview, *preview_geometry, extended, field, {}, &plain, &built_after).ok());
  EXPECT_TRUE(detail::same_bla_table(built_alongside, built_after));
}

TEST(OrbitAlongside, TableIsTheRendersAtTheLocation1e50InDoubles) {
  expect_same_orbit_and_table(at_location("1e50.txt"), false);
}

TEST(OrbitAlongside, TableIsTheRendersAtTheLocation4e533InFloatExp) {
  expect_same_orbit_and_table(at_location("4e533.txt"), true);
}

// Through the public API: the preview drawn against the orbit with its
// table is the preview drawn against the plain orbit, and the orbit's bytes
// are the same.
TEST(OrbitAlongside, PreviewAndOrbitBytesAreThePlainOnes) {
  const ViewAndPreview views = at_location("1e50.txt");
  auto plain = compute_reference_orbit(views.view);
  auto with_table = compute_reference_orbit_with_table(views.view, views.preview);
  ASSERT_TRUE(plain.ok() && with_table.ok());
  EXPECT_EQ(serialize_reference_orbit(*with_table), serialize_reference_orbit(*plain));
  auto a = render_escape_time(views.preview, *with_table);
  auto b = render_escape_time(views.preview, *plain);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->counts, b->counts);
  EXPECT_EQ(a->smooth, b->smooth);
  EXPECT_GT(a->stats.bla_steps, 0u);
}

// The orbit's times: its own wall and CPU time, then the rest of the table
// alongside it; an orbit without a table has no rest, one read from bytes
// no times.
TEST(OrbitAlongside, TimesSayHowLongTheOrbitAndTheTableTook) {
  const ViewAndPreview views = at_location("1e50.txt");
  auto with_table = compute_reference_orbit_with_table(views.view, views.preview);
  auto plain = compute_reference_orbit(views.view);
  ASSERT_TRUE(with_table.ok() && plain.ok());
  const OrbitTimes times = with_table->times();
  EXPECT_GT(times.orbit_seconds, 0.0);
  EXPECT_GT(times.orbit_cpu_seconds, 0.0);
  EXPECT_GT(times.table_seconds, 0.0);
  EXPECT_GT(plain->times().orbit_cpu_seconds, 0.0);
  EXPECT_EQ(plain->times().table_seconds, 0.0);
  auto read = deserialize_reference_orbit(serialize_reference_orbit(*plain));
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->times().orbit_seconds, 0.0);
}

// The shared locations' orbits escape before their iterations (1e50's at
// 192,860 of 263,010); one that runs to them, on the real axis inside the
// set, has the table of the longest layout.
TEST(OrbitAlongside, TableIsTheRendersForAnOrbitRunningToItsIterations) {
  ViewAndPreview views;
  views.view.view =
      View{"-1.7548776662466927600495088963585286918946066177727931439892839706460806551280810907382270928422503036",
           "0", "1e60"};
  views.view.max_iterations = 20000;  // tables are built alongside orbits of 2^14 iterations and more
  views.view.width = 80;
  views.view.height = 60;
  views.view.threads = 2;
  views.preview = views.view;
  views.preview.width = 10;
  views.preview.height = 8;
  views.preview.restart_series = false;
  views.preview.vector_perturbation = false;
  auto orbit = compute_reference_orbit(views.view);
  ASSERT_TRUE(orbit.ok());
  EXPECT_EQ(orbit->length(), views.view.max_iterations);
  expect_same_orbit_and_table(views, false);
}

// A render that computes its own orbit (as the in-process renders do)
// builds its table alongside it, beside the restart series: the table is the
// one it builds after a given orbit, and so are the counts.
void expect_render_alongside_is_render_after(const std::string& location, bool extended) {
  EscapeParams view = at_location(location).view;
  view.width = 64;
  view.height = 48;
  auto geometry = detail::decode_view(view);
  ASSERT_TRUE(geometry.ok());
  ASSERT_EQ(detail::renders_extended(*geometry), extended);
  detail::BlaCache built_alongside, built_after;
  EscapeField alongside = test::blank_field(view), after = test::blank_field(view);
  ASSERT_TRUE(detail::render_perturbation(view, *geometry, extended, alongside, {}, nullptr, &built_alongside).ok());
  detail::Reference plain;
  ASSERT_TRUE(
      detail::compute_reference(view, *geometry, extended, detail::wide_reference_wanted(view), {}, plain).ok());
  ASSERT_TRUE(detail::render_perturbation(view, *geometry, extended, after, {}, &plain, &built_after).ok());
  ASSERT_NE(built_alongside.table, nullptr);
  EXPECT_TRUE(detail::same_bla_table(built_alongside, built_after));
  EXPECT_EQ(alongside.counts, after.counts);
  EXPECT_EQ(alongside.smooth, after.smooth);
  EXPECT_GT(alongside.stats.bla_steps, 0u);
}

TEST(OrbitAlongside, RenderOfItsOwnOrbitBuildsTheSameTableAt1e50InDoubles) {
  expect_render_alongside_is_render_after("1e50.txt", false);
}

TEST(OrbitAlongside, RenderOfItsOwnOrbitBuildsTheSameTableAt4e533InFloatExp) {
  expect_render_alongside_is_render_after("4e533.txt", true);
}

TEST(OrbitAlongside, CancelledOrbitKeepsNoTable) {
  const ViewAndPreview views = at_location("1e50.txt");
  std::atomic<bool> cancel{true};
  RenderControl control;
  control.cancel = &cancel;
  auto orbit = compute_reference_orbit_with_table(views.view, views.preview, control);
  ASSERT_FALSE(orbit.ok());
  EXPECT_EQ(orbit.error().message(), "interrupted");
}

TEST(OrbitAlongside, TableOfAnotherViewIsRefused) {
  ViewAndPreview views = at_location("1e50.txt");
  views.preview.max_iterations += 1;
  auto orbit = compute_reference_orbit_with_table(views.view, views.preview);
  ASSERT_FALSE(orbit.ok());
  EXPECT_EQ(orbit.error().message(), "the table's view is not of the orbit's set, centre and iterations");
}

}  // namespace
}  // namespace glint::escape
