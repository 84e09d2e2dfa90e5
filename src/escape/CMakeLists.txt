# Escape-time sets (Mandelbrot, Julia), deep zoom by perturbation, location files.
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
glint_module(escape DEPS glint::core glint::color glm::glm PRIVATE_DEPS PkgConfig::MPFR PkgConfig::HWY)
# The cubic radii's bisection and the FloatExp merges: the same bits on every instruction set as the scalar
# loops', so nothing fused.
set_source_files_properties(bla_radius_simd.cpp bla_merge_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
