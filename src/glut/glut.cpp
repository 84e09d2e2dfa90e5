// Headless GLUT: one window that is a glint drawable, a main loop on a
// virtual clock, and every frame written to a PNG file.
//
//   frames     a PNG at each glutSwapBuffers (double-buffered) or at each
//              glFlush/glFinish after drawing (single-buffered), named
//              $GLINT_OUTPUT/frame-0000.png, frame-0001.png, ...
//   the loop   tick k is virtual time k * 1000/60 ms (glutGet(GLUT_ELAPSED_TIME));
//              each tick delivers the next scripted event (from tick 1), fires the
//              timers that are due, calls the display callback if a redisplay
//              was posted, then the idle callback (freeglut's order). It ends after $GLINT_FRAMES
//              frames (default 1), at glutLeaveMainLoop, or when nothing can
//              change any more (no idle callback, timers or events left, no
//              redisplay posted).
//   events     $GLINT_KEYS: characters, <name> for a special key, and mouse
//              and window events such as <click left 10 20> (headless.h,
//              docs/opengl.md), one per tick.
//   size       $GLINT_SIZE=WxH overrides the program's window size.
#include <GL/freeglut.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <glint/core/png.h>
#include <glint/core/text.h>
#include <glint/gl/context.h>
#include <glint/glut/headless.h>
#include <glint/render/framebuffer.h>

#include "glut_internal.h"

namespace glint::glut {
namespace {

constexpr double tick_ms = 1000.0 / 60.0;
constexpr long max_frames_limit = 1000000;
// Ticks without a new frame after which the loop gives up (an idle callback that never redraws).
constexpr long idle_tick_limit = 100000;

struct Timer {
  double due;
  long order;
  void (*callback)(int);
  int value;
};

struct Glut {
  bool initialised = false;
  int init_x = -1, init_y = -1, init_width = 300, init_height = 300;
  unsigned display_mode = GLUT_RGBA | GLUT_SINGLE;
  bool window = false;
  int width = 0, height = 0;
  bool double_buffered = false;

  void (*display)() = nullptr;
  void (*reshape)(int, int) = nullptr;
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboard_up)(unsigned char, int, int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*special_up)(int, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passive_motion)(int, int) = nullptr;
  void (*idle)() = nullptr;
  void (*visibility)(int) = nullptr;
  void (*window_status)(int) = nullptr;
  void (*entry)(int) = nullptr;
  void (*mouse_wheel)(int, int, int, int) = nullptr;
  void (*close)() = nullptr;

  std::vector<Timer> timers;
  long timer_order = 0;
  bool redisplay = false;
  bool reshape_pending = false;
  bool leave = false;
  int action_on_close = GLUT_ACTION_EXIT;
  long tick = 0;

