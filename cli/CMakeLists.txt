# The command-line program: one subcommand per stage, in data-flow order.
add_executable(liondance main.cpp cmd_scene.cpp cmd_plan.cpp cmd_animate.cpp cmd_render.cpp)
target_link_libraries(liondance PRIVATE liondance::planner liondance::animator liondance::offscreen CLI11::CLI11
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
