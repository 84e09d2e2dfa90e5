#pragma once
// SIMD kernels for the innermost loop of triangle rasterization: one run of
// covered pixels on one row. Compiled for every instruction set Highway
// targets and dispatched at run time; each lane does exactly the scalar
// arithmetic (no fused multiply-adds), so the image does not depend on the
// instruction set chosen.

#include <cstdint>

namespace glint::render::detail {

// A plane on one row: f(x) = base + fx x, where base = f0 + fy y, exactly
// as Plane::at evaluates it in the scalar rasterizer.
struct SpanPlane {
  float base, fx;
};

struct Span {
  int x_first = 0;  // pixel index of the first pixel in the run
  int count = 0;
  SpanPlane z, q;
  bool constant_q = false;   // q is the same everywhere (an orthographic view)
  SpanPlane color[4];        // RGBA planes times q (smooth spans)
  std::uint32_t flat_color;  // packed RGBA8 (flat spans)
  bool depth_test = true, depth_write = true;
  std::uint32_t color_write_mask = 0xffffffffu;  // the bits of a packed pixel written (glColorMask)
  float* depth_row = nullptr;
  std::uint32_t* color_row = nullptr;
};

// One directional light's terms with the material folded in, for per-pixel
// Phong shading: the unit direction to the light, the halfway vector for an
// infinite viewer, and the diffuse and specular products (material x light).
struct PhongLight {
  float to_light[3];
  float halfway[3];
  float diffuse[3];
  float specular[3];
};

// A run of pixels lit per pixel (OpenGL's lighting equation with directional
// lights): the normal (and for a local viewer the eye position) interpolated
// perspective-correctly and renormalised at every pixel.
struct PhongSpan {
  int x_first = 0;
  int count = 0;
  SpanPlane z, q;
  SpanPlane normal[3];         // times q
  SpanPlane eye[3];            // times q; read only for a local viewer
  bool negate_normal = false;  // a back face under two-sided lighting
  bool local_viewer = false;
  bool reflection = false;   // Phong's R.V instead of GL's N.H
  float base[3];             // emission + ambient terms, the same at every pixel
  std::uint8_t alpha = 255;  // the material's diffuse alpha as unorm8
  float shininess = 0;
  const PhongLight* lights = nullptr;
  int light_count = 0;
  bool depth_test = true, depth_write = true;
  std::uint32_t color_write_mask = 0xffffffffu;  // the bits of a packed pixel written (glColorMask)
  float* depth_row = nullptr;
  std::uint32_t* color_row = nullptr;
};

// x^y for x in (0, 1] and y >= 0 by exp2(y log2 x), with the same additions
// and multiplications in every lane and instruction set (to about 1e-7
// relative for the specular exponents GL allows, 0 .. 128).
float phong_power(float x, float y);

// Depth test, then writes the interpolated (perspective-correct) colour.
void shade_smooth_span(const Span& span);
// Depth test, then writes span.flat_color.
void shade_flat_span(const Span& span);
// Depth test, then lights each visible pixel.
void shade_phong_span(const PhongSpan& span);
// The instruction set the kernels run with ("AVX3", "AVX2", ...).
const char* span_kernel_target();

}  // namespace glint::render::detail