  // From the environment.
  long max_frames = 1;
  std::string output = ".";
  int forced_width = 0, forced_height = 0;
  std::vector<ScriptedEvent> events;
  std::size_t next_event = 0;
  unsigned buttons_down = 0;  // scripted buttons held, bit per GLUT button
  long frames_written = 0;
  int next_menu = 1;
};

Glut& glut_state() {
  static Glut g;
  return g;
}

// freeglut's fgError: the program's error function if it set one, else standard error; then the program ends.
[[noreturn]] void fatal(const std::string& message, int status = 1) {
  if (!call_error_function(message)) {
    std::fprintf(stderr, "glint_gl: %s\n", message.c_str());
    std::fflush(stderr);
  }
  std::exit(status);
}

bool parse_size(const std::string& text, int& width, int& height) {
  const auto size = glint::parse_image_size(text, render::max_image_side);
  if (!size) return false;
  width = size->width;
  height = size->height;
  return true;
}

void read_environment(Glut& g) {
  if (const char* frames = std::getenv(frames_variable)) {
    char* end = nullptr;
    const long n = std::strtol(frames, &end, 10);
    if (end == frames || *end != '\0' || n < 1 || n > max_frames_limit)
      fatal("GLINT_FRAMES: expected a whole number of frames from 1 to " + std::to_string(max_frames_limit) +
                ", got \"" + frames + "\"",
            2);
    g.max_frames = n;
  }
  if (const char* output = std::getenv(output_variable); output != nullptr && *output != '\0') g.output = output;
  if (const char* size = std::getenv(size_variable); size != nullptr && *size != '\0') {
    if (!parse_size(size, g.forced_width, g.forced_height))
      fatal(std::string("GLINT_SIZE: expected WIDTHxHEIGHT within 1x1 .. ") + std::to_string(render::max_image_side) +
                "x" + std::to_string(render::max_image_side) + ", got \"" + size + "\"",
            2);
  }
  if (const char* script = std::getenv(keys_variable)) {
    auto parsed = parse_script(script);
    if (!parsed) fatal("GLINT_KEYS: " + parsed.error().message(), 2);
    g.events = std::move(*parsed);
  }
  if (const char* threads = std::getenv(threads_variable)) {
    char* end = nullptr;
    const long n = std::strtol(threads, &end, 10);
    if (end == threads || *end != '\0' || n < 0 || n > 1024)
      fatal(std::string("GLINT_THREADS: expected 0 (all cores) to 1024, got \"") + threads + "\"", 2);
    gl::set_threads(unsigned(n));
  }
}

void ensure_initialised() {
  Glut& g = glut_state();
  if (g.initialised) return;
  g.initialised = true;
  read_environment(g);
}

void write_frame() {
  Glut& g = glut_state();
  if (!g.window || g.frames_written >= g.max_frames) return;
  char name[32];
  std::snprintf(name, sizeof name, "frame-%04ld.png", g.frames_written);
  std::error_code ec;
  std::filesystem::create_directories(g.output, ec);
  const std::string path = (std::filesystem::path(g.output) / name).string();
  if (Status written = write_png(path, gl::read_drawable(3)); !written) fatal(written.error().message());
  ++g.frames_written;
  gl::take_damage();
}

void on_flush() {
  Glut& g = glut_state();
  if (g.window && !g.double_buffered && gl::take_damage()) write_frame();
}

void call_reshape() {
  Glut& g = glut_state();
  g.reshape_pending = false;
  if (g.reshape != nullptr) {
    g.reshape(g.width, g.height);
  } else {
    glViewport(0, 0, g.width, g.height);  // GLUT's default reshape
  }
}

void resize_window(int width, int height);

// One scripted event, to the callbacks freeglut would call for it.
void deliver(const ScriptedEvent& e) {
  Glut& g = glut_state();
  using Kind = ScriptedEvent::Kind;
  switch (e.kind) {
    case Kind::wait: return;
    case Kind::special:
      if (g.special != nullptr) g.special(e.key, 0, 0);
      if (g.special_up != nullptr) g.special_up(e.key, 0, 0);
      return;
    case Kind::key:
      if (g.keyboard != nullptr) g.keyboard(static_cast<unsigned char>(e.key), 0, 0);
      if (g.keyboard_up != nullptr) g.keyboard_up(static_cast<unsigned char>(e.key), 0, 0);
      return;
    case Kind::mouse:
      if (e.state == GLUT_DOWN) {
        g.buttons_down |= 1u << e.button;
      } else {
        g.buttons_down &= ~(1u << e.button);
      }
      if (g.mouse != nullptr) g.mouse(e.button, e.state, e.x, e.y);
      return;
    case Kind::motion:
      if (g.buttons_down != 0) {
        if (g.motion != nullptr) g.motion(e.x, e.y);
      } else if (g.passive_motion != nullptr) {
        g.passive_motion(e.x, e.y);
      }
      return;
    case Kind::wheel:
      // freeglut on X11: the wheel callback if set, else X buttons 4 and 5 as GLUT buttons 3 and 4, down then up.
      if (g.mouse_wheel != nullptr) {
        g.mouse_wheel(0, e.direction, e.x, e.y);
      } else if (g.mouse != nullptr) {
        const int button = e.direction > 0 ? 3 : 4;
        g.mouse(button, GLUT_DOWN, e.x, e.y);
        g.mouse(button, GLUT_UP, e.x, e.y);
      }
      return;
    case Kind::reshape: resize_window(e.width, e.height); return;
    case Kind::visibility:
      if (g.window_status != nullptr) g.window_status(e.state == GLUT_VISIBLE ? GLUT_FULLY_RETAINED : GLUT_HIDDEN);
      if (g.visibility != nullptr) g.visibility(e.state);
      if (e.state == GLUT_VISIBLE) g.redisplay = true;  // an exposed window repaints
      return;
    case Kind::entry:
      if (g.entry != nullptr) g.entry(e.state);
      return;
  }
}

void resize_window(int width, int height) {
  Glut& g = glut_state();
  if (!g.window || width < 1 || height < 1) return;
  width = std::min(width, render::max_image_side);
  height = std::min(height, render::max_image_side);
  if (width == g.width && height == g.height) return;
  if (Status resized = gl::resize_drawable(width, height); !resized)
    fatal("glutReshapeWindow: " + resized.error().message());
  g.width = width;
  g.height = height;
  g.reshape_pending = true;
  g.redisplay = true;
}

// One tick of the loop; false when the loop should end.
bool run_tick() {
  Glut& g = glut_state();
  const double now = double(g.tick) * tick_ms;
  if (g.tick > 0 && g.next_event < g.events.size()) deliver(g.events[g.next_event++]);
  if (g.reshape_pending) call_reshape();
  // Timers due now fire in due order; ones they register wait for a later tick.
  std::vector<Timer> due;
  for (auto it = g.timers.begin(); it != g.timers.end();) {
    if (it->due <= now) {
      due.push_back(*it);
      it = g.timers.erase(it);
    } else {
      ++it;
    }
  }
  std::sort(due.begin(), due.end(),
            [](const Timer& a, const Timer& b) { return a.due != b.due ? a.due < b.due : a.order < b.order; });
  for (const Timer& t : due) t.callback(t.value);
  // freeglut's loop displays the windows that need it, then calls the idle
  // callback: the first frame shows the state before the first idle call.
  if (g.redisplay && g.display != nullptr) {
    g.redisplay = false;
    g.display();
  }
  if (g.idle != nullptr) g.idle();
  ++g.tick;
  if (g.leave || g.frames_written >= g.max_frames) return false;
  const bool quiet =
      g.idle == nullptr && g.timers.empty() && g.next_event >= g.events.size() && !g.redisplay && !g.reshape_pending;
  return !quiet;
}

void finish_loop() {
  Glut& g = glut_state();
  if (g.close != nullptr) g.close();
  if (g.frames_written == 0)
    gl::diagnostic(std::string("no frame was written: the display callback never called ") +
                   (g.double_buffered ? "glutSwapBuffers" : "glFlush or glFinish after drawing"));
}

}  // namespace
}  // namespace glint::glut

