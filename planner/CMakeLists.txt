add_library(liondance_planner
  src/input_error.cpp
  src/json_fields.cpp
  src/atomic_file.cpp
  src/geometry.cpp
  src/layout.cpp
  src/scene.cpp
  src/pole_graph.cpp
  src/rules.cpp
  src/potential_field.cpp
  src/cost_model.cpp
  src/moves.cpp
  src/search.cpp
  src/plan.cpp
  src/svg.cpp)
target_include_directories(liondance_planner PUBLIC include)
target_link_libraries(liondance_planner PUBLIC nlohmann_json::nlohmann_json glm::glm PRIVATE liondance_warnings)
