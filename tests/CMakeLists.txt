# Tests mirror the code: one folder per stage, plus the command-line program.
include(GoogleTest)
set(LIONDANCE_SCENES_DIR "${PROJECT_SOURCE_DIR}/scenes")

add_subdirectory(base)
add_subdirectory(planner)
add_subdirectory(animator)
add_subdirectory(offscreen)
add_subdirectory(cli)
if(LIONDANCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
