# Tests of glint's OpenGL library.
#  - glint_gl_tests: state and error semantics call by call, batching, lists,
#    arrays, GLU and the headless GLUT, linked against glint::gl;
#  - glint_gl_example_tests: every program in examples/gl built twice from the
#    same source, against glint and against Mesa's libGL + GLU + freeglut
#    (run on a private Xvfb server), their PNG frames compared at the
#    rendering core's tolerance.
pkg_check_modules(GL_MESA_GLUT REQUIRED IMPORTED_TARGET glut gl glu)

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(glint_gl_tests ${unit_sources})
target_link_libraries(glint_gl_tests PRIVATE glint::gl GTest::gtest GTest::gtest_main glint_test_support)
glint_test_defaults(glint_gl_tests)
# GCC 12 reports a false -Wmaybe-uninitialized inside <regex> (std::function in
# its NFA) when optimising with the sanitizers on; the warning is in the
# standard library, not in this test.
set_source_files_properties(header_values_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
gtest_discover_tests(glint_gl_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# glint_gl_example(NAME FRAMES): examples/gl/NAME.c as NAME_glint (glint) and
# NAME_mesa (Mesa + freeglut, with the frame-capturing wrappers), and a line
# "NAME FRAMES glint-binary mesa-binary" in the list the comparison test reads.
set(GLINT_GL_EXAMPLE_LIST "")
function(glint_gl_example name frames)
  set(source ${PROJECT_SOURCE_DIR}/examples/gl/${name}.c)
  add_executable(gl_example_${name}_glint ${source})
  target_link_libraries(gl_example_${name}_glint PRIVATE glint::gl m)
  add_executable(gl_example_${name}_mesa ${source} ${CMAKE_CURRENT_SOURCE_DIR}/mesa_capture.cpp)
  target_link_libraries(gl_example_${name}_mesa PRIVATE PkgConfig::GL_MESA_GLUT glint::core m)
  target_link_options(gl_example_${name}_mesa PRIVATE -Wl,--wrap=glutSwapBuffers -Wl,--wrap=glFlush
                      -Wl,--wrap=glutTimerFunc -Wl,--wrap=glutPostRedisplay)
  foreach(target gl_example_${name}_glint gl_example_${name}_mesa)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/examples)
    if(GLINT_SANITIZE)
      target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
      target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    endif()
  endforeach()
  add_dependencies(glint_gl_example_tests gl_example_${name}_glint gl_example_${name}_mesa)
  set(GLINT_GL_EXAMPLE_LIST "${GLINT_GL_EXAMPLE_LIST}${name} ${frames} $<TARGET_FILE:gl_example_${name}_glint> $<TARGET_FILE:gl_example_${name}_mesa>\n" PARENT_SCOPE)
endfunction()

add_executable(glint_gl_example_tests ${CMAKE_CURRENT_SOURCE_DIR}/examples/example_compare.cpp)
target_link_libraries(glint_gl_example_tests PRIVATE glint::core GTest::gtest GTest::gtest_main glint_test_support)
glint_test_defaults(glint_gl_example_tests)

glint_gl_example(bezier_curve_evalcoord 1)
glint_gl_example(bezier_curve_mapgrid 1)
glint_gl_example(quadrics_lit 1)
glint_gl_example(platonic_solids 1)
glint_gl_example(teapot 1)
glint_gl_example(bezier_patch 1)
glint_gl_example(shade_model 1)
glint_gl_example(vertex_arrays 1)
glint_gl_example(display_lists 1)
glint_gl_example(animation_timer 4)
glint_gl_example(primitives 1)
glint_gl_example(wire_shapes 1)
glint_gl_example(texture_checker 1)
glint_gl_example(texture_1d_mipmap 1)
glint_gl_example(glu_scale_image 1)
glint_gl_example(cylinder_rhombic 1)
glint_gl_example(picking 1)
glint_gl_example(nurbs_surface 1)
glint_gl_example(labels 1)
glint_gl_example(scissor 1)
glint_gl_example(color_mask 1)
glint_gl_example(alpha_test 1)
glint_gl_example(polygon_offset 1)
glint_gl_example(texgen_contours 1)
glint_gl_example(sphere_map 1)
glint_gl_example(copy_tex_image 1)
glint_gl_example(texture_env_combine 1)

file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/examples.txt CONTENT "${GLINT_GL_EXAMPLE_LIST}")
target_compile_definitions(glint_gl_example_tests PRIVATE
  GLINT_GL_EXAMPLE_LIST="${CMAKE_CURRENT_BINARY_DIR}/examples.txt")
gtest_discover_tests(glint_gl_example_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# `glint run`'s end-to-end test (tests/cli/run_test.cpp) runs one of these
# examples: once tests/ has defined glint_cli_tests, tell it where the
# example is and build the example first.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR}/tests CALL
  target_compile_definitions glint_cli_tests PRIVATE
  "GLINT_GL_RUN_EXAMPLE=\"$<TARGET_FILE:gl_example_animation_timer_glint>\"")
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR}/tests CALL
  add_dependencies glint_cli_tests gl_example_animation_timer_glint)

# link_test.cpp compiles programs with the generated glint-gl.pc.
set(glint_gl_extra_flags "-w")
if(GLINT_SANITIZE)
  set(glint_gl_extra_flags "-w -fsanitize=address,undefined")
endif()
target_compile_definitions(glint_gl_tests PRIVATE
  GLINT_C_COMPILER="${CMAKE_C_COMPILER}"
  GLINT_GL_PC_DIR="${CMAKE_BINARY_DIR}"
  GLINT_EXTRA_FLAGS="${glint_gl_extra_flags}")
