# OBJ loading against fast_obj, tinyobjloader and Assimp: time, peak memory, ratios.
find_package(tinyobjloader REQUIRED)
find_package(assimp REQUIRED)
add_executable(glint_bench_obj obj_bench.cpp obj_generator.cpp)
target_link_libraries(glint_bench_obj PRIVATE glint::io tinyobjloader::tinyobjloader assimp::assimp)
target_compile_definitions(glint_bench_obj PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
glint_apply_defaults(glint_bench_obj)

# fast_obj (github thisistherk/fast_obj) is not packaged in Debian: given a
# fetched tree of it, its fast_obj.c is built here with the build type's
# flags (as glint's own code is) and the bench runs it too.
set(GLINT_BENCH_FAST_OBJ_DIR "" CACHE PATH "a fetched fast_obj source tree to benchmark against (optional)")
if(GLINT_BENCH_FAST_OBJ_DIR)
  if(NOT EXISTS "${GLINT_BENCH_FAST_OBJ_DIR}/fast_obj.c")
    message(FATAL_ERROR "GLINT_BENCH_FAST_OBJ_DIR: no fast_obj.c in ${GLINT_BENCH_FAST_OBJ_DIR}")
  endif()
  add_library(glint_bench_fast_obj STATIC "${GLINT_BENCH_FAST_OBJ_DIR}/fast_obj.c")
  target_include_directories(glint_bench_fast_obj SYSTEM PUBLIC "${GLINT_BENCH_FAST_OBJ_DIR}")
  target_link_libraries(glint_bench_obj PRIVATE glint_bench_fast_obj)
  target_compile_definitions(glint_bench_obj PRIVATE GLINT_BENCH_HAVE_FAST_OBJ)
endif()
