# liondance-compare: the helper behind `liondance compare` (cmd_compare.cpp
# execs it). A program of its own so that only it links OpenImageIO, which
# brings ~260 shared libraries and half a second of start-up; the main
# program stays lean (tests/cli/check_links.sh). It is built beside the main
# program (the same folder, where cli/cmd_compare.cpp looks for it) and
# installed beside it.
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4, which is not
# installed; CMake refuses to generate with a missing include directory.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${oiio_target})
    foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
      get_target_property(dirs ${oiio_target} ${prop})
      if(dirs)
        list(FILTER dirs EXCLUDE REGEX "opencv4")
        set_target_properties(${oiio_target} PROPERTIES ${prop} "${dirs}")
      endif()
    endforeach()
  endif()
endforeach()

add_executable(liondance-compare main.cpp frame_pairs.cpp verdict.cpp image_compare.cpp report.cpp html_report.cpp)
target_link_libraries(liondance-compare PRIVATE liondance::base OpenImageIO::OpenImageIO CLI11::CLI11
                                                liondance_warnings)
set_target_properties(liondance-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:liondance>)
# Building the program builds its helper, so `liondance compare` works in every build tree.
add_dependencies(liondance liondance-compare)
install(TARGETS liondance-compare RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