using namespace glint;
using namespace glint::glut;

extern "C" {

void glutInit(int* pargc, char** argv) {
  Glut& g = glut_state();
  ensure_initialised();
  if (pargc == nullptr || argv == nullptr) return;
  // Removes GLUT's own options from the command line, as GLUT does.
  int kept = 1;
  for (int i = 1; i < *pargc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "-display" || arg == "-geometry") && i + 1 < *pargc) {
      if (arg == "-geometry") {
        int w = 0, h = 0, x = 0, y = 0;
        const int n = std::sscanf(argv[i + 1], "%dx%d+%d+%d", &w, &h, &x, &y);
        if (n >= 2 && w > 0 && h > 0) {
          g.init_width = w;
          g.init_height = h;
        }
      }
      ++i;
      continue;
    }
    if (arg == "-direct" || arg == "-indirect" || arg == "-iconic" || arg == "-gldebug" || arg == "-sync") continue;
    argv[kept++] = argv[i];
  }
  if (*pargc > 0) {
    *pargc = kept;
    argv[kept] = nullptr;
  }
}

void glutInitWindowPosition(int x, int y) {
  glut_state().init_x = x;
  glut_state().init_y = y;
}
void glutInitWindowSize(int width, int height) {
  if (width > 0 && height > 0) {
    glut_state().init_width = width;
    glut_state().init_height = height;
  }
}
void glutInitDisplayMode(unsigned int displayMode) { glut_state().display_mode = displayMode; }
void glutInitDisplayString(const char* displayMode) {
  const std::string mode = displayMode != nullptr ? displayMode : "";
  auto has = [&](const char* word) { return mode.find(word) != std::string::npos; };
  glut_state().display_mode = (has("double") ? GLUT_DOUBLE : GLUT_SINGLE) | (has("depth") ? GLUT_DEPTH : 0u) |
                              (has("stencil") ? GLUT_STENCIL : 0u) | (has("acc") ? GLUT_ACCUM : 0u);
}

