// glint mandelbrot / glint julia: escape-time images at any depth, with
// location files, zoom sequences, count arrays and a progress bar.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include <glint/color/palette.h>
#include <glint/core/png.h>
#include <glint/escape/coloring.h>
#include <glint/escape/decimal.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>
#include <glint/escape/npy.h>
#include <glint/escape/reference_orbit.h>
#include <glint/escape/settings.h>
#include <glint/media/exr.h>
#include <glint/media/video.h>

#include "command.h"
#include "file_names.h"
#include "frame_sequence.h"
#include "option_checks.h"
#include "poster.h"

namespace glint::cli {
namespace {

using namespace glint::escape;

struct EscapeOptions {
  bool julia = false;
  std::string name;
  std::string re, im, zoom, location, c, size = "512x512", formula = "plus", palette = "fire";
  std::string output, counts, write_location, wide = "auto";
  std::string exr, video;  // EXR keyframes; a zoom video from the frames
  int fps = 30;
  double length = 0;          // the video's seconds (0: one per keyframe after the first)
  long long iterations = -1;  // not given: the location's, else 256
  int power = 2, frames = 1, depth = 8, band_rows = 0;
  double cycle = 0;
  unsigned threads = 0;
  bool bands = false, smooth = false, equalize = false, distance = false, zoom_in = false, quiet = false;
  bool resume = false, poster = false;
};

// A progress bar with the time left, redrawn at most ten times a second.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled), start_(Clock::now()) {}
  ~ProgressBar() {
    if (drawn_) std::fputc('\n', stderr);
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void show(double fraction, const std::string& label) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (drawn_ && now - last_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
    last_ = now;
    drawn_ = true;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '=');
    bar.append(static_cast<std::size_t>(width - filled), ' ');
    char eta[32] = "--:--";
    if (fraction > 0.001) {
      const long left = static_cast<long>(elapsed * (1.0 - fraction) / fraction + 0.5);
      std::snprintf(eta, sizeof eta, "%ld:%02ld", left / 60, left % 60);
    }
    std::fprintf(stderr, "\r%s [%s] %3d%%  ETA %s ", label.c_str(), bar.c_str(), static_cast<int>(fraction * 100), eta);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_, last_;
};

// The zoom video from the frames' PNGs, read back from the outermost in.
int write_video(const EscapeOptions& o, ProgressBar& bar) {
  std::vector<std::string> keyframes;
  for (int frame = 0; frame < o.frames; ++frame)
    keyframes.push_back(frame_path(o.output, o.zoom_in ? frame : o.frames - 1 - frame, o.frames));
  media::VideoSettings video;
  video.fps = o.fps;
  video.seconds = o.length > 0 ? o.length : o.frames - 1;
  video.threads = o.threads;
  OutputSet outputs;
  Status written = reserve_outputs(outputs, {o.video});
  if (written)
    written = media::write_zoom_video(o.video, keyframes, video, [&](std::size_t done, std::size_t total) {
      bar.show(static_cast<double>(done) / static_cast<double>(total), o.name + " video");
    });
  if (written) written = outputs.commit();
  return written ? exit_ok : report(with_location(written.error(), o.name), exit_failure);
}

int run_escape(EscapeOptions& o) {
  const std::string& cmd = o.name;
  // Under mpirun every rank runs this command; the root alone prints.
  const cluster::Session session;
  if (!session.is_root()) silence_reports();
  auto bad = [&](const std::string& what) { return report(cmd + ": " + what, exit_bad_input); };

  EscapeSettings settings;
  settings.kind = o.julia ? SetKind::julia : SetKind::mandelbrot;
  settings.view = default_view(settings.kind);
  settings.c = o.c;
  settings.iterations = 256;
  if (!o.location.empty()) {
    if (!o.re.empty() || !o.im.empty() || !o.zoom.empty()) return bad("give either --location or --re/--im/--zoom");
    auto location = read_location(o.location);
    if (!location) return report(with_location(location.error(), cmd), exit_bad_input);
    settings.view = location->view;
    settings.iterations = location->iterations;
  }
  if (!o.re.empty()) settings.view.re = o.re;
  if (!o.im.empty()) settings.view.im = o.im;
  if (!o.zoom.empty()) settings.view.zoom = o.zoom;
  // --iterations is checked to be 1 .. max_iteration_limit as it is parsed.
  if (o.iterations != -1) settings.iterations = o.iterations;
  settings.size = o.poster ? "1x1" : o.size;  // a poster's size has limits of its own (set_poster_size)
  settings.formula = o.formula;
  settings.power = o.power;
  auto mode = choose_coloring(o.bands, o.smooth, o.equalize, o.cycle);
  if (!mode) return report(with_location(as_flag_error(mode.error()), cmd), exit_bad_input);
  settings.smooth = *mode != Coloring::bands;
  settings.distance = o.distance;
  settings.wide_precision = o.wide;
  settings.threads = o.threads;
  auto checked = escape_params(settings);
  if (!checked) return report(with_location(as_flag_error(checked.error()), cmd), exit_bad_input);
  EscapeParams params = std::move(*checked);
  // The EXR channels NF, T and DEX/DEY: smooth counts, phases, distances.
  if (!o.exr.empty()) params.smooth = params.distance = params.phase = true;
  if (!o.video.empty() && o.frames < 2) return bad("--video: needs --frames 2 or more (the keyframes)");
  if (!o.video.empty() && (params.width % 2 != 0 || params.height % 2 != 0))
    return bad("--video: yuv420p needs an even width and height");
  if (o.poster) {
    if (Status sized = set_poster_size(params, o.size); !sized)
      return report(with_location(as_flag_error(sized.error()), cmd), exit_bad_input);
    if (o.frames != 1 || o.equalize || !o.counts.empty() || !o.exr.empty() || !o.video.empty())
      return bad(
          "--poster: not with --frames, --equalize (its colours depend on the whole image), --counts, --exr or "
          "--video");
    // Its bands are coloured as they come, so nothing may depend on the whole image.
    if (*mode == Coloring::range)
      return bad("--poster: the default colouring scales to the whole image's range; give --smooth, --bands or --cycle");
  }
  if (o.frames < 1 || o.frames > 100000) return bad("--frames: expected 1 to 100000");
  if (o.depth != 8 && o.depth != 16) return bad("--depth: expected 8 or 16");
  auto palette = color::named_palette(o.palette, 256);
  if (!palette) return report(with_location(palette.error(), cmd + ": --palette"), exit_bad_input);
  const double log10_zoom = *log10_of_decimal(params.view.zoom, "zoom");

  ColorParams color_params;
  color_params.mode = *mode;
  color_params.distance_shading = o.distance;
  color_params.cycle = o.cycle;
  if (Status valid = validate(color_params); !valid)
    return report(with_location(as_flag_error(valid.error()), cmd), exit_bad_input);

  if (o.poster) {
    PosterJob job{params, &*palette, color_params, o.depth, o.band_rows, o.output, o.write_location,
                  session.is_root() && !o.quiet && isatty(STDERR_FILENO) != 0};
    if (Status drawn = render_poster(session, job); !drawn)
      return report(with_location(drawn.error(), cmd), exit_failure);
    return exit_ok;
  }

  // Each frame's picture, counts and location, put in place together, so that
  // a zoom sequence stopped part way keeps its finished frames. Every frame's
  // paths are checked before the first frame is drawn.
  auto frame_outputs = [&](int frame) {
    auto name = [&](const std::string& path) {
      return path.empty() || o.frames == 1 ? path : frame_path(path, frame, o.frames);
    };
    return std::vector<std::string>{name(o.output), name(o.counts), name(o.write_location), name(o.exr)};
  };
  for (int frame = 0; frame < o.frames; ++frame)
    for (const std::string& path : frame_outputs(frame))
      if (Status s = path.empty() ? Status{} : check_output_path(path); !s)
        return report(with_location(s.error(), cmd), exit_failure);
  if (Status s = o.video.empty() ? Status{} : check_output_path(o.video); !s)
    return report(with_location(s.error(), cmd), exit_failure);

  ProgressBar bar(session.is_root() && !o.quiet && isatty(STDERR_FILENO) != 0);
  FramePlan plan;
  plan.frames = o.frames;
  plan.resume = o.resume;
  plan.outputs = frame_outputs;
  plan.params = [&](int frame) {
    EscapeParams frame_params = params;
    // A video's keyframes are each twice the zoom of the next, as zoomasm takes them.
    if (o.frames > 1)
      frame_params.view.zoom = o.video.empty() ? frame_zoom(log10_zoom, frame, o.frames, o.zoom_in)
                                               : media::keyframe_zoom(log10_zoom, frame, o.frames, o.zoom_in);
    return frame_params;
  };
  const bool one_process = session.size() == 1;
  std::size_t frames_done = 0;
  auto render_frame = [&](int frame, const ReferenceOrbit& orbit) -> Status {
    const std::vector<std::string> paths = frame_outputs(frame);
    OutputSet outputs;
    GLINT_TRY(reserve_outputs(outputs, paths));
    const EscapeParams frame_params = plan.params(frame);
    const std::string label =
        o.frames > 1 ? cmd + " " + std::to_string(frame + 1) + "/" + std::to_string(o.frames) : cmd;
    RenderControl control;
    // Several ranks: the bar counts finished frames instead (below).
    if (one_process)
      control.progress = [&](std::size_t done, std::size_t total) {
        bar.show((static_cast<double>(frames_done) + static_cast<double>(done) / static_cast<double>(total)) / o.frames,
                 label);
      };
    auto field = render_escape_time(frame_params, orbit, control);
    if (!field) return field.error();
    const std::string& out = paths[0];
    const std::string view_text = format_location(Location{frame_params.view, frame_params.max_iterations});
    auto write_images = [&](const auto& image) {
      Status png = write_png(out, image);
      if (!png || o.exr.empty()) return png;
      return media::write_escape_exr(paths[3], *field, image, view_text);
    };
    if (o.depth == 16) {
      auto image = color_field16(*field, *palette, color_params);
      GLINT_TRY(image ? write_images(*image) : Status(image.error()));
    } else {
      auto image = color_field8(*field, *palette, color_params);
      GLINT_TRY(image ? write_images(*image) : Status(image.error()));
    }
    if (!o.counts.empty())
      GLINT_TRY(write_npy_u32(paths[1], field->counts, static_cast<std::size_t>(field->height),
                              static_cast<std::size_t>(field->width)));
    if (!o.write_location.empty())
      GLINT_TRY(write_location(paths[2], Location{frame_params.view, frame_params.max_iterations}));
    return outputs.commit();
  };
  FrameTally tally;
  Status rendered = render_frames(
      session, plan, render_frame,
      [&](const cluster::WorkProgress& done) {
        frames_done = done.done;
        if (!one_process)
          bar.show(static_cast<double>(done.done) / static_cast<double>(done.total), cmd + " frames");
      },
      tally);
  if (!rendered) return report(with_location(rendered.error(), cmd), exit_failure);
  if (o.resume && !o.quiet && session.is_root())
    std::fprintf(stderr, "glint: %s: %d frames rendered, %d already written\n", cmd.c_str(), tally.rendered,
                 tally.skipped);
  // The root assembles the video once every rank's keyframes are in place.
  if (!o.video.empty() && session.is_root()) return write_video(o, bar);
  return exit_ok;
}

std::function<int()> setup_escape(CLI::App& app, bool julia) {
  auto o = std::make_shared<EscapeOptions>();
  o->julia = julia;
  o->name = julia ? "julia" : "mandelbrot";
  if (julia) app.add_option("--c", o->c, "The Julia set's c as RE,IM, e.g. -1,0 (the basilica)")->required();
  app.add_option("--re", o->re, "Centre, real part (a decimal of any length)");
  app.add_option("--im", o->im, "Centre, imaginary part");
  app.add_option("--zoom", o->zoom, "Zoom: the image's height spans 4/zoom (any exponent, e.g. 1e300)");
  app.add_option("--location", o->location, "A location file (Re:, Im:, Zoom:, Iterations:)");
  app.add_option("--iterations", o->iterations, "Maximum iterations (default 256, or the location's)")
      ->check(whole_number(1, escape::max_iteration_limit));
  app.add_option("--size", o->size, "Image size WxH (default 512x512)")->check(non_empty());
  app.add_option("--formula", o->formula, "plus: z^d + c (default); minus: z^d - c, the course's form");
  app.add_option("--power", o->power, "d in z^d + c, 2 to 64 (default 2)")->check(whole_number(0, 1u << 30));
  app.add_option("--palette", o->palette, "Colour table: fire (default), grey, ocean, rainbow, classic");
  app.add_flag("--bands", o->bands, "The course's bands, palette[count mod 256], instead of the default colouring");
  app.add_flag("--smooth", o->smooth, "Smooth counts cycling through the palette every --cycle iterations");
  app.add_option("--cycle", o->cycle,
                 "Iterations per trip through the palette, for --bands and --smooth (default: its 256 entries; "
                 "given alone: --smooth)")
      ->check(finite_number());
  app.add_flag("--equalize", o->equalize, "Histogram-equalised colours");
  app.add_flag("--distance", o->distance, "Shade the exterior by the distance estimate (outlines filaments)");
  app.add_option("--wide-precision", o->wide,
                 "Deep views: re-iterate the pixels whose count a 53-bit mantissa gets wrong (distance estimate "
                 "under 2^-30 pixel) with 106 bits, about 100 ns per iteration each: auto (default: views of "
                 "at least 524288 iterations in renders of at most 2^34 pixels x iterations, while sensitive "
                 "pixels x iterations <= 2^30, judged on a 16x16 sample first), off, sensitive (any deep "
                 "view, any cost)");
  app.add_option("--depth", o->depth, "PNG bits per sample: 8 (default) or 16")->check(whole_number(0, 1u << 30));
  app.add_option("-o,--output", o->output, "Output PNG")->required();
  app.add_option("--counts", o->counts, "Also write the escape counts as a NumPy .npy (uint32, shape (H, W))");
  app.add_option("--write-location", o->write_location, "Also write the rendered view as a location file");
  app.add_option("--frames", o->frames, "Render N frames from the view out to the whole set (OUT-0000.png ...)")
      ->check(whole_number(1, 100000));
  app.add_flag("--zoom-in", o->zoom_in, "With --frames: from the whole set in to the view");
  app.add_option("--exr", o->exr,
                 "Also write an EXR keyframe (OUT-0000.exr ... with --frames) with Kalles Fraktaler's and "
                 "Fraktaler-3's channels R G B N NF T DEX DEY, for glint colorize and their tools");
  app.add_option("--video", o->video,
                 "With --frames N: the frames become keyframes each twice the zoom of the next, and are "
                 "assembled into a zoom video (H.264, yuv420p), e.g. zoom.mp4");
  app.add_option("--fps", o->fps, "The video's frames per second (default 30)")->check(whole_number(1, 240));
  app.add_option("--length", o->length, "The video's length in seconds (default: 1 per keyframe after the first)")
      ->check(finite_number(0, 86400));
  app.add_flag("--resume", o->resume,
               "Skip the frames whose outputs all exist already (those of a stopped run: outputs appear only "
               "once complete)");
  app.add_flag("--poster", o->poster,
               "One image larger than memory should hold (up to 32768 x 1048576): rendered in bands of rows "
               "(over the ranks under mpirun) and written as a streamed PNG; with --smooth, --bands or --cycle");
  app.add_option("--band-rows", o->band_rows, "With --poster: rows per band (default: about 2 million pixels)")
      ->check(whole_number(1, 1u << 20));
  app.add_option("--threads", o->threads, "Worker threads (default: all cores)")->check(whole_number(0, 1024));
  app.add_flag("-q,--quiet", o->quiet, "No progress bar");
  app.footer(
      "Colouring (default): smooth counts over the view's own range, log(1 + mu - min) / log(1 + range), one "
      "pass through the palette (see docs/mandelbrot.md).\n"
      "Memory: about 20 bytes per pixel with --bands, up to 35 with smooth counts (every other colouring), "
      "--distance and --depth 16 (the 2^28-pixel limit: "
      "5 to 9 GB), 60 more with --exr while a frame is written, and for a deep view about 120 bytes per "
      "iteration of its reference orbit (300 past zoom 1e290)");
  return [o] { return run_escape(*o); };
}

const bool registered_mandelbrot = register_command({
    "mandelbrot",
    "Render the Mandelbrot set at any depth (perturbation, BLA, extended exponents)",
    [](CLI::App& app) { return setup_escape(app, false); },
});
const bool registered_julia = register_command({
    "julia",
    "Render a Julia set z^d + c at any depth",
    [](CLI::App& app) { return setup_escape(app, true); },
});

}  // namespace
}  // namespace glint::cli
