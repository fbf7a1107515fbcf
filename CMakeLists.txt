cmake_minimum_required(VERSION 3.22)
project(spanbench VERSION 0.1.0 LANGUAGES C CXX)

# A default build type only when the user gave none.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPANBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
# The sanitizer build (CMakePresets.json "asan") builds only the rooms cheap to build and free of
# PCL/OpenCV/GL: localizer/common, worlds, sim, the prior map's reader and their in-process tests
# (no CLI).
option(SPANBENCH_CHEAP_ROOMS_ONLY "Build only common, worlds, sim and their in-process tests" OFF)
# The fuzz build (CMakePresets.json "fuzz", clang): the cheap rooms' libraries and the libFuzzer
# targets of the config and data readers (tests/fuzz), no GoogleTest suite.
option(SPANBENCH_FUZZ "Build only the readers' libFuzzer targets (needs clang)" OFF)
if(SPANBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPANBENCH_FUZZ needs clang (libFuzzer): use the \"fuzz\" preset")
  endif()
  set(SPANBENCH_CHEAP_ROOMS_ONLY ON)
  set(SPANBENCH_BUILD_TESTS OFF)
endif()

set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SpanbenchTarget)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)

add_subdirectory(localizer/common)  # spanbench_common: helpers of every room
add_subdirectory(localizer)  # cheap rooms only: just spanbench_map_io (map.yaml, towers.pcd)
add_subdirectory(worlds)
add_subdirectory(sim)
if(NOT SPANBENCH_CHEAP_ROOMS_ONLY)
  add_subdirectory(tools)
elseif(SPANBENCH_FUZZ)
  add_subdirectory(tools/loop)  # cheap part only: what spanbench merge reads (fuzz_merge)
endif()

if(SPANBENCH_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(SPANBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
