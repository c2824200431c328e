target_sources(softlight PRIVATE camera.cpp demo.cpp demo_textures.cpp demo_shadows.cpp model_view.cpp render.cpp global_illumination.cpp shadows.cpp)
