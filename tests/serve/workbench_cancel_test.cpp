// The workbench's terrain and planet requests of one session: the newer one
// cancels the one in progress (409 and its message, soon), whether it waits,
// generates its heightfield, draws its one big mesh or measures it, and is
// answered with the command's own picture; the time limit and the server's
// stop end them too.

#include <glint/serve/server.h>

#include <chrono>
#include <fstream>
#include <future>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>

#include <glint/core/png.h>

#include "support/cli_runner.h"

namespace glint::serve {
namespace {

using Clock = std::chrono::steady_clock;
using test::run_glint;
using test::scratch_path;

std::unique_ptr<Server> start_server(unsigned concurrent_renders, double max_seconds = RequestLimits{}.max_seconds) {
  ServerOptions options;
  options.port = 0;
  options.root = test::fresh_folder("workbench-cancel-root");
  options.concurrent_renders = concurrent_renders;
  options.limits.max_seconds = max_seconds;
  auto server = Server::start(options);
  EXPECT_TRUE(server) << server.error().message();
  return server ? std::move(*server) : nullptr;
}

struct Served {
  int status = 0;
  std::string body;
  double seconds = 0;  // from the request to its answer
};

Served get(int port, const std::string& path, const httplib::Params& params) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(300);
  const Clock::time_point start = Clock::now();
  auto response = client.Get(path, params, httplib::Headers{});
  EXPECT_TRUE(response) << path;
  if (!response) return {};
  return {response->status, response->body, std::chrono::duration<double>(Clock::now() - start).count()};
}

std::future<Served> get_later(int port, const std::string& path, const httplib::Params& params) {
  return std::async(std::launch::async, [=] { return get(port, path, params); });
}

// Waits up to a minute for `done`: what the server says it is doing, not a
// sleep, orders the requests (under a load of 10 and more a request's thread
// can start a tenth of a second after the next one's).
template <class Condition>
bool eventually(Condition done) {
  const Clock::time_point end = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

// A terrain whose generation takes long enough to be superseded in the middle of it.
httplib::Params big_terrain(const std::string& seed, const std::string& session) {
  httplib::Params query = {{"method", "spectral"}, {"size", "1025"}, {"seed", seed}, {"image-size", "480x270"},
                           {"samples", "1"}};
  if (!session.empty()) query.emplace("session", session);
  return query;
}

const httplib::Params small_terrain = {{"method", "midpoint"}, {"dimension", "2.3"}, {"size", "65"},
                                       {"seed", "7"},          {"image-size", "96x54"}, {"samples", "1"},
                                       {"session", "page"}};

// The command's view for small_terrain.
std::string command_view() {
  const std::string path = scratch_path("workbench-cancel-view.png");
  const test::CliRun run = run_glint({"terrain", "--method", "midpoint", "--dimension", "2.3", "--size", "65", "--seed",
                                      "7", "--image-size", "96x54", "--samples", "1", "-o", path});
  EXPECT_EQ(run.exit_status, 0) << run.err;
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), {}};
}

std::vector<std::uint8_t> pixels(const std::string& png, const std::string& name) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary) << png;
  auto image = read_png(path);
  EXPECT_TRUE(image && std::holds_alternative<Image8>(*image));
  return image && std::holds_alternative<Image8>(*image) ? std::get<Image8>(*image).samples
                                                          : std::vector<std::uint8_t>{};
}

TEST(WorkbenchCancel, ANewerTerrainCancelsTheOneBeingGenerated) {
  auto server = start_server(2);
  ASSERT_TRUE(server);
  const int port = server->port();
  // The same work not superseded (another seed: no terrain kept from it).
  const Served whole = get(port, "/api/terrain.png", big_terrain("1", ""));
  ASSERT_EQ(whole.status, 200) << whole.body;

  auto older = get_later(port, "/api/terrain.png", big_terrain("2", "page"));
  ASSERT_TRUE(eventually([&] { return server->running_renders() == 1; }));
  std::this_thread::sleep_for(std::chrono::duration<double>(std::min(0.3, whole.seconds / 8)));
  const Served newer = get(port, "/api/terrain.png", small_terrain);
  const Served superseded = older.get();
  EXPECT_EQ(superseded.status, 409);
  EXPECT_EQ(superseded.body, "terrain: cancelled: a newer request of this session replaced it\n");
  EXPECT_LT(superseded.seconds, 0.6 * whole.seconds) << "the whole took " << whole.seconds << " s";
  ASSERT_EQ(newer.status, 200) << newer.body;
  EXPECT_EQ(pixels(newer.body, "workbench-cancel-newer.png"), pixels(command_view(), "workbench-cancel-command.png"));
}

