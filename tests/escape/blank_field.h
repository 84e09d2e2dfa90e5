// A field of a view's size with no pixel drawn yet, for the tests that call
// detail::render_perturbation (which fills one) directly.
#pragma once

#include <cstddef>

#include <glint/escape/escape_time.h>

namespace glint::test {

inline escape::EscapeField blank_field(const escape::EscapeParams& view) {
  escape::EscapeField field;
  field.width = view.width;
  field.height = view.height;
  field.max_iterations = view.max_iterations;
  field.power = view.power;
  field.counts.assign(static_cast<std::size_t>(field.width) * static_cast<std::size_t>(field.height),
                      escape::never_escaped);
  field.smooth.assign(field.counts.size(), 0.0f);
  return field;
}

}  // namespace glint::test
