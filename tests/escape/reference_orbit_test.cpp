// The reference orbit as a value: a render against the orbit it would
// compute is the same render, the bytes round-trip, a deeper frame's orbit
// serves a shallower frame at the same centre, and an orbit that does not
// serve a view is refused with the reason.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <thread>
#include <vector>

#include <glint/escape/escape_time.h>
#include <glint/escape/reference_orbit.h>

namespace glint::escape {
namespace {

// A point near the seahorse valley: by zoom 1e12 (pixel spacing 1e-13, a
// perturbation view) its pixels escape after 1900 to 3000 iterations.
const char* const centre_re = "-0.743643887037158704752191506114774";
const char* const centre_im = "0.131825904205311970493132056385139";

EscapeParams deep_view(const std::string& zoom, std::uint32_t iterations = 3000) {
  EscapeParams p;
  p.view = View{centre_re, centre_im, zoom};
  p.width = 40;
  p.height = 30;
  p.max_iterations = iterations;
  p.smooth = true;
  p.threads = 2;
  return p;
}

std::size_t escaped(const EscapeField& field) {
  std::size_t n = 0;
  for (std::uint32_t c : field.counts) n += c != never_escaped ? 1 : 0;
  return n;
}

TEST(ReferenceOrbit, RenderingAgainstItsOwnOrbitIsTheSameRender) {
  const EscapeParams p = deep_view("1e12");
  auto own = render_escape_time(p);
  auto orbit = compute_reference_orbit(p);
  ASSERT_TRUE(own && orbit) << (own ? orbit.error().message() : own.error().message());
  ASSERT_FALSE(orbit->empty());
  EXPECT_EQ(orbit->length(), own->stats.reference_length);
  EXPECT_EQ(orbit->precision_bits(), own->stats.reference_precision_bits);
  auto given = render_escape_time(p, *orbit);
  ASSERT_TRUE(given) << given.error().message();
  EXPECT_GT(escaped(*own), own->counts.size() / 4);  // a view with structure, not one flat colour
  EXPECT_EQ(given->counts, own->counts);
  EXPECT_EQ(given->smooth, own->smooth);
}

TEST(ReferenceOrbit, BytesRoundTripToTheSameRender) {
  for (const char* zoom : {"1e12", "1e295"}) {  // doubles, and FloatExp past 1e290 (its own copy)
    const EscapeParams p = deep_view(zoom, 3000);
    auto orbit = compute_reference_orbit(p);
    ASSERT_TRUE(orbit) << orbit.error().message();
    const std::vector<std::uint8_t> bytes = serialize_reference_orbit(*orbit);
    EXPECT_GT(bytes.size(), 16 * orbit->length());
    auto back = deserialize_reference_orbit(bytes);
    ASSERT_TRUE(back) << back.error().message();
    EXPECT_EQ(back->length(), orbit->length());
    EXPECT_EQ(serialize_reference_orbit(*back), bytes);
    auto own = render_escape_time(p);
    auto sent = render_escape_time(p, *back);
    ASSERT_TRUE(own && sent);
    EXPECT_EQ(sent->counts, own->counts) << zoom;
    EXPECT_EQ(sent->smooth, own->smooth) << zoom;
  }
}

TEST(ReferenceOrbit, TheDeepestFramesOrbitServesTheShallowerFrames) {
  auto deepest = compute_reference_orbit(deep_view("1e25"));
  ASSERT_TRUE(deepest);
  const EscapeParams shallow = deep_view("1e12");
  EXPECT_TRUE(check_orbit_serves(*deepest, shallow));
  auto own = render_escape_time(shallow);
  auto shared = render_escape_time(shallow, *deepest);
  ASSERT_TRUE(own && shared) << (own ? shared.error().message() : own.error().message());
  // The orbit at more bits is the more accurate one: the counts agree but for
  // pixels a rounding moves, far below one in a hundred.
  std::size_t differ = 0;
  for (std::size_t i = 0; i < own->counts.size(); ++i) differ += own->counts[i] != shared->counts[i] ? 1 : 0;
  EXPECT_LE(differ * 100, own->counts.size());
}

TEST(ReferenceOrbit, AnOrbitThatDoesNotServeTheViewIsRefused) {
  auto shallow = compute_reference_orbit(deep_view("1e12"));
  ASSERT_TRUE(shallow);
  auto too_few_bits = render_escape_time(deep_view("1e45"), *shallow);
  ASSERT_FALSE(too_few_bits);
  EXPECT_NE(too_few_bits.error().message().find("bits"), std::string::npos) << too_few_bits.error().message();
  EscapeParams elsewhere = deep_view("1e12");
  elsewhere.view.re += "1";
  EXPECT_NE(check_orbit_serves(*shallow, elsewhere).error().message().find("centre"), std::string::npos);
  EXPECT_FALSE(check_orbit_serves(*shallow, deep_view("1e12", 2500)));
  EscapeParams cubic = deep_view("1e12");
  cubic.power = 3;
  EXPECT_FALSE(check_orbit_serves(*shallow, cubic));
  auto extended_view = deep_view("1e295", 3000);
  auto doubles_only = compute_reference_orbit(deep_view("1e280", 3000));
  ASSERT_TRUE(doubles_only);
  EXPECT_FALSE(check_orbit_serves(*doubles_only, extended_view));
}

TEST(ReferenceOrbit, CutOrCorruptBytesAreRefused) {
  auto orbit = compute_reference_orbit(deep_view("1e12", 500));
  ASSERT_TRUE(orbit);
  std::vector<std::uint8_t> bytes = serialize_reference_orbit(*orbit);
  for (std::size_t size : {std::size_t{0}, std::size_t{7}, std::size_t{30}, bytes.size() / 2, bytes.size() - 1}) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size));
    EXPECT_FALSE(deserialize_reference_orbit(cut)) << size;
  }
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(deserialize_reference_orbit(longer));
  std::vector<std::uint8_t> other = bytes;
  other[0] = 'X';
  auto refused = deserialize_reference_orbit(other);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message(), "not a glint reference orbit");
}

