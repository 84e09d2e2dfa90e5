// XYZ and L*a*b* against published values.

#include <glint/color/cie.h>

#include <cmath>

#include <gtest/gtest.h>

#include <glint/color/srgb.h>

namespace glint::color {
namespace {

TEST(Srgb, TransferFunctionKnotsAndInverse) {
  // IEC 61966-2-1: the linear toe meets the power curve at 0.04045 encoded,
  // 0.0031308 linear; the curve passes through (0.5, 0.214041).
  EXPECT_NEAR(srgb_to_linear(0.04045), 0.04045 / 12.92, 1e-12);
  EXPECT_NEAR(srgb_to_linear(0.5), 0.214041, 1e-6);
  EXPECT_NEAR(linear_to_srgb(0.214041), 0.5, 1e-6);
  EXPECT_NEAR(linear_to_srgb(0.0031308), 0.0031308 * 12.92, 1e-7);
  EXPECT_EQ(srgb_to_linear(0.0), 0.0);
  EXPECT_NEAR(srgb_to_linear(1.0), 1.0, 1e-15);
  for (int i = -1000; i <= 2000; ++i) {
    const double encoded = i / 1000.0;
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(encoded)), encoded, 1e-12);
  }
  EXPECT_EQ(linear_to_srgb8(glm::vec3(0.2145f, 0.0f, 1.0f)),
            (std::array<std::uint8_t, 3>{128, 0, 255}));  // 0.2145 encodes to 0.5006
}

TEST(Xyz, MatrixMatchesIec61966) {
  // IEC 61966-2-1:1999, section 5.2, publishes the sRGB -> XYZ matrix to four
  // decimals; ours is derived from the primaries and white, so agrees to
  // within rounding of those four decimals.
  const double published[3][3] = {{0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
  const glm::dmat3& m = linear_srgb_to_xyz_matrix();
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      EXPECT_NEAR(m[column][row], published[row][column], 0.6e-4) << row << "," << column;
    }
  }
  // The inverse published in the same standard: 3.2406 -1.5372 -0.4986 /
  // -0.9689 1.8758 0.0415 / 0.0557 -0.2040 1.0570.
  const double inverse[3][3] = {{3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
  const glm::dmat3& mi = xyz_to_linear_srgb_matrix();
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      EXPECT_NEAR(mi[column][row], inverse[row][column], 4e-4) << row << "," << column;
    }
  }
}

TEST(Xyz, WhiteIsD65) {
  // D65 at (x, y) = (0.3127, 0.3290): X = x / y, Z = (1 - x - y) / y.
  const Xyz white = rgb_to_xyz({1, 1, 1});
  EXPECT_NEAR(white.x, 0.3127 / 0.3290, 1e-12);
  EXPECT_NEAR(white.y, 1.0, 1e-12);
  EXPECT_NEAR(white.z, (1 - 0.3127 - 0.3290) / 0.3290, 1e-12);
  // The usual four-decimal D65 white, 0.95047, 1, 1.08883 (CIE 15 via ASTM E308).
  EXPECT_NEAR(white.x, 0.95047, 2e-5);
  EXPECT_NEAR(white.z, 1.08883, 3e-4);
  const Xyz black = rgb_to_xyz({0, 0, 0});
  EXPECT_EQ(black.x, 0.0);
  EXPECT_EQ(black.y, 0.0);
  EXPECT_EQ(black.z, 0.0);
}

TEST(Xyz, PrimariesHaveTheirChromaticities) {
  const struct {
    Rgb rgb;
    double x, y;
  } primaries[] = {{{1, 0, 0}, 0.64, 0.33}, {{0, 1, 0}, 0.30, 0.60}, {{0, 0, 1}, 0.15, 0.06}};
  for (const auto& p : primaries) {
    const Xyz xyz = rgb_to_xyz(p.rgb);
    const double sum = xyz.x + xyz.y + xyz.z;
    EXPECT_NEAR(xyz.x / sum, p.x, 1e-12);
    EXPECT_NEAR(xyz.y / sum, p.y, 1e-12);
  }
}

TEST(Lab, ClosedFormValues) {
  EXPECT_NEAR(xyz_to_lab(d65_white()).l, 100.0, 1e-12);
  EXPECT_NEAR(xyz_to_lab(d65_white()).a, 0.0, 1e-12);
  EXPECT_NEAR(xyz_to_lab(d65_white()).b, 0.0, 1e-12);
  // At the knee Y = (6/29)^3 both branches give L* = 116 * 6/29 - 16 = 8.
  const double knee = std::pow(6.0 / 29.0, 3.0);
  EXPECT_NEAR(xyz_to_lab({knee * d65_white().x, knee, knee * d65_white().z}).l, 8.0, 1e-9);
  // Below the knee L* = (29/3)^3 Y (CIE 15:2004 eq. 8.1).
  EXPECT_NEAR(xyz_to_lab({0.001 * d65_white().x, 0.001, 0.001 * d65_white().z}).l, std::pow(29.0 / 3.0, 3.0) * 0.001,
              1e-9);
  // Middle grey: Y = 0.18 gives L* = 116 * 0.18^(1/3) - 16 = 49.496.
  EXPECT_NEAR(xyz_to_lab({0.18 * d65_white().x, 0.18, 0.18 * d65_white().z}).l, 49.4961, 1e-4);
}

TEST(Lab, PublishedValuesOfTheSrgbPrimaries) {
  // The widely published L*a*b* (D65) of the sRGB primaries, e.g. by Bruce
  // Lindbloom's CIE colour calculator: red 53.24, 80.09, 67.20; green 87.73,
  // -86.18, 83.18; blue 32.30, 79.19, -107.86.
  const struct {
    Rgb rgb;
    Lab lab;
  } references[] = {
      {{1, 0, 0}, {53.24, 80.09, 67.20}}, {{0, 1, 0}, {87.73, -86.18, 83.18}}, {{0, 0, 1}, {32.30, 79.19, -107.86}}};
  for (const auto& reference : references) {
    const Lab lab = xyz_to_lab(rgb_to_xyz(reference.rgb));
    EXPECT_NEAR(lab.l, reference.lab.l, 0.01);
    EXPECT_NEAR(lab.a, reference.lab.a, 0.01);
    EXPECT_NEAR(lab.b, reference.lab.b, 0.01);
  }
}

TEST(Lab, RoundTripsOverADenseXyzGrid) {
  constexpr int steps = 30;
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      for (int k = 0; k <= steps; ++k) {
        const Xyz xyz{1.2 * i / steps, 1.2 * j / steps, 1.2 * k / steps};
        const Xyz back = lab_to_xyz(xyz_to_lab(xyz));
        EXPECT_NEAR(back.x, xyz.x, 1e-12);
        EXPECT_NEAR(back.y, xyz.y, 1e-12);
        EXPECT_NEAR(back.z, xyz.z, 1e-12);
        const Rgb rgb = xyz_to_rgb(xyz);  // unclamped, so invertible everywhere
        const Xyz again = rgb_to_xyz(rgb);
        EXPECT_NEAR(again.x, xyz.x, 1e-12);
        EXPECT_NEAR(again.y, xyz.y, 1e-12);
        EXPECT_NEAR(again.z, xyz.z, 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace glint::color
