#pragma once
// glint mandelbrot/julia's frames shared out over the ranks of an MPI run
// (one process without a launcher): which frames are left to render, the
// deepest frame's reference orbit computed once and broadcast, and the
// frames handed out costliest first.

#include <functional>
#include <string>
#include <vector>

#include <glint/cluster/session.h>
#include <glint/core/result.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/reference_orbit.h>

namespace glint::cli {

struct FramePlan {
  int frames = 1;
  // With resume, a frame whose every output exists already is skipped.
  bool resume = false;
  std::function<std::vector<std::string>(int frame)> outputs;  // "" for an output not asked for
  std::function<escape::EscapeParams(int frame)> params;
};

// The reference orbit of params on every rank (empty for a view rendered
// directly): computed on the root alone and sent to the others as bytes; an
// error on the root reaches every rank.
Result<escape::ReferenceOrbit> broadcast_reference_orbit(const cluster::Session& session,
                                                         const escape::EscapeParams& params);

struct FrameTally {
  int rendered = 0, skipped = 0;
};

// Renders every frame left through render(frame, orbit), each frame on one
// rank. The orbit is the deepest frame's (of the whole sequence, rendered
// or not, so that a resumed run's frames are the bytes of an uninterrupted
// one): an empty one when no frame left needs an orbit. progress (root
// only) hears of each frame finished. Every rank returns the same status;
// the tally is the root's.
Status render_frames(const cluster::Session& session, const FramePlan& plan,
                     const std::function<Status(int frame, const escape::ReferenceOrbit& orbit)>& render,
                     const std::function<void(const cluster::WorkProgress&)>& progress, FrameTally& tally);

// Whether every output of a frame exists under its final name. Outputs are
// written beside it and renamed into place only once complete and on the
// disk (core/file.h), a frame's outputs all together after all are written,
// so a frame whose names all exist is complete; one killed between two of
// its renames lacks a name and is rendered again.
bool frame_complete(const std::vector<std::string>& outputs);

// The items of 0 .. count-1 left to make, as the root sees the disk, on
// every rank, in order: with resume, an item whose outputs are all complete
// (frame_complete) is left out and counted in `skipped` (on the root), and
// the temporary files a killed run left beside the others' outputs are
// removed. The frames of a sequence and the tiles of a terrain both resume
// this way. Every rank must call it.
std::vector<std::size_t> items_left(const cluster::Session& session, std::size_t count, bool resume,
                                    const std::function<std::vector<std::string>(std::size_t item)>& outputs,
                                    int& skipped);

}  // namespace glint::cli
