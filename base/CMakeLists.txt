# The foundation under the stages, knowing none of them: input errors, JSON
# reading and formatting, atomic file writes, enum name tables, the file
# format versioning rule, the mesh types (mesh.h). Every stage links it; it
# links only nlohmann_json and glm (header-only).
add_library(liondance_base
  src/input_error.cpp
  src/json.cpp
  src/format.cpp
  src/image_size.cpp
  src/settings_table.cpp
  src/atomic_file.cpp
  src/format_version.cpp
  src/confined_path.cpp
  src/stop_signal.cpp
  src/closest_points.cpp)
add_library(liondance::base ALIAS liondance_base)
# liondance/base/version.h: the version of project(VERSION).
configure_file(include/liondance/base/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/liondance/base/version.h @ONLY)
target_include_directories(liondance_base PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(liondance_base PUBLIC nlohmann_json::nlohmann_json glm::glm PRIVATE liondance_warnings)

# The glTF layer: the one tinygltf implementation unit and the one GLB writer
# (the animator's export, the asset tool). Header-only tinygltf; the
# configuration macros are PUBLIC so that every file that includes
# tiny_gltf.h (it declares the image loader or not, and its loader class's
# defaults depend on them) sees the same one: no image writer, images read
# through stb_image (Debian's libstb-dev), whose implementation is compiled
# only in src/tinygltf_impl.cpp, for PNG and JPEG (glTF's two formats) alone.
# The stb include folder is PRIVATE: only that unit includes stb_image.h.
find_package(TinyGLTF REQUIRED)
find_path(LIONDANCE_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
add_library(liondance_gltf src/glb_writer.cpp src/tinygltf_impl.cpp)
add_library(liondance::gltf ALIAS liondance_gltf)
target_include_directories(liondance_gltf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(liondance_gltf SYSTEM PRIVATE ${LIONDANCE_STB_INCLUDE_DIR})
target_link_libraries(liondance_gltf PUBLIC liondance_base PRIVATE liondance_warnings)
target_compile_definitions(liondance_gltf PUBLIC TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_USE_CPP14)
