# OpenGL 1.x on glint's pipeline (glint_gl), with GLU (src/glu, glint_glu)
# and the headless GLUT (src/glut, glint_glut) built on it as Mesa's GLU and
# freeglut are built on libGL. Programs include the drop-in headers with
# -I<source>/include/glint/gl and link glint::gl, which brings all three (or
# use the pkg-config file glint-gl.pc generated below), instead of -lGL -lGLU -lglut.
glint_module(gl NO_ALIAS DEPS glint::core glint::geometry glint::render)
target_include_directories(glint_gl PUBLIC ${PROJECT_SOURCE_DIR}/include/glint/gl)

add_library(glint_opengl INTERFACE)
add_library(glint::gl ALIAS glint_opengl)
target_link_libraries(glint_opengl INTERFACE glint_glut glint_glu glint_gl)

# glint-gl.pc in the build tree: the include folder and the static libraries
# with what they need (libpng, libjpeg, zlib, Highway for the rasterizer kernels, OpenMP, the
# C++ runtime). Keep this in step with the modules' external dependencies.
set(GLINT_GL_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/include/glint/gl)
set(GLINT_GL_LINK_LINE
    "$<TARGET_FILE:glint_glut> $<TARGET_FILE:glint_glu> $<TARGET_FILE:glint_gl> $<TARGET_FILE:glint_render> $<TARGET_FILE:glint_geometry> $<TARGET_FILE:glint_core> -lpng -ljpeg -lz -lhwy -fopenmp -lstdc++ -lm")
configure_file(${PROJECT_SOURCE_DIR}/cmake/glint-gl.pc.in ${CMAKE_BINARY_DIR}/glint-gl.pc.in @ONLY)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/glint-gl.pc INPUT ${CMAKE_BINARY_DIR}/glint-gl.pc.in)
