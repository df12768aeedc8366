# The animator stage: a plan's configurations -> timed poses (motion.json, .glb).
find_package(TinyGLTF REQUIRED)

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
  src/cloth.cpp
  src/animate.cpp
  src/gltf_export.cpp
  # The one tinygltf implementation in the program (the renderer loads glTF
  # through it too): header-only, without its image readers and writers.
  src/tinygltf_impl.cpp)
add_library(liondance::animator ALIAS liondance_animator)
target_include_directories(liondance_animator PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(liondance_animator PUBLIC liondance_planner glm::glm nlohmann_json::nlohmann_json
                                         PRIVATE liondance_warnings)
# Every file that includes tiny_gltf.h must see the same configuration.
target_compile_definitions(liondance_animator PUBLIC TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE
                                                     TINYGLTF_NO_EXTERNAL_IMAGE TINYGLTF_USE_CPP14)
