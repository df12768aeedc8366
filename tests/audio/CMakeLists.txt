# The drums (audio/): the score and the synthesis apart, then `liondance
# audio` as a user and a listener meet it: aubioonset hears the accents on
# the motion's events, the clip carries the sound, runs are byte-identical,
# a full disk leaves nothing.
add_executable(liondance_audio_tests drums_test.cpp)
target_link_libraries(liondance_audio_tests PRIVATE liondance_audio GTest::gtest_main liondance_warnings)
gtest_discover_tests(liondance_audio_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

if(TARGET liondance)
  set(bin $<TARGET_FILE:liondance>)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
  set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
  set(data ${PROJECT_SOURCE_DIR}/tests/cli/data)
  file(MAKE_DIRECTORY ${out})

  foreach(case listen_default listen_routine listen_can_fail deterministic wav_format clip_sound disk_full)
    add_test(NAME audio.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/audio_test.sh ${bin} ${out}/cases ${case})
    set_tests_properties(audio.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()

  function(audio_cli_test name code regex)
    add_test(NAME audio.cli_${name} COMMAND ${expect} ${code} ${regex} ${ARGN})
  endfunction()
  audio_cli_test(help 0 "Exit codes: 0 written, 1 the scene has no plan" -- ${bin} audio --help)
  audio_cli_test(output_required 2 "--output is required" -- ${bin} audio)
  audio_cli_test(missing_motion 2 "error: .*nope\\.json: cannot open the file for reading" --absent ${out}/missing.wav
                 -- ${bin} audio --motion ${data}/nope.json -o ${out}/missing.wav)
  audio_cli_test(malformed_motion 2 "error: .*malformed\\.json: malformed JSON at line 3" --absent ${out}/malformed.wav
                 -- ${bin} audio --motion ${data}/malformed.json -o ${out}/malformed.wav)
  audio_cli_test(scene_as_motion 2 "error: .*tiny\\.json: missing required key \"format\"" --absent ${out}/scene.wav
                 -- ${bin} audio --motion ${data}/tiny.json -o ${out}/scene.wav)
  audio_cli_test(unwritable 3 "cannot write /nonexistent/dir/d\\.wav: No such file or directory"
                 -- ${bin} audio --motion ${CMAKE_CURRENT_SOURCE_DIR}/data/still.motion.json -o /nonexistent/dir/d.wav)
  audio_cli_test(plans_and_animates 0 "drums for tiny: [0-9.]+ s at 120 bpm" --present ${out}/tiny.wav
                 -- ${bin} audio ${data}/tiny.json -o ${out}/tiny.wav)
  audio_cli_test(no_path 1 "unreachable\\.json: no plan to animate \\(no_path\\)" --absent ${out}/unreachable.wav
                 -- ${bin} audio ${LIONDANCE_SCENES_DIR}/unreachable.json -o ${out}/unreachable.wav)
  audio_cli_test(list 0 "0\\.0000  hold" -- ${bin} audio --motion ${CMAKE_CURRENT_SOURCE_DIR}/data/still.motion.json
                 -o ${out}/list.wav --list)
endif()
