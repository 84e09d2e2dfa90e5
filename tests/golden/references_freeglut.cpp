// freeglut's shapes and GL's evaluators, drawn by Mesa through GLX on a
// private Xvfb server that runs while the tests do.
#include "golden/references.h"

#include <gtest/gtest.h>

#include "reference/glut_reference.h"

// Mesa's DRI driver, which GLX loads for the reference, is unloaded before
// LeakSanitizer's exit check, so the allocations it keeps for the process's
// life cannot be attributed to a library or suppressed by name: leak checking
// is off for this binary only. glint's own code is leak-checked by the unit
// tests and by the OSMesa golden binary.
extern "C" int __lsan_is_turned_off() { return 1; }

namespace glint::test {
namespace {

// Starts the X server and freeglut once for the program (not for listing the
// tests: GoogleTest sets environments up only to run them), stops them at its end.
class GlutEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { started = start_glut_reference(); }
  void TearDown() override { stop_glut_reference(); }
  static inline Status started = make_error("the freeglut reference is not started");
};
[[maybe_unused]] ::testing::Environment* const environment = ::testing::AddGlobalTestEnvironment(new GlutEnvironment);

Result<Image8> render_started(const scene::SceneDescription& scene) {
  if (!GlutEnvironment::started) return GlutEnvironment::started.error();
  return render_with_glut(scene);
}

}  // namespace

const std::vector<Reference>& served_references() {
  static const std::vector<Reference> references = {{"freeglut", render_started}};
  return references;
}

}  // namespace glint::test
