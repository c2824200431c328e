softlight_test(scene_test unit shading_test.cpp)
