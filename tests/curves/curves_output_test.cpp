// Curves in files: CSV and SVG round trips, SVG path reading, the anti-aliased plotter.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glint/core/png.h>
#include <glint/curves/curve_io.h>
#include <glint/curves/generator_curve.h>
#include <glint/curves/lsystem.h>
#include <glint/curves/plot.h>

#include "support/cli_runner.h"

namespace glint::curves {
namespace {

TEST(CurveCsv, RoundTripsEveryBitAndSeparatesStrokes) {
  auto plant = builtin_lsystem_curve("plant", 2);
  ASSERT_TRUE(plant);
  auto read = parse_curve_csv(curve_to_csv(plant->curve), "plant.csv");
  ASSERT_TRUE(read) << read.error().message();
  ASSERT_EQ(read->polylines.size(), plant->curve.polylines.size());
  for (std::size_t i = 0; i < read->polylines.size(); ++i)
    EXPECT_EQ(read->polylines[i].points, plant->curve.polylines[i].points);
}

TEST(CurveCsv, AcceptsHeadersCommentsAndOtherSeparators) {
  auto curve = parse_curve_csv("x,y\n# a comment\n0,0\r\n1;2\n3\t4\n  5 6 \n", "in.csv");
  ASSERT_TRUE(curve) << curve.error().message();
  EXPECT_EQ(curve->polylines.front().points, (std::vector<glm::dvec2>{{0, 0}, {1, 2}, {3, 4}, {5, 6}}));
  auto bad = parse_curve_csv("0,0\n1,nan\n", "in.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().where, "in.csv:2");
  EXPECT_FALSE(parse_curve_csv("", "empty.csv"));
}

TEST(CurveSvg, RoundTripsToTenDigits) {
  auto koch = generator_curve(*parse_initiator("triangle"), *parse_generator("koch"), 3);
  ASSERT_TRUE(koch);
  auto read = parse_curve_svg(curve_to_svg(koch->curve), "koch.svg");
  ASSERT_TRUE(read) << read.error().message();
  const auto& a = read->polylines.front().points;
  const auto& b = koch->curve.polylines.front().points;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].x, b[i].x, 1e-9);
    EXPECT_NEAR(a[i].y, b[i].y, 1e-9);
  }
}

TEST(CurveSvg, ReadsPathsPolygonsAndLines) {
  const std::string svg =
      "<svg><!-- <polyline points='9,9'/> -->"
      "<path d='M0 0 L1 0 l0,-1 h-1 z M5,5 7,5 V3'/>"
      "<polygon points='0,0 2,0 2,-2'/>"
      "<line x1='0' y1='0' x2='3' y2='-4'/></svg>";
  auto curve = parse_curve_svg(svg, "test.svg");
  ASSERT_TRUE(curve) << curve.error().message();
  ASSERT_EQ(curve->polylines.size(), 4u);
  // SVG's y points down; glint's up.
  EXPECT_EQ(curve->polylines[0].points, (std::vector<glm::dvec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}));
  EXPECT_EQ(curve->polylines[1].points, (std::vector<glm::dvec2>{{5, -5}, {7, -5}, {7, -3}}));
  EXPECT_EQ(curve->polylines[2].points, (std::vector<glm::dvec2>{{0, 0}, {2, 0}, {2, 2}, {0, 0}}));
  EXPECT_EQ(curve->polylines[3].points, (std::vector<glm::dvec2>{{0, 0}, {3, 4}}));
  auto curved = parse_curve_svg("<svg>\n<path d='M0 0 C 1 1 2 2 3 3'/></svg>", "c.svg");
  ASSERT_FALSE(curved);
  EXPECT_NE(curved.error().what.find("'C'"), std::string::npos);
  EXPECT_EQ(curved.error().where, "c.svg:2:1");
  EXPECT_FALSE(parse_curve_svg("<svg></svg>", "none.svg"));
}

