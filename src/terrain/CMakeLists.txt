# Gradient noise and fBm, fractal terrain and planets.
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
glint_module(terrain DEPS glint::core glint::geometry glm::glm PRIVATE_DEPS PkgConfig::HWY)
set_source_files_properties(noise.cpp noise_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)  # noise: same bits in scalar and SIMD
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC's first scheduling pass (off by default on x86) interleaves the independent vectors of a block before
  # register allocation: 2D fBm about 15% faster on Zen 5. Scheduling never reorders floating-point arithmetic.
  set_property(SOURCE noise_simd.cpp APPEND PROPERTY COMPILE_OPTIONS -fschedule-insns -fsched-pressure)
endif()
