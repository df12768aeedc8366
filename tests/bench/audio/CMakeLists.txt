# 60 s of a routine's drums: score, synthesis, WAV bytes (goal: under 1 s). Not a test.
add_executable(liondance_audio_bench drums_bench.cpp)
target_link_libraries(liondance_audio_bench PRIVATE liondance_audio benchmark::benchmark_main liondance_warnings)
