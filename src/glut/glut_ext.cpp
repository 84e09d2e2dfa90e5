// freeglut's calls beyond the window and its main loop (glut.cpp): game mode
// and full screen, overlays, colour maps and devices a headless window does
// not have, context settings, error and warning functions, and
// glutGetProcAddress. Each returns what freeglut returns on a display that
// lacks the feature, so that programs probing for one take their fallback.
#include <GL/freeglut.h>

#include <algorithm>
#include <cstdarg>
#include <cstring>
#include <string>

#include <glint/gl/context.h>

#include "glut_internal.h"
#include "proc_table.h"

namespace glint::glut {
namespace {

struct ContextSettings {
  int major = 1, minor = 0;  // freeglut's defaults
  int flags = 0;
  int profile = 0;
};

struct Extras {
  ContextSettings context;
  void (*error)(const char*, va_list) = nullptr;
  void (*warning)(const char*, va_list) = nullptr;
  bool game_mode = false;
  void* menu_data = nullptr;
};

Extras& extras() {
  static Extras e;
  return e;
}

void call_with_arguments(void (*callback)(const char*, va_list), const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  callback(format, arguments);
  va_end(arguments);
}

void warn_through_callback(const std::string& message) {
  if (extras().warning != nullptr) call_with_arguments(extras().warning, "%s", message.c_str());
}

}  // namespace

bool call_error_function(const std::string& message) {
  if (extras().error == nullptr) return false;
  call_with_arguments(extras().error, "%s", message.c_str());
  return true;
}

int context_setting(GLenum query) {
  const ContextSettings& c = extras().context;
  switch (query) {
    case GLUT_INIT_MAJOR_VERSION: return c.major;
    case GLUT_INIT_MINOR_VERSION: return c.minor;
    case GLUT_INIT_FLAGS: return c.flags;
    case GLUT_INIT_PROFILE: return c.profile;
    default: return -1;
  }
}

}  // namespace glint::glut

using namespace glint;
using namespace glint::glut;

extern "C" {

// The headless window is the game-mode window: entering keeps it (freeglut
// returns the game-mode window's id), and glutGameModeGet describes it.
void glutGameModeString(const char*) {}
int glutEnterGameMode(void) {
  extras().game_mode = true;
  return glutGetWindow();
}
void glutLeaveGameMode(void) { extras().game_mode = false; }
int glutGameModeGet(GLenum query) {
  switch (query) {
    case GLUT_GAME_MODE_ACTIVE: return extras().game_mode ? 1 : 0;
    case GLUT_GAME_MODE_POSSIBLE: return 1;
    case GLUT_GAME_MODE_WIDTH: return glutGet(GLUT_WINDOW_WIDTH);
    case GLUT_GAME_MODE_HEIGHT: return glutGet(GLUT_WINDOW_HEIGHT);
    case GLUT_GAME_MODE_PIXEL_DEPTH: return 24;
    case GLUT_GAME_MODE_REFRESH_RATE: return 60;
    case GLUT_GAME_MODE_DISPLAY_CHANGED: return 0;
    default: return -1;
  }
}
void glutFullScreenToggle(void) { glutFullScreen(); }
void glutLeaveFullScreen(void) {}

// Video resizing is not possible (freeglut's answer on X11 too).
int glutVideoResizeGet(GLenum) { return 0; }
void glutSetupVideoResizing(void) {}
void glutStopVideoResizing(void) {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}

void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay(void) {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}
void glutOverlayDisplayFunc(void (*)(void)) {}

// An RGBA window has no colour map: freeglut returns -1 for its entries.
void glutSetColor(int, GLfloat, GLfloat, GLfloat) {}
GLfloat glutGetColor(int, int) { return -1.0f; }
void glutCopyColormap(int) {}
void glutReportErrors(void) {}

void glutJoystickFunc(void (*)(unsigned int, int, int, int), int) {}
void glutForceJoystickFunc(void) {}
void glutSpaceballMotionFunc(void (*)(int, int, int)) {}
void glutSpaceballRotateFunc(void (*)(int, int, int)) {}
void glutSpaceballButtonFunc(void (*)(int, int)) {}
void glutButtonBoxFunc(void (*)(int, int)) {}
void glutDialsFunc(void (*)(int, int)) {}
void glutTabletMotionFunc(void (*)(int, int)) {}
void glutTabletButtonFunc(void (*)(int, int, int, int)) {}
void glutPositionFunc(void (*)(int, int)) {}
void glutMultiEntryFunc(void (*)(int, int)) {}
void glutMultiButtonFunc(void (*)(int, int, int, int, int)) {}
void glutMultiMotionFunc(void (*)(int, int, int)) {}
void glutMultiPassiveFunc(void (*)(int, int, int)) {}
void glutAppStatusFunc(void (*)(int)) {}

int glutJoystickGetNumAxes(int) { return 0; }
int glutJoystickGetNumButtons(int) { return 0; }
int glutJoystickNotWorking(int) { return 1; }
float glutJoystickGetDeadBand(int, int) { return 0.0f; }
void glutJoystickSetDeadBand(int, int, float) {}
float glutJoystickGetSaturation(int, int) { return 0.0f; }
void glutJoystickSetSaturation(int, int, float) {}
void glutJoystickSetMinRange(int, float*) {}
void glutJoystickSetMaxRange(int, float*) {}
void glutJoystickSetCenter(int, float*) {}
void glutJoystickGetMinRange(int, float*) {}
void glutJoystickGetMaxRange(int, float*) {}
void glutJoystickGetCenter(int, float*) {}

void glutSetMenuFont(int, void*) {}
void glutMenuDestroyFunc(void (*)(void)) {}
void* glutGetMenuData(void) { return extras().menu_data; }
void glutSetMenuData(void* data) { extras().menu_data = data; }

// freeglut lists no multisample or other mode values without a display that offers them.
int* glutGetModeValues(GLenum, int* size) {
  if (size != nullptr) *size = 0;
  return nullptr;
}

void glutInitContextVersion(int majorVersion, int minorVersion) {
  extras().context.major = majorVersion;
  extras().context.minor = minorVersion;
}
void glutInitContextFlags(int flags) { extras().context.flags = flags; }
void glutInitContextProfile(int profile) { extras().context.profile = profile; }
// freeglut calls it once the context exists; the headless context exists from glutCreateWindow on.
void glutInitContextFunc(void (*)(void)) {}
void glutInitErrorFunc(void (*callback)(const char* fmt, va_list ap)) { extras().error = callback; }
void glutInitWarningFunc(void (*callback)(const char* fmt, va_list ap)) {
  extras().warning = callback;
  gl::set_diagnostic_sink(callback != nullptr ? warn_through_callback : nullptr);
}
void glutSetVertexAttribCoord3(GLint) {}
void glutSetVertexAttribNormal(GLint) {}
void glutSetVertexAttribTexCoord2(GLint) {}

GLUTproc glutGetProcAddress(const char* procName) {
  if (procName == nullptr) return nullptr;
  const auto procs = named_procs();
  const auto found = std::lower_bound(procs.begin(), procs.end(), procName, [](const NamedProc& p, const char* name) {
    return std::strcmp(p.name, name) < 0;
  });
  return found != procs.end() && std::strcmp(found->name, procName) == 0 ? found->proc : nullptr;
}

}  // extern "C"