TEST(WorkbenchCancel, AWaitingRequestSupersededLeavesAtOnceAndOtherSessionsKeepTheirs) {
  auto server = start_server(1);
  ASSERT_TRUE(server);
  const int port = server->port();
  // Another session's terrain holds the one slot; this session's first request waits for it.
  auto other = get_later(port, "/api/terrain.png", big_terrain("3", "other"));
  ASSERT_TRUE(eventually([&] { return server->running_renders() == 1; }));
  auto waiting = get_later(port, "/api/terrain-heightmap.png", big_terrain("4", "page"));
  ASSERT_TRUE(eventually([&] { return server->waiting_renders() == 1; }));
  auto newer = get_later(port, "/api/terrain.png", small_terrain);
  const Served superseded = waiting.get();
  EXPECT_EQ(other.wait_for(std::chrono::seconds(0)), std::future_status::timeout)
      << "the waiting request left only when the slot came free";
  EXPECT_EQ(superseded.status, 409);
  EXPECT_EQ(superseded.body, "terrain: cancelled: a newer request of this session replaced it\n");
  const Served others = other.get();
  EXPECT_EQ(others.status, 200) << others.body;
  const Served answered = newer.get();
  ASSERT_EQ(answered.status, 200) << answered.body;
  EXPECT_EQ(pixels(answered.body, "workbench-cancel-after-wait.png"),
            pixels(command_view(), "workbench-cancel-command-2.png"));
}

TEST(WorkbenchCancel, ANewerPlanetCancelsTheOlderAndTerrainsAreAnotherKind) {
  auto server = start_server(1);
  ASSERT_TRUE(server);
  const int port = server->port();
  auto other = get_later(port, "/api/terrain.png", big_terrain("5", "other"));
  // Once it holds the one slot, this session's planet and terrain wait
  // behind it; a newer planet replaces the planet only. (With sleeps of a
  // tenth of a second in place of these waits, a loaded machine could let
  // the small planet take the slot first and end before it was replaced,
  // or start the older planet's request after the newer's.)
  ASSERT_TRUE(eventually([&] { return server->running_renders() == 1; }));
  auto planet = get_later(port, "/api/planet.png", {{"subdivisions", "3"}, {"size", "64x64"}, {"session", "page"}});
  auto terrain = get_later(port, "/api/terrain.png", small_terrain);
  ASSERT_TRUE(eventually([&] { return server->waiting_renders() == 2; }));
  auto newer_planet = get_later(port, "/api/planet.png",
                                {{"subdivisions", "3"}, {"size", "64x64"}, {"seed", "9"}, {"session", "page"}});
  const Served superseded = planet.get();
  EXPECT_EQ(superseded.status, 409);
  EXPECT_EQ(superseded.body, "planet: cancelled: a newer request of this session replaced it\n");
  EXPECT_EQ(other.get().status, 200);
  EXPECT_EQ(terrain.get().status, 200);
  EXPECT_EQ(newer_planet.get().status, 200);
}

// A terrain of no session, abandoned by its client while it is generated,
// stops too (its connection is watched: ClientConnection): the one slot
// comes free for the next request long before the whole would have ended.
TEST(WorkbenchCancel, ATerrainWhoseClientLeavesIsCancelled) {
  auto server = start_server(1);
  ASSERT_TRUE(server);
  const int port = server->port();
  const Served whole = get(port, "/api/terrain.png", big_terrain("6", ""));
  ASSERT_EQ(whole.status, 200) << whole.body;

  const Clock::time_point start = Clock::now();
  {
    httplib::Client client("127.0.0.1", port);
    const auto patience = std::chrono::duration<double>(std::min(0.3, whole.seconds / 8));
    client.set_read_timeout(std::chrono::duration_cast<std::chrono::microseconds>(patience));
    EXPECT_FALSE(client.Get("/api/terrain.png", big_terrain("7", ""), httplib::Headers{}))
        << "the terrain came before its client gave up";
  }
  const Served next = get(port, "/api/terrain.png", small_terrain);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_EQ(next.status, 200) << next.body;
  EXPECT_LT(seconds, 0.6 * whole.seconds) << "the whole took " << whole.seconds << " s";
  EXPECT_EQ(pixels(next.body, "workbench-cancel-after-leaving.png"),
            pixels(command_view(), "workbench-cancel-command-3.png"));
}

