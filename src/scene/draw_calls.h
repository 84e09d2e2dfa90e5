#pragma once
// The draw calls of a prepared scene, issued in one place for render_prepared
// and explain_pixel alike, so that an explanation sees the very state
// (matrices, lights, materials, shading) the picture was drawn with.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>

#include <glint/core/result.h>
#include <glint/render/state.h>
#include <glint/scene/prepare.h>
#include <glint/scene/render.h>

namespace glint::scene::detail {

struct SceneDraw {
  std::size_t object = 0;                // index into the scene's objects
  std::optional<std::uint32_t> material;  // the model's own material drawn; none: the scene's
  const render::DrawState& state;
  const geometry::Mesh& mesh;
  std::span<const geometry::PrimitiveRange> ranges;
};

// Calls `draw` for each draw call of `prepared` at width x height, in order.
Status for_each_draw(const PreparedScene& prepared, const RenderOptions& options, int width, int height,
                     const std::function<void(const SceneDraw&)>& draw);

}  // namespace glint::scene::detail
