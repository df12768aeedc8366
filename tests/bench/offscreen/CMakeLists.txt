# A plain timing program (the pipeline overlaps drawing and encoding, which a
# per-iteration benchmark would hide): bench_offscreen [FRAMES] [--quick].
add_executable(bench_offscreen bench_offscreen.cpp)
target_link_libraries(bench_offscreen PRIVATE liondance_offscreen_internal liondance_warnings)
target_compile_definitions(bench_offscreen PRIVATE LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}")
