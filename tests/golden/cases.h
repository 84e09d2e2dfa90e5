#pragma once
// The golden-image cases: tests/golden/cases.json lists every scene with the
// reference it is checked against and the tolerance (docs/testing.md):
//   {"tolerance": {"mean": 1.0, "threshold": 8, "share": 0.01},
//    "cases": [{"scene": "scene/sphere_gouraud_directional.json", "reference": "osmesa"},
//              {"scene": "analytic/phong_sphere.json", "reference": "analytic",
//               "tolerance": {"share": 0.02}}, ...]}
// A case's tolerance keys replace the file's; a case is named by its scene's
// file name without the extension.

#include <ostream>
#include <string>
#include <vector>

#include <glint/core/result.h>

#include "support/image_compare.h"

namespace glint::test {

// "osmesa": the scene's GL calls through OSMesa and GLU (reference/gl_reference.h);
// "freeglut": the same calls with freeglut's shapes and GL evaluators under Xvfb
// (reference/glut_reference.h); "analytic": a closed form (reference/analytic_sphere.h).
inline const std::vector<std::string> reference_kinds = {"osmesa", "freeglut", "analytic"};

struct GoldenCase {
  std::string name;       // sphere_gouraud_directional
  std::string scene;      // relative to golden_dir()
  std::string reference;  // one of reference_kinds
  Tolerance tolerance;
};

// tests/golden in the source tree.
std::string golden_dir();

// Reads and checks a cases file: known keys and reference kinds, scenes that
// exist, names that are unique. Errors name the file and the key's path.
Result<std::vector<GoldenCase>> read_cases(const std::string& path);

// For GoogleTest's messages: the case's name and scene.
void PrintTo(const GoldenCase& golden_case, std::ostream* out);

}  // namespace glint::test
