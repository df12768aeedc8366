find_package(benchmark REQUIRED)
# Benchmarks report what they measure; they are not tests and ctest does not run them.
add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE liondance_planner benchmark::benchmark liondance_warnings)
