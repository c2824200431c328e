target_sources(softlight PRIVATE camera.cpp demo.cpp render.cpp)
