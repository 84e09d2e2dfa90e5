# Deep-zoom and shallow escape-time renders against published and measured peers.
add_executable(glint_bench_mandelbrot mandelbrot_bench.cpp fraktaler3.cpp)
target_link_libraries(glint_bench_mandelbrot PRIVATE glint::escape)
target_compile_definitions(glint_bench_mandelbrot PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
glint_apply_defaults(glint_bench_mandelbrot)
