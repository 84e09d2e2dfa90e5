# Gradient noise and fBm, fractal terrain and planets.
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
glint_module(terrain DEPS glint::core glint::geometry glm::glm PRIVATE_DEPS PkgConfig::HWY)
set_source_files_properties(noise.cpp noise_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)  # noise: same bits in scalar and SIMD
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC's first scheduling pass (off by default on x86), with its register-pressure model, interleaves the
  # independent vectors of a block before register allocation: fBm 2D about 25% and 3D about 10% faster on Zen 5.
  # Scheduling only reorders independent instructions, so the bits stay the same.
  set_property(SOURCE noise_simd.cpp APPEND PROPERTY COMPILE_OPTIONS -fschedule-insns -fsched-pressure
                                                                     --param=sched-pressure-algorithm=2)
endif()
