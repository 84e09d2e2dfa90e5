#pragma once
// Why a pixel of a scene's picture has its colour: the object and triangle
// seen there and the illumination equation's terms that coloured it
// (`glint explain`, the server's scene viewer). The numbers come from the
// pipeline's own lighting code (render/pixel_probe.h) under the very draw
// state render_prepared draws with, and the picture is drawn too, so that
// the explained colour can be checked against the pixel written.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <glint/core/result.h>
#include <glint/render/pixel_probe.h>
#include <glint/scene/prepare.h>
#include <glint/scene/render.h>

namespace glint::scene {

struct PixelExplanation {
  int x = 0, y = 0;           // the pixel: column, and row counted from the top (as in the PNG)
  int width = 0, height = 0;  // the picture's size
  std::size_t object = 0;     // index into the scene's objects
  std::string object_path;    // "objects[2]"
  std::string object_type;    // "sphere"
  std::optional<std::uint32_t> material;  // a model's own material (index into the mesh's materials)
  std::string material_name;              // its name; empty for the scene's material
  render::TriangleAtPixel triangle;
  render::PixelShade shade;
  // What the explanation leaves out, where it changes the colour written: a
  // texture modulating the shaded colour, or a translucent material blended
  // over what lies behind.
  bool textured = false;
  bool blended = false;
  std::array<std::uint8_t, 3> explained{};  // shade.color as the framebuffer stores it (to_unorm8)
  std::array<std::uint8_t, 3> rendered{};   // the pixel of the picture render_prepared drew
};

// Explains pixel (x, y) (row 0 at the top) of `prepared` drawn with
// `options` (its size and shading; supersampling is left out: the pixel is
// explained, and drawn, with one sample at its centre). Fails for a pixel
// outside the picture and for one where no filled triangle is drawn (the
// background, or only lines, points or labels).
Result<PixelExplanation> explain_pixel(const PreparedScene& prepared, int x, int y, const RenderOptions& options = {});

// The explanation as one JSON object (`glint explain --json`, the server's
// answer), `indent` spaces per level (negative: one line). Vectors are
// arrays [x, y, z]; colours [r, g, b, a] in [0, 1] or [r, g, b] in 8 bits;
// a term that does not apply (H in the reflection model, a Gouraud pixel's
// own equation) is absent. docs/explain.md lists the keys.
std::string explanation_json(const PixelExplanation& explanation, int indent = 2);

}  // namespace glint::scene
