cmake_minimum_required(VERSION 3.20)
project(tracepick VERSION 0.1.0 LANGUAGES CXX)

# Operator-guided bin picking, built like Drake's systems framework.
# Layout and conventions: README.md ("Architecture").

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(TRACEPICK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRACEPICK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Sources include "tracepick/<folder>/<file>.h". In the build tree that prefix
# is a link to the source root; installed headers live under include/tracepick.
set(TRACEPICK_BUILD_INCLUDE_DIR "${CMAKE_BINARY_DIR}/include")
file(MAKE_DIRECTORY "${TRACEPICK_BUILD_INCLUDE_DIR}")
if(NOT EXISTS "${TRACEPICK_BUILD_INCLUDE_DIR}/tracepick")
  file(CREATE_LINK "${CMAKE_SOURCE_DIR}" "${TRACEPICK_BUILD_INCLUDE_DIR}/tracepick" SYMBOLIC)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

add_library(tracepick)
add_library(tracepick::tracepick ALIAS tracepick)
target_include_directories(tracepick PUBLIC
  $<BUILD_INTERFACE:${TRACEPICK_BUILD_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tracepick PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(tracepick PUBLIC cxx_std_17)

# Each layer adds its sources to the tracepick target.
add_subdirectory(common)
add_subdirectory(systems)
add_subdirectory(perception)
add_subdirectory(plants)
add_subdirectory(diagrams)

# Before the subdirectories, so examples can register their own smoke tests.
if(TRACEPICK_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(examples)
add_subdirectory(apps)

if(TRACEPICK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TRACEPICK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/Install.cmake)
