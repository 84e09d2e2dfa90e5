# End-to-end tests of the glint command line: each runs the built binary.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(glint_cli_tests ${sources})
target_link_libraries(glint_cli_tests PRIVATE glint::glint GTest::gtest GTest::gtest_main glint_test_support)
add_dependencies(glint_cli_tests glint_cli)
glint_test_defaults(glint_cli_tests)
glint_discover_tests(glint_cli_tests)
