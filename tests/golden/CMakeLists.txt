# The golden-image tests (docs/testing.md): one runner over the cases in
# cases.json, built into one binary per GL library, each running the cases
# whose reference it serves:
#  - glint_golden_tests: "osmesa" and "analytic" cases, wireframe pictures
#    against Mesa's glPolygonMode(GL_LINE) (wireframe_test.cpp), and the tests of the
#    cases file and of the image comparison;
#  - glint_golden_freeglut_tests: "freeglut" cases, on a private Xvfb server
#    the binary starts and stops itself.
add_library(glint_golden_runner OBJECT golden_test.cpp cases.cpp)
target_link_libraries(glint_golden_runner PUBLIC glint::scene GTest::gtest glint_test_support)
glint_test_defaults(glint_golden_runner)

add_executable(glint_golden_tests references_osmesa.cpp cases_test.cpp image_compare_test.cpp wireframe_test.cpp)
target_link_libraries(glint_golden_tests PRIVATE glint_golden_runner glint_reference_osmesa glint_reference_analytic)

add_executable(glint_golden_freeglut_tests references_freeglut.cpp)
target_link_libraries(glint_golden_freeglut_tests PRIVATE glint_golden_runner glint_reference_freeglut)

foreach(target glint_golden_tests glint_golden_freeglut_tests)
  target_link_libraries(${target} PRIVATE GTest::gtest_main)
  glint_test_defaults(${target})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endforeach()
