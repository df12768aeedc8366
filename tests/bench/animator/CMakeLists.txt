# Animating a 100-move plan at 60 fps (goal: under 50 ms). Not a test.
add_executable(liondance_animator_bench animate_bench.cpp)
target_link_libraries(liondance_animator_bench PRIVATE liondance_animator benchmark::benchmark_main liondance_warnings)
target_include_directories(liondance_animator_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../animator)

# The coupled pair per scene (issue 12's table): tail arm, facing difference, hands. Not a test.
add_executable(liondance_coupling_table coupling_table.cpp)
target_link_libraries(liondance_coupling_table PRIVATE liondance_animator_internal liondance_warnings)
