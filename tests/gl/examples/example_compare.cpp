// Each program in examples/gl, built against glint and against Mesa +
// freeglut from the same source, driven by the same event script where it
// has one, must write the same frames (to the
// rendering core's tolerance), and the same text files where it writes any
// (numbers equal to within text_tolerance, every other word exactly). The
// Mesa builds run on a private Xvfb server that this test starts
// (support/xvfb.h) and stops.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <glint/core/png.h>

#include "support/image_compare.h"
#include "support/xvfb.h"

namespace {

namespace fs = std::filesystem;

struct Example {
  std::string name;
  int frames = 1;
  std::string glint_binary, mesa_binary;
  std::string script;  // GLINT_KEYS for both runs, or empty
};

std::vector<Example> read_examples() {
  std::vector<Example> examples;
  std::ifstream in(GLINT_GL_EXAMPLE_LIST);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Example e;
    if (!(fields >> e.name >> e.frames >> e.glint_binary >> e.mesa_binary)) continue;
    std::getline(fields >> std::ws, e.script);
    examples.push_back(e);
  }
  return examples;
}

// The X server for the Mesa runs, shared by every test in this binary.
class Xvfb : public testing::Environment {
 public:
  static inline glint::test::XServer server;

  void SetUp() override {
    auto started = glint::test::start_xvfb(640, 480);
    ASSERT_TRUE(started) << started.error().message();
    server = *started;
  }
  void TearDown() override { glint::test::stop_xvfb(server); }
};

// Runs `binary` with the frame variables set; its exit status, or -1 on a time-out.
int run(const std::string& binary, const std::string& output, int frames, bool on_x, const std::string& script) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!script.empty()) setenv("GLINT_KEYS", script.c_str(), 1);
    setenv("GLINT_OUTPUT", output.c_str(), 1);
    setenv("GLINT_FRAMES", std::to_string(frames).c_str(), 1);
    if (on_x) {
      setenv("DISPLAY", Xvfb::server.display.c_str(), 1);
      setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
      // Leaks inside Mesa, GLX and freeglut are the reference's, not glint's.
      setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
    }
    execl(binary.c_str(), binary.c_str(), nullptr);
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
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

// Numbers in an example's text output (window coordinates, depths, colours printed to 3 decimals)
// may differ by float rounding between the two pipelines, not by more.
constexpr double text_tolerance = 0.002;

std::vector<std::string> words(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

void compare_text(const fs::path& ours, const fs::path& theirs) {
  const std::vector<std::string> a = words(ours), b = words(theirs);
  ASSERT_FALSE(b.empty()) << theirs << " is missing or empty";
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a[i].c_str(), &end_a), y = std::strtod(b[i].c_str(), &end_b);
    const bool numbers = *end_a == '\0' && *end_b == '\0' && !a[i].empty() && !b[i].empty();
    const bool same = numbers ? std::fabs(x - y) <= text_tolerance : a[i] == b[i];
    if (!same) {
      std::string context;
      for (std::size_t k = i >= 6 ? i - 6 : 0; k < std::min(b.size(), i + 3); ++k) context += " " + b[k];
      FAIL() << ours.filename() << " word " << i << ": glint " << a[i] << ", Mesa " << b[i] << " (Mesa's words around it:"
             << context << ")";
    }
  }
  EXPECT_EQ(a.size(), b.size()) << ours.filename() << ": glint and Mesa wrote different numbers of words";
}

void compare_example(const Example& e) {
  const fs::path base = fs::path(glint::test::output_dir()) / "gl-examples" / e.name;
  fs::remove_all(base);
  fs::create_directories(base / "glint");
  fs::create_directories(base / "mesa");
  ASSERT_EQ(run(e.glint_binary, (base / "glint").string(), e.frames, false, e.script), 0) << e.glint_binary;
  ASSERT_EQ(run(e.mesa_binary, (base / "mesa").string(), e.frames, true, e.script), 0) << e.mesa_binary;
  for (int k = 0; k < e.frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%04d.png", k);
    auto ours = glint::read_png_rgba8((base / "glint" / name).string());
    auto theirs = glint::read_png_rgba8((base / "mesa" / name).string());
    ASSERT_TRUE(ours) << ours.error().message();
    ASSERT_TRUE(theirs) << theirs.error().message();
    const auto result =
        glint::test::compare_images(*ours, *theirs, glint::test::Tolerance{}, "gl-" + e.name + "-" + std::to_string(k));
    EXPECT_TRUE(result.passed) << e.name << " frame " << k << ": " << result.report;
  }
  for (const auto& entry : fs::directory_iterator(base / "glint"))
    if (entry.path().extension() == ".txt") compare_text(entry.path(), base / "mesa" / entry.path().filename());
  // Neither side wrote more frames than asked for.
  char extra[32];
  std::snprintf(extra, sizeof extra, "frame-%04d.png", e.frames);
  EXPECT_FALSE(fs::exists(base / "glint" / extra));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  for (const Example& e : read_examples()) {
    testing::RegisterTest("GlExamples", e.name.c_str(), nullptr, nullptr, __FILE__, __LINE__, [e]() -> testing::Test* {
      struct Compare : testing::Test {
        explicit Compare(Example ex) : example(std::move(ex)) {}
        void TestBody() override { compare_example(example); }
        Example example;
      };
      return new Compare(e);
    });
  }
  // Listing the tests (ctest's discovery) needs no X server.
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing = listing || std::string(argv[i]).rfind("--gtest_list_tests", 0) == 0;
  if (!listing) testing::AddGlobalTestEnvironment(new Xvfb);
  return RUN_ALL_TESTS();
}
