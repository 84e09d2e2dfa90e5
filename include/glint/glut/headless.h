#pragma once
// The headless GLUT's run controls, shared with `glint run`: the environment
// variables a program linked against glint_glut (glint::gl) reads, and the key script.

#include <string>
#include <vector>

#include <glint/core/result.h>

namespace glint::glut {

// Environment variables read at glutInit (or glutCreateWindow).
inline constexpr const char* frames_variable = "GLINT_FRAMES";    // frames to write (default 1)
inline constexpr const char* output_variable = "GLINT_OUTPUT";    // folder for frame-NNNN.png (default .)
inline constexpr const char* size_variable = "GLINT_SIZE";        // WxH, overriding the window size
inline constexpr const char* keys_variable = "GLINT_KEYS";        // the key script
inline constexpr const char* threads_variable = "GLINT_THREADS";  // rasterizer threads (0 = all cores)

// One scripted key press: a character for the keyboard callback, or a GLUT_KEY_* code for the special one.
struct ScriptedKey {
  bool special = false;
  int key = 0;  // -1: <wait>, a tick without a key
};

// Parses a key script: each character is one press; <name> is a named key
// (left right up down pageup pagedown home end insert f1..f12 space esc enter
// tab backspace delete lt wait). One press is delivered per main-loop tick.
Result<std::vector<ScriptedKey>> parse_keys(const std::string& script);

}  // namespace glint::glut
