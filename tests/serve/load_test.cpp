// glint serve under load on loopback: 20 clients for a bounded time
// (GLINT_SERVE_LOAD_SECONDS, default 12), 16 zooming, some of them leaving
// mid-render and some superseding their own render, and 4 orbiting the
// scene viewer's showcase. The server keeps answering, abandoned and
// superseded work is cancelled, nothing is left running, and memory stays
// bounded.

#include <glint/serve/server.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <httplib.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::serve {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

double load_seconds() {
  const char* text = std::getenv("GLINT_SERVE_LOAD_SECONDS");
  return text != nullptr && std::atof(text) > 0 ? std::atof(text) : 12.0;
}

// The last record's type of a stream body ('F' the picture, 'e' an error).
char last_record(const std::string& body, std::string* payload) {
  std::size_t at = 0;
  char type = 0;
  while (at + 5 <= body.size()) {
    std::size_t length = 0;
    for (int i = 0; i < 4; ++i) length = length << 8 | static_cast<unsigned char>(body[at + 1 + i]);
    if (at + 5 + length > body.size()) return 0;
    type = body[at];
    *payload = body.substr(at + 5, length);
    at += 5 + length;
  }
  return at == body.size() ? type : 0;
}

struct Tally {
  std::atomic<int> pictures{0}, superseded{0}, abandoned{0}, failures{0}, probes{0}, frames{0};
};

// The scene viewer's frames while the mouse orbits (one sample, quick compression), 3 degrees a frame.
template <class TimePoint>
void orbit(httplib::Client& client, TimePoint end, Tally& tally) {
  for (int step = 0; Clock::now() < end; ++step) {
    const std::string query = "/api/scene.png?path=showcase.json&size=320x240&samples=1&compression=1&pitch=10&yaw=" +
                              std::to_string(3 * step % 360);
    auto frame = client.Get(query);
    if (frame && frame->status == 200 && frame->body.rfind("\x89PNG", 0) == 0)
      ++tally.frames;
    else
      ++tally.failures;
  }
}

TEST(ServeLoad, TwentyClientsZoomingAndOrbitingSomeLeavingMidRender) {
  ServerOptions options;
  options.port = 0;
  options.root = test::fresh_folder("serve-load-root");
  std::filesystem::copy_file(test::source_dir() + "/examples/showcase.json", options.root + "/showcase.json");
  options.threads = 2;
  auto started = Server::start(options);
  ASSERT_TRUE(started) << started.error().message();
  Server& server = **started;
  const std::size_t memory_before = resident_bytes();
  std::atomic<std::size_t> memory_peak{memory_before};

  Tally tally;
  const auto end = Clock::now() + std::chrono::duration<double>(load_seconds());
  auto stream = [&](httplib::Client& client, const std::string& query, bool leave_early) {
    std::string body;
    int chunks = 0;
    auto response = client.Get("/api/mandelbrot.stream?" + query, httplib::Headers{},
                               [&](const char* data, std::size_t length) {
                                 body.append(data, length);
                                 return !(leave_early && ++chunks >= 2);
                               });
    if (leave_early) {
      ++tally.abandoned;
      return;
    }
    std::string payload;
    const char type = response && response->status == 200 ? last_record(body, &payload) : 0;
    if (type == 'F')
      ++tally.pictures;
    else if (type == 'e' && payload.find("cancelled: a newer view") != std::string::npos)
      ++tally.superseded;
    else
      ++tally.failures;
  };
  std::vector<std::thread> clients;
  for (int id = 0; id < 20; ++id) {
    clients.emplace_back([&, id] {
      std::mt19937 random(static_cast<unsigned>(id));
      httplib::Client client("127.0.0.1", server.port());
      client.set_read_timeout(60);
      if (id % 5 == 4) return orbit(client, end, tally);
      const std::string session = "client-" + std::to_string(id);
      double zoom = 1;
      for (int step = 0; Clock::now() < end; ++step) {
        zoom = zoom > 1e12 ? 1 : zoom * 4;
        const double re = -0.743643887 + 1e-3 * std::uniform_real_distribution<double>(-1, 1)(random) / zoom;
        char query[256];
        std::snprintf(query, sizeof query, "re=%.17g&im=0.131825904&zoom=%g&iterations=%d&size=160x120&session=%s",
                      re, zoom, 500 + 200 * step % 3000, session.c_str());
        const int kind = step % 4;
        if (kind == 1) {
          stream(client, query, true);
        } else if (kind == 2) {
          // A zoom that supersedes a render in progress, on a second connection.
          auto first = std::async(std::launch::async, [&, q = std::string(query)] {
            httplib::Client other("127.0.0.1", server.port());
            other.set_read_timeout(60);
            stream(other, q, false);
          });
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          std::snprintf(query, sizeof query, "re=%.17g&im=0.131825904&zoom=%g&iterations=600&size=160x120&session=%s",
                        re, zoom * 2, session.c_str());
          stream(client, query, false);
          first.get();
        } else {
          stream(client, query, false);
        }
        memory_peak = std::max(memory_peak.load(), resident_bytes());
      }
    });
  }
  // Meanwhile the server keeps answering other requests.
  std::thread prober([&] {
    httplib::Client client("127.0.0.1", server.port());
    client.set_read_timeout(60);
    while (Clock::now() < end) {
      auto page = client.Get("/");
      auto location = client.Get("/api/location?re=0&im=0&zoom=1");
      if (page && page->status == 200 && location && location->status == 200) ++tally.probes;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  });
  for (std::thread& client : clients) client.join();
  prober.join();

  // Every request that was not left ended with its picture or was superseded.
  EXPECT_EQ(tally.failures.load(), 0);
  EXPECT_GT(tally.pictures.load(), 20);
  EXPECT_GT(tally.abandoned.load(), 0);
  EXPECT_GT(tally.frames.load(), 4);
  EXPECT_GT(tally.probes.load(), 5);
  EXPECT_TRUE([&] {
    const auto until = Clock::now() + std::chrono::seconds(15);
    while (Clock::now() < until && server.active_renders() != 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return server.active_renders() == 0;
  }()) << server.active_renders() << " renders still running after the clients left";
  EXPECT_GT(server.cancelled_renders(), 0u);
  EXPECT_LE(server.cancelled_renders(),
            static_cast<std::size_t>(tally.abandoned.load() + tally.superseded.load()));
  httplib::Client after("127.0.0.1", server.port());
  auto picture = after.Get("/api/mandelbrot.png?size=32x24");
  ASSERT_TRUE(picture);
  EXPECT_EQ(picture->status, 200);
  // Two renders of 160 x 120 at a time need a few MB; sanitizer quarantine
  // and the threads' stacks account for the rest.
  EXPECT_LT(memory_peak.load() - memory_before, std::size_t{1} << 30);
  std::printf(
      "load: %d pictures, %d superseded, %d abandoned, %d scene frames, %d other, %zu cancelled, %d probes, "
      "peak +%zu MB\n",
      tally.pictures.load(), tally.superseded.load(), tally.abandoned.load(), tally.frames.load(),
      tally.failures.load(), server.cancelled_renders(), tally.probes.load(), (memory_peak.load() - memory_before) >> 20);
}

}  // namespace
}  // namespace glint::serve
