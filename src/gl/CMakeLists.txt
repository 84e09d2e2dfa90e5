# OpenGL 1.x on glint's pipeline (glint_gl), with GLU (src/glu, glint_glu)
# and the headless GLUT (src/glut, glint_glut) built on it as Mesa's GLU and
# freeglut are built on libGL. Programs include the drop-in headers with
# -I<source>/include/glint/gl and link glint::gl, which brings all three (or
# use the pkg-config file glint-gl.pc, see cmake/GlintInstall.cmake), instead of -lGL -lGLU -lglut.
glint_module(gl NO_ALIAS DEPS glint::core glint::geometry glint::render)
target_include_directories(glint_gl PUBLIC ${PROJECT_SOURCE_DIR}/include/glint/gl)

add_library(glint_opengl INTERFACE)
add_library(glint::gl ALIAS glint_opengl)
target_link_libraries(glint_opengl INTERFACE glint_glut glint_glu glint_gl)
