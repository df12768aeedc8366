# Reads the reference images' thresholds from tests/reference/manifest.json
# into LIONDANCE_REFERENCE_LARGE_DIFFERENCE, _MAX_LARGE_PERCENT and
# _MAX_MEAN_DIFFERENCE (numbers, as the manifest writes them), and
# LIONDANCE_REFERENCE_DIR; editing the manifest re-runs CMake.
set(LIONDANCE_REFERENCE_DIR "${CMAKE_CURRENT_LIST_DIR}")
set(_manifest "${CMAKE_CURRENT_LIST_DIR}/manifest.json")
set_property(DIRECTORY "${PROJECT_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_manifest}")
file(READ "${_manifest}" _manifest_text)
foreach(_key large_difference max_large_percent max_mean_difference)
  string(JSON _value GET "${_manifest_text}" thresholds ${_key})
  string(TOUPPER "${_key}" _name)
  set(LIONDANCE_REFERENCE_${_name} "${_value}")
endforeach()
