# The foundation under the stages, knowing none of them: input errors, JSON
# reading and formatting, atomic file writes, enum name tables, the file
# format versioning rule. Every stage links it; it links only nlohmann_json.
add_library(liondance_base
  src/input_error.cpp
  src/json.cpp
  src/atomic_file.cpp
  src/format_version.cpp)
add_library(liondance::base ALIAS liondance_base)
target_include_directories(liondance_base PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(liondance_base PUBLIC nlohmann_json::nlohmann_json PRIVATE liondance_warnings)
