# Zoom sequences over MPI ranks: scaling on this machine (1 rank x 2 threads
# against 2 ranks x 1 thread), the reference orbit's cost, size and
# broadcast, and per-frame costs for the cluster model (docs/performance-mandelbrot.md).
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(glint_bench_cluster cluster_bench.cpp)
target_link_libraries(glint_bench_cluster PRIVATE glint::escape glint::cluster MPI::MPI_CXX)
glint_apply_defaults(glint_bench_cluster)
# A poster's bands: what each band builds again from the orbit (the BLA table) against its bytes.
add_executable(glint_bench_poster poster_bench.cpp)
target_link_libraries(glint_bench_poster PRIVATE glint::escape)
glint_apply_defaults(glint_bench_poster)
