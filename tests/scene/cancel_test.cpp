// RenderOptions::cancel: a flag set ends the render with "cancelled" before
// any drawing; a flag never set gives the same pixels as none.

#include <gtest/gtest.h>

#include <atomic>

#include <glint/scene/generated_views.h>
#include <glint/scene/render.h>

namespace glint::scene {
namespace {

SceneDescription small_planet() {
  terrain::PlanetOptions planet;
  planet.subdivisions = 3;
  return planet_scene(planet, 64, 64, 1);
}

TEST(SceneCancel, AFlagNeverSetGivesTheSamePixels) {
  const std::atomic<bool> never{false};
  RenderOptions watched;
  watched.cancel = &never;
  auto plain = render_scene(small_planet());
  auto with_flag = render_scene(small_planet(), watched);
  ASSERT_TRUE(plain) << plain.error().message();
  ASSERT_TRUE(with_flag) << with_flag.error().message();
  EXPECT_TRUE(plain->samples == with_flag->samples);
}

TEST(SceneCancel, AFlagSetEndsTheRenderWithCancelled) {
  const std::atomic<bool> set{true};
  RenderOptions options;
  options.cancel = &set;
  auto image = render_scene(small_planet(), options);
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().message(), "cancelled");
  auto prepared = prepare_scene(small_planet());
  ASSERT_TRUE(prepared) << prepared.error().message();
  auto drawn = render_prepared(*prepared, options);
  ASSERT_FALSE(drawn);
  EXPECT_EQ(drawn.error().message(), "cancelled");
}

}  // namespace
}  // namespace glint::scene
