#pragma once
// NumPy arrays that own glint's buffers (no copy), and errors as ValueError.

#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <glint/core/result.h>

namespace glint::python {

namespace py = pybind11;

// A C-contiguous array of `shape` over the vector's storage, which the array
// keeps alive: returning a render's buffer costs no copy.
template <class T>
py::array_t<T> adopt(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owner = new std::vector<T>(std::move(values));
  py::capsule release(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(std::move(shape), owner->data(), release);
}

// The CLI's message (file:line:column or key path, then what was expected).
[[noreturn]] inline void raise(const Error& error) { throw py::value_error(error.message()); }

template <class T>
T take(Result<T>&& result) {
  if (!result) raise(result.error());
  return std::move(*result);
}

// A library error's key (widePrecision, as the scene format and the CLI's
// --wide-precision name it) written as the Python keyword (wide_precision).
inline Error as_keyword_error(Error error) {
  std::string keyword;
  for (char c : error.where) {
    if (c >= 'A' && c <= 'Z') keyword += '_', c = char(c - 'A' + 'a');
    keyword += c;
  }
  error.where = keyword;
  return error;
}

inline void check(const Status& status) {
  if (!status) raise(status.error());
}

void bind_scene(py::module_& m);
void bind_escape(py::module_& m);
void bind_fractal(py::module_& m);
void bind_color(py::module_& m);
void bind_model(py::module_& m);

}  // namespace glint::python
