# fBm throughput against FastNoise2 (optional: an install prefix made by
# build_fastnoise2.sh, given as -DGLINT_FASTNOISE2_DIR=...) and libnoise's
# Perlin module (Debian's libnoise-dev).
find_library(LIBNOISE_LIBRARY noise REQUIRED)
find_path(LIBNOISE_INCLUDE_DIR libnoise/noise.h REQUIRED)
set(GLINT_FASTNOISE2_DIR "" CACHE PATH "FastNoise2 install prefix for bench/noise (empty: benchmark without it)")
add_executable(glint_bench_noise noise_bench.cpp)
target_include_directories(glint_bench_noise SYSTEM PRIVATE ${LIBNOISE_INCLUDE_DIR})
target_link_libraries(glint_bench_noise PRIVATE glint::terrain glint::core ${LIBNOISE_LIBRARY})
if(GLINT_FASTNOISE2_DIR)
  find_package(FastNoise2 REQUIRED CONFIG PATHS ${GLINT_FASTNOISE2_DIR} NO_DEFAULT_PATH)
  target_link_libraries(glint_bench_noise PRIVATE FastNoise2::FastNoise)
  target_compile_definitions(glint_bench_noise PRIVATE GLINT_BENCH_FASTNOISE2=1)
endif()
glint_apply_defaults(glint_bench_noise)
