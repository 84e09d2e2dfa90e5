find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(glint_test_support STATIC ${support_sources})
target_include_directories(glint_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_test_support PUBLIC glint::core GTest::gtest)
glint_driver_defaults(glint_test_support)
# Defaults for the tests' environment variables GLINT_CLI and GLINT_TEST_OUTPUT.
target_compile_definitions(glint_test_support PRIVATE
  GLINT_DEFAULT_CLI="$<TARGET_FILE:glint_cli>"
  GLINT_DEFAULT_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
  GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One test binary per module, from tests/<module>/*.cpp.
foreach(module ${GLINT_MODULES})
  if(TARGET glint_${module} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  elseif(TARGET glint_${module})
    glint_test(${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(reference)
add_subdirectory(golden)
add_subdirectory(conformance)
# Deep-zoom correctness at the heaviest shared locations against brute-force
# MPFR (minutes on 2 cores): opt in with -DGLINT_SLOW_TESTS=ON, run with ctest -L slow.
option(GLINT_SLOW_TESTS "Add the slow deep-zoom correctness test" OFF)
if(GLINT_SLOW_TESTS AND TARGET glint_escape_tests)
  add_test(NAME escape_mandelbrot_depth_slow COMMAND glint_escape_tests --gtest_also_run_disabled_tests
           --gtest_filter=MandelbrotDepthSlow.* WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(escape_mandelbrot_depth_slow PROPERTIES LABELS slow TIMEOUT 3600)
endif()
add_subdirectory(install)
