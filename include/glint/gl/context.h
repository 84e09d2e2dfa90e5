#pragma once
// The C++ side of glint's OpenGL library (glint_gl): the headless drawable
// that the C entry points of <GL/gl.h> draw into. GLUT programs get one from
// glutCreateWindow; C++ code and tests make one directly.
//
// There is one current context per process, as with a single GLUT window;
// the GL entry points are not thread-safe (neither is a GL context).

#include <cstdint>
#include <string>
#include <vector>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/geometry/mesh.h>

namespace glint::gl {

// The buffers a drawable has besides its RGBA8 colour (GLUT_DEPTH,
// GLUT_STENCIL, GLUT_ACCUM): a 24-bit depth buffer, an 8-bit stencil buffer,
// a 16-bit signed accumulation buffer. Without a depth buffer the depth test
// never runs (nor writes depth), and without a stencil buffer neither does
// the stencil test, as GL specifies; glAccum needs the accumulation buffer.
// The samples a pixel of a multisample drawable has (GL_SAMPLES), as llvmpipe's.
inline constexpr int multisample_samples = 4;

struct DrawableBuffers {
  bool depth = true;
  bool stencil = false;
  bool accum = false;
  bool multisample = false;  // four samples a pixel, as llvmpipe's GLUT_MULTISAMPLE visual
};

// Makes a fresh context with an RGBA8 drawable of width x height
// (1 .. render::max_image_side each) and `buffers` current, with every GL
// state at its initial value and the viewport set to the whole drawable.
Status create_context(int width, int height, const DrawableBuffers& buffers = {});
// Resizes the drawable (contents undefined afterwards, as in a window resize);
// the state is kept.
Status resize_drawable(int width, int height);
// Drops the current context (GL calls then do nothing, as without a context).
void destroy_context();
[[nodiscard]] bool has_context();

// What the drawable shows now, after drawing everything pending; row 0 is
// the top of the picture. `channels` 3 (RGB) or 4 (RGBA).
Image8 read_drawable(int channels = 3);

// Threads the rasterizer uses (0 = all cores, the default; $GLINT_THREADS sets it).
void set_threads(unsigned threads);

// Messages the library prints on standard error, each once per process:
// "glint_gl: NAME: what is not supported". They go through here so that
// tests can collect them instead.
using DiagnosticSink = void (*)(const std::string& message);
void set_diagnostic_sink(DiagnosticSink sink);  // nullptr: standard error
// Says "glint_gl: MESSAGE" through the sink, once per distinct message.
void diagnostic(const std::string& message);

// What GLU and GLUT (glint_glu, glint_glut) build on besides GL's entry
// points, each doing nothing without a current context.

// Draws `mesh` as if its primitives were sent with glBegin/glEnd now, the
// attributes it lacks taking the current values; inside glNewList it is
// recorded (and drawn in GL_COMPILE_AND_EXECUTE mode).
void draw_mesh(const geometry::Mesh& mesh);
// Draws everything sent so far into the drawable (glFlush without the flush hook).
void draw_pending();
// Whether anything was drawn or cleared since the last call.
bool take_damage();
// Called after each glFlush and glFinish has drawn everything (GLUT's single-buffered frames).
void set_flush_hook(void (*hook)());
// Decodes client pixels by the unpack state (alignment, row length) into
// `components` floats per pixel, rows bottom-up as given, integers
// normalised to [0, 1] or [-1, 1]; errors name a bad format or type.
Result<std::vector<float>> unpack_pixels(int width, int height, unsigned format, unsigned type, const void* pixels,
                                         int& components);
// The same pixels as a texture image: RGBA8 with the components the internal format keeps.
Result<Image8> unpack_texture_image(int width, int height, unsigned format, unsigned type, const void* pixels,
                                    int internal_format);

}  // namespace glint::gl
