# Tests for src/io. png_test builds its palette, grey and 16-bit inputs with libpng
# itself, so it links PNG::PNG directly.
softlight_test(io_test unit png_test.cpp golden_harness_test.cpp allocation_tracker.cpp)
target_link_libraries(io_test PRIVATE softlight_golden PNG::PNG)
