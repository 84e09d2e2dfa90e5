// The C++ side of glint_gl (<glint/gl/context.h>): the current context and
// what GLU and GLUT build on.
#include <glint/gl/context.h>

#include <cstdio>
#include <memory>
#include <mutex>
#include <set>

#include "gl_context.h"

namespace glint::gl {
namespace {

std::unique_ptr<Context> the_context;
DiagnosticSink the_sink = nullptr;
unsigned default_threads = 0;

Error no_context(const char* where) { return make_error("no current context", where); }

}  // namespace

Context* current() { return the_context.get(); }

void diagnostic(const std::string& message) {
  static std::mutex mutex;
  static std::set<std::string> said;
  const std::lock_guard lock(mutex);
  if (!said.insert(message).second) return;
  if (the_sink != nullptr) {
    the_sink(message);
  } else {
    std::fprintf(stderr, "glint_gl: %s\n", message.c_str());
  }
}

Status create_context(int width, int height, const DrawableBuffers& buffers) {
  auto fb = render::Framebuffer::create(width, height, 1);
  if (!fb) return fb.error();
  the_context = std::make_unique<Context>(width, height, buffers);
  the_context->set_threads(default_threads);
  return {};
}

Status resize_drawable(int width, int height) {
  if (!the_context) return no_context("resize_drawable");
  return the_context->resize(width, height);
}

void destroy_context() { the_context.reset(); }
bool has_context() { return the_context != nullptr; }

Image8 read_drawable(int channels) {
  if (!the_context) return {};
  the_context->flush();
  return the_context->framebuffer().resolve(channels);
}

void set_threads(unsigned threads) {
  default_threads = threads;
  if (the_context) the_context->set_threads(threads);
}

void set_diagnostic_sink(DiagnosticSink sink) { the_sink = sink; }

void draw_mesh(const geometry::Mesh& mesh) {
  if (the_context) the_context->emit_mesh(mesh);
}

void draw_pending() {
  if (the_context) the_context->flush();
}

bool take_damage() { return the_context && the_context->take_damage(); }

void set_flush_hook(void (*hook)()) { flush_hook = hook; }

Result<std::vector<float>> unpack_pixels(int width, int height, unsigned format, unsigned type, const void* pixels,
                                         int& components) {
  if (!the_context) return no_context("unpack_pixels");
  return unpack_components(*the_context, width, height, format, type, pixels, components);
}

Result<Image8> unpack_texture_image(int width, int height, unsigned format, unsigned type, const void* pixels,
                                    int internal_format) {
  if (!the_context) return no_context("unpack_texture_image");
  return unpack_image(*the_context, width, height, format, type, pixels, internal_format);
}

}  // namespace glint::gl
