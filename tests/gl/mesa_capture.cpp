// Linked into the Mesa build of each example (with -Wl,--wrap= for
// glutSwapBuffers, glFlush, glutTimerFunc and glutPostRedisplay): writes the
// window's picture to $GLINT_OUTPUT/frame-NNNN.png at each swap
// (double-buffered) or flush after drawing (single-buffered), as glint's
// headless GLUT does, and exits after $GLINT_FRAMES frames so that the real
// freeglut main loop ends.
//
// The event script ($GLINT_KEYS, parsed by glint's own parser) is delivered
// as glint's loop delivers it: one event per tick from tick 1, before the
// timers due at that tick, straight to the callbacks the program registered
// (the --wrap'd glut*Func calls record them); after the last event, a tick
// that posts no redisplay ends the program, as glint's loop ends when nothing
// can change any more.
//
// Timers run on glint's virtual clock (docs/opengl.md: tick k is at
// k * 1000/60 ms), not on freeglut's wall clock: under load the wall clock
// could let two timer steps pass between frames, or an Expose repaint could
// write a frame twice. Here the clock moves only after a frame is written,
// tick by tick, firing the timers due in due order, until one posts a
// redisplay; and a tick writes one frame at most, as in glint's loop.
#include <GL/freeglut.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glint/core/image.h>
#include <glint/core/png.h>
#include <glint/glut/headless.h>

extern "C" {
void __real_glutSwapBuffers(void);
void __real_glFlush(void);
void __real_glutTimerFunc(unsigned int time, void (*callback)(int), int value);
void __real_glutPostRedisplay(void);
void __wrap_glutPostRedisplay(void);
void __real_glutKeyboardFunc(void (*callback)(unsigned char, int, int));
void __real_glutKeyboardUpFunc(void (*callback)(unsigned char, int, int));
void __real_glutSpecialFunc(void (*callback)(int, int, int));
void __real_glutSpecialUpFunc(void (*callback)(int, int, int));
void __real_glutMouseFunc(void (*callback)(int, int, int, int));
void __real_glutMotionFunc(void (*callback)(int, int));
void __real_glutPassiveMotionFunc(void (*callback)(int, int));
void __real_glutMouseWheelFunc(void (*callback)(int, int, int, int));
void __real_glutVisibilityFunc(void (*callback)(int));
void __real_glutWindowStatusFunc(void (*callback)(int));
void __real_glutEntryFunc(void (*callback)(int));
}

namespace {

long frames_written = 0;

constexpr double tick_ms = 1000.0 / 60.0;
// As glint's loop: a clock that runs this long without a redisplay stops.
constexpr long tick_limit = 100000;

struct Timer {
  double due;  // virtual ms
  long order;
  void (*callback)(int);
  int value;
};
std::vector<Timer> timers;
long timer_order = 0;
long tick = 0;
long last_frame_tick = -1;
bool redisplay_posted = false;

// The program's callbacks, as it registered them.
struct Callbacks {
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboard_up)(unsigned char, int, int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*special_up)(int, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passive_motion)(int, int) = nullptr;
  void (*mouse_wheel)(int, int, int, int) = nullptr;
  void (*visibility)(int) = nullptr;
  void (*window_status)(int) = nullptr;
  void (*entry)(int) = nullptr;
} callbacks;

std::vector<glint::glut::ScriptedEvent> read_script() {
  const char* script = std::getenv("GLINT_KEYS");
  if (script == nullptr) return {};
  auto parsed = glint::glut::parse_script(script);
  if (!parsed) {
    std::fprintf(stderr, "mesa_capture: GLINT_KEYS: %s\n", parsed.error().message().c_str());
    std::exit(2);
  }
  return *parsed;
}
const std::vector<glint::glut::ScriptedEvent> events = read_script();
std::size_t next_event = 0;
unsigned buttons_down = 0;

// The event to the callbacks freeglut calls for it (as src/glut/glut.cpp's deliver does).
void deliver(const glint::glut::ScriptedEvent& e) {
  using Kind = glint::glut::ScriptedEvent::Kind;
  const Callbacks& c = callbacks;
  switch (e.kind) {
    case Kind::wait: return;
    case Kind::special:
      if (c.special != nullptr) c.special(e.key, 0, 0);
      if (c.special_up != nullptr) c.special_up(e.key, 0, 0);
      return;
    case Kind::key:
      if (c.keyboard != nullptr) c.keyboard(static_cast<unsigned char>(e.key), 0, 0);
      if (c.keyboard_up != nullptr) c.keyboard_up(static_cast<unsigned char>(e.key), 0, 0);
      return;
    case Kind::mouse:
      buttons_down = e.state == GLUT_DOWN ? buttons_down | (1u << e.button) : buttons_down & ~(1u << e.button);
      if (c.mouse != nullptr) c.mouse(e.button, e.state, e.x, e.y);
      return;
    case Kind::motion:
      if (buttons_down != 0) {
        if (c.motion != nullptr) c.motion(e.x, e.y);
      } else if (c.passive_motion != nullptr) {
        c.passive_motion(e.x, e.y);
      }
      return;
    case Kind::wheel:
      if (c.mouse_wheel != nullptr) {
        c.mouse_wheel(0, e.direction, e.x, e.y);
      } else if (c.mouse != nullptr) {
        c.mouse(e.direction > 0 ? 3 : 4, GLUT_DOWN, e.x, e.y);
        c.mouse(e.direction > 0 ? 3 : 4, GLUT_UP, e.x, e.y);
      }
      return;
    case Kind::reshape:
      // freeglut reshapes and repaints when the X server has resized the window.
      glutReshapeWindow(e.width, e.height);
      redisplay_posted = true;
      return;
    case Kind::visibility:
      if (c.window_status != nullptr) c.window_status(e.state == GLUT_VISIBLE ? GLUT_FULLY_RETAINED : GLUT_HIDDEN);
      if (c.visibility != nullptr) c.visibility(e.state);
      if (e.state == GLUT_VISIBLE) __wrap_glutPostRedisplay();
      return;
    case Kind::entry:
      if (c.entry != nullptr) c.entry(e.state);
      return;
  }
}

