// glint run PROGRAM [--frames N] [--output DIR] [--size WxH] [--keys "..."] [--threads N] [-- ARGS...]
// Runs an OpenGL/GLUT program linked against glint_gl headless: its window's
// frames go to DIR/frame-NNNN.png, scripted key, mouse and window events
// feed its callbacks. The options reach the program through the variables of
// <glint/glut/headless.h>.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <glint/glut/font_files.h>
#include <glint/glut/headless.h>
#include <glint/render/framebuffer.h>

#include "command.h"
#include "option_checks.h"

namespace glint::cli {
namespace {

namespace fs = std::filesystem;

constexpr long max_frames = 1000000;

struct RunArgs {
  std::string program;
  std::vector<std::string> arguments;
  long frames = 1;
  std::string output = ".";
  std::string size;
  std::string keys;
  long threads = -1;  // -1: leave the program's default
};

Status check_size(const std::string& text) {
  const auto x = text.find('x');
  auto bad = [&] { return make_error("--size: expected WIDTHxHEIGHT such as 640x480, got \"" + text + "\""); };
  if (x == std::string::npos || x == 0 || x + 1 == text.size()) return bad();
  for (std::size_t i = 0; i < text.size(); ++i)
    if (i != x && (text[i] < '0' || text[i] > '9')) return bad();
  const std::string limit = std::to_string(render::max_image_side);
  if (x > 5 || text.size() - x - 1 > 5)
    return make_error("--size: " + text + " is over the limit of " + limit + " per side");
  const int width = std::stoi(text.substr(0, x)), height = std::stoi(text.substr(x + 1));
  if (width < 1 || height < 1 || width > render::max_image_side || height > render::max_image_side)
    return make_error("--size: " + text + " is outside 1x1 .. " + limit + "x" + limit);
  return {};
}

// Frames frame-0000.png, frame-0001.png, ... written since `start`.
long count_new_frames(const fs::path& dir, fs::file_time_type start) {
  long count = 0;
  for (;; ++count) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%04ld.png", count);
    std::error_code ec;
    const fs::path path = dir / name;
    if (!fs::exists(path, ec) || fs::last_write_time(path, ec) < start) break;
  }
  return count;
}

bool is_stopping_signal(int signal) { return signal == SIGINT || signal == SIGTERM || signal == SIGHUP; }

// The program writes each frame through a temporary file beside it
// (frame-NNNN.png.tmpXXXXXXXX, glint/core/file.h), which it cannot remove
// when a signal or a crash ends it: glint removes the ones it left in DIR,
// made since `start`. Doing it here, after the child has ended, holds however
// the child ended (SIGKILL and crashes included) and needs no signal handler
// in the user's program.
void remove_frame_temporaries(const fs::path& dir, fs::file_time_type start) {
  static const std::regex temporary(R"(frame-[0-9]{4,}\.png\.tmp[0-9a-f]{8})");
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code entry_ec;
    if (std::regex_match(it->path().filename().string(), temporary) && it->is_regular_file(entry_ec) &&
        fs::last_write_time(it->path(), entry_ec) >= start && !entry_ec)
      fs::remove(it->path(), entry_ec);
  }
}

