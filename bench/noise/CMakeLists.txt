# fBm throughput against libnoise's Perlin module (Debian's libnoise-dev).
find_library(LIBNOISE_LIBRARY noise REQUIRED)
find_path(LIBNOISE_INCLUDE_DIR libnoise/noise.h REQUIRED)
add_executable(glint_bench_noise noise_bench.cpp)
target_include_directories(glint_bench_noise SYSTEM PRIVATE ${LIBNOISE_INCLUDE_DIR})
target_link_libraries(glint_bench_noise PRIVATE glint::terrain glint::core ${LIBNOISE_LIBRARY})
glint_apply_defaults(glint_bench_noise)
