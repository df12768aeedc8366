# The command-line program: one subcommand per stage, in data-flow order.
# The default scene, built in: scenes/default.json's bytes as a string.
set(default_scene_cpp ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp)
add_custom_command(
  OUTPUT ${default_scene_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/scenes/default.json -DOUTPUT=${default_scene_cpp} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_default_scene.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/scenes/default.json ${CMAKE_CURRENT_SOURCE_DIR}/embed_default_scene.cmake
  COMMENT "Building scenes/default.json into the program" VERBATIM)

add_executable(liondance main.cpp flags.cpp dance.cpp scene_input.cpp ${default_scene_cpp} cmd_scene.cpp cmd_plan.cpp cmd_animate.cpp
                         cmd_render.cpp cmd_batch.cpp cmd_audio.cpp)
target_include_directories(liondance PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liondance PRIVATE liondance::farm liondance::planner liondance::animator liondance::offscreen liondance::audio CLI11::CLI11
                                        liondance_warnings)

# The default assets beside the program, in the installed layout
# (<prefix>/bin/liondance, <prefix>/share/liondance/assets/*.glb): the build
# tree stages the same layout (<build>/cli/liondance, <build>/share/...), so
# the program finds them the same way in both.
file(GLOB liondance_default_assets CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/assets/*.glb)
set(staged_assets_dir ${PROJECT_BINARY_DIR}/share/liondance/assets)
set(staged_assets "")
foreach(asset ${liondance_default_assets})
  get_filename_component(name ${asset} NAME)
  add_custom_command(OUTPUT ${staged_assets_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${asset} ${staged_assets_dir}/${name}
                     DEPENDS ${asset} VERBATIM)
  list(APPEND staged_assets ${staged_assets_dir}/${name})
endforeach()
add_custom_target(liondance_stage_assets ALL DEPENDS ${staged_assets})
add_dependencies(liondance liondance_stage_assets)

install(TARGETS liondance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${liondance_default_assets} DESTINATION ${CMAKE_INSTALL_DATADIR}/liondance/assets)
file(GLOB liondance_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
install(FILES ${liondance_scenes} DESTINATION ${CMAKE_INSTALL_DATADIR}/liondance/scenes)

# `liondance compare` runs the helper liondance-compare, built beside it from
# compare/ (a folder of its own, added after this one): the helper alone
# links OpenImageIO.
target_sources(liondance PRIVATE cmd_compare.cpp)