int glutCreateWindow(const char* /*title*/) {
  ensure_initialised();
  Glut& g = glut_state();
  if (g.window) fatal("glutCreateWindow: glint's headless GLUT has a single window; a second one is not supported");
  g.width = g.forced_width > 0 ? g.forced_width : std::min(g.init_width, render::max_image_side);
  g.height = g.forced_height > 0 ? g.forced_height : std::min(g.init_height, render::max_image_side);
  // The buffers the display mode asks for, and only those: Mesa's GLX
  // prefers visuals without the depth, stencil and accumulation buffers a
  // program did not ask for.
  const gl::DrawableBuffers buffers{(g.display_mode & GLUT_DEPTH) != 0, (g.display_mode & GLUT_STENCIL) != 0,
                                    (g.display_mode & GLUT_ACCUM) != 0, (g.display_mode & GLUT_MULTISAMPLE) != 0};
  if (Status created = gl::create_context(g.width, g.height, buffers); !created)
    fatal("glutCreateWindow: " + created.error().message());
  g.window = true;
  g.double_buffered = (g.display_mode & GLUT_DOUBLE) != 0;
  gl::set_flush_hook(on_flush);
  return 1;
}
int glutCreateSubWindow(int, int, int, int, int) {
  fatal("glutCreateSubWindow: sub-windows are not supported by glint's headless GLUT");
}
void glutDestroyWindow(int) {
  Glut& g = glut_state();
  g.leave = true;
}
void glutSetWindow(int) {}
int glutGetWindow(void) { return glut_state().window ? 1 : 0; }
void glutSetWindowTitle(const char*) {}
void glutSetIconTitle(const char*) {}
void glutReshapeWindow(int width, int height) {
  // $GLINT_SIZE fixes the window's size against the program; a scripted <reshape> still changes it.
  if (glut_state().forced_width > 0) return;
  resize_window(width, height);
}


void glutPositionWindow(int x, int y) {
  glut_state().init_x = x;
  glut_state().init_y = y;
}
void glutShowWindow(void) {}
void glutHideWindow(void) {}
void glutIconifyWindow(void) {}
void glutPushWindow(void) {}
void glutPopWindow(void) {}
void glutFullScreen(void) { gl::diagnostic("glutFullScreen: the window keeps its size (there is no screen)"); }
void glutPostRedisplay(void) { glut_state().redisplay = true; }
void glutPostWindowRedisplay(int) { glut_state().redisplay = true; }
void glutSwapBuffers(void) {
  if (!gl::has_context()) return;
  gl::draw_pending();
  if (glut_state().double_buffered) write_frame();
}
void glutWarpPointer(int, int) {}
void glutSetCursor(int) {}

// Menus never open without a pointer; they are accepted so that programs that build them run.
int glutCreateMenu(void (*)(int)) { return glut_state().next_menu++; }
void glutDestroyMenu(int) {}
int glutGetMenu(void) { return glut_state().next_menu - 1; }
void glutSetMenu(int) {}
void glutAddMenuEntry(const char*, int) {}
void glutAddSubMenu(const char*, int) {}
void glutChangeToMenuEntry(int, const char*, int) {}
void glutChangeToSubMenu(int, const char*, int) {}
void glutRemoveMenuItem(int) {}
void glutAttachMenu(int) {}
void glutDetachMenu(int) {}

