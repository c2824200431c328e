target_sources(softlight PRIVATE png.cpp)
