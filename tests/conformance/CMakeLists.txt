# The OpenGL Programming Guide's example programs (as mesa-demos keeps them in
# src/redbook/) as a conformance set: each built unmodified at test time
# against glint (its build tree's glint-gl.pc) and against Mesa + freeglut
# (with tests/gl/mesa_capture.cpp linked in), run headless, and compared frame
# by frame. The programs are not glint's and are not in this repository: the
# tests read them from $GLINT_REDBOOK_DIR or ../shared/redbook and skip with
# a one-line reason when neither exists. Label: redbook.
pkg_check_modules(REDBOOK_MESA REQUIRED IMPORTED_TARGET glut gl glu)
# The Mesa side parses the event script with glint's own parser, as tests/gl's examples do.
add_library(glint_mesa_capture STATIC ${PROJECT_SOURCE_DIR}/tests/gl/mesa_capture.cpp
            ${PROJECT_SOURCE_DIR}/src/glut/headless.cpp)
target_link_libraries(glint_mesa_capture PRIVATE glint::core PkgConfig::REDBOOK_MESA)
glint_driver_defaults(glint_mesa_capture)

add_executable(glint_redbook_tests redbook_test.cpp)
target_link_libraries(glint_redbook_tests PRIVATE glint::core GTest::gtest glint_test_support)
glint_test_defaults(glint_redbook_tests)
add_dependencies(glint_redbook_tests glint_mesa_capture glint_glut glint_glu glint_gl glint_render glint_geometry)

set(mesa_wraps "-Wl,--wrap=glutSwapBuffers -Wl,--wrap=glFlush -Wl,--wrap=glutTimerFunc -Wl,--wrap=glutPostRedisplay")
foreach(callback ${GLINT_GLUT_CALLBACKS})
  string(APPEND mesa_wraps " -Wl,--wrap=${callback}")
endforeach()
set(redbook_flags "-w")
if(GLINT_SANITIZE)
  set(redbook_flags "-w -fsanitize=address,undefined")
endif()
target_compile_definitions(glint_redbook_tests PRIVATE
  GLINT_C_COMPILER="${CMAKE_C_COMPILER}"
  GLINT_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  GLINT_GL_PC_DIR="${CMAKE_BINARY_DIR}"
  GLINT_REDBOOK_FLAGS="${redbook_flags}"
  GLINT_MESA_WRAPS="${mesa_wraps}"
  GLINT_REDBOOK_INCLUDE="${CMAKE_CURRENT_SOURCE_DIR}/include"
  GLINT_REDBOOK_MANIFEST="${CMAKE_CURRENT_SOURCE_DIR}/redbook.txt"
  GLINT_MESA_CAPTURE_LIBRARY="$<TARGET_FILE:glint_mesa_capture>"
  GLINT_CORE_LIBRARY="$<TARGET_FILE:glint_core>")
# Listed when ctest runs, so that an edit of redbook.txt needs no rebuild.
gtest_discover_tests(glint_redbook_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS redbook TIMEOUT 300)
