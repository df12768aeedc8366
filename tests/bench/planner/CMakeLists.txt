add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE liondance_planner_internal benchmark::benchmark liondance_warnings)
target_compile_definitions(bench_planner PRIVATE LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}")
# Every case once, briefly, so that CI notices a case that no longer finds
# what it measures (bench_planner exits 1); the 80 x 80 walks-only field by
# fewest_moves (seconds) is left to a full run.
add_test(NAME bench.planner_cases_find_what_they_measure
         COMMAND bench_planner --benchmark_min_time=0.001
                 --benchmark_filter=-BM_SquareFieldWalksOnly/side:80/search:1)
