#include "frame_sequence.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>

#include <sys/stat.h>

#include <glint/escape/decimal.h>

namespace glint::cli {
namespace {

using escape::EscapeParams;
using escape::ReferenceOrbit;

// A frame's cost grows with its depth (its pixels run longer before they
// escape, and deep frames iterate by perturbation): the deepest first.
double depth_of(const EscapeParams& params) {
  auto log10_zoom = escape::log10_of_decimal(params.view.zoom, "zoom");
  return log10_zoom ? *log10_zoom : 0.0;
}

// The temporary files a run stopped by SIGKILL left beside a frame's outputs
// (NAME.tmp and 8 hex digits, core/file.cpp's names): removed before the
// frame is rendered again.
void remove_leftovers(const std::vector<std::string>& outputs) {
  for (const std::string& output : outputs) {
    if (output.empty() || output == "-") continue;
    const std::filesystem::path path(output);
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    const std::string prefix = path.filename().string() + ".tmp";
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
      const std::string name = entry.path().filename().string();
      if (name.size() != prefix.size() + 8 || name.compare(0, prefix.size(), prefix) != 0) continue;
      if (!std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()), name.end(),
                       [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }))
        continue;
      std::filesystem::remove(entry.path(), error);
    }
  }
}

}  // namespace

std::vector<std::size_t> items_left(const cluster::Session& session, std::size_t count, bool resume,
                                    const std::function<std::vector<std::string>(std::size_t item)>& outputs,
                                    int& skipped) {
  std::vector<std::uint8_t> left(count, 1);
  if (session.is_root() && resume) {
    for (std::size_t item = 0; item < count; ++item) {
      const std::vector<std::string> paths = outputs(item);
      if (frame_complete(paths)) {
        left[item] = 0;
        ++skipped;
      } else {
        remove_leftovers(paths);
      }
    }
  }
  session.broadcast(left);
  std::vector<std::size_t> items;
  for (std::size_t item = 0; item < left.size(); ++item)
    if (left[item] != 0) items.push_back(item);
  return items;
}

Result<ReferenceOrbit> broadcast_reference_orbit(const cluster::Session& session, const escape::EscapeParams& params) {
  ReferenceOrbit orbit;
  Status computed;
  if (session.is_root()) {
    // The table of params' own view is built as the orbit is (its render then reads it).
    auto result = escape::compute_reference_orbit_with_table(params, params);
    if (result)
      orbit = std::move(*result);
    else
      computed = result.error();
  }
  GLINT_TRY(session.broadcast(computed));
  if (session.size() == 1) return orbit;
  std::vector<std::uint8_t> bytes;
  if (session.is_root()) bytes = escape::serialize_reference_orbit(orbit);
  session.broadcast(bytes);
  if (session.is_root()) return orbit;
  return escape::deserialize_reference_orbit(bytes);
}

namespace {

// The deepest frame's orbit on every rank.
Result<ReferenceOrbit> shared_orbit(const cluster::Session& session, const FramePlan& plan,
                                    const std::vector<std::size_t>& frames) {
  bool needed = false;
  for (std::size_t frame : frames) {
    auto needs = escape::needs_reference_orbit(plan.params(static_cast<int>(frame)));
    if (!needs) return needs.error();
    needed = needed || *needs;
  }
  if (!needed) return ReferenceOrbit{};
  int deepest = 0;
  for (int frame = 1; frame < plan.frames; ++frame)
    if (depth_of(plan.params(frame)) > depth_of(plan.params(deepest))) deepest = frame;
  return broadcast_reference_orbit(session, plan.params(deepest));
}

}  // namespace

bool frame_complete(const std::vector<std::string>& outputs) {
  for (const std::string& output : outputs) {
    if (output.empty()) continue;
    struct stat info {};
    if (output == "-" || ::stat(output.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return false;
  }
  return true;
}

Status render_frames(const cluster::Session& session, const FramePlan& plan,
                     const std::function<Status(int frame, const ReferenceOrbit& orbit)>& render,
                     const std::function<void(const cluster::WorkProgress&)>& progress, FrameTally& tally) {
  std::vector<std::size_t> frames =
      items_left(session, static_cast<std::size_t>(plan.frames), plan.resume,
                 [&](std::size_t frame) { return plan.outputs(static_cast<int>(frame)); }, tally.skipped);
  auto orbit = shared_orbit(session, plan, frames);
  // Every rank reads the same bytes: a failure to read them on one rank is everyone's.
  GLINT_TRY(session.first_failure(orbit ? Status{} : Status(orbit.error())));
  std::vector<double> depth(static_cast<std::size_t>(plan.frames), 0.0);
  for (std::size_t frame : frames) depth[frame] = depth_of(plan.params(static_cast<int>(frame)));
  std::stable_sort(frames.begin(), frames.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  return cluster::share_work(
      session, frames, [&](std::size_t frame) { return render(static_cast<int>(frame), *orbit); },
      [&](const cluster::WorkProgress& done) {
        tally.rendered = static_cast<int>(done.done);
        if (progress) progress(done);
      });
}

}  // namespace glint::cli