TEST(CurvePlot, AntiAliasedLineHasTheRequestedWidth) {
  // A horizontal segment across a 200 x 200 picture, through pixel centres' row boundaries.
  const Curve line{{Polyline{{{0, 0}, {1, 1}}}, Polyline{{{0, 0.5}, {1, 0.5}}}}};
  PlotStyle style;
  style.size = 200;
  style.margin = 0;
  style.stroke_width = 3;
  auto image = plot_curve(line, style);
  ASSERT_TRUE(image);
  EXPECT_EQ(image->width, 200);
  EXPECT_EQ(image->height, 200);
  // The horizontal line sits at y = 100 pixels: rows 98..101 are covered 0.5, 1, 1, 0.5.
  const int column = 20;
  EXPECT_EQ(image->pixel(column, 97)[0], 255);
  EXPECT_EQ(image->pixel(column, 98)[0], 127);
  EXPECT_EQ(image->pixel(column, 99)[0], 0);
  EXPECT_EQ(image->pixel(column, 100)[0], 0);
  EXPECT_EQ(image->pixel(column, 101)[0], 127);
  EXPECT_EQ(image->pixel(column, 102)[0], 255);
  // The diagonal has grey levels between (anti-aliasing) and its ink adds up to its area.
  double ink = 0;
  int greys = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const int v = image->pixel(x, y)[0];
      if (std::abs(x + y - 199) > 10) continue;  // near the diagonal only (y runs down)
      if (x > 40 && x < 160) ink += (255 - v) / 255.0;
      greys += v > 0 && v < 255;
    }
  EXPECT_GT(greys, 100);
  // The diagonal between x = 40 and 160 (less the crossing) is 120 sqrt(2) long and 3 wide.
  EXPECT_NEAR(ink, 120 * std::sqrt(2.0) * 3, 40);
}

TEST(CurvePlot, AspectKeptAndLimitsChecked) {
  auto koch = generator_curve(*parse_initiator("segment"), *parse_generator("koch"), 4);
  ASSERT_TRUE(koch);
  PlotStyle style;
  style.size = 300;
  auto image = plot_curve(koch->curve, style);
  ASSERT_TRUE(image);
  EXPECT_EQ(image->width, 300);
  EXPECT_EQ(image->height, std::lround(std::sqrt(3.0) / 6 * 300 * 0.92 + 300 * 0.08));
  style.size = 100000;
  EXPECT_FALSE(plot_curve(koch->curve, style));
  style.size = 300;
  style.stroke_width = 0;
  EXPECT_FALSE(plot_curve(koch->curve, style));
  EXPECT_FALSE(plot_curve(Curve{{Polyline{{{1, 1}, {1, 1}}}}}, PlotStyle{}));
}

TEST(CurveFiles, WritesByExtensionAndRefusesUnknownOnes) {
  auto hilbert = builtin_lsystem_curve("sierpinski", 2);
  ASSERT_TRUE(hilbert);
  PlotStyle style;
  style.size = 64;
  const std::string png = test::scratch_path("curves_output_sierpinski.png");
  ASSERT_TRUE(write_curve_file(png, hilbert->curve, style));
  auto image = read_png_rgba8(png);
  ASSERT_TRUE(image);
  EXPECT_EQ(std::max(image->width, image->height), 64);
  const std::string csv = test::scratch_path("curves_output_sierpinski.csv");
  ASSERT_TRUE(write_curve_file(csv, hilbert->curve, style));
  auto back = read_curve_file(csv);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->polylines.front().points, hilbert->curve.polylines.front().points);
  const std::string bad = test::scratch_path("curves_output_sierpinski.txt");
  EXPECT_FALSE(write_curve_file(bad, hilbert->curve, style));
  EXPECT_FALSE(std::filesystem::exists(bad));
  EXPECT_FALSE(read_curve_file(png));
}

}  // namespace
}  // namespace glint::curves
