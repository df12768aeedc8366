# The command-line program: one subcommand per stage, in data-flow order.
add_executable(liondance main.cpp cmd_scene.cpp cmd_plan.cpp cmd_animate.cpp cmd_render.cpp)
target_link_libraries(liondance PRIVATE liondance_planner CLI11::CLI11 liondance_warnings)
foreach(stage liondance_animator liondance_offscreen)
  if(TARGET ${stage})
    target_link_libraries(liondance PRIVATE ${stage})
  endif()
endforeach()
