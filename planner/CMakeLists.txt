add_library(liondance_planner
  src/geometry.cpp
  src/layout.cpp
  src/scene.cpp
  src/pole_graph.cpp
  src/rules.cpp
  src/potential_field.cpp
  src/cost_model.cpp
  src/moves.cpp
  src/search.cpp
  src/failure.cpp
  src/best_first_search.cpp
  src/fewest_moves.cpp
  src/plan.cpp
  src/routine.cpp
  src/svg.cpp)
add_library(liondance::planner ALIAS liondance_planner)
target_include_directories(liondance_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(liondance_planner PUBLIC liondance::base nlohmann_json::nlohmann_json glm::glm PRIVATE liondance_warnings)
# The planner's private headers (planner/src) for its tests, benchmarks and
# tools only: no stage and no command links this (tests/check_layout.py).
add_library(liondance_planner_internal INTERFACE)
target_include_directories(liondance_planner_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(liondance_planner_internal INTERFACE liondance_planner)
