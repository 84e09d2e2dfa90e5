#pragma once
// The references one golden-test binary can draw. OSMesa and GLX both define
// the gl* entry points, so they cannot share a process: the runner is built
// twice, each time with one references_*.cpp, and each binary runs the cases
// whose reference it serves.

#include <functional>
#include <string>
#include <vector>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/scene/description.h>

namespace glint::test {

struct Reference {
  std::string kind;  // as in cases.json
  std::function<Result<Image8>(const scene::SceneDescription&)> render;
};

// The references this binary serves.
const std::vector<Reference>& served_references();

}  // namespace glint::test
