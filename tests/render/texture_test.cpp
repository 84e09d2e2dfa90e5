#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <glint/render/texture.h>

namespace glint::render {
namespace {

// A 4x4 checkerboard of black and white texels (plus a red texel at (0, 0)).
Texture checker() {
  Texture t;
  Image8 image(4, 4, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const std::uint8_t v = (x + y) % 2 ? 255 : 0;
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  }
  image.pixel(0, 0)[0] = 255;
  t.levels.push_back(image);
  return t;
}

TEST(Texture, NearestPicksTheTexelContainingTheCoordinate) {
  Texture t = checker();
  t.min_filter = Filter::nearest;
  t.mag_filter = Filter::nearest;
  EXPECT_EQ(t.sample({0.1f, 0.1f}, -1), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(t.sample({0.3f, 0.1f}, -1), glm::vec4(1, 1, 1, 1));
  // Repeat wrapping: 1.1 is 0.1.
  EXPECT_EQ(t.sample({1.1f, 1.1f}, -1), glm::vec4(1, 0, 0, 1));
}

TEST(Texture, LinearBlendsTheFourNearestTexelCentres) {
  Texture t = checker();
  t.min_filter = Filter::linear;
  // Halfway between texel centres (0.5 + 1) / 4 in s, on the centre line of row 1.
  const glm::vec4 c = t.sample({0.25f, 0.375f}, -1);
  EXPECT_NEAR(c.g, 0.5f, 1e-6);
  EXPECT_NEAR(c.b, 0.5f, 1e-6);
}

TEST(Texture, ClampToEdgeRepeatsTheEdgeTexel) {
  Texture t = checker();
  t.wrap_s = t.wrap_t = Wrap::clamp_to_edge;
  t.min_filter = Filter::linear;  // no mipmaps needed
  t.mag_filter = Filter::linear;
  EXPECT_EQ(t.sample({-3.0f, 0.0f}, -1), glm::vec4(1, 0, 0, 1));
}

TEST(Texture, ClampWithNearestTakesTheEdgeTexelNotTheBorder) {
  Texture t = checker();
  t.wrap_s = t.wrap_t = Wrap::clamp;
  t.min_filter = t.mag_filter = Filter::nearest;
  t.border = {0, 0, 1, 1};
  // s >= 1 and s < 0 clamp to the last and first texels (GL's rule, and Mesa's).
  EXPECT_EQ(t.sample({1.0f, 0.1f}, -1), glm::vec4(1, 1, 1, 1));  // texel (3, 0)
  EXPECT_EQ(t.sample({1.7f, 1.2f}, -1), glm::vec4(0, 0, 0, 1));  // texel (3, 3)
  EXPECT_EQ(t.sample({-0.5f, -0.5f}, -1), glm::vec4(1, 0, 0, 1));
  // Linear filtering still blends the border in beyond the edge.
  t.mag_filter = Filter::linear;
  EXPECT_NEAR(t.sample({1.0f, 0.375f}, -1).b, 0.5f, 1e-6);  // black texel (3, 1) and the blue border
}

TEST(Texture, MipmapsAverageAndCompleteness) {
  Texture t = checker();
  EXPECT_FALSE(t.complete());  // the default minification filter needs mipmaps
  t.generate_mipmaps();
  ASSERT_EQ(t.levels.size(), 3u);
  EXPECT_TRUE(t.complete());
  // Far minified (lod 2 = the 1x1 level): the average of the checkerboard.
  const glm::vec4 c = t.sample({0.3f, 0.6f}, 2.0f);
  EXPECT_NEAR(c.g, 0.5f, 1.0f / 255);
  // Incomplete textures sample as white: texturing is disabled, as in GL.
  Texture empty;
  EXPECT_EQ(empty.sample({0.5f, 0.5f}, 0), glm::vec4(1));
}

TEST(TextureEnv, ModesCombineAsGlTexEnvSays) {
  const glm::vec4 f(0.5f, 0.4f, 0.2f, 0.8f), t(0.5f, 1.0f, 0.0f, 0.25f), env(1, 0, 0, 1);
  EXPECT_EQ(apply_texture_env(TextureEnvMode::modulate, f, t, env), f * t);
  EXPECT_EQ(apply_texture_env(TextureEnvMode::replace, f, t, env), t);
  const glm::vec4 decal = apply_texture_env(TextureEnvMode::decal, f, t, env);
  EXPECT_FLOAT_EQ(decal.r, 0.5f * 0.75f + 0.5f * 0.25f);
  EXPECT_FLOAT_EQ(decal.a, 0.8f);
  const glm::vec4 blend = apply_texture_env(TextureEnvMode::blend, f, t, env);
  EXPECT_FLOAT_EQ(blend.r, 0.5f * 0.5f + 1 * 0.5f);
  EXPECT_FLOAT_EQ(blend.g, 0.0f);
  EXPECT_FLOAT_EQ(blend.a, 0.2f);
}

TEST(TextureEnv, BaseFormatsDecideWhichComponentsTheTexelGives) {
  const glm::vec4 f(0.5f, 0.4f, 0.2f, 0.8f);
  TextureEnv env;
  // An alpha texel (0, 0, 0, A) modulates alpha only; a luminance one colour only.
  EXPECT_EQ(apply_texture_env(env, TextureBase::alpha, f, {0, 0, 0, 0.5f}), glm::vec4(0.5f, 0.4f, 0.2f, 0.4f));
  EXPECT_EQ(apply_texture_env(env, TextureBase::luminance, f, {0.5f, 0.5f, 0.5f, 1}),
            glm::vec4(0.25f, 0.2f, 0.1f, 0.8f));
  env.mode = TextureEnvMode::replace;
  EXPECT_EQ(apply_texture_env(env, TextureBase::rgb, f, {1, 0, 0, 1}), glm::vec4(1, 0, 0, 0.8f));
  env.mode = TextureEnvMode::decal;  // undefined for luminance: the fragment, as Mesa
  EXPECT_EQ(apply_texture_env(env, TextureBase::luminance, f, {1, 1, 1, 1}), f);
  env.mode = TextureEnvMode::add;
  EXPECT_EQ(apply_texture_env(env, TextureBase::intensity, f, {0.5f, 0.5f, 0.5f, 0.5f}),
            glm::vec4(1.0f, 0.9f, 0.7f, 1.0f));
}

TEST(TextureEnv, CombineAppliesOperandsFunctionAndScale) {
  TextureEnv env;
  env.mode = TextureEnvMode::combine;
  env.color = {0.25f, 0.5f, 0.75f, 0.5f};
  env.combine.rgb = CombineFunction::interpolate;  // a0 a2 + a1 (1 - a2), a2 = the constant's alpha
  env.combine.rgb_operand[2] = CombineOperand::src_alpha;
  const glm::vec4 f(0.2f, 0.4f, 0.6f, 1.0f), t(1.0f, 0.0f, 0.5f, 0.5f);
  const glm::vec4 c = apply_texture_env(env, TextureBase::rgba, f, t);
  EXPECT_FLOAT_EQ(c.r, 0.6f);
  EXPECT_FLOAT_EQ(c.g, 0.2f);
  EXPECT_FLOAT_EQ(c.a, 0.5f);  // alpha: modulate t.a f.a
  env.combine.rgb = CombineFunction::dot3_rgba;
  env.combine.rgb_scale = 2;
  // 4 ((0.5)(-0.3) + (-0.5)(-0.1) + 0 (0.1)) = -0.4, scaled and clamped to 0, in alpha too.
  EXPECT_EQ(apply_texture_env(env, TextureBase::rgba, f, t), glm::vec4(0));
  env.combine.rgb = CombineFunction::subtract;
  env.combine.rgb_operand[1] = CombineOperand::one_minus_src_color;  // t - (1 - f), x 2
  env.combine.alpha = CombineFunction::add;
  env.combine.alpha_scale = 4;
  const glm::vec4 d = apply_texture_env(env, TextureBase::rgba, f, t);
  EXPECT_FLOAT_EQ(d.r, 0.4f);
  EXPECT_FLOAT_EQ(d.g, 0.0f);
  EXPECT_FLOAT_EQ(d.b, 0.2f);
  EXPECT_FLOAT_EQ(d.a, 1.0f);
}

TEST(TextureEnv, TheCrossbarReadsAnotherUnitsTexel) {
  TextureEnv env;
  env.mode = TextureEnvMode::combine;
  env.combine.rgb = CombineFunction::subtract;  // unit 2's texel - unit 0's
  env.combine.rgb_source = {unit_texture_source(2), unit_texture_source(0), CombineSource::constant};
  env.combine.alpha = CombineFunction::replace;
  env.combine.alpha_source[0] = unit_texture_source(1);
  EXPECT_TRUE(env.combine.reads_other_units());
  UnitTexels units{};
  units[0] = {0.25f, 0.5f, 0.0f, 1.0f};
  units[1] = {0.0f, 0.0f, 0.0f, 0.375f};
  units[2] = {1.0f, 0.75f, 0.5f, 0.0f};
  const glm::vec4 f(0.5f), own(0.125f);
  EXPECT_EQ(apply_texture_env(env, TextureBase::rgba, f, own, f, &units), glm::vec4(0.75f, 0.25f, 0.5f, 0.375f));
  // Without the other units' texels (a pixel rectangle's), they read as Mesa's unused unit: 0.
  EXPECT_EQ(apply_texture_env(env, TextureBase::rgba, f, own, f), glm::vec4(0));
  env.combine.rgb_source = {CombineSource::texture, CombineSource::previous, CombineSource::constant};
  env.combine.alpha_source[0] = CombineSource::primary_color;
  EXPECT_FALSE(env.combine.reads_other_units());
}

TEST(TexGen, GeneratesPlanesAndReflectionsAsMesa) {
  TexGen g;
  g.coordinates[0] = {true, TexGenMode::object_linear, {1, 2, 0, 0.5f}, {}};
  g.coordinates[1] = {true, TexGenMode::eye_linear, {}, {0, 0, -1, 0}};
  g.coordinates[2] = {true, TexGenMode::normal_map, {}, {}};
  const glm::vec4 t = g.generate({1, 1, 0, 1}, {0, 0, -2, 1}, {0, 1, 0}, {9, 9, 9, 7});
  EXPECT_EQ(t, glm::vec4(3.5f, 2.0f, 0.0f, 7.0f));  // r: the normal's z; q not generated: the given one
  // A sphere map seen head on: u = (0, 0, -1) reflects to (0, 0, 1), the map's centre.
  g.coordinates[0].mode = g.coordinates[1].mode = TexGenMode::sphere_map;
  const glm::vec4 centre = g.generate({0, 0, 0, 1}, {0, 0, -2, 1}, {0, 0, 1}, {});
  EXPECT_FLOAT_EQ(centre.s, 0.5f);
  EXPECT_FLOAT_EQ(centre.t, 0.5f);
  // A normal tilted 45 degrees towards x.
  const glm::vec3 n = glm::normalize(glm::vec3(1, 0, 1));
  const glm::vec4 side = g.generate({0, 0, 0, 1}, {0, 0, -2, 1}, n, {});
  // r = (0, 0, -1) - 2 (n.u) n = (1, 0, 0): m = 2 sqrt(1 + 0 + 1), s = 1 / m + 1/2.
  EXPECT_NEAR(side.s, 1 / (2 * std::sqrt(2.0f)) + 0.5f, 1e-6f);
  EXPECT_NEAR(side.t, 0.5f, 1e-6f);
}

}  // namespace
}  // namespace glint::render
