find_package(GTest REQUIRED)
include(GoogleTest)

# The environment of every test: an internal error in the GL front end aborts (it only
# prints a message in release builds otherwise), so no test can pass over a bug.
set(SOFTLIGHT_TEST_ENVIRONMENT "SOFTLIGHT_ABORT_ON_INTERNAL_ERROR=1" CACHE INTERNAL "")

# softlight_test(NAME LABEL source...): one GoogleTest binary, registered with CTest
# test by test and labelled (unit, golden, gl, mesa, fuzz).
function(softlight_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE softlight::softlight softlight_tools GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    SOFTLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOFTLIGHT_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${label} ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")
endfunction()

add_subdirectory(core)
add_subdirectory(lighting)
add_subdirectory(geometry)
add_subdirectory(raster)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(golden)
add_subdirectory(cli)
add_subdirectory(tools)
add_subdirectory(architecture)
# The GL front end's tests: conformance, and the comparison with Mesa (which needs
# libosmesa6-dev). On by default; CI runs them.
option(SOFTLIGHT_GL_TESTS "Build the GL conformance and Mesa comparison tests" ON)
if(SOFTLIGHT_GL_TESTS)
  add_subdirectory(gl)
  add_subdirectory(mesa)
endif()
add_subdirectory(effects)
# Robustness (docs/robustness.md): hostile files through the command, geometry that
# breaks rasterizers, limits, interrupted renders, determinism and concurrency; and the
# fuzz targets, whose seeds and regression inputs ctest replays.
add_subdirectory(robustness)
add_subdirectory(fuzz)
