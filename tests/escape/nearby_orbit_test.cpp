// A view rendered against the orbit of a nearby view (the explorer's
// previews of a zoom or a pan): the pixel deltas start from the view's
// centre minus that orbit's c, and the counts are the view's own render's
// but for the few pixels a rounding moves; an orbit that cannot serve is
// refused with the reason.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include <glint/escape/escape_time.h>
#include <glint/escape/reference_orbit.h>

namespace glint::escape {
namespace {

// The seahorse-valley point of reference_orbit_test.cpp: pixels escape
// after 1900 to 3000 iterations at zoom 1e12.
const char* const centre_re = "-0.743643887037158704752191506114774";
const char* const centre_im = "0.131825904205311970493132056385139";

EscapeParams view_at(const std::string& re, const std::string& im, const std::string& zoom,
                     std::uint32_t iterations = 3000) {
  EscapeParams p;
  p.view = View{re, im, zoom};
  p.width = 40;
  p.height = 30;
  p.max_iterations = iterations;
  p.smooth = true;
  p.threads = 2;
  p.wide_precision = WidePrecision::off;
  return p;
}

// `decimal` moved by `digit` x 10^-place away from zero (place beyond its last digit).
std::string extended_by(std::string decimal, std::size_t place, char digit) {
  const std::size_t decimals = decimal.size() - decimal.find('.') - 1;
  return decimal.append(place - decimals - 1, '0') + digit;
}

struct Agreement {
  std::size_t differ = 0, largest = 0, escaped = 0;  // largest: the most two escaped counts differ by
  std::size_t smooth_differ = 0;                     // pixels whose counts agree and smooth values differ by over 1e-3
};

Agreement compare(const EscapeField& a, const EscapeField& b) {
  Agreement out;
  for (std::size_t i = 0; i < a.counts.size(); ++i) {
    out.escaped += a.counts[i] != never_escaped ? 1 : 0;
    if (a.counts[i] != b.counts[i]) {
      ++out.differ;
      if (a.counts[i] != never_escaped && b.counts[i] != never_escaped)
        out.largest = std::max<std::size_t>(
            out.largest, a.counts[i] > b.counts[i] ? a.counts[i] - b.counts[i] : b.counts[i] - a.counts[i]);
      continue;
    }
    out.smooth_differ += std::fabs(a.smooth[i] - b.smooth[i]) > 1e-3f ? 1 : 0;
  }
  return out;
}

// Zoomed by 2 at a point of the 1e12 view (its centre 9 pixels left and 6
// up of the new one's), in doubles and past 1e290 (FloatExp), with the
// orbit of the shallower view run to as many iterations as the new view's
// and to more.
TEST(NearbyOrbit, AZoomRenderedAgainstThePreviousViewsOrbitHasItsOwnCounts) {
  struct Case {
    EscapeParams before, after;
  };
  // Past 1e290: about c = i (a Misiurewicz point, its orbit never
  // escaping), where the pixels escape after 785 to 801 iterations.
  const std::string near_i_re = extended_by("0.0", 296, '6'), near_i_im = extended_by("1.0", 296, '4');
  const Case cases[] = {
      {view_at(centre_re, centre_im, "1e12"),
       view_at("-0.743643887036558704752191506114774", "0.131825904204911970493132056385139", "2e12")},
      {view_at(centre_re, centre_im, "1e12", 4000),
       view_at("-0.743643887036558704752191506114774", "0.131825904204911970493132056385139", "2e12")},
      {view_at("0", "1", "1e295"), view_at(near_i_re, near_i_im, "2e295")},
  };
  for (const Case& c : cases) {
    const std::string what = c.after.view.zoom + " from an orbit of " + std::to_string(c.before.max_iterations);
    auto orbit = compute_reference_orbit(c.before);
    ASSERT_TRUE(orbit) << orbit.error().message();
    ASSERT_TRUE(check_orbit_nearby(*orbit, c.after)) << check_orbit_nearby(*orbit, c.after).error().message();
    auto own = render_escape_time(c.after);
    auto nearby = render_escape_time_nearby(c.after, *orbit);
    ASSERT_TRUE(own && nearby) << (own ? nearby.error().message() : own.error().message());
    EXPECT_EQ(nearby->stats.reference_length, orbit->length());
    const Agreement agreement = compare(*own, *nearby);
    EXPECT_GT(agreement.escaped, own->counts.size() / 4) << what;  // a view with structure
    // Rounding differs against another orbit, and a pixel near the set whose
    // orbit parts from its own by rounding can escape far later or sooner:
    // one in a hundred may differ (measured at 2e12: 3 of the 1200 counts,
    // by up to 58 iterations, and 6 smooth values of the others by over 1e-3;
    // at 2e295 none).
    EXPECT_LE(agreement.differ * 100, own->counts.size()) << what;
    EXPECT_LE(agreement.smooth_differ * 100, own->counts.size()) << what;
  }
}

// The explorer draws a zoom's preview against the previous view's orbit
// after that view's own render built its BLA table: the zoom reads that
// table (built for a wider view, so valid for the narrower one, its radii
// the smaller) instead of building one (at 1e50, 32 ms instead of 283:
// bench/serve), its counts still the view's own but for rounding, and the
// orbit's own view still finds its table. The table here is a hundred
// times wider than the zoom's.
TEST(NearbyOrbit, AZoomReadsTheTableAWiderViewBuilt) {
  const EscapeParams deep = view_at(centre_re, centre_im, "1e12"), wider = view_at(centre_re, centre_im, "1e10");
  EscapeParams after =
      view_at("-0.743643887036558704752191506114774", "0.131825904204911970493132056385139", "2e12");
  after.vector_perturbation = false;  // every pixel in the BLA loop, where the skips show
  auto orbit = compute_reference_orbit(deep);
  ASSERT_TRUE(orbit) << orbit.error().message();
  auto wider_kept = render_escape_time(wider, *orbit);  // builds the table, kept with the orbit
  // The same orbit from its bytes, which carry no table: the zoom builds its own.
  auto bare = deserialize_reference_orbit(serialize_reference_orbit(*orbit));
  ASSERT_TRUE(wider_kept && bare);
  auto with_kept = render_escape_time_nearby(after, *orbit);
  auto with_own_table = render_escape_time_nearby(after, *bare);
  auto own = render_escape_time(after);
  ASSERT_TRUE(with_kept && with_own_table && own);
  for (const EscapeField* field : {&*with_kept, &*with_own_table}) {
    const Agreement agreement = compare(*own, *field);
    EXPECT_GT(agreement.escaped, own->counts.size() / 4);
    EXPECT_LE(agreement.differ * 100, own->counts.size());
  }
  EXPECT_GT(with_kept->stats.skipped, 0u);
  // The table stays the wider view's: its render against the orbit again,
  // and against the bare copy (its own table), give the same counts.
  auto wider_again = render_escape_time(wider, *orbit);
  auto wider_bare = render_escape_time(wider, *bare);
  ASSERT_TRUE(wider_again && wider_bare);
  EXPECT_EQ(wider_again->counts, wider_kept->counts);
  EXPECT_EQ(wider_again->counts, wider_bare->counts);
}

// The restart series left out (the explorer's previews): the same counts but
// for rounding, the pixels taking BLA steps where the series would skip.
TEST(NearbyOrbit, ARenderWithoutTheRestartSeriesHasTheSameCounts) {
  EscapeParams p = view_at(centre_re, centre_im, "1e12");
  p.width = 64;
  p.height = 48;
  auto with_series = render_escape_time(p);
  p.restart_series = false;
  auto without = render_escape_time(p);
  ASSERT_TRUE(with_series && without);
  const Agreement agreement = compare(*with_series, *without);
  EXPECT_LE(agreement.differ * 100, with_series->counts.size());
  EXPECT_LE(agreement.largest, 2u);
}

TEST(NearbyOrbit, AnOrbitThatCannotServeIsRefused) {
  auto orbit = compute_reference_orbit(view_at(centre_re, centre_im, "1e12"));
  ASSERT_TRUE(orbit);
  // Its centre 30 pixels left of the view's: outside a picture 40 wide.
  const EscapeParams outside = view_at("-0.743643887035158704752191506114774", centre_im, "2e12");
  EXPECT_EQ(check_orbit_nearby(*orbit, outside).error().message(),
            "the reference orbit's centre lies outside the view");
  EXPECT_FALSE(render_escape_time_nearby(outside, *orbit));
  // 1e30 needs 181 bits, 60 more than the orbit's 121.
  auto deeper = check_orbit_nearby(*orbit, view_at(centre_re, centre_im, "1e30"));
  ASSERT_FALSE(deeper);
  EXPECT_NE(deeper.error().message().find("bits"), std::string::npos) << deeper.error().message();
  EscapeParams cubic = view_at(centre_re, centre_im, "2e12");
  cubic.power = 3;
  EXPECT_FALSE(check_orbit_nearby(*orbit, cubic));
  EscapeParams wide = view_at(centre_re, centre_im, "2e12");
  wide.wide_precision = WidePrecision::sensitive_pixels;
  EXPECT_NE(check_orbit_nearby(*orbit, wide).error().message().find("106-bit"), std::string::npos);
  auto doubles_only = compute_reference_orbit(view_at(centre_re, centre_im, "1e289"));
  ASSERT_TRUE(doubles_only);
  EXPECT_FALSE(check_orbit_nearby(*doubles_only, view_at(centre_re, centre_im, "2e295")));
  EXPECT_TRUE(check_orbit_nearby(ReferenceOrbit{}, view_at("-0.75", "0.1", "10")));  // shallow: needs none
  // Stopped at 2000 iterations without escaping: no use to a view of 3000.
  auto stopped = compute_reference_orbit(view_at(centre_re, centre_im, "1e12", 2000));
  ASSERT_TRUE(stopped);
  ASSERT_EQ(stopped->length(), 2000u);
  auto short_orbit = check_orbit_nearby(*stopped, view_at(centre_re, centre_im, "2e12"));
  ASSERT_FALSE(short_orbit);
  EXPECT_NE(short_orbit.error().message().find("without escaping"), std::string::npos);
}

}  // namespace
}  // namespace glint::escape