TEST(ReferenceOrbit, ShallowViewsNeedNone) {
  EscapeParams p;
  p.width = 32;
  p.height = 24;
  auto needs = needs_reference_orbit(p);
  ASSERT_TRUE(needs);
  EXPECT_FALSE(*needs);
  auto orbit = compute_reference_orbit(p);
  ASSERT_TRUE(orbit);
  EXPECT_TRUE(orbit->empty());
  auto back = deserialize_reference_orbit(serialize_reference_orbit(*orbit));
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->empty());
  auto plain = render_escape_time(p);
  auto given = render_escape_time(p, *orbit);
  ASSERT_TRUE(plain && given);
  EXPECT_EQ(plain->counts, given->counts);
  EXPECT_TRUE(*needs_reference_orbit(deep_view("1e12")));
}

// A poster's bands, rendered apart (at rows that cut across the renderer's
// tiles) and stacked, are the whole render: shallow (direct), deep in
// doubles (the vector kernel, and the scalar loops with distance
// estimates), and past 1e290 (FloatExp).
TEST(ReferenceOrbit, BandsOfRowsStackUpToTheWholeRender) {
  struct Case {
    const char* zoom;
    bool distance;
  };
  for (const Case& c : {Case{"1e3", false}, Case{"1e12", false}, Case{"1e12", true}, Case{"1e295", false}}) {
    EscapeParams p = deep_view(c.zoom);
    p.width = 37;
    p.height = 45;
    p.distance = c.distance;
    auto whole = render_escape_time(p);
    auto orbit = compute_reference_orbit(p);
    ASSERT_TRUE(whole && orbit);
    std::vector<std::uint32_t> counts;
    std::vector<float> smooth, distance;
    for (int first = 0; first < p.height; first += 7) {
      const int rows = std::min(7, p.height - first);
      auto band = render_escape_rows(p, *orbit, first, rows);
      ASSERT_TRUE(band) << band.error().message();
      ASSERT_EQ(band->height, rows);
      counts.insert(counts.end(), band->counts.begin(), band->counts.end());
      smooth.insert(smooth.end(), band->smooth.begin(), band->smooth.end());
      distance.insert(distance.end(), band->distance.begin(), band->distance.end());
    }
    EXPECT_EQ(counts, whole->counts) << c.zoom << (c.distance ? " distance" : "");
    EXPECT_EQ(smooth, whole->smooth) << c.zoom;
    EXPECT_EQ(distance, whole->distance) << c.zoom;
  }
}

