#include "gl_multisample.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstddef>
#include <utility>

#include "entry.h"
#include "gl_context.h"

namespace glint::gl {
Result<SampleBuffers> SampleBuffers::create(int width, int height, bool stencil) {
  SampleBuffers buffers;
  for (render::Framebuffer& sample : buffers.samples_) {
    auto fb = render::Framebuffer::create(width, height, 1);
    if (!fb) return fb.error();
    sample = std::move(*fb);
    sample.clear(glm::vec4(0), 1.0f);
    if (stencil) sample.add_stencil();
  }
  return buffers;
}

void SampleBuffers::begin_writing(const render::Framebuffer& resolved) {
  written_ = true;
  if (!resolved_) return;
  resolved_ = false;
  render::Framebuffer& first = samples_[0];
  const bool stencil = first.has_stencil() && resolved.has_stencil();
  for (int y = 0; y < first.height(); ++y) {
    for (int x = 0; x < first.width(); ++x) {
      const std::uint32_t color = resolved.color_at(x, y);
      const float depth = resolved.depth_at(x, y);
      const bool new_color = color != first.color_at(x, y);
      const bool new_depth = depth != first.depth_at(x, y);
      const bool new_stencil = stencil && resolved.stencil_at(x, y) != first.stencil_at(x, y);
      if (!new_color && !new_depth && !new_stencil) continue;
      for (render::Framebuffer& sample : samples_) {
        if (new_color) sample.color_row(y)[x] = color;
        if (new_depth) sample.depth_row(y)[x] = depth;
        if (new_stencil) sample.stencil_row(y)[x] = resolved.stencil_at(x, y);
      }
    }
  }
}

void SampleBuffers::resolve_into(render::Framebuffer& resolved) {
  if (!written_) return;
  written_ = false;
  resolved_ = true;
  const render::Framebuffer& first = samples_[0];
  const bool stencil = first.has_stencil() && resolved.has_stencil();
  const auto width = std::size_t(first.width());
  for (int y = 0; y < first.height(); ++y) {
    std::copy_n(samples_[0].color_row(y), width, resolved.color_row(y));
    std::copy_n(samples_[0].depth_row(y), width, resolved.depth_row(y));
    if (stencil) std::copy_n(samples_[0].stencil_row(y), width, resolved.stencil_row(y));
  }
}

std::uint32_t Context::sample_mask() const {
  const MultisampleState& m = attributes_.multisample;
  if (!buffers_.multisample || !m.enabled || !m.coverage) return ~0u;
  // Mesa's st_update_sample_state: the first value x 4 samples (rounded
  // down), whatever their positions, the same at every pixel.
  const auto covered = unsigned(float(m.coverage_value) * float(multisample_samples));
  const std::uint32_t mask = (1u << covered) - 1u;
  return m.coverage_invert ? ~mask : mask;
}

void Context::render_samples(render::DrawState& state, const render::MeshView& mesh,
                             std::span<const geometry::PrimitiveRange> ranges) {
  samples_->begin_writing(framebuffer_);
  const bool multisample = attributes_.multisample.enabled;
  const std::uint32_t mask = sample_mask();
  state.rectangular_lines = multisample;
  for (int s = 0; s < multisample_samples; ++s) {
    if ((mask >> s & 1u) == 0) continue;
    state.sample_offset = multisample ? glm::vec2(0.5f) - multisample_positions[std::size_t(s)] : glm::vec2(0);
    state.coverage_alpha_above = float(s) * (1.0f / float(multisample_samples));
    render::draw(samples_->sample(s), state, mesh, threads_, ranges);
  }
}

void apply_multisample_state(const Attributes& a, const DrawableBuffers& buffers, render::DrawState& s) {
  // As Mesa's st_update_blend: only with GL_MULTISAMPLE on and multisample buffers.
  const bool multisample = buffers.multisample && a.multisample.enabled;
  s.alpha_to_coverage = multisample && a.multisample.alpha_to_coverage;
  s.alpha_to_one = multisample && a.multisample.alpha_to_one;
  s.coverage_alpha_above = 0;  // sample 0's, which pixel rectangles take (render_samples sets each sample's)
}

bool query_multisample_state(const Context& ctx, GLenum pname, std::vector<double>& out) {
  const bool multisample = ctx.buffers().multisample;
  const MultisampleState& m = ctx.attributes().multisample;
  switch (pname) {
    case GL_SAMPLE_BUFFERS: out.push_back(multisample ? 1 : 0); return true;
    case GL_SAMPLES: out.push_back(multisample ? multisample_samples : 0); return true;
    case GL_SAMPLE_COVERAGE_VALUE: out.push_back(m.coverage_value); return true;
    case GL_SAMPLE_COVERAGE_INVERT: out.push_back(m.coverage_invert ? 1 : 0); return true;
    default: return false;
  }
}

}  // namespace glint::gl

using namespace glint::gl;

extern "C" {

void glSampleCoverage(GLclampf value, GLboolean invert) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glSampleCoverage(value, invert));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  MultisampleState& m = ctx->attributes().multisample;
  m.coverage_value = std::clamp(double(value), 0.0, 1.0);
  m.coverage_invert = invert != GL_FALSE;
}
void glSampleCoverageARB(GLclampf value, GLboolean invert) { glSampleCoverage(value, invert); }

}  // extern "C"