// Runs the virtual clock from the frame just written to the next redisplay:
// at least one tick, so that a redisplay the idle callback posts makes the
// next frame (glint's loop calls it once a tick, after the display).
void advance_clock(int) {
  redisplay_posted = false;
  for (long ticks = 0;
       ticks == 0 || ((!timers.empty() || next_event < events.size()) && !redisplay_posted && ticks < tick_limit);
       ++ticks) {
    ++tick;
    if (next_event < events.size()) deliver(events[next_event++]);
    const double now = double(tick) * tick_ms;
    std::vector<Timer> due;
    for (auto it = timers.begin(); it != timers.end();) {
      if (it->due <= now) {
        due.push_back(*it);
        it = timers.erase(it);
      } else {
        ++it;
      }
    }
    std::sort(due.begin(), due.end(),
              [](const Timer& a, const Timer& b) { return a.due != b.due ? a.due < b.due : a.order < b.order; });
    for (const Timer& t : due) t.callback(t.value);
  }
  if (!events.empty() && !redisplay_posted && timers.empty() && next_event >= events.size()) std::exit(0);
}

// One frame a tick: a repaint at a tick that has its frame writes nothing.
bool frame_due() { return tick > last_frame_tick; }

void frame_written() {
  last_frame_tick = tick;
  // From freeglut's loop, after the display callback has returned.
  __real_glutTimerFunc(0, advance_clock, 0);
}

long frame_limit() {
  const char* frames = std::getenv("GLINT_FRAMES");
  return frames != nullptr ? std::atol(frames) : 1;
}

void capture(GLenum buffer) {
  const int width = glutGet(GLUT_WINDOW_WIDTH), height = glutGet(GLUT_WINDOW_HEIGHT);
  std::vector<unsigned char> rgb(std::size_t(width) * std::size_t(height) * 3);
  glReadBuffer(buffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  glint::Image8 image(width, height, 3);
  for (int y = 0; y < height; ++y)  // GL's rows run bottom-up, a PNG's top-down
    for (int x = 0; x < width * 3; ++x)
      image.samples[std::size_t(y) * std::size_t(width) * 3 + std::size_t(x)] =
          rgb[std::size_t(height - 1 - y) * std::size_t(width) * 3 + std::size_t(x)];
  const char* dir = std::getenv("GLINT_OUTPUT");
  char name[32];
  std::snprintf(name, sizeof name, "/frame-%04ld.png", frames_written);
  if (!glint::write_png(std::string(dir != nullptr ? dir : ".") + name, image)) std::exit(3);
  ++frames_written;
}

}  // namespace

extern "C" {

void __wrap_glutSwapBuffers(void) {
  const bool due = frame_due();
  if (due) capture(GL_BACK);
  __real_glutSwapBuffers();
  if (frames_written >= frame_limit()) std::exit(0);
  if (due) frame_written();
}

void __wrap_glFlush(void) {
  __real_glFlush();
  if (glutGet(GLUT_WINDOW_DOUBLEBUFFER) != 0 || !frame_due()) return;
  capture(GL_FRONT);
  if (frames_written >= frame_limit()) std::exit(0);
  frame_written();
}

void __wrap_glutTimerFunc(unsigned int time, void (*callback)(int), int value) {
  timers.push_back({double(tick) * tick_ms + time, timer_order++, callback, value});
}

void __wrap_glutPostRedisplay(void) {
  redisplay_posted = true;
  __real_glutPostRedisplay();
}

void __wrap_glutKeyboardFunc(void (*callback)(unsigned char, int, int)) {
  callbacks.keyboard = callback;
  __real_glutKeyboardFunc(callback);
}
void __wrap_glutKeyboardUpFunc(void (*callback)(unsigned char, int, int)) {
  callbacks.keyboard_up = callback;
  __real_glutKeyboardUpFunc(callback);
}
void __wrap_glutSpecialFunc(void (*callback)(int, int, int)) {
  callbacks.special = callback;
  __real_glutSpecialFunc(callback);
}
void __wrap_glutSpecialUpFunc(void (*callback)(int, int, int)) {
  callbacks.special_up = callback;
  __real_glutSpecialUpFunc(callback);
}
void __wrap_glutMouseFunc(void (*callback)(int, int, int, int)) {
  callbacks.mouse = callback;
  __real_glutMouseFunc(callback);
}
void __wrap_glutMotionFunc(void (*callback)(int, int)) {
  callbacks.motion = callback;
  __real_glutMotionFunc(callback);
}
void __wrap_glutPassiveMotionFunc(void (*callback)(int, int)) {
  callbacks.passive_motion = callback;
  __real_glutPassiveMotionFunc(callback);
}
void __wrap_glutMouseWheelFunc(void (*callback)(int, int, int, int)) {
  callbacks.mouse_wheel = callback;
  __real_glutMouseWheelFunc(callback);
}
void __wrap_glutVisibilityFunc(void (*callback)(int)) {
  callbacks.visibility = callback;
  __real_glutVisibilityFunc(callback);
}
void __wrap_glutWindowStatusFunc(void (*callback)(int)) {
  callbacks.window_status = callback;
  __real_glutWindowStatusFunc(callback);
}
void __wrap_glutEntryFunc(void (*callback)(int)) {
  callbacks.entry = callback;
  __real_glutEntryFunc(callback);
}

}  // extern "C"
