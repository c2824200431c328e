cmake_minimum_required(VERSION 3.25)
project(softlight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOFTLIGHT_BUILD_TESTS "Build the test suite" ON)
option(SOFTLIGHT_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
if(SOFTLIGHT_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Threads REQUIRED)
find_package(PNG REQUIRED)

add_library(softlight STATIC)
add_library(softlight::softlight ALIAS softlight)
target_include_directories(softlight
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(softlight PUBLIC Threads::Threads PRIVATE PNG::PNG)
# The renderer's floating-point code never relies on errno from math functions; this
# lets sqrt vectorize.
target_compile_options(softlight PRIVATE -fno-math-errno)

add_subdirectory(src)
add_subdirectory(tools)

if(SOFTLIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(SOFTLIGHT_BUILD_BENCH "Build the benchmarks" ON)
if(SOFTLIGHT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installation and packaging (library, headers, pkg-config, CMake package).
include(cmake/packaging.cmake OPTIONAL)