void glutTimerFunc(unsigned int time, void (*callback)(int), int value) {
  Glut& g = glut_state();
  if (callback == nullptr) return;
  const double now = double(g.tick) * tick_ms;
  g.timers.push_back({now + time, g.timer_order++, callback, value});
}
void glutIdleFunc(void (*callback)(void)) { glut_state().idle = callback; }
void glutKeyboardFunc(void (*callback)(unsigned char, int, int)) { glut_state().keyboard = callback; }
void glutKeyboardUpFunc(void (*callback)(unsigned char, int, int)) { glut_state().keyboard_up = callback; }
void glutSpecialFunc(void (*callback)(int, int, int)) { glut_state().special = callback; }
void glutSpecialUpFunc(void (*callback)(int, int, int)) { glut_state().special_up = callback; }
void glutReshapeFunc(void (*callback)(int, int)) { glut_state().reshape = callback; }
void glutVisibilityFunc(void (*callback)(int)) { glut_state().visibility = callback; }
void glutDisplayFunc(void (*callback)(void)) { glut_state().display = callback; }
void glutMouseFunc(void (*callback)(int, int, int, int)) { glut_state().mouse = callback; }
void glutMotionFunc(void (*callback)(int, int)) { glut_state().motion = callback; }
void glutPassiveMotionFunc(void (*callback)(int, int)) { glut_state().passive_motion = callback; }
void glutEntryFunc(void (*callback)(int)) { glut_state().entry = callback; }
void glutMenuStateFunc(void (*)(int)) {}
void glutMenuStatusFunc(void (*)(int, int, int)) {}
void glutWindowStatusFunc(void (*callback)(int)) { glut_state().window_status = callback; }
void glutCloseFunc(void (*callback)(void)) { glut_state().close = callback; }
void glutWMCloseFunc(void (*callback)(void)) { glut_state().close = callback; }
void glutMouseWheelFunc(void (*callback)(int, int, int, int)) { glut_state().mouse_wheel = callback; }

void glutMainLoop(void) {
  Glut& g = glut_state();
  ensure_initialised();
  if (!g.window) fatal("glutMainLoop: no window (call glutCreateWindow first)");
  if (g.display == nullptr) fatal("glutMainLoop: no display callback was registered with glutDisplayFunc");
  call_reshape();
  if (g.visibility != nullptr) g.visibility(GLUT_VISIBLE);
  g.redisplay = true;
  long last_frames = g.frames_written, idle_ticks = 0;
  while (run_tick()) {
    idle_ticks = g.frames_written == last_frames ? idle_ticks + 1 : 0;
    last_frames = g.frames_written;
    if (idle_ticks > idle_tick_limit) {
      gl::diagnostic("glutMainLoop: no new frame in " + std::to_string(idle_tick_limit) + " ticks; stopping");
      break;
    }
  }
  finish_loop();
  if (g.action_on_close == GLUT_ACTION_EXIT) std::exit(0);
}

void glutMainLoopEvent(void) {
  Glut& g = glut_state();
  ensure_initialised();
  if (!g.window) return;
  if (g.tick == 0) {
    call_reshape();
    g.redisplay = true;
  }
  if (!run_tick() && (g.leave || g.frames_written >= g.max_frames)) {
    finish_loop();
    std::exit(0);
  }
}

void glutLeaveMainLoop(void) { glut_state().leave = true; }
void glutExit(void) { glut_state().leave = true; }
void glutSetOption(GLenum option, int value) {
  if (option == GLUT_ACTION_ON_WINDOW_CLOSE) glut_state().action_on_close = value;
}
void* glutGetWindowData(void) { return nullptr; }
void glutSetWindowData(void*) {}

