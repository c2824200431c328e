# tests for src/core
softlight_test(core_test unit math_test.cpp image_test.cpp thread_pool_test.cpp)
