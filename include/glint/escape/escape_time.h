#pragma once
// Escape-time sets: the Mandelbrot set and Julia sets of z -> z^d + c (or
// z^d - c, the course's form), rendered to per-pixel iteration counts at any
// zoom, and coloured into images.
//
// The view: a centre given as decimal strings of any length, a zoom given as
// a decimal with any exponent, where the image's height spans 4/zoom of the
// complex plane. Pixel (x, y), x to the right and y down from 0, is
//   c = centre + ((x + 0.5 - W/2) s, (H/2 - y - 0.5) s),  s = 4 / (zoom H).
// For a Julia set this point is z_0 and c is fixed.
//
// Count of a pixel: the first n with |z_n| > 2 (Mandelbrot: z_0 = 0, z_1 = c;
// Julia: z_0 = the pixel), or never_escaped when |z| <= 2 up to the maximum.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glint/core/result.h>

namespace glint::escape {

enum class Formula { plus, minus };  // z^d + c (usual) or z^d - c (the course's)
enum class SetKind { mandelbrot, julia };

inline constexpr std::uint32_t never_escaped = 0xffffffffu;

// Limits checked before any work starts.
inline constexpr int max_image_side = 32768;
inline constexpr std::size_t max_image_pixels = std::size_t{1} << 28;  // 16384 x 16384
inline constexpr std::uint32_t max_iteration_limit = 2'000'000'000u;
inline constexpr int max_power = 64;
inline constexpr long max_zoom_exponent = 100000;  // zoom < 1e100000 (a 332,000-bit reference orbit)
// Deep (perturbation) views store the reference orbit and its BLA table,
// about 150 bytes per iteration: at most 3 GB.
inline constexpr std::uint32_t max_deep_iterations = 20'000'000u;

struct View {
  std::string re = "0";  // centre, decimal
  std::string im = "0";
  std::string zoom = "1";  // decimal, > 0; the height spans 4/zoom
};

// Deep views whose orbits run for about 10^6 iterations (the 5e227 and
// 1e1086 locations) have pixels whose count changes when c moves by far less
// than a pixel: 2^-40 pixel at 1e1086, where double (53-bit) perturbation's
// rounding moves it by about that much. Their exterior distance estimate is
// as small: such pixels (estimate below sensitive_distance_pixels) are
// iterated again with a 106-bit mantissa.
// A wide pixel costs about 100 ns per iteration (plain steps, no BLA), so
// the automatic choice re-iterates them only while their count times the
// maximum iterations stays within wide_iteration_budget (about two minutes
// of CPU time), judged first on a 16 x 16 sample of pixels (beyond it the
// view takes its usual path) and again on the whole image (beyond it the
// pixels keep their 53-bit counts; stats.sensitive_pixels says how many).
// The pass also needs every pixel's distance estimate, from the scalar loops
// rather than the vectorised kernel (4 times the CPU time at 1e1086), so the
// automatic choice takes it only for renders of at most wide_render_budget
// pixel-iterations (pixels times the maximum): a 64 x 64 render of a
// million-iteration view, not a 1024 x 1024 one, where the pixels this
// close to the set are a few in 10^4 (111 of 1024 x 1024 at 1e1086).
enum class WidePrecision {
  automatic,         // sensitive_pixels for views of at least wide_precision_iterations, within the budgets
  off,               // 53-bit mantissas only
  sensitive_pixels,  // re-iterate the sensitive pixels of any perturbation view, whatever it costs
};
inline constexpr std::uint32_t wide_precision_iterations = std::uint32_t{1} << 19;
inline constexpr double sensitive_distance_pixels = 0x1p-30;
inline constexpr std::uint64_t wide_iteration_budget = std::uint64_t{1} << 30;
inline constexpr std::uint64_t wide_render_budget = std::uint64_t{1} << 34;

struct EscapeParams {
  SetKind kind = SetKind::mandelbrot;
  Formula formula = Formula::plus;
  int power = 2;                      // d in z^d + c, 2..max_power
  double julia_re = 0, julia_im = 0;  // c of a Julia set
  View view;
  int width = 512, height = 512;
  std::uint32_t max_iterations = 256;
  bool smooth = false;             // also compute continuous iteration counts
  bool distance = false;           // also compute exterior distance estimates
  bool phase = false;              // also record arg z at the escape (EXR keyframes' T channel)
  bool interior_detection = true;  // find interior points early (cardioid, bulb, exact cycles)
  bool use_bla = true;             // bilinear approximation in perturbation renders
  // After a rebase, in double views of z^2 + c, a Taylor series of the orbit
  // from index 1 skips thousands of iterations; its set-up is serial and
  // grows with the orbit (about 50 ms at 1e50's 193,000 iterations), so a
  // preview of a few thousand pixels goes faster without it (same counts
  // up to rounding: the pixels take BLA steps instead).
  bool restart_series = true;
  // Views in doubles where BLA would skip under half the iterations (judged
  // on a sample of pixels) use the vectorised perturbation kernel instead.
  bool vector_perturbation = true;
  // With sensitive pixels re-iterated, the render takes the scalar
  // perturbation loop with dz/dc (for the distance estimates) instead of the
  // vectorised kernel.
  WidePrecision wide_precision = WidePrecision::automatic;
  unsigned threads = 0;  // 0 = all cores
};

// How a render was done, for benchmarks and tests.
enum class Method { direct_double, perturbation_double, perturbation_vector, perturbation_extended };

struct RenderStats {
  Method method = Method::direct_double;
  std::uint64_t iterations = 0;  // sum of the pixels' iterations (skipped ones included)
  std::uint64_t skipped = 0;     // iterations skipped by bilinear approximation
  std::uint64_t perturbation_steps = 0;
  std::uint64_t bla_steps = 0;
  std::uint64_t quadratic_steps = 0;  // BLA steps valid only with their dz^2 (and dz^3) terms
  std::uint64_t cubic_steps = 0;      // of those, the steps valid only with their dz^3 term
  std::uint64_t series_steps = 0;     // BLA steps by a restart series
  std::uint64_t rebases = 0;
  std::uint64_t kernel_exits = 0;      // times a pixel left the vectorised kernel for the scalar BLA loop
  std::uint64_t sensitive_pixels = 0;  // distance estimate below sensitive_distance_pixels (when looked for)
  std::uint64_t wide_pixels = 0;       // pixels re-iterated with a 106-bit mantissa
  std::size_t reference_length = 0;
  long reference_precision_bits = 0;
};

// The per-pixel results, row-major, row 0 at the top.
struct EscapeField {
  int width = 0, height = 0;
  std::uint32_t max_iterations = 0;
  int power = 2;
  std::vector<std::uint32_t> counts;  // first n with |z_n| > 2, or never_escaped
  std::vector<float> smooth;          // continuous count (if asked): n + 1 - log_d(log2 |z_n|) at |z_n| > 2^16
  std::vector<float> distance;        // exterior distance estimate in pixels (if asked); 0 inside
  std::vector<float> phase;           // arg z_n at the escape in turns, [0, 1) (if asked); 0 inside
  RenderStats stats;
};

// A rectangle of a field's pixels: columns [x, x + width), rows [y, y + height).
struct FieldRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// Progress and cancellation for long renders. progress(done, total) may be
// called from any worker thread (calls are serialised); a render whose cancel
// flag becomes true stops soon after and returns an error.
// tile(field, rect), when set, is called as each tile the workers share out
// is done, after its progress call and serialised with it: `field` is the
// field being rendered (sized as the one returned) and its values inside
// `rect` are written. A later pass may still change a few of them (the wide
// precision pass re-iterates sensitive pixels); the field returned is final.
// Neither callback is called for the reference orbit or the sampling that
// chooses a method, only for the pixels' own pass.
struct RenderControl {
  std::function<void(std::size_t done, std::size_t total)> progress;
  std::function<void(const EscapeField& field, const FieldRect& rect)> tile;
  const std::atomic<bool>* cancel = nullptr;
};

// Checks the parameters (every limit above) without rendering.
Status validate(const EscapeParams& params);

// Renders the counts (and the smooth and distance values if asked). Shallow
// views iterate in double precision, vectorised; deeper ones use one MPFR
// reference orbit with perturbation, rebasing and bilinear approximation, in
// doubles or, past zoom 1e290, in FloatExp.
Result<EscapeField> render_escape_time(const EscapeParams& params, const RenderControl& control = {});

}  // namespace glint::escape
