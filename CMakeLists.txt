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
find_package(JPEG REQUIRED)
# Scene files and glTF (io), --vary (tools) and tests: one version for all.
find_package(nlohmann_json 3.11 REQUIRED)

include(cmake/layers.cmake)
include(cmake/isa.cmake)
add_subdirectory(src)
add_subdirectory(tools)
add_subdirectory(examples)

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

# Sanitizer and fuzzing builds (scripts/sanitize.sh, scripts/fuzz.sh, docs/robustness.md).
# They apply to every target of the project, so this block walks the finished directory
# tree rather than relying on add_compile_options, which only reaches targets created
# after it.
set(SOFTLIGHT_SANITIZE "" CACHE STRING
  "Sanitizers for every target: address,undefined | thread | empty for none")
option(SOFTLIGHT_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

function(softlight_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    softlight_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

set(softlight_instrument_compile "")
set(softlight_instrument_link "")
if(SOFTLIGHT_SANITIZE)
  if(NOT SOFTLIGHT_SANITIZE MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
    message(FATAL_ERROR "SOFTLIGHT_SANITIZE must be address,undefined, thread or empty "
      "(got '${SOFTLIGHT_SANITIZE}')")
  endif()
  # No recovery: the first report fails the test that triggered it. Frame pointers
  # keep the reports' stacks complete.
  list(APPEND softlight_instrument_compile -fsanitize=${SOFTLIGHT_SANITIZE}
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # C programs (the GL tests' and the Mesa comparison's) load the C++ GL library, whose
  # checks need the C++ parts of the runtimes too.
  list(APPEND softlight_instrument_link -fsanitize=${SOFTLIGHT_SANITIZE}
    $<$<LINK_LANGUAGE:C>:-fsanitize-link-c++-runtime> $<$<LINK_LANGUAGE:C>:-lstdc++>)
endif()
if(SOFTLIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOFTLIGHT_FUZZ needs clang (libFuzzer); configure with "
      "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # Coverage feedback for everything; only the fuzz targets link libFuzzer's main.
  list(APPEND softlight_instrument_compile -fsanitize=fuzzer-no-link)
endif()
if(softlight_instrument_compile)
  softlight_collect_targets(${PROJECT_SOURCE_DIR} softlight_all_targets)
  foreach(target IN LISTS softlight_all_targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      target_compile_options(${target} PRIVATE ${softlight_instrument_compile})
    endif()
    if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY)$")
      target_link_options(${target} PRIVATE ${softlight_instrument_link})
    endif()
    if(type MATCHES "^(SHARED_LIBRARY|MODULE_LIBRARY)$")
      # The sanitizer runtimes live in the executable that loads the library, so the
      # library's references to them stay undefined at its own link (this overrides
      # the GL libraries' --no-undefined).
      target_link_options(${target} PRIVATE LINKER:-z,undefs)
    endif()
  endforeach()
endif()
