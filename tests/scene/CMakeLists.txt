softlight_test(scene_test unit shading_test.cpp global_illumination_test.cpp)
