# Fuzzing the readers (scripts/dev/fuzz.sh builds with -DLIONDANCE_FUZZ=ON in its
# own tree, clang only): one libFuzzer target per reader (readers.h), and in
# the ordinary test build a replay of every crash the fuzzers found
# (regressions/TARGET/*) through the same readers.
add_library(liondance_fuzz_readers STATIC readers.cpp)
target_link_libraries(liondance_fuzz_readers PUBLIC liondance::planner liondance::animator liondance::offscreen
                                             PRIVATE liondance_warnings)
target_compile_definitions(liondance_fuzz_readers PRIVATE LIONDANCE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

if(LIONDANCE_FUZZ)
  foreach(target scene plan motion model frame_spec)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE liondance_fuzz_readers liondance_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(LIONDANCE_BUILD_TESTS)
  add_executable(liondance_fuzz_regression_tests regression_test.cpp)
  target_link_libraries(liondance_fuzz_regression_tests PRIVATE liondance_fuzz_readers GTest::gtest_main
                                                                liondance_warnings)
  target_compile_definitions(liondance_fuzz_regression_tests
                             PRIVATE LIONDANCE_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions")
  # A timeout, since some regressions are hangs (each replays in well under a second now).
  gtest_discover_tests(liondance_fuzz_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()
