// glint_bench_cluster LOCATION WxH FRAMES THREADS [SAMPLE]
//   Run alone (one rank) or under mpirun. Renders the zoom-out of LOCATION
//   (FRAMES frames, spaced as glint mandelbrot --frames spaces them: evenly
//   in log zoom from the location out to zoom 1) at WxH, the frames
//   shared out deepest first as `glint mandelbrot --frames` does; with SAMPLE,
//   only SAMPLE frames evenly spread over the sequence. Prints (rank 0):
//   the reference orbit's compute time, its bytes, serialise and broadcast
//   time, each frame's render time (on the rank that rendered it), the wall
//   time of the frames, and a list schedule of the measured frame costs on
//   64 and 1024 ranks. The machine's load is printed beside the numbers.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <queue>
#include <string>
#include <vector>

#include <mpi.h>

#include <glint/cluster/session.h>
#include <glint/escape/coloring.h>
#include <glint/escape/decimal.h>
#include <glint/escape/location.h>
#include <glint/escape/reference_orbit.h>

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one;
}

// Makespan of frames handed out in order to the first idle of `ranks` ranks.
double list_schedule(const std::vector<double>& costs, int ranks) {
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (int r = 0; r < ranks; ++r) free_at.push(0.0);
  double end = 0;
  for (double c : costs) {
    const double start = free_at.top();
    free_at.pop();
    free_at.push(start + c);
    end = std::max(end, start + c);
  }
  return end;
}

}  // namespace

int main(int argc, char** argv) {
  const glint::cluster::Session session;
  if (argc < 5) {
    if (session.is_root()) std::fprintf(stderr, "usage: glint_bench_cluster LOCATION WxH FRAMES THREADS [SAMPLE]\n");
    return 2;
  }
  auto location = glint::escape::read_location(argv[1]);
  if (!location) {
    if (session.is_root()) std::fprintf(stderr, "%s\n", location.error().message().c_str());
    return 1;
  }
  glint::escape::EscapeParams params;
  params.view = location->view;
  params.max_iterations = location->iterations;
  std::sscanf(argv[2], "%dx%d", &params.width, &params.height);
  const int frames = std::atoi(argv[3]);
  params.threads = static_cast<unsigned>(std::atoi(argv[4]));
  const int sample = argc > 5 ? std::atoi(argv[5]) : frames;
  const double log10_zoom = *glint::escape::log10_of_decimal(params.view.zoom, "zoom");
  auto frame_params = [&](int frame) {
    glint::escape::EscapeParams p = params;
    if (frames > 1) p.view.zoom = glint::escape::frame_zoom(log10_zoom, frame, frames, false);
    return p;
  };
  if (session.is_root())
    std::printf("%s %dx%d, %d frames (%d rendered), %d rank(s) x %u thread(s), load %s\n", argv[1], params.width,
                params.height, frames, sample, session.size(), params.threads, load_average().c_str());

  // The deepest frame's orbit: computed on the root, serialised, broadcast.
  MPI_Barrier(MPI_COMM_WORLD);
  glint::escape::ReferenceOrbit orbit;
  std::vector<std::uint8_t> bytes;
  double compute_s = 0, serialise_s = 0;
  if (session.is_root()) {
    auto t = Clock::now();
    auto computed = glint::escape::compute_reference_orbit(frame_params(0));
    compute_s = seconds_since(t);
    if (!computed) {
      std::fprintf(stderr, "%s\n", computed.error().message().c_str());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    orbit = *computed;
    t = Clock::now();
    bytes = glint::escape::serialize_reference_orbit(orbit);
    serialise_s = seconds_since(t);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  auto t = Clock::now();
  session.broadcast(bytes);
  MPI_Barrier(MPI_COMM_WORLD);
  const double broadcast_s = seconds_since(t);
  double deserialise_s = 0;
  if (!session.is_root()) {
    t = Clock::now();
    orbit = *glint::escape::deserialize_reference_orbit(bytes);
    deserialise_s = seconds_since(t);
  }
  double deserialise_max = 0;
  MPI_Reduce(&deserialise_s, &deserialise_max, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (session.is_root())
    std::printf(
        "orbit: %zu iterations at %ld bits: compute %.2f s, %zu bytes, serialise %.3f s, broadcast %.3f s "
        "(%d ranks), deserialise %.3f s\n",
        orbit.length(), orbit.precision_bits(), compute_s, bytes.size(), serialise_s, broadcast_s, session.size(),
        deserialise_max);

  std::vector<std::size_t> order;
  for (int k = 0; k < sample; ++k)
    order.push_back(static_cast<std::size_t>(sample == 1 ? 0 : static_cast<long>(k) * (frames - 1) / (sample - 1)));
  std::vector<double> cost(static_cast<std::size_t>(frames), 0.0), all_cost(cost.size(), 0.0);
  MPI_Barrier(MPI_COMM_WORLD);
  t = Clock::now();
  const glint::Status status = glint::cluster::share_work(session, order, [&](std::size_t frame) -> glint::Status {
    const auto start = Clock::now();
    auto field = glint::escape::render_escape_time(frame_params(static_cast<int>(frame)), orbit);
    if (!field) return field.error();
    cost[frame] = seconds_since(start);
    return {};
  });
  const double wall_s = seconds_since(t);
  MPI_Reduce(cost.data(), all_cost.data(), frames, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  if (!session.is_root()) return status ? 0 : 1;
  if (!status) {
    std::fprintf(stderr, "%s\n", status.error().message().c_str());
    return 1;
  }
  double total = 0;
  std::vector<double> sampled;
  for (std::size_t frame : order) {
    std::printf("  frame %4zu zoom %-24s %8.3f s\n", frame, frame_params(static_cast<int>(frame)).view.zoom.c_str(),
                all_cost[frame]);
    total += all_cost[frame];
    sampled.push_back(all_cost[frame]);
  }
  std::printf("frames: %.2f s of rendering, %.2f s wall (load %s)\n", total, wall_s, load_average().c_str());
  // The whole sequence's costs, each frame's from the sample nearest in depth, deepest first.
  std::vector<double> costs;
  for (int frame = 0; frame < frames; ++frame) {
    std::size_t nearest = 0;
    for (std::size_t k = 0; k < order.size(); ++k)
      if (std::abs(static_cast<long>(order[k]) - frame) < std::abs(static_cast<long>(order[nearest]) - frame))
        nearest = k;
    costs.push_back(sampled[nearest]);
  }
  double sequence = 0;
  for (double c : costs) sequence += c;
  for (int ranks : {1, 2, 64, 1024}) {
    const double broadcast = broadcast_s * std::ceil(std::log2(std::max(2, ranks)));  // a tree: log2 R hops
    const double span = compute_s + broadcast + list_schedule(costs, ranks);
    std::printf("model: %4d ranks: %.1f s (orbit %.1f + broadcast %.2f + frames %.1f), efficiency %.0f%%\n", ranks,
                span, compute_s, broadcast, span - compute_s - broadcast,
                100.0 * (compute_s + sequence) / (ranks * span));
  }
  return 0;
}
