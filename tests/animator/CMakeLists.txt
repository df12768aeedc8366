# Tests of the animator stage: unit tests, believability over every scene,
# the glTF export checked by the Khronos validator, and `liondance animate`
# run as a user runs it.
add_executable(liondance_animator_tests
  two_bone_ik_test.cpp
  settings_test.cpp
  motion_io_test.cpp
  rig_test.cpp
  timeline_test.cpp
  poser_test.cpp
  expression_test.cpp
  animate_test.cpp
  scenes_test.cpp
  gltf_export_test.cpp
  gltf_green_test.cpp
  lion_skin_test.cpp
  lion_parts_test.cpp
  motion_test.cpp
  skeleton_test.cpp
  segment_drive_test.cpp
  cloth_test.cpp
  lion_head_test.cpp
  routine_test.cpp)
# The export's tests read the shipped meshes (scenes/assets) with the renderer's loader.
target_link_libraries(liondance_animator_tests PRIVATE liondance_animator_internal liondance_planner_internal liondance_offscreen liondance::gltf GTest::gtest_main liondance_warnings)
target_compile_definitions(liondance_animator_tests PRIVATE LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}"
                           LIONDANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(liondance_animator_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

if(TARGET liondance)
  set(cli $<TARGET_FILE:liondance>)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/cli)
  file(MAKE_DIRECTORY ${work})

  # The .glb of the default scene passes the Khronos glTF validator with no errors or warnings.
  add_test(NAME animator.glb_passes_gltf_validator
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_glb.sh ${cli} ${LIONDANCE_SCENES_DIR}/default.json ${work})

  # `liondance animate` as a user runs it: exit codes and messages.
  add_test(NAME animator.cli_animate_default
           COMMAND bash -c "\"$1\" animate \"$2\" -o \"$3/default.motion.json\" && grep -q '\"format\": \"liondance-motion/1.3\"' \"$3/default.motion.json\""
                   _ ${cli} ${LIONDANCE_SCENES_DIR}/default.json ${work})
  add_test(NAME animator.cli_animate_with_plan
           COMMAND bash -c "\"$1\" plan \"$2\" -o \"$3/lane.plan.json\" && \"$1\" animate \"$2\" --plan \"$3/lane.plan.json\" -o \"$3/lane.motion.json\" && test -s \"$3/lane.motion.json\""
                   _ ${cli} ${LIONDANCE_SCENES_DIR}/lane.json ${work})
  add_test(NAME animator.cli_animate_unreachable_exits_1
           COMMAND ${cli} animate ${LIONDANCE_SCENES_DIR}/unreachable.json -o ${work}/unreachable.motion.json)
  set_tests_properties(animator.cli_animate_unreachable_exits_1 PROPERTIES WILL_FAIL TRUE)
  add_test(NAME animator.cli_animate_unreachable_says_why
           COMMAND bash -c "\"$1\" animate \"$2\" -o \"$3/unreachable.motion.json\"; echo \"exit $?\"; test ! -e \"$3/unreachable.motion.json\" && echo no-file"
                   _ ${cli} ${LIONDANCE_SCENES_DIR}/unreachable.json ${work})
  set_tests_properties(animator.cli_animate_unreachable_says_why PROPERTIES
                       PASS_REGULAR_EXPRESSION "no path.*exit 1.*no-file")
  add_test(NAME animator.cli_animate_bad_animation_field
           COMMAND bash -c "\"$1\" animate \"$2\" -o \"$3/bad.motion.json\"; echo \"exit $?\""
                   _ ${cli} ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_animation.json ${work})
  set_tests_properties(animator.cli_animate_bad_animation_field PROPERTIES
                       PASS_REGULAR_EXPRESSION "bad_animation.json: /animation/fsp: .*exit 2")
  add_test(NAME animator.cli_animate_missing_scene
           COMMAND bash -c "\"$1\" animate /nonexistent/scene.json -o \"$2/x.json\"; echo \"exit $?\"" _ ${cli} ${work})
  set_tests_properties(animator.cli_animate_missing_scene PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/scene.json.*exit 2")
  add_test(NAME animator.cli_animate_bad_plan
           COMMAND bash -c "\"$1\" animate \"$2\" --plan \"$3\" -o \"$4/x.json\"; echo \"exit $?\""
                   _ ${cli} ${LIONDANCE_SCENES_DIR}/default.json ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_plan.json ${work})
  set_tests_properties(animator.cli_animate_bad_plan PROPERTIES PASS_REGULAR_EXPRESSION "bad_plan.json.*exit 2")
  add_test(NAME animator.cli_animate_needs_output
           COMMAND bash -c "\"$1\" animate \"$2\"; echo \"exit $?\"" _ ${cli} ${LIONDANCE_SCENES_DIR}/default.json)
  set_tests_properties(animator.cli_animate_needs_output PROPERTIES PASS_REGULAR_EXPRESSION "-o.*exit 2")
endif()
