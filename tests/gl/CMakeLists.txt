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

# glint_gl_example(NAME FRAMES [SCRIPT]): examples/gl/NAME.c as NAME_glint
# (glint) and NAME_mesa (Mesa + freeglut, with the frame-capturing and
# event-scripting wrappers), and a line "NAME FRAMES glint-binary
# mesa-binary [SCRIPT]" in the list the comparison test reads; SCRIPT, an
# event script (GLINT_KEYS), drives both runs.
set(GLINT_GL_EXAMPLE_LIST "")
set(glint_glut_callbacks glutKeyboardFunc glutKeyboardUpFunc glutSpecialFunc glutSpecialUpFunc glutMouseFunc
    glutMotionFunc glutPassiveMotionFunc glutMouseWheelFunc glutVisibilityFunc glutWindowStatusFunc glutEntryFunc)
# tests/conformance links mesa_capture.cpp the same way.
set(GLINT_GLUT_CALLBACKS ${glint_glut_callbacks} PARENT_SCOPE)
function(glint_gl_example name frames)
  set(source ${PROJECT_SOURCE_DIR}/examples/gl/${name}.c)
  add_executable(gl_example_${name}_glint ${source})
  target_link_libraries(gl_example_${name}_glint PRIVATE glint::gl m)
  # The Mesa side parses the script with glint's own parser (it needs GLUT's constants only).
  add_executable(gl_example_${name}_mesa ${source} ${CMAKE_CURRENT_SOURCE_DIR}/mesa_capture.cpp
                 ${PROJECT_SOURCE_DIR}/src/glut/headless.cpp)
  target_link_libraries(gl_example_${name}_mesa PRIVATE PkgConfig::GL_MESA_GLUT glint::core m)
  target_link_options(gl_example_${name}_mesa PRIVATE -Wl,--wrap=glutSwapBuffers -Wl,--wrap=glFlush
                      -Wl,--wrap=glutTimerFunc -Wl,--wrap=glutPostRedisplay)
  foreach(callback ${glint_glut_callbacks})
    target_link_options(gl_example_${name}_mesa PRIVATE -Wl,--wrap=${callback})
  endforeach()
  foreach(target gl_example_${name}_glint gl_example_${name}_mesa)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/examples)
    if(GLINT_SANITIZE)
      target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
      target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    endif()
  endforeach()
  add_dependencies(glint_gl_example_tests gl_example_${name}_glint gl_example_${name}_mesa)
  set(script "")
  if(ARGC GREATER 2)
    set(script " ${ARGV2}")
  endif()
  set(GLINT_GL_EXAMPLE_LIST "${GLINT_GL_EXAMPLE_LIST}${name} ${frames} $<TARGET_FILE:gl_example_${name}_glint> $<TARGET_FILE:gl_example_${name}_mesa>${script}\n" PARENT_SCOPE)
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
glint_gl_example(nurbs_trimmed 1)
glint_gl_example(nurbs_holes 1)
glint_gl_example(nurbs_hole_shapes 1)
glint_gl_example(nurbs_outline_polygon 1)
glint_gl_example(nurbs_outline_patch 1)
glint_gl_example(nurbs_spans 1)
glint_gl_example(nurbs_maps 1)
glint_gl_example(labels 1)
glint_gl_example(scissor 1)
glint_gl_example(color_mask 1)
glint_gl_example(alpha_test 1)
glint_gl_example(polygon_offset 1)
glint_gl_example(tess_polygons 1)
glint_gl_example(tess_winding 1)
glint_gl_example(mandelbrot_drawpixels 3)
glint_gl_example(pixel_zoom 1)
glint_gl_example(pixel_store_unpack 1)
glint_gl_example(pixel_maps 1)
glint_gl_example(copy_pixels 1)
glint_gl_example(read_pixels 1)
glint_gl_example(raster_lit 1)
glint_gl_example(bitmap_placement 1)
glint_gl_example(point_grid 1)
glint_gl_example(smooth_points_lines 1)
glint_gl_example(color_material_enable 1)
glint_gl_example(material_per_vertex 1)
glint_gl_example(quads_clipped 1)
glint_gl_example(clamp_nearest 1)
glint_gl_example(quads_split 1)
glint_gl_example(clip_planes 1)
glint_gl_example(line_stipple 1)
glint_gl_example(polygon_stipple 1)
glint_gl_example(idle_order 3)
glint_gl_example(fog_modes 1)
glint_gl_example(stencil_reflection 1)
glint_gl_example(accum_antialias 1)
glint_gl_example(logic_op_xor 1)
glint_gl_example(no_depth_buffer 1)
glint_gl_example(depth_funcs 1)
glint_gl_example(feedback 1)
glint_gl_example(teaset 1)
glint_gl_example(point_parameters 1)
# Nine frames: the first, then one per event (a click is a press and a release, a drag three events);
# sizes where no edge passes through pixel centres, where glint's fill rule differs from Mesa's.
glint_gl_example(mouse_pick 9 "<click left 78 80><drag right 20 20 80 20><wheel up 120 80><move 190 80><reshape 208 128>")
glint_gl_example(texgen_contours 1)
glint_gl_example(sphere_map 1)
glint_gl_example(copy_tex_image 1)
glint_gl_example(texture_env_combine 1)
glint_gl_example(multitexture 1)
glint_gl_example(texture_crossbar 1)
glint_gl_example(cube_map 1)
glint_gl_example(texture_3d 1)
glint_gl_example(shadow_compare 1)
glint_gl_example(separate_specular 1)
glint_gl_example(polygon_offset_modes 1)
glint_gl_example(multisample_pinwheel 1)
glint_gl_example(multisample_lines 1)
glint_gl_example(multisample_edges 1)
glint_gl_example(multisample_coverage 1)
glint_gl_example(raster_texcoords 1)
glint_gl_example(normal_scaling 1)
glint_gl_example(edge_flags 1)
glint_gl_example(projective_texture 1)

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

