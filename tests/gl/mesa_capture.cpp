// Linked into the Mesa build of each example (with -Wl,--wrap= for
// glutSwapBuffers, glFlush, glutTimerFunc and glutPostRedisplay): writes the
// window's picture to $GLINT_OUTPUT/frame-NNNN.png at each swap
// (double-buffered) or flush after drawing (single-buffered), as glint's
// headless GLUT does, and exits after $GLINT_FRAMES frames so that the real
// freeglut main loop ends.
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

extern "C" {
void __real_glutSwapBuffers(void);
void __real_glFlush(void);
void __real_glutTimerFunc(unsigned int time, void (*callback)(int), int value);
void __real_glutPostRedisplay(void);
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

// Runs the virtual clock from the frame just written to the next redisplay:
// at least one tick, so that a redisplay the idle callback posts makes the
// next frame (glint's loop calls it once a tick, after the display).
void advance_clock(int) {
  redisplay_posted = false;
  for (long ticks = 0; ticks == 0 || (!timers.empty() && !redisplay_posted && ticks < tick_limit); ++ticks) {
    ++tick;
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

}  // extern "C"
