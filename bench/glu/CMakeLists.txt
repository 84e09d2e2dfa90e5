# The tessellator's benchmark: tess_bench.c built against glint's GLU and
# against Mesa's libGLU (the symbols would clash in one program);
# bench/glu/compare.sh runs the two alternately and prints the ratios.
pkg_check_modules(MESA_GLU REQUIRED IMPORTED_TARGET glu gl)
add_executable(tess_bench_glint tess_bench.c)
target_link_libraries(tess_bench_glint PRIVATE glint::gl m)
add_executable(tess_bench_mesa tess_bench.c)
target_link_libraries(tess_bench_mesa PRIVATE PkgConfig::MESA_GLU m)
