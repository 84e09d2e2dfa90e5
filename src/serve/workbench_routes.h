#pragma once
// The fractal workbench's and the colour page's endpoints (docs/serve.md):
//   GET /api/curve                  a Koch-style, Hilbert or Peano curve: its points, segment count,
//                                   similarity dimension and box-counting estimate (JSON)
//   GET /api/terrain                a terrain's levels and its measured dimension (JSON)
//   GET /api/terrain.png            the terrain's rendered view, as `glint terrain -o` draws it
//   GET /api/terrain-heightmap.png  its 16-bit heightmap, as `glint terrain --heightmap` writes it
//   GET /api/planet.png             a planet, as `glint planet` draws it
//   GET /api/colour                 a colour in every model, as `glint color VALUE --all` writes it (JSON)
// Parameters are the commands' options without their dashes, checked as the
// commands check them; a bad one is answered 400 with the command's message.

#include <glint/serve/server.h>

namespace httplib {
class Server;
}

namespace glint::serve {

class LiveRenders;
class RenderGate;

// A drawn curve is sent point by point: at most this many segments.
inline constexpr std::uint64_t max_served_curve_segments = std::uint64_t{1} << 17;  // 131,072
// Terrains are generated here at most this many samples a side (a view's
// mesh holds about 200 bytes a sample: 210 MB at 1025^2).
inline constexpr int max_served_terrain_size = 1025;
// Planets at most this icosphere level (163,842 vertices, about 30 MB).
inline constexpr int max_served_planet_subdivisions = 7;

// Registers the endpoints on `http`. Pictures wait for a slot of `gate`, as
// the Mandelbrot renders do, so that at most its number of them run at once,
// and each terrain and planet request is one of `live`, which the server's
// stop cancels.
void add_workbench_routes(httplib::Server& http, const ServerOptions& options, RenderGate& gate, LiveRenders& live);

}  // namespace glint::serve
