// The OpenGL Programming Guide's example programs, unmodified, built against
// glint and against Mesa + freeglut at test time and compared frame by frame
// at the rendering core's tolerance (support/image_compare.h). redbook.txt
// says what each program is expected to do:
//   match      glint draws Mesa's frames;
//   differs    glint does not yet (the reason follows); the test fails the
//              day it does, so that the list never claims less than is true;
// and the programs Mesa's llvmpipe cannot run either are listed there with
// the reason and not run. Every .c file of the folder must be in the list.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <glint/core/png.h>

#include "support/image_compare.h"
#include "support/shell.h"
#include "support/xvfb.h"

namespace {

namespace fs = std::filesystem;

struct Program {
  std::string name;
  std::string status;  // match, differs or reference-cannot
  int frames = 1;  // 0: the program prints what it finds and draws nothing to compare
  std::string reason;
};

std::vector<Program> read_manifest() {
  std::vector<Program> programs;
  std::ifstream in(GLINT_REDBOOK_MANIFEST);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Program p;
    if (!(fields >> p.name >> p.status >> p.frames)) continue;
    std::getline(fields >> std::ws, p.reason);
    programs.push_back(p);
  }
  return programs;
}

// $GLINT_REDBOOK_DIR, else ../shared/redbook beside the checkout, else "".
std::string redbook_dir() {
  std::error_code ec;
  if (const char* dir = std::getenv("GLINT_REDBOOK_DIR"); dir != nullptr && *dir != '\0')
    return fs::is_directory(dir, ec) ? dir : "";
  const std::string shared = glint::test::shared_dir();
  if (shared.empty()) return "";
  const std::string dir = shared + "/redbook";
  return fs::is_directory(dir, ec) ? dir : "";
}

#define GLINT_REQUIRE_REDBOOK(dir)                                                                   \
  do {                                                                                               \
    if ((dir).empty())                                                                               \
      GTEST_SKIP() << "needs the Programming Guide's programs in $GLINT_REDBOOK_DIR or ../shared/redbook"; \
  } while (false)

using Shell = glint::test::ShellRun;

Shell shell(const std::string& command) { return glint::test::run_shell(command + " 2>&1"); }

std::string pkg_config(const std::string& arguments) {
  return std::string("$(PKG_CONFIG_PATH=") + GLINT_GL_PC_DIR + " pkg-config " + arguments + ")";
}

Shell build_against_glint(const std::string& source, const std::string& binary) {
  return shell(std::string(GLINT_C_COMPILER) + " " + GLINT_REDBOOK_FLAGS + " -I" + GLINT_REDBOOK_INCLUDE + " " + source +
               " -o " + binary + " " + pkg_config("--cflags --libs glint-gl") + " -lm");
}

// The same source against Mesa's headers and libraries, with the frame
// capture of tests/gl/mesa_capture.cpp wrapped around freeglut's calls
// (linked whole: freeglut itself calls the wrapped glFlush) and GLEW, which
// some of the programs initialise.
Shell build_against_mesa(const std::string& source, const std::string& binary) {
  const std::string object = binary + ".o";
  Shell compiled = shell(std::string(GLINT_C_COMPILER) + " " + GLINT_REDBOOK_FLAGS + " -I" + GLINT_REDBOOK_INCLUDE +
                         " -c " + source + " -o " + object);
  if (compiled.status != 0) return compiled;
  return shell(std::string(GLINT_CXX_COMPILER) + " " + GLINT_REDBOOK_FLAGS + " " + object +
               " -Wl,--whole-archive " + GLINT_MESA_CAPTURE_LIBRARY + " -Wl,--no-whole-archive " + GLINT_CORE_LIBRARY + " -o " + binary + " " +
               pkg_config("--libs libpng libjpeg libhwy zlib glew glut glu gl") +
               " -pthread -lm " + GLINT_MESA_WRAPS);
}

