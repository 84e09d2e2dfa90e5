#pragma once
// The headless GLUT's run controls, shared with `glint run`: the environment
// variables a program linked against glint_glut (glint::gl) reads, and the event script.

#include <string>
#include <vector>

#include <glint/core/result.h>

namespace glint::glut {

// Environment variables read at glutInit (or glutCreateWindow).
inline constexpr const char* frames_variable = "GLINT_FRAMES";    // frames to write (default 1)
inline constexpr const char* output_variable = "GLINT_OUTPUT";    // folder for frame-NNNN.png (default .)
inline constexpr const char* size_variable = "GLINT_SIZE";        // WxH, overriding the window size
inline constexpr const char* keys_variable = "GLINT_KEYS";        // the event script (keys, mouse, window)
inline constexpr const char* threads_variable = "GLINT_THREADS";  // rasterizer threads (0 = all cores)

// One scripted event, delivered at one main-loop tick.
struct ScriptedEvent {
  enum class Kind {
    key,         // `key` to the keyboard callback (then the keyboard-up one)
    special,     // a GLUT_KEY_* `key` to the special callback (then special-up)
    wait,        // a tick without an event
    mouse,       // `button` (GLUT_LEFT_BUTTON ..) goes `state` (GLUT_DOWN, GLUT_UP) at (x, y)
    motion,      // the pointer moves to (x, y): the motion callback while a button is down, else the passive one
    wheel,       // the wheel turns `direction` (+1 up, -1 down) at (x, y), as freeglut reports it
    reshape,     // the window becomes `width` x `height` (glutReshapeWindow)
    visibility,  // the window's visibility becomes `state` (GLUT_VISIBLE, GLUT_NOT_VISIBLE)
    entry,       // the pointer enters or leaves the window: `state` GLUT_ENTERED or GLUT_LEFT
  };
  Kind kind = Kind::key;
  int key = 0;
  int button = 0, state = 0, direction = 0;
  int x = 0, y = 0;  // window coordinates, from the top left, as GLUT's callbacks take them
  int width = 0, height = 0;
};

// Parses an event script: each character is one key press; <name> is a
// named key (left right up down pageup pagedown home end insert f1..f12
// space esc enter tab backspace delete lt wait); and these, with numbers in
// window coordinates from the top left:
//   <press B X Y>  <release B X Y>   button B (left, middle, right) down or up at (X, Y)
//   <click B X Y>                    press then release (two ticks)
//   <drag B X1 Y1 X2 Y2>             press at 1, move to 2, release there (three ticks)
//   <move X Y>                       the pointer moves (motion with a button down, else passive motion)
//   <wheel up X Y>  <wheel down X Y> one wheel step: glutMouseWheelFunc's callback if there is one,
//                                    else the mouse callback's buttons 3 (up) and 4 (down), down then up
//   <reshape W H>                    the window is resized
//   <hide>  <show>  <enter>  <leave> visibility and entry events
// One event is delivered per main-loop tick.
Result<std::vector<ScriptedEvent>> parse_script(const std::string& script);

}  // namespace glint::glut
