# Farm tests: each file mirrors a farm source.
add_executable(farm_tests frame_spec_test.cpp progress_test.cpp resume_test.cpp batch_test.cpp)
target_link_libraries(farm_tests PRIVATE liondance::farm GTest::gtest_main liondance_warnings)
gtest_discover_tests(farm_tests DISCOVERY_TIMEOUT 60)
