#pragma once
// SIMD kernels for the innermost loop of triangle rasterization: one run of
// covered pixels on one row. Compiled for every instruction set Highway
// targets and dispatched at run time; each lane does exactly the scalar
// arithmetic (no fused multiply-adds), so the image does not depend on the
// instruction set chosen.

#include <cstdint>

namespace glint::render::detail {

// A plane f(px, py) = f0 + fx px + fy py over the centres of pixels (px, py).
struct Plane {
  float f0 = 0, fx = 0, fy = 0;
  // The row's part first, so that a run of pixels on one row evaluates
  // row_base + fx x with the very same arithmetic (SpanPlane).
  [[nodiscard]] float at(float x, float y) const { return (f0 + fy * y) + fx * x; }
  [[nodiscard]] float row_base(float y) const { return f0 + fy * y; }
};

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

// A small triangle's box (at most 16 x 16 pixels, the part of one tile),
// drawn whole by one call: coverage from the edge functions in each lane
// instead of a walk of its edges row by row, then the depth test and the
// colour with the arithmetic of the span kernels, so that every pixel is
// the one shade_flat_span or shade_smooth_span would give it.
struct TriangleBlock {
  int x_first = 0, y_first = 0;  // the box's first pixel
  int width = 0, height = 0;
  // E_k at the centre of pixel (x_first, y_first), and what one pixel right
  // and one row up add; a pixel is covered where every E_k >= 0.
  std::int32_t edge[3], edge_dx[3], edge_dy[3];
  Plane z, q;
  bool constant_q = false;
  bool smooth = true;  // colour planes (times q), or flat_color
  Plane color[4];
  std::uint32_t flat_color = 0;
  bool depth_test = true, depth_write = true;
  std::uint32_t color_write_mask = 0xffffffffu;
  float* depth_pixels = nullptr;  // the framebuffer's first row, `stride` pixels a row
  std::uint32_t* color_pixels = nullptr;
  int stride = 0;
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
// The covered pixels of a small triangle's box: depth test, then the flat or interpolated colour.
void shade_triangle_block(const TriangleBlock& block);
// Depth test, then lights each visible pixel.
void shade_phong_span(const PhongSpan& span);
// The instruction set the kernels run with ("AVX3", "AVX2", ...).
const char* span_kernel_target();

}  // namespace glint::render::detail
