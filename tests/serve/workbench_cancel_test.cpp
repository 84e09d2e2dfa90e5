// The workbench's terrain and planet requests of one session: the newer one
// cancels the one in progress (409 and its message, soon), and is answered
// with the command's own picture.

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

std::unique_ptr<Server> start_server(unsigned concurrent_renders) {
  ServerOptions options;
  options.port = 0;
  options.root = test::fresh_folder("workbench-cancel-root");
  options.concurrent_renders = concurrent_renders;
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
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto waiting = get_later(port, "/api/terrain-heightmap.png", big_terrain("4", "page"));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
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
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // This session's planet and terrain wait; a newer planet replaces the planet only.
  auto planet = get_later(port, "/api/planet.png", {{"subdivisions", "3"}, {"size", "64x64"}, {"session", "page"}});
  auto terrain = get_later(port, "/api/terrain.png", small_terrain);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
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

}  // namespace
}  // namespace glint::serve
