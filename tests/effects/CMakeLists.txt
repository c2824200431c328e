# Tests for src/effects. The allocation tracker (shared with tests/io) shows that
# oversized texture headers are refused before pixel memory is allocated.
softlight_test(effects_test unit texture_test.cpp texturing_test.cpp ../io/allocation_tracker.cpp)
