# Geometry tests: unit tests, and the evaluator checked against Mesa's own
# evaluators through OSMesa's feedback mode. The golden images against
# freeglut's shapes are in tests/golden (glint_golden_freeglut_tests).
pkg_check_modules(GEOMETRY_OSMESA REQUIRED IMPORTED_TARGET osmesa)

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(glint_geometry_tests ${unit_sources})
target_link_libraries(glint_geometry_tests PRIVATE glint::geometry glint::scene PkgConfig::GEOMETRY_OSMESA
                      GTest::gtest GTest::gtest_main glint_test_support)
glint_test_defaults(glint_geometry_tests)
gtest_discover_tests(glint_geometry_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
