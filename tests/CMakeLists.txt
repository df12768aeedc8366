# Tests mirror the code: one folder per stage, plus the command-line program.
include(GoogleTest)
set(LIONDANCE_SCENES_DIR "${PROJECT_SOURCE_DIR}/scenes")
# The reference images (tests/reference: offscreen's and the golden frames) and
# their one set of thresholds, read from its manifest for the checks below.
include(reference/thresholds.cmake)

add_subdirectory(base)
add_subdirectory(farm)
add_subdirectory(planner)
add_subdirectory(animator)
add_subdirectory(offscreen)
add_subdirectory(audio)
add_subdirectory(cli)
add_subdirectory(reports)
add_subdirectory(fuzz)
add_subdirectory(scripts)
if(LIONDANCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The layout's rule: each stage includes only base/ and the earlier stages' include/ folders;
# only tests/ and tools/ reach a stage's src/; include/ holds exactly what others use.
find_program(LIONDANCE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME layout.stages_include_only_contracts COMMAND ${LIONDANCE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
                                                           ${PROJECT_SOURCE_DIR})

# The reference images: the manifest and the folders agree.
add_subdirectory(reference)
