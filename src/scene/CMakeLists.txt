target_sources(softlight PRIVATE camera.cpp demo.cpp demo_textures.cpp demo_shadows.cpp demo_custom.cpp model_view.cpp render.cpp global_illumination.cpp shadows.cpp)
# The custom-shading demo uses the example shaders of examples/shaders.
target_include_directories(softlight PRIVATE ${PROJECT_SOURCE_DIR}/examples)
