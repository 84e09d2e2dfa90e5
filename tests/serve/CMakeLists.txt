# The server's endpoints through cpp-httplib's client on loopback, against
# the command line's own messages and pictures, and a bounded load test.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
glint_test(serve DEPS PkgConfig::HTTPLIB)
add_dependencies(glint_serve_tests glint_cli)
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/browser ${CMAKE_BINARY_DIR}/tests/browser)
