#include <glint/render/pipeline.h>

#include <span>

#include <glm/matrix.hpp>

#include "stages.h"
#include "vertex_stage.h"

namespace glint::render {

glm::vec3 interpolate_normal(const glm::vec3* normals, const float* weights, int count) {
  glm::vec3 sum(0);
  for (int i = 0; i < count; ++i) sum += weights[i] * normals[i];
  return detail::safe_normalize(sum);
}

glm::mat3 normal_matrix(const glm::mat4& modelview) { return glm::transpose(glm::inverse(glm::mat3(modelview))); }

namespace {

MeshView view_of(const geometry::Mesh& mesh) {
  return {mesh.positions, mesh.normals, mesh.texcoords, mesh.colors, mesh.indices, {}, {}};
}

// The stages in order; false where `cancel` stopped them. A stage that
// left batches out hands on records that are partly unset, so the next
// stage never starts after one did (the flag, once set, stays set: the
// load after a stage's threads have joined sees it).
bool run_stages(Framebuffer& fb, const DrawState& state, const MeshView& mesh, unsigned threads,
                std::span<const geometry::PrimitiveRange> ranges, const std::atomic<bool>* cancel) {
  const detail::DrawPlan plan = detail::plan_draw(fb, state, mesh, ranges);
  const detail::VertexShader shader(plan, state, mesh);
  const detail::VertexRecords vertices = detail::run_vertex_stage(plan, state, mesh, shader, threads, cancel);
  if (detail::stopped(cancel)) return false;
  detail::RegionSplit regions;
  regions.count = detail::region_count(plan, threads);
  if (regions.count != 0) {
    regions.rasterize = [&](const detail::ScreenWork& work) { detail::run_raster_rows(plan, state, work, fb, cancel); };
    detail::run_primitive_stage(plan, state, mesh, ranges, shader, vertices, fb, threads, cancel, regions);
    return !detail::stopped(cancel);
  }
  const std::span<const detail::ScreenWork> work =
      detail::run_primitive_stage(plan, state, mesh, ranges, shader, vertices, fb, threads, cancel);
  if (detail::stopped(cancel)) return false;
  detail::run_raster_stage(plan, state, work, fb, threads, cancel);
  return !detail::stopped(cancel);
}

}  // namespace

void draw(Framebuffer& fb, const DrawState& state, const geometry::Mesh& mesh, unsigned threads) {
  draw(fb, state, mesh, threads, mesh.ranges);
}

void draw(Framebuffer& fb, const DrawState& state, const geometry::Mesh& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges) {
  run_stages(fb, state, view_of(mesh), threads, ranges, nullptr);
}

void draw(Framebuffer& fb, const DrawState& state, const MeshView& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges) {
  run_stages(fb, state, mesh, threads, ranges, nullptr);
}

Status draw(Framebuffer& fb, const DrawState& state, const geometry::Mesh& mesh, unsigned threads,
            std::span<const geometry::PrimitiveRange> ranges, const std::atomic<bool>& cancel) {
  return draw(fb, state, view_of(mesh), threads, ranges, cancel);
}

Status draw(Framebuffer& fb, const DrawState& state, const MeshView& mesh, unsigned threads,
            std::span<const geometry::PrimitiveRange> ranges, const std::atomic<bool>& cancel) {
  if (!run_stages(fb, state, mesh, threads, ranges, &cancel)) return make_error("cancelled");
  return {};
}

}  // namespace glint::render
