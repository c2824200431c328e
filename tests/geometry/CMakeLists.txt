# tests for src/geometry
softlight_test(geometry_test unit mesh_test.cpp normals_test.cpp shapes_test.cpp)
