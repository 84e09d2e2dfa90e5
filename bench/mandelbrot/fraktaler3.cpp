#include "fraktaler3.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

extern char** environ;

namespace glint::bench {
namespace {

using namespace glint::escape;
using Clock = std::chrono::steady_clock;

struct Timing {
  double wall = 0;
  double user = 0;  // user CPU seconds, all threads
  bool finished = true;
};

double user_seconds(const rusage& usage) {
  return static_cast<double>(usage.ru_utime.tv_sec) + 1e-6 * static_cast<double>(usage.ru_utime.tv_usec);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Fraktaler-3's parameters for the same view: its zoom is glint's (the
// image's height spans 4 / zoom), and every one of its iteration limits (the
// reference's, the plain perturbation steps' and the BLA steps' per pixel,
// 1024 by default) is the location's, so neither renderer stops early.
std::string fraktaler3_parameters(const Location& location, int size, const std::string& output) {
  const std::string n = std::to_string(location.iterations);
  return "location.real = \"" + location.view.re + "\"\n" + "location.imag = \"" + location.view.im + "\"\n" +
         "location.zoom = \"" + location.view.zoom + "\"\n" + "bailout.iterations = " + n + "\n" +
         "bailout.maximum_reference_iterations = " + n + "\n" + "bailout.maximum_perturb_iterations = " + n + "\n" +
         "bailout.maximum_bla_steps = " + n + "\n" + "image.width = " + std::to_string(size) + "\n" +
         "image.height = " + std::to_string(size) + "\n" + "render.filename = \"" + output + "\"\n";
}

// Runs a command with its output to log, stopping it after timeout_seconds
// (then counted as unfinished).
std::optional<Timing> run_process(std::vector<std::string> args, const std::string& log, double timeout_seconds) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const auto start = Clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return std::nullopt;
  Timing timing;
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0) return std::nullopt;
    if (std::chrono::duration<double>(Clock::now() - start).count() > timeout_seconds) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      timing.finished = false;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  timing.wall = std::chrono::duration<double>(Clock::now() - start).count();
  timing.user = user_seconds(usage);
  if (timing.finished && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) return std::nullopt;
  return timing;
}

// The peer in batch mode (it writes an OpenEXR image of all its channels).
std::optional<Timing> run_peer(const std::string& binary, const std::string& wisdom, const std::string& parameters,
                               const std::string& log, double timeout_seconds) {
  return run_process({binary, "-b", "-P", "-w", wisdom, parameters}, log, timeout_seconds);
}

// glint's CLI, from the location file to a PNG, as a user would run it.
std::optional<Timing> run_glint_cli(const std::string& binary, const std::string& location, int size,
                                    unsigned threads, const std::string& output, const std::string& log) {
  const std::string extent = std::to_string(size) + "x" + std::to_string(size);
  return run_process({binary, "mandelbrot", "--location", location, "--size", extent, "--threads",
                      std::to_string(threads), "--output", output},
                     log, 1e9);
}

std::optional<Timing> run_glint(const Location& location, int size, unsigned threads) {
  EscapeParams p;
  p.view = location.view;
  p.width = p.height = size;
  p.max_iterations = location.iterations;
  p.threads = threads;
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  const auto start = Clock::now();
  const auto field = render_escape_time(p);
  Timing timing;
  timing.wall = std::chrono::duration<double>(Clock::now() - start).count();
  getrusage(RUSAGE_SELF, &after);
  timing.user = user_seconds(after) - user_seconds(before);
  if (!field) return std::nullopt;
  return timing;
}

struct Series {
  std::vector<double> wall, user;
  bool finished = true;
  void add(const Timing& t) {
    wall.push_back(t.wall);
    user.push_back(t.user);
    finished = finished && t.finished;
  }
};

std::string seconds_text(const Series& s) {
  if (s.wall.empty()) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%s%.2f", s.finished ? "" : ">", median(s.wall));
  return text;
}

}  // namespace

int compare_with_fraktaler3(const Fraktaler3Options& options) {
  char folder_template[] = "/tmp/glint-fraktaler3-XXXXXX";
  const char* folder = mkdtemp(folder_template);
  if (folder == nullptr) {
    std::printf("cannot make a temporary folder\n");
    return 1;
  }
  const std::string work = folder;
  const std::string log = work + "/fraktaler3.log";
  const std::string default_wisdom = work + "/none.toml";  // absent: the peer takes its default wisdom
  // The peer renders with every hardware thread and has no option to change it.
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::printf("glint against Fraktaler-3 (%s), %dx%d, %u threads each, medians of %d alternating rounds\n",
              options.binary.c_str(), options.size, options.size, threads, options.rounds);
  std::printf(
      "wall seconds unless marked user (CPU, all threads); glint: the render in this process; glint CLI: the whole "
      "process to a PNG; F3: the whole process to its EXR; ratios: F3's better wisdom over glint; log %s\n\n",
      log.c_str());
  std::printf("%-11s %8s %8s %8s %10s %10s %10s %9s %9s %9s\n", "location", "glint", "user", "CLI", "F3 default",
              "F3 tuned", "F3 user", "ratio", "user", "CLI ratio");
  const char* files[] = {"1e14.txt", "1e50.txt", "5e113.txt", "5e227.txt", "4e533.txt", "1e1086.txt"};
  for (const char* file : files) {
    if (!options.only.empty() && options.only != file) continue;
    const auto location = read_location(options.locations + "/" + file);
    if (!location) {
      std::printf("%s: %s\n", file, location.error().message().c_str());
      return 1;
    }
    const std::string parameters = work + "/" + file + ".f3.toml";
    std::ofstream(parameters) << fraktaler3_parameters(*location, options.size, work + "/" + file);
    Series glint, cli, by_default, tuned;
    for (int round = 0; round < options.rounds; ++round) {
      const auto g = run_glint(*location, options.size, threads);
      if (!g) {
        std::printf("%s: glint failed\n", file);
        return 1;
      }
      glint.add(*g);
      if (!options.glint_cli.empty()) {
        const auto c = run_glint_cli(options.glint_cli, options.locations + "/" + file, options.size, threads,
                                     work + "/" + file + ".png", log);
        if (!c) {
          std::printf("%s: %s failed (see %s)\n", file, options.glint_cli.c_str(), log.c_str());
          return 1;
        }
        cli.add(*c);
      }
      // Once the default wisdom has run past the limit, it is not run again.
      if (by_default.finished) {
        const auto d = run_peer(options.binary, default_wisdom, parameters, log, options.timeout_seconds);
        if (!d) {
          std::printf("%s: Fraktaler-3 failed (see %s)\n", file, log.c_str());
          return 1;
        }
        by_default.add(*d);
      }
      if (!options.tuned_wisdom.empty()) {
        const auto t = run_peer(options.binary, options.tuned_wisdom, parameters, log, options.timeout_seconds);
        if (!t) {
          std::printf("%s: Fraktaler-3 with %s failed (see %s)\n", file, options.tuned_wisdom.c_str(), log.c_str());
          return 1;
        }
        tuned.add(*t);
      }
    }
    // The peer's better wisdom: the smaller median wall time of those that finished.
    const Series* best = by_default.finished ? &by_default : nullptr;
    if (!tuned.wall.empty() && tuned.finished && (best == nullptr || median(tuned.wall) < median(best->wall)))
      best = &tuned;
    char ratio[32] = "-", user_ratio[32] = "-", peer_user[32] = "-", cli_ratio[32] = "-";
    if (best != nullptr) {
      std::snprintf(ratio, sizeof ratio, "%.2fx", median(best->wall) / median(glint.wall));
      std::snprintf(user_ratio, sizeof user_ratio, "%.2fx", median(best->user) / median(glint.user));
      std::snprintf(peer_user, sizeof peer_user, "%.2f", median(best->user));
      if (!cli.wall.empty()) std::snprintf(cli_ratio, sizeof cli_ratio, "%.2fx", median(best->wall) / median(cli.wall));
    }
    std::printf("%-11s %8.2f %8.2f %8s %10s %10s %10s %9s %9s %9s\n", file, median(glint.wall), median(glint.user),
                seconds_text(cli).c_str(), seconds_text(by_default).c_str(), seconds_text(tuned).c_str(), peer_user,
                ratio, user_ratio, cli_ratio);
    // The images (the peer's EXR of all channels is tens of megabytes) are not kept.
    std::remove((work + "/" + file + ".exr").c_str());
    std::remove((work + "/" + file + ".png").c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace glint::bench
