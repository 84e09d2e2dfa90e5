// The CIE 1931 colour-matching functions and visible wavelengths.

#include <glint/color/spectrum.h>

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace glint::color {
namespace {

TEST(Cmf, TableCoversTheVisibleRangeIn5nmSteps) {
  const auto table = cie1931_table();
  ASSERT_EQ(table.size(), 81u);
  for (std::size_t i = 0; i < table.size(); ++i) EXPECT_EQ(table[i].nm, 380.0 + 5.0 * static_cast<double>(i));
}

TEST(Cmf, SumsMatchCie015Table) {
  // CIE 015:2004 Table T.4 prints the sums of its 5 nm columns:
  // 21.371524, 21.371327, 21.371540. A mistyped entry would change them.
  double x = 0, y = 0, z = 0;
  for (const CmfSample& s : cie1931_table()) {
    x += s.x;
    y += s.y;
    z += s.z;
  }
  EXPECT_NEAR(x, 21.371524, 1.5e-6);
  EXPECT_NEAR(y, 21.371327, 1.5e-6);
  EXPECT_NEAR(z, 21.371540, 1.5e-6);
}

TEST(Cmf, PublishedValues) {
  // y-bar is the photopic luminous efficiency V(lambda): 1 at 555 nm and
  // 0.503 at both 510 and 610 nm (CIE 015:2004 Table T.4).
  EXPECT_EQ(cie1931_cmf(555).y, 1.0);
  EXPECT_NEAR(cie1931_cmf(510).y, 0.503, 1e-12);
  EXPECT_NEAR(cie1931_cmf(610).y, 0.503, 1e-12);
  EXPECT_NEAR(cie1931_cmf(600).x, 1.0622, 1e-12);  // x-bar's long-wave peak row
  EXPECT_NEAR(cie1931_cmf(445).z, 1.7826, 1e-12);  // z-bar's peak row
  EXPECT_NEAR(cie1931_cmf(380).x, 0.001368, 1e-12);
  EXPECT_NEAR(cie1931_cmf(780).y, 0.000015, 1e-12);
  // Interpolation half-way between 550 and 555 nm.
  EXPECT_NEAR(cie1931_cmf(552.5).y, (0.994950 + 1.0) / 2.0, 1e-12);
  // Chromaticities of the spectral locus published with the table: 520 nm at
  // (0.07430, 0.83380), 700 nm at (0.73469, 0.26531).
  for (const auto& [nm, cx, cy] : {std::tuple{520.0, 0.07430, 0.83380}, std::tuple{700.0, 0.73469, 0.26531}}) {
    const Xyz xyz = cie1931_cmf(nm);
    const double sum = xyz.x + xyz.y + xyz.z;
    EXPECT_NEAR(xyz.x / sum, cx, 5e-5) << nm;
    EXPECT_NEAR(xyz.y / sum, cy, 5e-5) << nm;
  }
  // Outside the table, nothing.
  EXPECT_EQ(cie1931_cmf(379.9), Xyz{});
  EXPECT_EQ(cie1931_cmf(780.1), Xyz{});
}

TEST(Cmf, EqualEnergyWhiteHasEqualTristimulusValues) {
  // The CIE scaled x-bar, y-bar and z-bar to equal areas, so illuminant E
  // sits at chromaticity (1/3, 1/3).
  double x = 0, y = 0, z = 0;
  for (double nm = 380; nm <= 780; nm += 1) {
    const Xyz s = cie1931_cmf(nm);
    x += s.x;
    y += s.y;
    z += s.z;
  }
  EXPECT_NEAR(x / (x + y + z), 1.0 / 3.0, 1e-4);
  EXPECT_NEAR(y / (x + y + z), 1.0 / 3.0, 1e-4);
}

TEST(Wavelength, EverySpectralColorIsOutOfGamutAndMappedToFullBrightness) {
  for (double nm = 380; nm <= 780; nm += 0.5) {
    const Result<SpectralColor> color = wavelength_to_color(nm);
    ASSERT_TRUE(color.ok()) << nm;
    EXPECT_TRUE(color->out_of_gamut) << nm;
    EXPECT_GT(color->white_added, 0.0) << nm;
    const double lowest = std::min({color->linear.x, color->linear.y, color->linear.z});
    const double highest = std::max({color->linear.x, color->linear.y, color->linear.z});
    EXPECT_NEAR(lowest, 0.0, 1e-12) << nm;
    EXPECT_NEAR(highest, 1.0, 1e-12) << nm;
    // The mapping is exact_linear + white, scaled: undo it and compare.
    const glm::dvec3 unmapped =
        color->linear *
            (std::max({color->exact_linear.x, color->exact_linear.y, color->exact_linear.z}) + color->white_added) -
        glm::dvec3(color->white_added);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(unmapped[i], color->exact_linear[i], 1e-12) << nm;
  }
}

TEST(Wavelength, HuesFollowTheSpectrum) {
  // Red at 650 nm, green at 530 nm and blue-violet at 450 nm dominate their
  // channel; yellow near 575 nm has red and green both strong.
  const auto rgb = [](double nm) { return wavelength_to_color(nm)->rgb; };
  EXPECT_NEAR(rgb(650).r, 1.0, 1e-12);
  EXPECT_NEAR(rgb(650).g, 0.0, 1e-12);
  EXPECT_NEAR(rgb(530).g, 1.0, 1e-12);
  EXPECT_NEAR(rgb(450).b, 1.0, 1e-12);
  EXPECT_GT(rgb(575).r, 0.8);
  EXPECT_GT(rgb(575).g, 0.8);
  EXPECT_LT(rgb(575).b, 0.1);
}

TEST(Wavelength, OutsideTheVisibleRangeIsAnError) {
  for (double nm : {379.0, 780.5, 900.0, -1.0, std::nan("")}) {
    const Result<SpectralColor> color = wavelength_to_color(nm);
    ASSERT_FALSE(color.ok()) << nm;
    EXPECT_NE(color.error().what.find("380..780"), std::string::npos);
  }
}

TEST(Bands, TheCoursesSevenBandsTileItsRange) {
  const auto bands = course_bands();
  ASSERT_EQ(bands.size(), 7u);
  EXPECT_EQ(bands.front().min_nm, course_min_nm);
  EXPECT_EQ(bands.back().max_nm, course_max_nm);
  for (std::size_t i = 1; i < bands.size(); ++i) EXPECT_EQ(bands[i].min_nm, bands[i - 1].max_nm);
  const char* names[] = {"violet", "indigo", "blue", "green", "yellow", "orange", "red"};
  for (std::size_t i = 0; i < bands.size(); ++i) {
    EXPECT_EQ(bands[i].name, names[i]);
    EXPECT_EQ(band_name(bands[i].band), names[i]);
    EXPECT_EQ(band_of((bands[i].min_nm + bands[i].max_nm) / 2), bands[i].band);
    EXPECT_EQ(band_of(bands[i].min_nm), bands[i].band);
  }
  EXPECT_EQ(band_of(700), Band::red);
  EXPECT_EQ(band_of(550), Band::green);
  EXPECT_EQ(band_of(399.9), std::nullopt);
  EXPECT_EQ(band_of(700.1), std::nullopt);
}

}  // namespace
}  // namespace glint::color
