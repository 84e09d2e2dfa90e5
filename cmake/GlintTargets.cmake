# Shared settings for every glint target: warnings, sanitizers, include paths.

set(GLINT_MODULE_TARGETS "" CACHE INTERNAL "glint module libraries")

function(glint_apply_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion)
  if(GLINT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GLINT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# glint_module(NAME [NO_ALIAS] [DEPS targets...]): a library glint_NAME (alias glint::NAME unless NO_ALIAS)
# built from every .cpp under src/NAME, with public headers in include/glint/NAME.
function(glint_module name)
  cmake_parse_arguments(ARG "NO_ALIAS" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)
    return()  # a module whose first sources are still being written
  endif()
  add_library(glint_${name} STATIC ${sources})
  if(NOT ARG_NO_ALIAS)
    add_library(glint::${name} ALIAS glint_${name})
  endif()
  target_include_directories(glint_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glint_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  glint_apply_defaults(glint_${name})
  set(GLINT_MODULE_TARGETS ${GLINT_MODULE_TARGETS} glint_${name} CACHE INTERNAL "")
endfunction()

# Extra compile options for the programs that drive the library (the command
# line, the test binaries and their support code), not for the library itself:
# scripts/test.sh passes -O0 here, which nearly halves their compile time while
# the library keeps its optimisation and every target keeps its sanitizers.
set(GLINT_DRIVER_OPTIONS "" CACHE STRING "Compile options for the CLI and the tests, e.g. -O0")

function(glint_driver_defaults target)
  glint_apply_defaults(${target})
  target_compile_options(${target} PRIVATE ${GLINT_DRIVER_OPTIONS})
endfunction()

# A test binary's defaults, with GoogleTest's header compiled once per binary
# instead of once per file (it is the larger part of most test files' compile time).
function(glint_test_defaults target)
  glint_driver_defaults(${target})
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <string> <vector>)
endfunction()

# Registers a GoogleTest binary's tests with ctest. Suites named *Shared* read
# ../shared beside the checkout (real models): they carry the label "shared"
# and skip, saying why, when it is absent.
function(glint_discover_tests target)
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    TEST_FILTER "-*Shared*.*")
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    TEST_FILTER "*Shared*.*" PROPERTIES LABELS shared)
endfunction()

# glint_test(MODULE [DEPS targets...]): one GoogleTest binary from tests/MODULE/*.cpp.
function(glint_test module)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  # Called from tests/ (sources in tests/MODULE) or from tests/MODULE itself.
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${module})
  if(NOT IS_DIRECTORY ${dir})
    set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(glint_${module}_tests ${sources})
  target_link_libraries(glint_${module}_tests PRIVATE glint::${module} ${ARG_DEPS}
                        GTest::gtest GTest::gtest_main glint_test_support)
  glint_test_defaults(glint_${module}_tests)
  glint_discover_tests(glint_${module}_tests)
endfunction()
