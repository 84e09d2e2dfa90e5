// glint color, end to end.

#include <algorithm>

#include <gtest/gtest.h>

#include <glint/color/notation.h>

#include "support/cli_runner.h"

namespace glint::test {
namespace {

TEST(CliColor, ConvertsTheCoursesExercise) {
  CliRun run = run_glint({"color", "rgb:0.3,0.2,0.4", "--to", "cmyk"});
  EXPECT_EQ(run.exit_status, 0) << run.err;
  EXPECT_EQ(run.out, "cmyk:0.1,0.2,0,0.6\n");
  EXPECT_EQ(run.err, "");
  CliRun back = run_glint({"color", "cmyk:0.3,0.2,0.4,0.3", "--to", "rgb"});
  EXPECT_EQ(back.exit_status, 0) << back.err;
  EXPECT_EQ(back.out, "rgb:0.4,0.5,0.3\n");
}

TEST(CliColor, OutputFeedsBackIn) {
  // An 8-bit colour survives a trip through every finer space exactly.
  for (const char* space :
       {"rgb", "cmy", "cmyk", "rgb8", "rgb15", "rgb16", "hsv", "hsl", "hex", "xyz", "lab", "srgb-linear"}) {
    CliRun there = run_glint({"color", "hex:#4d3366", "--to", space});
    ASSERT_EQ(there.exit_status, 0) << space << ": " << there.err;
    const std::string value = there.out.substr(0, there.out.size() - 1);
    EXPECT_EQ(value.rfind(std::string(space) + ":", 0), 0u) << value;
    CliRun back = run_glint({"color", value, "--to", "hex"});
    EXPECT_EQ(back.exit_status, 0) << value << ": " << back.err;
    EXPECT_EQ(back.out, "hex:#4d3366\n") << value;
    EXPECT_EQ(back.err, "") << value;
  }
}

TEST(CliColor, AllPrintsEverySpace) {
  CliRun run = run_glint({"color", "hex:#4d3366", "--all"});
  EXPECT_EQ(run.exit_status, 0) << run.err;
  // Worked by hand: #4d3366 is RGB (77, 51, 102) / 255 = (0.301961, 0.2, 0.4);
  // CMY = 1 - RGB; K = 0.6, C = 0.698039 - 0.6; 15 bits: round(77 / 255 * 32767)
  // = 9894; 16 bits: 77 * 257 = 19789; hue = 60 * (4 + (R - G) / (B - G))
  // = 60 * (4 + 0.101961 / 0.2) = 270.588235.
  std::string expected =
      "rgb:0.301961,0.2,0.4\n"
      "cmy:0.698039,0.8,0.6\n"
      "cmyk:0.098039,0.2,0,0.6\n"
      "rgb8:77,51,102\n"
      "rgb15:9894,6553,13107\n"
      "rgb16:19789,13107,26214\n"
      "hsv:270.588235,0.5,0.4\n"
      "hsl:270.588235,0.333333,0.3\n"
      "hex:#4d3366\n";
  // XYZ, L*a*b* and linear values are checked against published data in the
  // library's tests; here the command must print what the library computes.
  const color::Rgb rgb = color::parse_color_value("hex:#4d3366")->rgb;
  for (color::Space space : {color::Space::xyz, color::Space::lab, color::Space::srgb_linear}) {
    expected += color::format_color_value(rgb, space)->text + "\n";
  }
  EXPECT_EQ(run.out, expected);
  EXPECT_EQ(run.err, "");
}

TEST(CliColor, WavelengthsAndIllegalCmykAddNotes) {
  CliRun run = run_glint({"color", "wavelength:470", "--to", "rgb8"});
  EXPECT_EQ(run.exit_status, 0) << run.err;
  EXPECT_EQ(run.out.rfind("rgb8:", 0), 0u);
  EXPECT_NE(run.err.find("glint: color: note: wavelength 470 nm lies outside the sRGB gamut"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("blue band (450-495 nm)"), std::string::npos) << run.err;
  CliRun cmyk = run_glint({"color", "cmyk:0.5,0,0,0.7", "--to", "rgb"});
  EXPECT_EQ(cmyk.exit_status, 0);
  EXPECT_EQ(cmyk.out, "rgb:0,0.3,0.3\n");
  EXPECT_NE(cmyk.err.find("not a legal colour"), std::string::npos) << cmyk.err;
}

TEST(CliColor, EveryBadValueIsAOneLineErrorWithStatus2) {
  const std::vector<std::vector<std::string>> bad = {
      {"color", "rgb:1.5,0,0", "--to", "cmyk"},
      {"color", "cmyk:0.1,0.2", "--to", "rgb"},
      {"color", "wavelength:900", "--to", "rgb"},
      {"color", "hex:#12345", "--to", "rgb"},
      {"color", "rgb8:256,0,0", "--to", "rgb"},
      {"color", "rgb:a,0,0", "--to", "rgb"},
      {"color", "nospace", "--to", "rgb"},
      {"color", "teal:1,2,3", "--to", "rgb"},
      {"color", "lab:50,200,200", "--to", "rgb"},
      {"color", "rgb:0.1,0.2,0.3", "--to", "wavelength"},
      {"color", "rgb:0.1,0.2,0.3", "--to", "pantone"},
      {"color", "rgb:0.1,0.2,0.3"},
      {"color", "rgb:0.1,0.2,0.3", "--to", "hex", "--all"},
      {"color"},
  };
  for (const std::vector<std::string>& args : bad) {
    CliRun run = run_glint(args);
    const std::string shown = args.size() > 1 ? args[1] : "(no value)";
    EXPECT_EQ(run.exit_status, 2) << shown;
    EXPECT_EQ(run.out, "") << shown;
    EXPECT_EQ(run.err.rfind("glint: ", 0), 0u) << shown << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << shown << ": " << run.err;
  }
  CliRun run = run_glint({"color", "rgb:1.5,0,0", "--to", "cmyk"});
  EXPECT_EQ(run.err, "glint: color: rgb:1.5,0,0: R = 1.5 is out of range; expected 0..1\n");
  run = run_glint({"color", "cmyk:0.1,0.2", "--to", "rgb"});
  EXPECT_EQ(run.err, "glint: color: cmyk:0.1,0.2: expected 4 components (C,M,Y,K), got 2\n");
  run = run_glint({"color", "wavelength:900", "--to", "rgb"});
  EXPECT_EQ(run.err, "glint: color: wavelength:900: nm = 900 is out of range; expected 380..780\n");
  run = run_glint({"color", "hex:#12345", "--to", "rgb"});
  EXPECT_EQ(run.err, "glint: color: hex:#12345: expected #rrggbb (6 hexadecimal digits), got 5 characters\n");
}

}  // namespace
}  // namespace glint::test
