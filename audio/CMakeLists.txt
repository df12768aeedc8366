# The drums: a motion -> the lion dance's percussion (score, synthesis) ->
# a WAV file. Linked only into the liondance program (and its tests and
# benchmark): libsndfile stays out of every other program.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
add_library(liondance_audio
  src/score.cpp
  src/synth.cpp
  src/wav.cpp)
add_library(liondance::audio ALIAS liondance_audio)
target_include_directories(liondance_audio PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(liondance_audio PUBLIC liondance::animator liondance::base
                                      PRIVATE PkgConfig::SNDFILE liondance_warnings)
