#include <glint/scene/explain.h>

#include <glint/core/image.h>

#include "draw_calls.h"

namespace glint::scene {

Result<PixelExplanation> explain_pixel(const PreparedScene& prepared, int x, int y, const RenderOptions& options) {
  const SceneDescription& scene = prepared.description;
  RenderOptions single = options;
  single.samples = 1;
  single.warnings = nullptr;
  const int width = single.width.value_or(scene.image.width);
  const int height = single.height.value_or(scene.image.height);
  const std::string pixel = std::to_string(x) + "," + std::to_string(y);
  if (x < 0 || y < 0 || x >= width || y >= height)
    return make_error("pixel " + pixel + " is outside the " + std::to_string(width) + "x" + std::to_string(height) +
                          " picture (columns 0.." + std::to_string(width - 1) + ", rows 0.." +
                          std::to_string(height - 1) + " from the top)",
                      scene.source);

  // GL's window coordinates: y up, at the pixel's centre.
  const float window_x = float(x) + 0.5f;
  const float window_y = float(height - 1 - y) + 0.5f;
  std::optional<PixelExplanation> found;
  float depth_written = 1.0f;  // the depth buffer at the pixel, as the draws so far leave it
  const Status probed = detail::for_each_draw(prepared, single, width, height, [&](const detail::SceneDraw& draw) {
    const render::MeshView view{draw.mesh.positions, draw.mesh.normals, draw.mesh.texcoords,
                                draw.mesh.colors,    draw.mesh.indices, {}};
    auto hit = render::triangle_at_pixel(draw.state, view, draw.ranges, window_x, window_y, depth_written);
    if (!hit) return;
    // A translucent draw blends over the pixel and leaves its depth as it
    // was: what it covers stays the object seen (and a later opaque draw
    // nearer than that covers both).
    if (draw.state.depth_write) depth_written = hit->depth;
    if (!draw.state.depth_write && found) {
      found->blended = true;
      return;
    }
    PixelExplanation e;
    e.object = draw.object;
    e.object_path = scene.objects[draw.object].path;
    e.object_type = scene.objects[draw.object].type;
    e.material = draw.material;
    if (draw.material) e.material_name = draw.mesh.materials[*draw.material].name;
    e.shade = render::shade_at_pixel(draw.state, view, *hit);
    e.triangle = std::move(*hit);
    e.textured = draw.state.textured();
    e.blended = draw.state.blend.enabled;
    found = std::move(e);
  });
  if (!probed) return probed.error();
  if (!found)
    return make_error("pixel " + pixel + " shows the background: no filled triangle is drawn there", scene.source);

  auto image = render_prepared(prepared, single);
  if (!image) return image.error();
  PixelExplanation& e = *found;
  e.x = x;
  e.y = y;
  e.width = width;
  e.height = height;
  const std::uint8_t* written = image->pixel(x, y);
  for (int k = 0; k < 3; ++k) {
    e.explained[std::size_t(k)] = to_unorm8(e.shade.color[k]);
    e.rendered[std::size_t(k)] = written[k];
  }
  return std::move(e);
}

}  // namespace glint::scene
