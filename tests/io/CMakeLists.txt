# The io tests link the peer loaders: shared models must give the counts
# tinyobjloader and Assimp report for them.
find_package(tinyobjloader REQUIRED)
find_package(assimp REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(glint_io_tests ${sources})
target_link_libraries(glint_io_tests PRIVATE glint::io tinyobjloader::tinyobjloader assimp::assimp
                      GTest::gtest GTest::gtest_main glint_test_support)
glint_test_defaults(glint_io_tests)
glint_discover_tests(glint_io_tests)
