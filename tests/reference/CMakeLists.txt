# The references golden images are checked against (docs/testing.md), one
# library each. OSMesa and GLX both define the gl* entry points, so a program
# links one of the two GL libraries, never both.
pkg_check_modules(REFERENCE_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(REFERENCE_GLU REQUIRED IMPORTED_TARGET glu)
pkg_check_modules(REFERENCE_GLUT REQUIRED IMPORTED_TARGET glut gl glu)

# Real OpenGL through Mesa's OSMesa and GLU. OSMesa comes first on the link
# line so that GLU's gl* calls resolve to OSMesa's entry points.
add_library(glint_reference_osmesa STATIC gl_reference.cpp scene_calls.cpp)
target_link_libraries(glint_reference_osmesa PUBLIC glint::scene PkgConfig::REFERENCE_OSMESA PkgConfig::REFERENCE_GLU)

# freeglut's shapes and GL's evaluators, drawn by Mesa through GLX on Xvfb.
add_library(glint_reference_freeglut STATIC glut_reference.cpp scene_calls.cpp)
target_link_libraries(glint_reference_freeglut PUBLIC glint::scene PkgConfig::REFERENCE_GLUT)

# The closed form: a ray-cast sphere.
add_library(glint_reference_analytic STATIC analytic_sphere.cpp)
target_link_libraries(glint_reference_analytic PUBLIC glint::scene glint::render)

foreach(target glint_reference_osmesa glint_reference_freeglut glint_reference_analytic)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  glint_driver_defaults(${target})
endforeach()
