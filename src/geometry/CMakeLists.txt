target_sources(softlight PRIVATE mesh.cpp normals.cpp shapes.cpp)
