#pragma once
// Helpers shared by the C entry points: the current context, display-list
// recording, and GL's argument checks.

#include <vector>

#include <glint/gl/context.h>

#include "gl_context.h"

// Binds `ctx` to the current context; without one the call does nothing (as without a GL context).
#define GLINT_CONTEXT(ctx)                            \
  ::glint::gl::Context* ctx = ::glint::gl::current(); \
  if (ctx == nullptr) return
#define GLINT_CONTEXT_OR(ctx, value)                  \
  ::glint::gl::Context* ctx = ::glint::gl::current(); \
  if (ctx == nullptr) return value

// Inside glNewList: records `call` (an entry-point call on copied arguments)
// and, in GL_COMPILE mode, returns without executing it.
#define GLINT_LIST(ctx, call)      \
  if (ctx->recording()) {          \
    ctx->record([=] { call; });    \
    if (!ctx->executing()) return; \
  }

// GL_INVALID_OPERATION between glBegin and glEnd.
#define GLINT_OUTSIDE_BEGIN(ctx) \
  if (ctx->refuse_inside_begin()) return

namespace glint::gl {

// The current-value setters and vertex call behind every glColor, glNormal,
// glTexCoord and glVertex variant (each records itself inside glNewList).
void set_color(const glm::vec4& c);
// The normal and vertex, the calls of a mesh's every vertex, take their
// values in registers: a reference made each caller store them for the
// callee to load back, a load that waited for those stores (store-to-load
// forwarding fails for a wider load than the stores that wrote it).
void set_normal(glm::vec3 n);
void set_texcoord(const glm::vec4& t);
// glMultiTexCoord: unit `unit`'s current texture coordinates (recorded in display lists).
void set_unit_texcoord(int unit, const glm::vec4& t);
void send_vertex(glm::vec4 p);

// The values of a glGet of fog, stencil, accumulation, logic-op or depth
// buffer state (gl_fragment.cpp); false for any other name.
bool query_fragment_state(const Context& ctx, GLenum pname, std::vector<double>& out);
// glGet of GL_SAMPLE_BUFFERS, GL_SAMPLES and glSampleCoverage's values (gl_multisample.cpp).
bool query_multisample_state(const Context& ctx, GLenum pname, std::vector<double>& out);

// Copies `count` values from a caller's array (for recording pointer arguments).
template <class T, std::size_t N>
std::array<T, N> copy_array(const T* values, std::size_t count = N) {
  std::array<T, N> out{};
  for (std::size_t i = 0; i < count && i < N; ++i) out[i] = values[i];
  return out;
}

}  // namespace glint::gl
