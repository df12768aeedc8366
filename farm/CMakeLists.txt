# The farm side of the pipeline, under the stages and above base, knowing
# none of the stages: which frames a run draws (the frame-spec grammar,
# shards from Slurm or Kubernetes), resuming a run (skip-existing), its
# progress report, and the batch driver (variants files, their shards,
# per-variant result records). The stages' work is the caller's. Links base.
add_library(liondance_farm src/frame_spec.cpp src/progress.cpp src/resume.cpp src/batch.cpp)
add_library(liondance::farm ALIAS liondance_farm)
target_include_directories(liondance_farm PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(liondance_farm PUBLIC liondance_base PRIVATE liondance_warnings)
