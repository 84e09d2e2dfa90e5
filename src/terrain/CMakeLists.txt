# Gradient noise and fBm, fractal terrain and planets.
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
glint_module(terrain DEPS glint::core glint::geometry glm::glm PRIVATE_DEPS PkgConfig::HWY)
set_source_files_properties(noise.cpp noise_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)  # noise: same bits in scalar and SIMD
