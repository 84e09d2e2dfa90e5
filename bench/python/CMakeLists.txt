# The Python module against the C++ API: glint_bench_python_peer makes the
# same calls as glint.render and glint.mandelbrot, in C++, on request from
# bench_python.py, which alternates the two (run.sh builds and runs both).
add_executable(glint_bench_python_peer python_peer.cpp)
target_link_libraries(glint_bench_python_peer PRIVATE glint::scene glint::escape)
glint_apply_defaults(glint_bench_python_peer)
