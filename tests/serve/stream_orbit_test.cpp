// A stream's preview of a zoom or a pan, drawn against the orbit the
// previous view left (its centre inside the new view) while the new view's
// own orbit is computed, and the same view asked again finding its own
// orbit kept: the full picture is the command's either way.

#include <glint/serve/server.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <httplib.h>

#include <glint/core/png.h>
#include <glint/escape/coloring.h>
#include <glint/escape/reference_orbit.h>
#include <glint/serve/escape_query.h>

#include "support/cli_runner.h"

namespace glint::serve {
namespace {

struct Stream {
  std::string preview, picture, stats, error;
};

Stream stream(httplib::Client& client, const std::string& query) {
  Stream out;
  auto response = client.Get("/api/mandelbrot.stream?" + query);
  EXPECT_TRUE(response && response->status == 200) << query;
  if (!response) return out;
  const std::string& body = response->body;
  std::size_t at = 0;
  while (at + 5 <= body.size()) {
    std::size_t length = 0;
    for (int i = 0; i < 4; ++i) length = length << 8 | static_cast<unsigned char>(body[at + 1 + i]);
    if (at + 5 + length > body.size()) break;
    const std::string payload = body.substr(at + 5, length);
    if (body[at] == 'P') out.preview = payload;
    if (body[at] == 'F') out.picture = payload;
    if (body[at] == 's') out.stats = payload;
    if (body[at] == 'e') out.error = payload;
    at += 5 + length;
  }
  return out;
}

Image8 decode(const std::string& png, const std::string& name) {
  const std::string path = test::scratch_path(name);
  std::ofstream(path, std::ios::binary) << png;
  auto image = read_png(path);
  EXPECT_TRUE(image) << image.error().message();
  return image ? std::get<Image8>(*image) : Image8{};
}

// The command's picture of the same view.
Image8 command_picture(const std::string& re, const std::string& im, const std::string& zoom,
                       const std::vector<std::string>& more) {
  const std::string path = test::scratch_path("serve-orbit-cli.png");
  std::vector<std::string> args = {"mandelbrot",   "--re", re,       "--im",    im,   "--zoom", zoom,
                                   "--iterations", "3000", "--size", "160x120", "-o", path,     "-q"};
  args.insert(args.end(), more.begin(), more.end());
  const test::CliRun run = test::run_glint(args);
  EXPECT_EQ(run.exit_status, 0) << run.err;
  auto image = read_png(path);
  EXPECT_TRUE(image);
  return image ? std::get<Image8>(*image) : Image8{};
}

double mean_difference(const Image8& a, const Image8& b) {
  if (a.samples.size() != b.samples.size() || a.samples.empty()) return 255;
  double sum = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) sum += std::abs(int{a.samples[i]} - int{b.samples[i]});
  return sum / static_cast<double>(a.samples.size());
}

TEST(ServeStreamOrbit, AZoomsPreviewIsDrawnAgainstThePreviousViewsOrbit) {
  ServerOptions options;
  options.port = 0;
  options.root = test::fresh_folder("serve-orbit-root");
  auto server = Server::start(options);
  ASSERT_TRUE(server) << server.error().message();
  httplib::Client client("127.0.0.1", (*server)->port());
  client.set_read_timeout(120);
  // The seahorse valley at 1e12, then zoomed by 2 at a point 30 pixels left
  // and 20 up of its centre: the old centre lies 30 and 20 of the new
  // view's pixels right of and below the new one.
  const std::string re = "-0.7436438870371587", im = "0.1318259042053119";
  const std::string zoomed_re = "-0.7436438870376587", zoomed_im = "0.1318259042056452";
  const std::string size = "&iterations=3000&size=160x120&session=zooming";
  const Stream first = stream(client, "re=" + re + "&im=" + im + "&zoom=1e12" + size);
  ASSERT_TRUE(first.error.empty()) << first.error;
  EXPECT_NE(first.stats.find("\"previewOrbit\":\"computed\""), std::string::npos) << first.stats;

  const std::string zoomed = "re=" + zoomed_re + "&im=" + zoomed_im + "&zoom=2e12" + size;
  const Stream second = stream(client, zoomed);
  ASSERT_TRUE(second.error.empty()) << second.error;
  EXPECT_NE(second.stats.find("\"previewOrbit\":\"nearby\""), std::string::npos) << second.stats;
  const Image8 picture = decode(second.picture, "serve-orbit-zoomed.png");
  EXPECT_TRUE(picture.samples == command_picture(zoomed_re, zoomed_im, "2e12", {}).samples)
      << "the full picture is not the command's";
  // The preview against the other orbit is the one the view's own orbit
  // gives but for rounding: a fresh server has no orbit to lend.
  auto fresh = Server::start(options);
  ASSERT_TRUE(fresh);
  httplib::Client fresh_client("127.0.0.1", (*fresh)->port());
  fresh_client.set_read_timeout(120);
  const Stream alone = stream(fresh_client, zoomed);
  EXPECT_NE(alone.stats.find("\"previewOrbit\":\"computed\""), std::string::npos) << alone.stats;
  const Image8 preview = decode(second.preview, "serve-orbit-preview.png");
  EXPECT_EQ(preview.width, 20);
  EXPECT_EQ(preview.height, 15);
  EXPECT_LT(mean_difference(preview, decode(alone.preview, "serve-orbit-preview-alone.png")), 1.0);

  // The same view in another palette: its own orbit, kept.
  const Stream again = stream(client, zoomed + "&palette=ocean");
  ASSERT_TRUE(again.error.empty()) << again.error;
  EXPECT_NE(again.stats.find("\"previewOrbit\":\"kept\""), std::string::npos) << again.stats;
  EXPECT_TRUE(decode(again.picture, "serve-orbit-again.png").samples ==
              command_picture(zoomed_re, zoomed_im, "2e12", {"--palette", "ocean"}).samples);

  // Far away (another part of the set): no orbit lies inside it.
  const Stream elsewhere = stream(client, "re=-1.2501&im=0.3801&zoom=1e12" + size);
  EXPECT_NE(elsewhere.stats.find("\"previewOrbit\":\"computed\""), std::string::npos) << elsewhere.stats;
}

// A first view's preview reads the BLA table built alongside its orbit:
// its pixels are, sample for sample, the preview drawn after a plain orbit
// (the server's preview parameters, coloured as the server colours it), and
// the full picture is the command's.
TEST(ServeStreamOrbit, AFirstViewsPreviewIsThePreviewDrawnAfterAPlainOrbit) {
  ServerOptions options;
  options.port = 0;
  options.root = test::fresh_folder("serve-orbit-first-root");
  auto server = Server::start(options);
  ASSERT_TRUE(server) << server.error().message();
  httplib::Client client("127.0.0.1", (*server)->port());
  client.set_read_timeout(120);
  // 20,000 iterations: tables are built alongside orbits of 2^14 and more.
  const std::string re = "-0.7436438870371587", im = "0.1318259042053119";
  const Stream first = stream(client, "re=" + re + "&im=" + im + "&zoom=1e12&iterations=20000&size=160x120");
  ASSERT_TRUE(first.error.empty()) << first.error;
  EXPECT_NE(first.stats.find("\"previewOrbit\":\"computed\""), std::string::npos) << first.stats;
  const std::string path = test::scratch_path("serve-orbit-first-cli.png");
  const test::CliRun run = test::run_glint({"mandelbrot", "--re", re, "--im", im, "--zoom", "1e12", "--iterations",
                                            "20000", "--size", "160x120", "-o", path, "-q"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  auto command = read_png(path);
  ASSERT_TRUE(command);
  EXPECT_TRUE(decode(first.picture, "serve-orbit-first.png").samples == std::get<Image8>(*command).samples)
      << "the full picture is not the command's";

  const Query query = {{"re", re}, {"im", im}, {"zoom", "1e12"}, {"iterations", "20000"}, {"size", "160x120"}};
  auto request = escape_request(escape::SetKind::mandelbrot, query, RequestLimits{});
  ASSERT_TRUE(request) << request.error().message();
  const escape::EscapeParams preview = stream_preview_params(request->params);
  ASSERT_EQ(preview.width, 20);
  ASSERT_EQ(preview.height, 15);
  auto orbit = escape::compute_reference_orbit(request->params);
  ASSERT_TRUE(orbit);
  auto field = escape::render_escape_time(preview, *orbit);
  ASSERT_TRUE(field);
  auto image = escape::color_field8(*field, request->palette, request->color);
  ASSERT_TRUE(image);
  EXPECT_TRUE(decode(first.preview, "serve-orbit-first-preview.png").samples == image->samples)
      << "the preview is not the one drawn after a plain orbit";
}

// A stream's preview is an eighth of each side up to its pixel budget and
// coarser past it, so that a big canvas's preview comes as soon as the
// page's: 1280 x 960 would take 19,200 pixels at an eighth.
TEST(ServeStreamPreview, IsAnEighthOfEachSideWithinItsPixelBudget) {
  auto preview_of = [](int width, int height) {
    escape::EscapeParams picture;
    picture.width = width;
    picture.height = height;
    picture.restart_series = true;
    picture.vector_perturbation = true;
    return stream_preview_params(picture);
  };
  for (const auto& [width, height] :
       {std::pair{96, 64}, std::pair{160, 120}, std::pair{740, 710}, std::pair{800, 800}}) {
    const escape::EscapeParams preview = preview_of(width, height);
    EXPECT_EQ(preview.width, width / 8) << width << "x" << height;
    EXPECT_EQ(preview.height, height / 8) << width << "x" << height;
  }
  for (const auto& [width, height] : {std::pair{1280, 960}, std::pair{2048, 2048}, std::pair{4096, 1024}}) {
    const escape::EscapeParams preview = preview_of(width, height);
    EXPECT_LE(preview.width * preview.height, stream_preview_max_pixels) << width << "x" << height;
    EXPECT_GT(preview.width * preview.height, stream_preview_max_pixels / 2) << width << "x" << height;
    const double aspect = static_cast<double>(width) / height;
    EXPECT_NEAR(static_cast<double>(preview.width) / preview.height, aspect, 0.03 * aspect)
        << width << "x" << height << ": the preview keeps the picture's shape";
  }
  const escape::EscapeParams tiny = preview_of(3, 2);
  EXPECT_EQ(tiny.width, 1);
  EXPECT_EQ(tiny.height, 1);
  EXPECT_FALSE(tiny.restart_series);
  EXPECT_FALSE(tiny.vector_perturbation);
  EXPECT_EQ(tiny.wide_precision, escape::WidePrecision::off);
}

}  // namespace
}  // namespace glint::serve
