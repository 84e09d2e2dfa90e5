# The Python module: glint/_glint (C++, pybind11) beside the package's Python
# files, laid out in the build tree as build/python/glint so that
# PYTHONPATH=build/python imports it, and installed into the Python prefix.
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glint/*.cpp)
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glint/*.py)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/glint)

pybind11_add_module(glint_python MODULE ${binding_sources})
set_target_properties(glint_python PROPERTIES OUTPUT_NAME _glint LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(glint_python PRIVATE glint::glint)
glint_apply_defaults(glint_python)

add_custom_target(glint_python_files ALL
                  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_files} ${package_dir}
                  DEPENDS ${package_files} COMMENT "Copying the glint package's Python files")
add_dependencies(glint_python glint_python_files)

# Relative to the install prefix, so that `cmake --install --prefix P` stays
# inside P: Debian's layout, where prefix /usr gives the interpreter's own
# /usr/lib/python3/dist-packages. An absolute path may be given instead.
set(GLINT_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the glint package (relative to the prefix, or absolute)")
install(TARGETS glint_python LIBRARY DESTINATION ${GLINT_PYTHON_INSTALL_DIR}/glint COMPONENT python)
install(FILES ${package_files} DESTINATION ${GLINT_PYTHON_INSTALL_DIR}/glint COMPONENT python)

if(GLINT_BUILD_TESTS)
  # One ctest test runs the whole pytest suite (any failure, or pytest's 5 for
  # "no tests collected", fails it). Under the sanitizers the module needs
  # ASan's runtime loaded first into the uninstrumented interpreter (and
  # libstdc++ right after it, or ASan cannot find the __cxa_throw it wraps),
  # with leak detection off: the interpreter's own allocations at exit are
  # not glint's. The CLI and the C++ tests keep detecting leaks.
  set(python_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} GLINT_CLI=$<TARGET_FILE:glint_cli>
      GLINT_SOURCE_DIR=${PROJECT_SOURCE_DIR})
  if(GLINT_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_env "LD_PRELOAD=${asan_runtime} ${cxx_runtime}" ASAN_OPTIONS=detect_leaks=0)
  endif()
  add_test(NAME python
           COMMAND ${CMAKE_COMMAND} -E env ${python_env}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 600)
endif()
