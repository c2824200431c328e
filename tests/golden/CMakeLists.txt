# softlight_golden: the golden-image comparison helper (golden.hpp) that image tests
# link; they include it as "golden/golden.hpp".
add_library(softlight_golden STATIC golden.cpp)
target_include_directories(softlight_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(softlight_golden PUBLIC softlight::softlight softlight_tools GTest::gtest)
# The same locations softlight_test() gives test binaries (tests/CMakeLists.txt).
target_compile_definitions(softlight_golden PRIVATE
  SOFTLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SOFTLIGHT_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")

# golden image tests below
softlight_test(golden_test golden image_test.cpp)
target_link_libraries(golden_test PRIVATE softlight_golden)