// The orbit keeps the BLA table of the last pixel spacing rendered against
// it: bands of two views of different spacings, rendered in turn (the kept
// table replaced at every band) and then from two threads at once, each
// stack up to their own whole render.
TEST(ReferenceOrbit, BandsOfTwoSpacingsInTurnAgainstOneOrbit) {
  for (const auto& zooms : {std::array<const char*, 2>{"3e12", "1e12"}, std::array<const char*, 2>{"4e295", "1e295"}}) {
    std::array<EscapeParams, 2> views{deep_view(zooms[0]), deep_view(zooms[1])};
    views[1].width = 37;
    auto orbit = compute_reference_orbit(views[0]);  // the deeper view's serves both
    ASSERT_TRUE(orbit) << orbit.error().message();
    auto bands = [&](int v, int first) {
      auto band = render_escape_rows(views[std::size_t(v)], *orbit, first, std::min(6, views[std::size_t(v)].height - first));
      EXPECT_TRUE(band) << band.error().message();
      return band ? band->counts : std::vector<std::uint32_t>{};
    };
    std::array<std::vector<std::uint32_t>, 2> in_turn, threaded;
    for (int first = 0; first < views[0].height; first += 6)
      for (int v : {0, 1}) {
        const auto counts = bands(v, first);
        in_turn[std::size_t(v)].insert(in_turn[std::size_t(v)].end(), counts.begin(), counts.end());
      }
    std::array<std::thread, 2> threads;
    for (int v : {0, 1})
      threads[std::size_t(v)] = std::thread([&, v] {
        for (int first = 0; first < views[std::size_t(v)].height; first += 6) {
          const auto counts = bands(v, first);
          threaded[std::size_t(v)].insert(threaded[std::size_t(v)].end(), counts.begin(), counts.end());
        }
      });
    for (std::thread& t : threads) t.join();
    for (int v : {0, 1}) {
      auto whole = render_escape_time(views[std::size_t(v)]);
      ASSERT_TRUE(whole);
      EXPECT_EQ(in_turn[std::size_t(v)], whole->counts) << zooms[std::size_t(v)] << " in turn";
      EXPECT_EQ(threaded[std::size_t(v)], whole->counts) << zooms[std::size_t(v)] << " from two threads";
    }
  }
}

TEST(ReferenceOrbit, PostersHaveLimitsOfTheirOwn) {
  EscapeParams poster = deep_view("1e12");
  poster.width = 32768;
  poster.height = 32768;  // 2^30 pixels: past max_image_pixels as one image
  EXPECT_FALSE(render_escape_time(poster));
  auto orbit = compute_reference_orbit(poster);
  ASSERT_TRUE(orbit) << orbit.error().message();
  auto band = render_escape_rows(poster, *orbit, 16384, 1);
  ASSERT_TRUE(band) << band.error().message();
  EXPECT_EQ(band->counts.size(), 32768u);
  EXPECT_FALSE(render_escape_rows(poster, *orbit, 32768, 1));  // past the last row
  EXPECT_FALSE(render_escape_rows(poster, *orbit, 0, 16384));  // a band past max_image_pixels
  poster.height = max_poster_side + 1;
  EXPECT_FALSE(render_escape_rows(poster, *orbit, 0, 1));
  EscapeParams wide = deep_view("1e12");
  wide.wide_precision = WidePrecision::sensitive_pixels;
  auto wide_orbit = compute_reference_orbit(wide);
  ASSERT_TRUE(wide_orbit);
  EXPECT_TRUE(render_escape_rows(wide, *wide_orbit, 0, wide.height));  // the whole image: allowed
  EXPECT_FALSE(render_escape_rows(wide, *wide_orbit, 0, 5));
}

}  // namespace
}  // namespace glint::escape
