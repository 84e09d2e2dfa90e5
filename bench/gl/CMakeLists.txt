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
# Issue 23's peer: the same program against TinyGL (github C-Chads/tinygl, not
# in Debian), built outside the repository by bench/gl/tinygl.sh, which
# passes its tree here. TinyGL's own Makefile compiles it with -fopenmp.
set(GLINT_TINYGL_DIR "" CACHE PATH "A built TinyGL tree (its src/libTinyGL.a and include/): adds gl_bench_tinygl")
if(GLINT_TINYGL_DIR)
  find_package(OpenMP REQUIRED COMPONENTS C)
  add_executable(gl_bench_tinygl gl_bench.cpp)
  target_compile_definitions(gl_bench_tinygl PRIVATE GLINT_BENCH_TINYGL)
  target_include_directories(gl_bench_tinygl SYSTEM BEFORE PRIVATE ${GLINT_TINYGL_DIR}/include)
  target_link_libraries(gl_bench_tinygl PRIVATE ${GLINT_TINYGL_DIR}/src/libTinyGL.a OpenMP::OpenMP_C glint::io
                                                glint::terrain)
  glint_apply_defaults(gl_bench_tinygl)
endif()
