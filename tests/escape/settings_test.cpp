// The escape-time settings by name: what `glint mandelbrot` and
// glint.mandelbrot both check, with errors naming the setting's key.

#include <glint/escape/settings.h>

#include <gtest/gtest.h>

namespace glint::escape {
namespace {

std::string refusal(const EscapeSettings& settings) {
  const Result<EscapeParams> params = escape_params(settings);
  return params ? std::string("accepted") : params.error().message();
}

TEST(EscapeSettings, BecomeTheRenderParameters) {
  EscapeSettings settings;
  settings.kind = SetKind::julia;
  settings.view = default_view(SetKind::julia);
  settings.c = "-0.8,0.156";
  settings.iterations = 300;
  settings.size = "40x30";
  settings.formula = "minus";
  settings.power = 3;
  settings.wide_precision = "sensitive";
  const Result<EscapeParams> params = escape_params(settings);
  ASSERT_TRUE(params) << params.error().message();
  EXPECT_EQ(params->kind, SetKind::julia);
  EXPECT_EQ(params->julia_re, -0.8);
  EXPECT_EQ(params->julia_im, 0.156);
  EXPECT_EQ(params->max_iterations, 300u);
  EXPECT_EQ(params->width, 40);
  EXPECT_EQ(params->height, 30);
  EXPECT_EQ(params->formula, Formula::minus);
  EXPECT_EQ(params->power, 3);
  EXPECT_EQ(params->wide_precision, WidePrecision::sensitive_pixels);
  EXPECT_EQ(default_view(SetKind::mandelbrot).re, "-0.75");
}

TEST(EscapeSettings, ErrorsNameTheSettingsKey) {
  EscapeSettings settings;
  settings.formula = "times";
  EXPECT_EQ(refusal(settings), "formula: expected plus or minus, not 'times'");
  settings = {};
  settings.wide_precision = "on";
  EXPECT_EQ(refusal(settings), "widePrecision: expected auto, off or sensitive, not 'on'");
  settings = {};
  settings.size = "64by48";
  EXPECT_EQ(refusal(settings).rfind("size: ", 0), 0u) << refusal(settings);
  settings = {};
  settings.iterations = 0;
  EXPECT_EQ(refusal(settings), "iterations must be from 1 to 2000000000, not 0");
  settings = {};
  settings.kind = SetKind::julia;
  settings.c = "1;2";
  EXPECT_EQ(refusal(settings), "c: expected RE,IM as two decimals, not '1;2'");
  settings = {};
  settings.power = 1;  // validate()'s own check, after the settings' own
  EXPECT_EQ(refusal(settings), "power must be from 2 to 64, not 1");
  ColorParams colors;
  colors.cycle = 2e9;
  EXPECT_EQ(validate(colors).error().message(), "cycle: expected 0 to 1e9 iterations");
}

}  // namespace
}  // namespace glint::escape
