#pragma once
// A stream's full picture in tiles, sent as they finish. The renderer
// reports its own work tiles (16 or 32 pixels a side, handed out to the
// threads in row order); they are gathered here into blocks of
// stream_tile_side pixels, and a block whose pixels are all done is copied
// out of the field being rendered, to be coloured and encoded on the
// connection's thread, off the render's workers.
//
// Colouring: bands, smooth cycling and distance shading colour each pixel
// on its own, so their tiles are the final picture's pixels. The default
// range colouring and equalisation read the whole view (its range of
// values, its histogram), unknown until the last tile: their tiles are
// coloured with the preview's range or values instead, close to the final
// colours but not the same bytes, and the picture that ends the stream,
// coloured whole, replaces them.

#include <chrono>
#include <string>
#include <vector>

#include <glint/color/palette.h>
#include <glint/core/result.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>

namespace glint::serve {

inline constexpr int stream_tile_side = 64;

// zlib's level for a stream's PNGs (the preview, the tiles, the full
// picture): each is drawn as it comes and replaced, so speed comes before
// size. Level 6, the files' default, took some 100 ms of zlib for a 740 x
// 710 picture, against 17 ms at level 1 for a fifth more bytes.
inline constexpr int stream_png_level = 1;

// Tiles are coloured and sent from this long after the preview on (those
// finished sooner wait until then): a picture done within it comes whole,
// with no colouring and PNG work spent on tiles nobody would see, which on
// 2 cores would slow the render they compete with (a shallow view's
// colouring and PNG cost about twice its render).
inline constexpr std::chrono::milliseconds stream_tile_delay{100};

// One finished block: its place in the picture and its pixels' values
// (a field of rect.width x rect.height, with the smooth and distance values
// the picture's field has).
struct FinishedTile {
  escape::FieldRect rect;
  escape::EscapeField values;
};

// Gathers a width x height render's work tiles into finished blocks. Not
// thread-safe: the renderer's tile callback calls it serialised.
class TileGatherer {
 public:
  TileGatherer(int width, int height);

  // Counts `rect` of `field` as done; returns the blocks it completes.
  std::vector<FinishedTile> add(const escape::EscapeField& field, const escape::FieldRect& rect);

 private:
  int width_, height_, blocks_x_;
  std::vector<int> remaining_;  // pixels still to come, per block, row-major
};

// The colouring of tiles coloured before the whole field is known: the
// picture's, with range mode's range or equalisation's values taken from
// the preview (the view's range to within the preview's coarser sampling).
escape::ColorParams tile_coloring(const escape::ColorParams& picture, const escape::EscapeField& preview);

// A tile record's payload: x, y, width and height (4 bytes each, big
// endian), then the tile's PNG.
Result<std::string> tile_payload(const FinishedTile& tile, const color::Palette& palette,
                                 const escape::ColorParams& coloring);

}  // namespace glint::serve