// Runs `binary` in `folder` (the programs read their data files from it)
// with the frame variables set and its standard output in `output`/stdout.txt;
// its exit status, or -1 when it is still running after `seconds`.
int run(const std::string& binary, const std::string& folder, const std::string& output, int frames,
        const std::string& display, int seconds) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0) _exit(126);
    setenv("GLINT_OUTPUT", output.c_str(), 1);
    // A program that only prints still gets one frame's limit; its output is what is compared.
    setenv("GLINT_FRAMES", std::to_string(frames > 0 ? frames : 1).c_str(), 1);
    // The programs exit without freeing what they allocate (tess.c's combine
    // callback mallocs every vertex), and Mesa, GLX and freeglut leak on
    // their own: leaks here are not glint's, whose own are checked by its
    // unit and example tests.
    setenv("ASAN_OPTIONS", "detect_leaks=0:verify_asan_link_order=0", 1);
    if (!display.empty()) {
      setenv("DISPLAY", display.c_str(), 1);
      setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    }
    const int printed = open((output + "/stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (printed >= 0) dup2(printed, STDOUT_FILENO);
    // A program that only prints is stopped, not ended: its output goes out
    // line by line (stdbuf's preload, which ASan must not refuse) so that none is lost.
    if (frames == 0) execlp("stdbuf", "stdbuf", "-oL", binary.c_str(), nullptr);
    execl(binary.c_str(), binary.c_str(), nullptr);
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// What glint did with the program: empty when it drew Mesa's frames, else
// the first way it did not.
std::string difference_from_mesa(const Program& p, const std::string& folder) {
  const fs::path base = fs::path(glint::test::output_dir()) / "redbook" / p.name;
  fs::remove_all(base);
  fs::create_directories(base / "glint");
  fs::create_directories(base / "mesa");
  const std::string source = folder + "/" + p.name + ".c";

  const Shell mesa_built = build_against_mesa(source, (base / "mesa-program").string());
  if (mesa_built.status != 0) {
    ADD_FAILURE() << p.name << " does not build against Mesa: " << mesa_built.output;
    return "the reference failed";
  }
  auto server = glint::test::start_xvfb(1024, 768);
  if (!server) {
    ADD_FAILURE() << server.error().message();
    return "the reference failed";
  }
  // A program that only prints never ends a frame, so freeglut's loop runs
  // on: it is stopped after a few seconds, its output complete.
  const bool prints = p.frames == 0;
  const int seconds = prints ? 5 : 60;
  const int mesa_status = run((base / "mesa-program").string(), folder, (base / "mesa").string(), p.frames,
                              server->display, seconds);
  glint::test::stop_xvfb(*server);
  if (mesa_status != 0 && !(prints && mesa_status == -1)) {
    ADD_FAILURE() << p.name << " against Mesa exited with " << mesa_status;
    return "the reference failed";
  }

  const Shell built = build_against_glint(source, (base / "glint-program").string());
  if (built.status != 0) return "does not build against glint:\n" + built.output;
  const int status = run((base / "glint-program").string(), folder, (base / "glint").string(), p.frames, "", seconds);
  if (status != 0 && !(prints && status == -1)) return "exits with " + std::to_string(status) + " against glint";
  if (prints) {
    const std::string ours = read_text(base / "glint" / "stdout.txt"), theirs = read_text(base / "mesa" / "stdout.txt");
    if (theirs.empty()) {
      ADD_FAILURE() << p.name << " printed nothing against Mesa";
      return "the reference failed";
    }
    return ours == theirs ? "" : "prints\n" + ours + "\nwhere Mesa prints\n" + theirs;
  }

  std::string differences;
  for (int k = 0; k < p.frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%04d.png", k);
    auto theirs = glint::read_png_rgba8((base / "mesa" / name).string());
    if (!theirs) {
      ADD_FAILURE() << p.name << ": Mesa wrote no " << name << ": " << theirs.error().message();
      return "the reference failed";
    }
    auto ours = glint::read_png_rgba8((base / "glint" / name).string());
    if (!ours) return std::string("glint wrote no ") + name + ": " + ours.error().message();
    const auto result = glint::test::compare_images(*ours, *theirs, glint::test::Tolerance{},
                                                    "redbook-" + p.name + "-" + std::to_string(k));
    if (!result.passed) differences += "frame " + std::to_string(k) + ": " + result.report + "\n";
  }
  return differences;
}

void check_program(const Program& p) {
  const std::string folder = redbook_dir();
  GLINT_REQUIRE_REDBOOK(folder);
  const std::string difference = difference_from_mesa(p, folder);
  if (difference == "the reference failed") return;
  if (p.status == "match") {
    EXPECT_EQ(difference, "") << p.name << " differs from Mesa";
  } else {
    EXPECT_NE(difference, "") << p.name << " now draws what Mesa draws: mark it `match` in redbook.txt";
    std::printf("%s differs as listed (%s):\n%s", p.name.c_str(), p.reason.c_str(), difference.c_str());
  }
}

TEST(Redbook, EveryProgramOfTheFolderIsListed) {
  const std::string folder = redbook_dir();
  GLINT_REQUIRE_REDBOOK(folder);
  std::set<std::string> listed;
  for (const Program& p : read_manifest()) listed.insert(p.name);
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".c") continue;
    EXPECT_TRUE(listed.count(entry.path().stem().string())) << entry.path().filename() << " is not in redbook.txt";
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  for (const Program& p : read_manifest()) {
    if (p.status == "reference-cannot") continue;
    testing::RegisterTest("Redbook", p.name.c_str(), nullptr, nullptr, __FILE__, __LINE__, [p]() -> testing::Test* {
      struct Check : testing::Test {
        explicit Check(Program listed) : program(std::move(listed)) {}
        void TestBody() override { check_program(program); }
        Program program;
      };
      return new Check(p);
    });
  }
  return RUN_ALL_TESTS();
}
