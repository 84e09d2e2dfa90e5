#pragma once
// Zoom videos assembled from flat keyframes (zoomasm takes exponential maps;
// this layers flat ones as mightymandel's zoom interpolator does): each
// keyframe has twice the zoom of the one before it, about the same centre,
// and the video's zoom grows exponentially, by one keyframe per
// (frames - 1) / (keyframes - 1) video frames, from the first keyframe to
// the last. Encoded through FFmpeg's libraries: H.264 (libx264 when the
// build has it, else another H.264 encoder, else MPEG-4 part 2), yuv420p.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <glint/core/image.h>
#include <glint/core/result.h>

namespace glint::media {

// Video frame `index` of `frames` shows the keyframes at depth
// (keyframes - 1) index / (frames - 1): keyframe floor(depth), zoomed by
// 2^fraction (the last frame is the last keyframe).
double frame_depth(std::size_t index, std::size_t frames, std::size_t keyframes);

// One video frame between keyframe `outer` and `inner` (twice its zoom, the
// same size), at 2^fraction times the outer one's zoom, fraction in [0, 1]:
// each pixel is sampled bilinearly from the inner keyframe where that
// covers it (the finer detail), else from the outer one. 8-bit RGB.
Image8 interpolate_keyframes(const Image8& outer, const Image8& inner, double fraction);

struct VideoSettings {
  int fps = 30;
  double seconds = 0;  // the video's length: round(fps seconds) frames, at least 2
  int quality = 18;    // H.264's constant rate factor (lower: better, larger)
  unsigned threads = 0;
};

// The encoder write_zoom_video uses ("libx264", ...), or "" when none.
std::string video_encoder_name();

// Encodes the keyframe PNGs (8- or 16-bit RGB, all one even size; read two at
// a time, so memory stays about three frames) into `path` through
// write_file_atomically; the container follows the name (.mp4, .mkv, ...).
// progress(done, total) after each video frame.
Status write_zoom_video(const std::string& path, const std::vector<std::string>& keyframes,
                        const VideoSettings& settings,
                        const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace glint::media

namespace glint::media {

// The zoom of keyframe `index` of a zoom video's `frames` (0-based), as a
// decimal for a View: the view's zoom (10^log10_zoom) halved `index` times
// (frame 0 the view, each next one half its zoom), or with zoom_in halved
// frames - 1 - index times (the last frame the view).
std::string keyframe_zoom(double log10_zoom, int index, int frames, bool zoom_in);

}  // namespace glint::media