// The view of a terrain already generated (its heightmap asked first, so the
// heightfield is kept): the request goes from its slot to the terrain's mesh
// and its one draw, most of the whole's time at this size (2 million
// triangles into 4800 x 2700 samples). Superseded 0.4 of the way through,
// it stops within a batch of the draw (measured on the sanitizer build,
// loaded: answered at 0.43 to 0.54 of the whole's time); were the draw not
// cut, the answer would come only after it (measured with the draw's flag
// left out: at 0.87 to 1.0, the PNG's encoding being the rest).
TEST(WorkbenchCancel, ATerrainSupersededWhileItsMeshIsDrawnAnswersSoon) {
  auto server = start_server(1);
  ASSERT_TRUE(server);
  const int port = server->port();
  httplib::Params view = {{"method", "midpoint"}, {"size", "1025"},       {"seed", "8"},
                          {"image-size", "1600x900"}, {"samples", "3"}};
  ASSERT_EQ(get(port, "/api/terrain-heightmap.png", view).status, 200);
  const Served whole = get(port, "/api/terrain.png", view);
  ASSERT_EQ(whole.status, 200) << whole.body;

  view.emplace("session", "page");
  auto older = get_later(port, "/api/terrain.png", view);
  ASSERT_TRUE(eventually([&] { return server->running_renders() == 1; }));
  std::this_thread::sleep_for(std::chrono::duration<double>(whole.seconds * 0.4));
  const Served newer = get(port, "/api/terrain.png", small_terrain);
  const Served superseded = older.get();
  EXPECT_EQ(superseded.status, 409);
  EXPECT_EQ(superseded.body, "terrain: cancelled: a newer request of this session replaced it\n");
  EXPECT_LT(superseded.seconds, 0.65 * whole.seconds) << "the whole took " << whole.seconds << " s";
  ASSERT_EQ(newer.status, 200) << newer.body;
  EXPECT_EQ(pixels(newer.body, "workbench-cancel-drawn.png"), pixels(command_view(), "workbench-cancel-command-4.png"));
}

// The measurement of a kept terrain (the madogram over every row and
// column, then the power spectrum) stops within a row when superseded.
TEST(WorkbenchCancel, ATerrainSupersededWhileItIsMeasuredAnswersSoon) {
  auto server = start_server(1);
  ASSERT_TRUE(server);
  const int port = server->port();
  httplib::Params terrain = {{"method", "midpoint"}, {"size", "1025"}, {"seed", "10"}};
  ASSERT_EQ(get(port, "/api/terrain-heightmap.png", terrain).status, 200);
  const Served whole = get(port, "/api/terrain", terrain);
  ASSERT_EQ(whole.status, 200) << whole.body;

  terrain.emplace("session", "page");
  auto older = get_later(port, "/api/terrain", terrain);
  ASSERT_TRUE(eventually([&] { return server->running_renders() == 1; }));
  std::this_thread::sleep_for(std::chrono::duration<double>(whole.seconds / 4));
  const Served newer = get(port, "/api/terrain.png", small_terrain);
  const Served superseded = older.get();
  EXPECT_EQ(superseded.status, 409);
  EXPECT_EQ(superseded.body, "terrain: cancelled: a newer request of this session replaced it\n");
  EXPECT_LT(superseded.seconds, 0.6 * whole.seconds) << "the whole took " << whole.seconds << " s";
  EXPECT_EQ(newer.status, 200) << newer.body;
}

// Past the server's time limit a terrain stops, as a Mandelbrot picture does (503 and the limit named).
TEST(WorkbenchCancel, ATerrainOverTheTimeLimitStops) {
  auto server = start_server(1, 0.2);
  ASSERT_TRUE(server);
  const Served over = get(server->port(), "/api/terrain.png", big_terrain("11", ""));
  EXPECT_EQ(over.status, 503);
  EXPECT_EQ(over.body,
            "terrain: stopped after 0.2 s, this server's time limit for one picture; ask for a smaller size or fewer "
            "samples\n");
  EXPECT_LT(over.seconds, 30);
  EXPECT_TRUE(eventually([&] { return server->active_renders() == 0; }));
}

// Stopping the server cancels a terrain in progress instead of waiting for it.
TEST(WorkbenchCancel, StoppingTheServerCancelsATerrain) {
  auto server = start_server(1);
  ASSERT_TRUE(server);
  const int port = server->port();
  const Served whole = get(port, "/api/terrain.png", big_terrain("12", ""));
  ASSERT_EQ(whole.status, 200) << whole.body;
  auto running = get_later(port, "/api/terrain.png", big_terrain("13", "page"));
  ASSERT_TRUE(eventually([&] { return server->running_renders() == 1; }));
  std::this_thread::sleep_for(std::chrono::duration<double>(std::min(0.3, whole.seconds / 8)));
  const Clock::time_point start = Clock::now();
  server->stop();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_LT(seconds, 0.6 * whole.seconds) << "the whole took " << whole.seconds << " s";
  const Served stopped = running.get();
  EXPECT_EQ(stopped.status, 409);
  EXPECT_EQ(stopped.body, "terrain: cancelled: the server is stopping\n");
}

}  // namespace
}  // namespace glint::serve