int glutGet(GLenum query) {
  Glut& g = glut_state();
  const bool depth = (g.display_mode & GLUT_DEPTH) != 0;
  const bool stencil = (g.display_mode & GLUT_STENCIL) != 0;
  const bool accum = (g.display_mode & GLUT_ACCUM) != 0;
  switch (query) {
    case GLUT_WINDOW_X: return std::max(g.init_x, 0);
    case GLUT_WINDOW_Y: return std::max(g.init_y, 0);
    case GLUT_WINDOW_WIDTH: return g.width;
    case GLUT_WINDOW_HEIGHT: return g.height;
    case GLUT_WINDOW_BUFFER_SIZE: return 32;
    case GLUT_WINDOW_STENCIL_SIZE: return stencil ? 8 : 0;
    case GLUT_WINDOW_DEPTH_SIZE: return depth ? 24 : 0;
    case GLUT_WINDOW_RED_SIZE:
    case GLUT_WINDOW_GREEN_SIZE:
    case GLUT_WINDOW_BLUE_SIZE:
    case GLUT_WINDOW_ALPHA_SIZE: return 8;
    case GLUT_WINDOW_ACCUM_RED_SIZE:
    case GLUT_WINDOW_ACCUM_GREEN_SIZE:
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return accum ? 16 : 0;
    case GLUT_WINDOW_NUM_SAMPLES: return (g.display_mode & GLUT_MULTISAMPLE) != 0 ? gl::multisample_samples : 0;
    case GLUT_WINDOW_STEREO:
    case GLUT_WINDOW_PARENT:
    case GLUT_WINDOW_NUM_CHILDREN:
    case GLUT_WINDOW_COLORMAP_SIZE:
    case GLUT_WINDOW_CURSOR:
    case GLUT_MENU_NUM_ITEMS:
    case GLUT_WINDOW_BORDER_WIDTH:
    case GLUT_WINDOW_BORDER_HEIGHT: return 0;
    case GLUT_WINDOW_DOUBLEBUFFER: return g.double_buffered ? 1 : 0;
    case GLUT_WINDOW_RGBA: return 1;
    case GLUT_SCREEN_WIDTH: return std::max(g.width, 1920);
    case GLUT_SCREEN_HEIGHT: return std::max(g.height, 1080);
    case GLUT_SCREEN_WIDTH_MM: return 508;
    case GLUT_SCREEN_HEIGHT_MM: return 286;
    case GLUT_DISPLAY_MODE_POSSIBLE: return (g.display_mode & (GLUT_INDEX | GLUT_STEREO)) == 0 ? 1 : 0;
    case GLUT_INIT_WINDOW_X: return g.init_x;
    case GLUT_INIT_WINDOW_Y: return g.init_y;
    case GLUT_INIT_WINDOW_WIDTH: return g.init_width;
    case GLUT_INIT_WINDOW_HEIGHT: return g.init_height;
    case GLUT_INIT_DISPLAY_MODE: return int(g.display_mode);
    case GLUT_ELAPSED_TIME: return int(double(g.tick) * tick_ms);
    case GLUT_INIT_STATE: return g.initialised ? 1 : 0;
    case GLUT_VERSION: return 30400;
    case GLUT_ACTION_ON_WINDOW_CLOSE: return g.action_on_close;
    case GLUT_FULL_SCREEN: return 0;
    case GLUT_INIT_MAJOR_VERSION:
    case GLUT_INIT_MINOR_VERSION:
    case GLUT_INIT_FLAGS:
    case GLUT_INIT_PROFILE: return context_setting(query);
    default: gl::diagnostic("glutGet(" + std::to_string(query) + "): unknown query, returning -1"); return -1;
  }
}

int glutDeviceGet(GLenum query) {
  switch (query) {
    case GLUT_HAS_KEYBOARD:
    case GLUT_HAS_MOUSE: return 1;
    case GLUT_NUM_MOUSE_BUTTONS: return 3;
    default: return 0;
  }
}
int glutGetModifiers(void) { return 0; }
int glutLayerGet(GLenum) { return 0; }
int glutExtensionSupported(const char*) { return 0; }
void glutIgnoreKeyRepeat(int) {}
void glutSetKeyRepeat(int) {}

}  // extern "C"
