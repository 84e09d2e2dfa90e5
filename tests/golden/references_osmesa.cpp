// The references that need no window system: OSMesa + GLU, and the closed form.
#include "golden/references.h"

#include "reference/analytic_sphere.h"
#include "reference/gl_reference.h"

namespace glint::test {

const std::vector<Reference>& served_references() {
  static const std::vector<Reference> references = {{"osmesa", render_with_mesa}, {"analytic", ray_cast_sphere}};
  return references;
}

}  // namespace glint::test
