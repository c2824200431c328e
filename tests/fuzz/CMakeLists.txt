# Fuzz targets (docs/robustness.md). Each folder holds one target's source, its seed
# inputs (seeds/) and a libFuzzer dictionary (<target>.dict); crashes that were found
# and fixed are kept under tests/data/regress/<target>/.
#
# With SOFTLIGHT_FUZZ (clang) each target links libFuzzer: build/tests/fuzz/fuzz_<t>,
# driven by scripts/fuzz.sh. Without it each target links replay_main.cpp instead and
# ctest replays its seeds and regression inputs (label fuzz), so every build, the
# sanitizer builds included, runs every input that ever crashed.

# Every GL, GLU and OSMesa enum value of the project's headers, for the GL program
# interpreter's argument table.
set(gl_enum_values "")
foreach(header gl.h glu.h osmesa.h)
  file(STRINGS ${PROJECT_SOURCE_DIR}/include/GL/${header} defines
    REGEX "^#define (GL|GLU|OSMESA)_[A-Za-z0-9_]+[ \t]+0x[0-9A-Fa-f]+")
  foreach(line IN LISTS defines)
    string(REGEX REPLACE "^#define [A-Za-z0-9_]+[ \t]+(0x[0-9A-Fa-f]+).*" "\\1" value "${line}")
    string(APPEND gl_enum_values "${value}u,\n")
  endforeach()
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gl_enums.inc CONTENT "${gl_enum_values}")

set(softlight_fuzz_targets obj ply stl gltf off scene png gl)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/softlight/texture.hpp)
  list(APPEND softlight_fuzz_targets texture)
endif()
set(SOFTLIGHT_FUZZ_TARGETS ${softlight_fuzz_targets} CACHE INTERNAL "")

set(fuzz_target_files)
foreach(t IN LISTS softlight_fuzz_targets)
  set(exe fuzz_${t})
  if(SOFTLIGHT_FUZZ)
    add_executable(${exe} ${t}/fuzz_${t}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    target_compile_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} ${t}/fuzz_${t}.cpp replay_main.cpp)
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR}/src)
  if(t STREQUAL "gl")
    target_link_libraries(${exe} PRIVATE softlight_gl)
  else()
    target_link_libraries(${exe} PRIVATE softlight::softlight softlight_tools)
  endif()
  list(APPEND fuzz_target_files ${exe})
  if(NOT SOFTLIGHT_FUZZ)
    add_test(NAME fuzz.replay.${t}
      COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/${t}/seeds ${PROJECT_SOURCE_DIR}/tests/data/regress/${t})
    set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS fuzz TIMEOUT 300
      ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")
  endif()
endforeach()
add_custom_target(fuzz_targets DEPENDS ${fuzz_target_files})
