add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE liondance_planner benchmark::benchmark liondance_warnings)
target_compile_definitions(bench_planner PRIVATE LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}")
