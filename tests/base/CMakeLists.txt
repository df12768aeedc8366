# Foundation tests: each file mirrors a base source.
add_executable(base_tests json_test.cpp enum_names_test.cpp format_version_test.cpp atomic_file_test.cpp glb_writer_test.cpp
  confined_path_test.cpp stop_signal_test.cpp split_mix64_test.cpp format_test.cpp image_size_test.cpp settings_table_test.cpp
  closest_points_test.cpp)
target_link_libraries(base_tests PRIVATE liondance::base liondance::gltf GTest::gtest_main liondance_warnings)
gtest_discover_tests(base_tests DISCOVERY_TIMEOUT 60)
