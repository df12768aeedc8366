find_package(benchmark REQUIRED)
# Benchmarks report what they measure; they are not tests and ctest does not
# run them. One folder per stage.
foreach(stage planner animator offscreen audio)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
