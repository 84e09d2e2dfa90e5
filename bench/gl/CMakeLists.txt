# Issue 10's benchmark: gl_bench.cpp built against glint_gl and against
# OSMesa (llvmpipe); bench/gl/compare.sh runs the two alternately.
pkg_check_modules(OSMESA_GL REQUIRED IMPORTED_TARGET osmesa)
add_executable(gl_bench_glint gl_bench.cpp)
target_link_libraries(gl_bench_glint PRIVATE glint::gl glint::io glint::terrain)
glint_apply_defaults(gl_bench_glint)
# The Mesa build must not see glint's drop-in GL headers: only the scene
# libraries (models, terrain), which call no GL function.
add_executable(gl_bench_mesa gl_bench.cpp)
target_compile_definitions(gl_bench_mesa PRIVATE GLINT_BENCH_MESA)
target_link_libraries(gl_bench_mesa PRIVATE PkgConfig::OSMESA_GL glint::io glint::terrain)
glint_apply_defaults(gl_bench_mesa)
