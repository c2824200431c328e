# Meshes, normal generation, procedural shapes.
softlight_layer(geometry mesh.cpp normals.cpp shapes.cpp)
