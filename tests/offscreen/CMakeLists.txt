# Tests of the offscreen stage, mirroring offscreen/src. Images are tiny
# (160x90) so the suite stays cheap on 2 cores and under ASan.
add_executable(liondance_offscreen_tests
  test_support.cpp
  context_test.cpp
  render_settings_test.cpp
  gltf_model_test.cpp
  default_assets_test.cpp
  frame_renderer_test.cpp
  frame_image_test.cpp
  output_paths_test.cpp
  encode_queue_test.cpp
  render_job_test.cpp
  reference_image_test.cpp
  cli_render_test.cpp)
target_link_libraries(liondance_offscreen_tests PRIVATE liondance_offscreen GTest::gtest_main liondance_warnings)
target_compile_definitions(liondance_offscreen_tests PRIVATE
  LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}"
  LIONDANCE_CLI="$<TARGET_FILE:liondance>"
  LIONDANCE_ASSETS_TOOL="$<TARGET_FILE:liondance_assets>"
  LIONDANCE_OFFSCREEN_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
  LIONDANCE_OFFSCREEN_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/offscreen_reference_failures")
add_dependencies(liondance_offscreen_tests liondance liondance_assets)
# Each test runs in its own process (llvmpipe starts its threads per context);
# under ASan a rendering test takes a few seconds.
gtest_discover_tests(liondance_offscreen_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
