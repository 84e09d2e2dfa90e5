// glint._glint: the C++ half of the glint package; glint/__init__.py gives
// it its Python face (scene dicts, Image, keyword defaults).
#include "arrays.h"

PYBIND11_MODULE(_glint, m) {
  m.doc() = "glint's C++ library: scenes, escape-time sets, terrain, curves, colour, models";
  glint::python::bind_scene(m);
  glint::python::bind_escape(m);
  glint::python::bind_fractal(m);
  glint::python::bind_color(m);
  glint::python::bind_model(m);
}