# link_test.cpp compiles programs with the generated glint-gl.pc;
# header_values_test.cpp compiles glint's prototypes against Mesa's headers.
set(glint_gl_extra_flags "-w")
if(GLINT_SANITIZE)
  set(glint_gl_extra_flags "-w -fsanitize=address,undefined")
endif()
target_compile_definitions(glint_gl_tests PRIVATE
  GLINT_C_COMPILER="${CMAKE_C_COMPILER}"
  GLINT_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  GLINT_GL_PC_DIR="${CMAKE_BINARY_DIR}"
  GLINT_EXTRA_FLAGS="${glint_gl_extra_flags}")

# The tessellator comparison (tess_compare_test.cpp): tess/tess_driver.c built
# against glint's GLU and against Mesa's libGLU, their callback streams compared.
add_executable(glint_tess_driver_glint ${CMAKE_CURRENT_SOURCE_DIR}/tess/tess_driver.c)
target_link_libraries(glint_tess_driver_glint PRIVATE glint::gl m)
add_executable(glint_tess_driver_mesa ${CMAKE_CURRENT_SOURCE_DIR}/tess/tess_driver.c)
target_link_libraries(glint_tess_driver_mesa PRIVATE PkgConfig::GL_MESA_GLUT m)
if(GLINT_SANITIZE)
  target_compile_options(glint_tess_driver_glint PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(glint_tess_driver_glint PRIVATE -fsanitize=address,undefined)
endif()
add_dependencies(glint_gl_tests glint_tess_driver_glint glint_tess_driver_mesa)
target_compile_definitions(glint_gl_tests PRIVATE
  GLINT_TESS_DRIVER_GLINT="$<TARGET_FILE:glint_tess_driver_glint>"
  GLINT_TESS_DRIVER_MESA="$<TARGET_FILE:glint_tess_driver_mesa>")

# The NURBS tessellator comparison (nurbs_compare_test.cpp): nurbs/nurbs_driver.c
# built against glint's GLU and against Mesa's libGLU, their callback streams compared.
add_executable(glint_nurbs_driver_glint ${CMAKE_CURRENT_SOURCE_DIR}/nurbs/nurbs_driver.c)
target_link_libraries(glint_nurbs_driver_glint PRIVATE glint::gl m)
add_executable(glint_nurbs_driver_mesa ${CMAKE_CURRENT_SOURCE_DIR}/nurbs/nurbs_driver.c)
target_link_libraries(glint_nurbs_driver_mesa PRIVATE PkgConfig::GL_MESA_GLUT m)
if(GLINT_SANITIZE)
  target_compile_options(glint_nurbs_driver_glint PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(glint_nurbs_driver_glint PRIVATE -fsanitize=address,undefined)
endif()
add_dependencies(glint_gl_tests glint_nurbs_driver_glint glint_nurbs_driver_mesa)
target_compile_definitions(glint_gl_tests PRIVATE
  GLINT_NURBS_DRIVER_GLINT="$<TARGET_FILE:glint_nurbs_driver_glint>"
  GLINT_NURBS_DRIVER_MESA="$<TARGET_FILE:glint_nurbs_driver_mesa>")
