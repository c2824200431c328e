softlight_test(scene_test unit shading_test.cpp global_illumination_test.cpp renderer_test.cpp)
# Custom shading hooks and the examples in examples/.
softlight_test(custom_shader_test unit custom_shader_test.cpp)
target_link_libraries(custom_shader_test PRIVATE softlight_example_shaders)
target_compile_definitions(custom_shader_test PRIVATE EXAMPLE_RIM_LIGHT="$<TARGET_FILE:example_rim_light>"
                                                      EXAMPLE_TOON="$<TARGET_FILE:example_toon>")
add_dependencies(custom_shader_test example_rim_light example_toon)
