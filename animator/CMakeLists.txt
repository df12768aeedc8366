# The animator stage: a plan's configurations -> timed poses (motion.json, .glb).
add_library(liondance_animator
  src/motion.cpp
  src/motion_io.cpp
  src/skeleton.cpp
  src/two_bone_ik.cpp
  src/settings.cpp
  src/rig.cpp
  src/timeline.cpp
  src/segment_drive.cpp
  src/poser.cpp
  src/lion_head.cpp
  src/expression.cpp
  src/cloth.cpp
  src/lion_skin.cpp
  src/lion_parts.cpp
  src/animate.cpp
  src/gltf_export.cpp)
add_library(liondance::animator ALIAS liondance_animator)
target_include_directories(liondance_animator PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(liondance_animator PUBLIC liondance::planner liondance::base glm::glm nlohmann_json::nlohmann_json
                                         PRIVATE liondance::gltf liondance_warnings)
# The animator's private headers (animator/src) for its tests, benchmarks and
# tools only: no stage and no command links this (tests/check_layout.py).
add_library(liondance_animator_internal INTERFACE)
target_include_directories(liondance_animator_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(liondance_animator_internal INTERFACE liondance_animator)
