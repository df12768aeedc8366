cmake_minimum_required(VERSION 3.25)
project(liondance VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIONDANCE_WERROR "Treat compiler warnings as errors" ON)
option(LIONDANCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIONDANCE_BUILD_TESTS "Build the tests" ON)
option(LIONDANCE_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(LIONDANCE_FUZZ "Build the readers' libFuzzer targets (tests/fuzz) with ASan + UBSan; clang only" OFF)

# Warnings for the project's own code only: imported targets' headers are SYSTEM.
add_library(liondance_warnings INTERFACE)
target_compile_options(liondance_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                    -Wno-sign-conversion $<$<BOOL:${LIONDANCE_WERROR}>:-Werror>)
if(LIONDANCE_SANITIZE)
  # GCC's `undefined` leaves out float-cast-overflow (clang's, in the fuzz
  # build, has it): named here so that ctest's replay of the fuzz
  # regressions catches a double cast to an integer it cannot hold.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(LIONDANCE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LIONDANCE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Coverage for libFuzzer everywhere; the targets link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
add_subdirectory(base)
add_subdirectory(farm)
add_subdirectory(planner)
add_subdirectory(animator)
add_subdirectory(offscreen)
# The drums (liondance audio): after the stages, linked only into the program.
add_subdirectory(audio)
add_subdirectory(cli)
# liondance-compare, the helper behind `liondance compare`: after cli, beside whose program it is built.
add_subdirectory(compare)

if(LIONDANCE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(LIONDANCE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
