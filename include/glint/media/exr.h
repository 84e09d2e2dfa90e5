#pragma once
// EXR keyframes of escape-time renders, in the channels Kalles Fraktaler
// 2.15 and Fraktaler-3 write, and zoomasm reads from their sequences (KF's
// manual, "EXR Channels and Metadata"; F3's image_raw::save_exr):
//
//   R, G, B   HALF   the coloured image, linear light
//   N         UINT   escape count + IterationsBias; 0xFFFFFFFF never escaped,
//                    0 not calculated. Counts past 32 bits are split into
//                    N0 (low) and N1 (high); glint's counts stay below 2^31,
//                    so it writes N and reads all three.
//   NF        FLOAT  fractional count: N + NF - IterationsBias is the
//                    continuous count
//   T         FLOAT  phase of the escaped z in turns, [0, 1)
//   DEX, DEY  FLOAT  directional distance estimate in pixels, x right and
//                    y down, pointing away from the set; its length is the
//                    distance to the boundary
//   glint.count UINT glint's own escape count (first n with |z_n| > 2),
//                    0xFFFFFFFF never escaped: a layer the tools ignore
//
// Header attributes: Iterations (int, or string past int's range), the
// maximum; IterationsBias (int or string), 1024 as both tools write it; and
// the view as text, under "glint" and under "KallesFraktaler2+" (KF's
// parameter keys Re:, Im:, Zoom:, Iterations:), as F3 writes its own
// parameters beside a KF copy. Never-escaped pixels have N = 0xFFFFFFFF and
// 0 in NF, T, DEX and DEY, as both tools write them.

#include <cstddef>
#include <cstdint>
#include <string>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/escape/escape_time.h>

namespace glint::media {

inline constexpr std::uint32_t exr_iterations_bias = 1024;
inline constexpr std::uint32_t exr_never_escaped = 0xffffffffu;

// Writes `field` with its colours `image` (8- or 16-bit sRGB, 3 channels, the
// field's size) through write_file_atomically. NF, T and DEX/DEY are written
// when the field has smooth values, phases and distances:
//   N = floor(smooth) + bias, NF = smooth - floor(smooth), in [0, 1) as
//        the tools define it, so that N + NF - bias is glint's continuous
//        count mu exactly. The tools' N is their escape count at their own
//        (large) bailout radius, where mu - n lies in [0, 1); at glint's
//        radius 2 it does not (30% of a view of the whole set has
//        mu - n outside it, from -0.2 to 3.5), so N is mu's whole part and
//        glint's escape count, which bands colouring needs, goes to
//        glint.count. Without smooth values N is the escape count + bias.
//   T = phase;
//   (DEX, DEY) = distance times the direction in which the smooth count
//        falls fastest (central differences over the neighbouring pixels,
//        (1, 0) where it is flat), rounded so that hypot(DEX, DEY) is the
//        distance again as a float.
// `view_text` is the location file's text of the view (may be empty).
Status write_escape_exr(const std::string& path, const escape::EscapeField& field, const Image8& image,
                        const std::string& view_text);
Status write_escape_exr(const std::string& path, const escape::EscapeField& field, const Image16& image,
                        const std::string& view_text);

struct ExrKeyframe {
  // counts from glint.count when there is one, else N (or N0, N1) - bias,
  // with never-escaped and not-calculated pixels
  // as escape::never_escaped; smooth = count + NF (with NF); distance =
  // hypot(DEX, DEY), 0 where not finite (with both); phase = T (with T).
  // max_iterations from Iterations, else the largest count + 1.
  escape::EscapeField field;
  std::int64_t bias = 0;           // IterationsBias (KF's and F3's 1024 when absent)
  std::string view_text;           // the "glint" attribute, else "KallesFraktaler2+", else ""
  std::size_t not_calculated = 0;  // pixels with N = 0 (and NF = 0)
};

// Reads a keyframe written by glint, Kalles Fraktaler or Fraktaler-3 (a
// scanline or tiled single-part file). Refused with a message naming the
// file: not an EXR, deep or multi-part, larger than max_pixels (checked on
// the header before any pixel memory is taken) or wider or taller than
// escape::max_image_side, no N (nor N0 and N1) channel of type UINT, counts
// that glint's 32-bit counts cannot hold, truncated or corrupt pixel data.
// Memory: about 36 bytes per pixel (the channels read and the field).
Result<ExrKeyframe> read_escape_exr(const std::string& path, std::size_t max_pixels = escape::max_image_pixels);

}  // namespace glint::media
