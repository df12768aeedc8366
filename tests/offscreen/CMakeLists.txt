# Tests of the offscreen stage, mirroring offscreen/src, in two programs
# (Magnum's FooTest / FooGLTest):
# - liondance_offscreen_tests needs no GL context (settings, meshes, files,
#   paths, the encode queue, the GL owner types' rules) and runs anywhere;
# - liondance_offscreen_gltests creates contexts on the CPU back ends (and a
#   GPU where one is listed): the back ends, the renderer, reference images,
#   and render jobs. The command line is tested as a user runs it, in tests/cli.
# Images are tiny (160x90) so the suites stay cheap on 2 cores and under ASan.
add_library(liondance_offscreen_test_support STATIC test_support.cpp)
target_link_libraries(liondance_offscreen_test_support
  PUBLIC liondance_offscreen_internal GTest::gtest
  PRIVATE liondance_warnings)
target_compile_definitions(liondance_offscreen_test_support PRIVATE LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}")

set(offscreen_test_definitions
  LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}"
  LIONDANCE_CLI="$<TARGET_FILE:liondance>"
  LIONDANCE_ASSETS_TOOL="$<TARGET_FILE:liondance_assets>"
  LIONDANCE_OFFSCREEN_REFERENCE_DIR="${LIONDANCE_REFERENCE_DIR}/offscreen"
  LIONDANCE_REFERENCE_LARGE_DIFFERENCE=${LIONDANCE_REFERENCE_LARGE_DIFFERENCE}
  LIONDANCE_REFERENCE_MAX_LARGE_PERCENT=${LIONDANCE_REFERENCE_MAX_LARGE_PERCENT}
  LIONDANCE_REFERENCE_MAX_MEAN_DIFFERENCE=${LIONDANCE_REFERENCE_MAX_MEAN_DIFFERENCE}
  LIONDANCE_OFFSCREEN_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/offscreen_reference_failures")

add_executable(liondance_offscreen_tests
  render_settings_test.cpp
  gltf_model_test.cpp
  default_assets_test.cpp
  frame_image_test.cpp
  output_paths_test.cpp
  encode_queue_test.cpp
  gl_objects_test.cpp
  render_passes_test.cpp
  scene_view_test.cpp)
# The default assets are found in <build>/share/liondance/assets (staged by the program's target).
add_dependencies(liondance_offscreen_tests liondance_assets liondance_stage_assets)

add_executable(liondance_offscreen_gltests
  context_test.cpp
  gl_objects_gltest.cpp
  frame_renderer_test.cpp
  frame_image_gltest.cpp
  render_job_test.cpp
  reference_image_test.cpp
  shadow_gltest.cpp
  lion_head_gltest.cpp
  green_gltest.cpp
  shaders_gltest.cpp
  texture_gltest.cpp)
add_dependencies(liondance_offscreen_gltests liondance liondance_assets)

foreach(suite liondance_offscreen_tests liondance_offscreen_gltests)
  # The private headers (offscreen/src) come with liondance_offscreen_internal;
  # gl_objects.h's tests call GL through the loader directly.
  target_link_libraries(${suite} PRIVATE liondance_offscreen_internal liondance_offscreen_test_support liondance_glad GTest::gtest_main
                                         liondance_warnings)
  target_compile_definitions(${suite} PRIVATE ${offscreen_test_definitions})
  # Each test runs in its own process (llvmpipe starts its threads per
  # context); under ASan a rendering test takes a few seconds.
  set(suite_properties TIMEOUT 300)
  if(LIONDANCE_SANITIZE AND suite STREQUAL "liondance_offscreen_gltests")
    # LeakSanitizer's tracer crashes (signal 11) at the exit of some of these
    # OSMesa processes, which tests pass or not by memory layout alone
    # (llvmpipe's threads). ASan and UBSan still check every GL test; the
    # leak check of the rendering path is the CLI's render tests under LSan.
    list(APPEND suite_properties ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  gtest_discover_tests(${suite} DISCOVERY_TIMEOUT 60 PROPERTIES ${suite_properties})
endforeach()
