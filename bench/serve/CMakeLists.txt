# glint serve through its HTTP endpoints on loopback: preview latency, time
# to the full picture, and the scene viewer's frame rate, against the same
# renders called directly (the server's overhead as a ratio).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
add_executable(glint_bench_serve serve_bench.cpp)
target_link_libraries(glint_bench_serve PRIVATE glint::serve glint::scene glint::escape PkgConfig::HTTPLIB PkgConfig::MPFR
                      nlohmann_json::nlohmann_json)
target_compile_definitions(glint_bench_serve PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
glint_apply_defaults(glint_bench_serve)
