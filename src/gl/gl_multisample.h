#pragma once
// A multisample drawable (GLUT_MULTISAMPLE), as Mesa's llvmpipe gives one to
// freeglut under Xvfb: four samples a pixel, each with its own colour, depth
// and stencil. The GL layer draws a primitive once per sample: render's
// DrawState::sample_offset moves the window so that pixel centres fall on
// that sample, which gives llvmpipe's coverage and depth at each sample,
// while the colours and texture coordinates stay at the pixel's centre (its
// shader runs once a pixel). Lines are then rectangles (DrawState::rectangular_lines).
// With GL_MULTISAMPLE disabled every sample is drawn at the pixel centre,
// GL's aliased drawing into all samples.
//
// The multisample fragment operations (GL_MULTISAMPLE on): glSampleCoverage's
// mask leaves samples out of a draw (Context::sample_mask), and alpha to
// coverage and to one act on each sample's fragments as llvmpipe's
// (DrawState::alpha_to_coverage); pixel rectangles, drawn into the resolved
// picture, take sample 0's share of both.
//
// The context's single-sample framebuffer holds the resolved picture
// (glReadPixels, glutSwapBuffers): every operation on pixel rectangles keeps
// working on it, and the pixels it changed are written back into all their
// samples before the next primitive, as GL writes a pixel rectangle's
// fragments into every sample.

#include <array>
#include <cstdint>

#include <glm/vec2.hpp>

#include <glint/core/result.h>
#include <glint/gl/context.h>
#include <glint/render/framebuffer.h>

namespace glint::gl {

// llvmpipe's 4x sample positions within a pixel (lp_rast.c, lp_sample_pos_4x:
// (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875) from its top
// left, y down, as gallium's window-system framebuffers are), in GL's window
// coordinates, y up from the pixel's bottom left.
inline constexpr std::array<glm::vec2, multisample_samples> multisample_positions{
    glm::vec2(0.375f, 0.875f), glm::vec2(0.875f, 0.625f), glm::vec2(0.125f, 0.375f), glm::vec2(0.625f, 0.125f)};

class SampleBuffers {
 public:
  // Samples for a width x height drawable, each cleared as the context's
  // framebuffer is (colour 0, depth 1, stencil 0).
  static Result<SampleBuffers> create(int width, int height, bool stencil);

  // Sample s, to draw or clear into: call begin_writing first.
  render::Framebuffer& sample(int s) { return samples_[std::size_t(s)]; }

  // Before the samples are written: the pixels whose colour, depth or
  // stencil in `resolved` differ from what resolve_into left there (a pixel
  // operation wrote them) take that value in every sample.
  void begin_writing(const render::Framebuffer& resolved);
  // Makes `resolved` the drawable's picture, if the samples changed since:
  // each pixel's colour, depth and stencil those of its sample 0. A quirk of
  // Mesa 22.3's llvmpipe reproduced on purpose: the resolve its state tracker
  // asks for (glReadPixels and the window's frame under Xvfb) copies sample 0
  // instead of averaging, so its multisampled pictures hold only the
  // primitives' own colours (the Programming Guide's multisamp: four colours,
  // no blended edge pixel) and an edge covers a pixel where it covers the
  // point (0.375, 0.875) of it, as tests/gl's multisample examples measure.
  void resolve_into(render::Framebuffer& resolved);

 private:
  std::array<render::Framebuffer, multisample_samples> samples_;
  bool written_ = false;  // samples written since resolve_into
  // `resolved` may hold pixels the samples lack: resolve_into ran (or the
  // drawable is new, both cleared alike), and begin_writing has not taken them since.
  bool resolved_ = true;
};

}  // namespace glint::gl
