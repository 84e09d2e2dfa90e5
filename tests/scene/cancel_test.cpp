// RenderOptions::cancel and PrepareOptions::cancel: a flag set ends the
// render with "cancelled" before any drawing, one set while an object is
// built ends the preparation before the next object, and a flag never set
// gives the same pixels as none.

#include <gtest/gtest.h>

#include <atomic>

#include <glint/scene/generated_views.h>
#include <glint/scene/prepare.h>
#include <glint/scene/registry.h>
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

TEST(SceneCancel, AFlagSetWhileAnObjectIsBuiltEndsThePreparation) {
  std::atomic<bool> cancel{false};
  int builds = 0;
  TypeRegistry types;
  types.add({"cancelling", "sets the flag while it builds", {}, [&](const ParamValues&, BuildContext& context) {
               ++builds;
               EXPECT_EQ(context.cancel, &cancel);
               cancel = true;
               return Result<geometry::Mesh>(geometry::Mesh{});
             }});
  SceneDescription scene = small_planet();
  scene.objects.assign(3, SceneObject{});
  for (SceneObject& object : scene.objects) object.type = "cancelling";
  PrepareOptions options;
  options.cancel = &cancel;
  auto prepared = prepare_scene(scene, options, types);
  ASSERT_FALSE(prepared);
  EXPECT_EQ(prepared.error().message(), "cancelled");
  EXPECT_EQ(builds, 1);
}

TEST(SceneCancel, APlanetsBuildSeesTheRendersFlag) {
  // The flag reaches the planet's own build through the preparation: the
  // type's builder returns "cancelled" itself, not a later check.
  const std::atomic<bool> set{true};
  BuildContext context;
  context.cancel = &set;
  const ObjectType* planet = builtin_types().find("planet");
  ASSERT_NE(planet, nullptr);
  auto mesh = planet->build(small_planet().objects[0].params, context);
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().message(), "cancelled");
  context.cancel = nullptr;
  EXPECT_TRUE(planet->build(small_planet().objects[0].params, context));
}

}  // namespace
}  // namespace glint::scene
