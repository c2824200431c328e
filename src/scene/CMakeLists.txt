target_sources(softlight PRIVATE camera.cpp demo.cpp demo_textures.cpp model_view.cpp render.cpp)
