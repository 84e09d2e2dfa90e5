# OpenGL 1.x, GLU and headless GLUT on glint's pipeline. Programs include the
# drop-in headers with -I<source>/include/glint/gl and link glint::gl (or use
# the pkg-config file glint-gl.pc, see cmake/GlintInstall.cmake) instead of -lGL -lGLU -lglut.
find_package(ZLIB REQUIRED)  # the X11 PCF fonts are gzip-compressed
glint_module(gl DEPS glint::core glint::geometry glint::render PRIVATE_DEPS ZLIB::ZLIB)
target_include_directories(glint_gl PUBLIC ${PROJECT_SOURCE_DIR}/include/glint/gl)

