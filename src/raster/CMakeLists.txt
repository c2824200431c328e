target_sources(softlight PRIVATE pipeline.cpp)