int run_program(const RunArgs& args) {
  const std::string where = "run: " + args.program;
  struct stat info {};
  if (stat(args.program.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
    return report(where + ": no such program", exit_bad_input);
  if (access(args.program.c_str(), X_OK) != 0) return report(where + ": not executable", exit_bad_input);
  if (!args.size.empty()) {
    if (Status s = check_size(args.size); !s) return report(s.error(), exit_bad_input);
  }
  if (auto script = glut::parse_script(args.keys); !script)
    return report("--keys: " + script.error().message(), exit_bad_input);

  std::error_code ec;
  fs::create_directories(args.output, ec);
  if (ec || !fs::is_directory(args.output))
    return report("--output: " + args.output + ": cannot create the folder" + (ec ? ": " + ec.message() : ""),
                  exit_failure);
  // File times have the file system's resolution: take the start a little early.
  const auto start = fs::file_time_type::clock::now() - std::chrono::seconds(1);

  // The program finds GLUT's fonts beside this glint, wherever its prefix was installed.
  const std::string data_dir = glut::program_data_dir();
  const bool has_data_dir = !data_dir.empty() && fs::is_directory(data_dir, ec);

  const pid_t pid = start_child([] { return fork(); });
  if (pid < 0) return report(where + ": cannot start: " + std::strerror(errno), exit_failure);
  if (pid == 0) {
    unblock_signals_for_child();
    setenv(glut::frames_variable, std::to_string(args.frames).c_str(), 1);
    setenv(glut::output_variable, args.output.c_str(), 1);
    if (!args.size.empty()) setenv(glut::size_variable, args.size.c_str(), 1);
    if (!args.keys.empty()) setenv(glut::keys_variable, args.keys.c_str(), 1);
    if (args.threads >= 0) setenv(glut::threads_variable, std::to_string(args.threads).c_str(), 1);
    if (has_data_dir) setenv(glut::data_dir_variable, data_dir.c_str(), 0);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(args.program.c_str()));
    for (const std::string& a : args.arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(args.program.c_str(), argv.data());
    _exit(127);
  }
  // Wait for the end without reaping, so that a signal forwarded meanwhile
  // cannot reach another process given the same id.
  siginfo_t ended{};
  while (waitid(P_PID, static_cast<id_t>(pid), &ended, WEXITED | WNOWAIT) < 0 && errno == EINTR) {}
  child_ending();
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  remove_frame_temporaries(args.output, start);
  int stopped_by = forwarded_signal();
  // Ctrl-C reaches the child straight from the terminal, and may end it before glint's own copy arrives.
  if (stopped_by == 0 && WIFSIGNALED(status) && is_stopping_signal(WTERMSIG(status))) stopped_by = WTERMSIG(status);
  if (stopped_by != 0) {
    report(where + ": stopped by SIG" + sigabbrev_np(stopped_by) + "; unfinished frames removed", exit_ok);
    return 128 + stopped_by;
  }
  if (WIFSIGNALED(status))
    return report(where + ": killed by signal " + std::to_string(WTERMSIG(status)), exit_failure);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return report(where + ": cannot be executed", exit_failure);
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return report(where + ": exited with status " + std::to_string(WEXITSTATUS(status)), exit_failure);
  const long frames = count_new_frames(args.output, start);
  if (frames == 0)
    return report(where +
                      ": wrote no frame (is it linked against glint_gl, and does its display callback call "
                      "glutSwapBuffers or glFlush?)",
                  exit_failure);
  std::printf("%ld frame%s in %s\n", frames, frames == 1 ? "" : "s", args.output.c_str());
  return exit_ok;
}

const bool registered = register_command(
    {"run", "Run an OpenGL/GLUT program linked against glint_gl, writing its frames as PNG files",
     [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<RunArgs>();
       app.add_option("program", args->program, "The program (built with glint-gl.pc or glint::gl)")->required();
       app.add_option("arguments", args->arguments, "Arguments for the program (after --)");
       app.add_option("--frames", args->frames, "Frames to write before the main loop ends (default 1)")
           ->check(CLI::Range(1L, max_frames));
       app.add_option("-o,--output", args->output, "Folder for frame-0000.png, frame-0001.png, ... (default .)");
       app.add_option("--size", args->size, "Window size WIDTHxHEIGHT, overriding the program's")->check(non_empty());
       app.add_option("--keys", args->keys,
                      "Events, one per frame tick: characters, <left> <right> <up> <down> <f1>.. <esc> <space> "
                      "<enter> <wait> <lt>, mouse events <click left X Y> <press B X Y> <release B X Y> "
                      "<drag B X1 Y1 X2 Y2> <move X Y> <wheel up X Y>, window events <reshape W H> <hide> <show> "
                      "<enter> <leave>");
       app.add_option("--threads", args->threads, "Rasterizer threads (0 = all cores)")->check(CLI::Range(0L, 1024L));
       app.footer(
           "Memory: glint run itself, constant (about 10 MB); the program, its own plus about 20 bytes per window "
           "pixel (4096x4096: 0.35 GB)");
       return [args] { return run_program(*args); };
     }});

}  // namespace
}  // namespace glint::cli
