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

void draw(Framebuffer& fb, const DrawState& state, const geometry::Mesh& mesh, unsigned threads) {
  draw(fb, state, mesh, threads, mesh.ranges);
}

void draw(Framebuffer& fb, const DrawState& state, const geometry::Mesh& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges) {
  draw(fb, state, MeshView{mesh.positions, mesh.normals, mesh.texcoords, mesh.colors, mesh.indices, {}, {}}, threads, ranges);
}

void draw(Framebuffer& fb, const DrawState& state, const MeshView& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges) {
  const detail::DrawPlan plan = detail::plan_draw(fb, state, mesh, ranges);
  const detail::VertexShader shader(plan, state, mesh);
  const detail::VertexRecords vertices = detail::run_vertex_stage(plan, state, mesh, shader, threads);
  const std::span<const detail::ScreenWork> work =
      detail::run_primitive_stage(plan, state, mesh, ranges, shader, vertices, fb, threads);
  detail::run_raster_stage(plan, state, work, fb, threads);
}

}  // namespace glint::render
