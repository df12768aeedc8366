# Planner tests: each file mirrors a planner source; scenes come from scenes/.
add_executable(planner_tests
  scene_test.cpp
  pole_graph_test.cpp
  rules_test.cpp
  potential_field_test.cpp
  cost_model_test.cpp
  moves_test.cpp
  search_test.cpp
  fewest_moves_test.cpp
  plan_test.cpp
  geometry_test.cpp
  layout_test.cpp
  svg_test.cpp
  routine_test.cpp)
target_link_libraries(planner_tests PRIVATE liondance_planner_internal GTest::gtest_main liondance_warnings)
target_compile_definitions(planner_tests PRIVATE LIONDANCE_SCENES_DIR="${LIONDANCE_SCENES_DIR}"
                                                 LIONDANCE_README="${PROJECT_SOURCE_DIR}/README.md")
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)
