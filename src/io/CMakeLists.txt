target_sources(softlight PRIVATE png.cpp)
# mesh import (mesh_import.cpp and friends) and the scene file parser (scene_file.cpp)
# add their sources below.
find_package(nlohmann_json 3 REQUIRED)
target_sources(softlight PRIVATE scene_vary.cpp)
target_link_libraries(softlight PRIVATE nlohmann_json::nlohmann_json)
# The scene file reader; nlohmann_json parses (its SAX interface lets io/scene_json
# record the line and column of every value).
find_package(nlohmann_json 3.11 REQUIRED)
target_sources(softlight PRIVATE scene_file.cpp scene_json.cpp scene_names.cpp scene_reader.cpp
  scene_file_options.cpp scene_file_camera.cpp scene_file_lights.cpp scene_file_materials.cpp
  scene_file_shapes.cpp scene_file_objects.cpp scene_file_transform.cpp)
target_link_libraries(softlight PRIVATE nlohmann_json::nlohmann_json)
# Mesh import: OBJ/MTL, PLY, STL and OFF readers of our own, and a glTF reader over
# nlohmann_json (docs/mesh-formats.md says why neither Assimp nor tinyobjloader).
find_package(nlohmann_json 3 REQUIRED)
target_sources(softlight PRIVATE mesh_import.cpp mesh_common.cpp obj_reader.cpp ply_reader.cpp
  stl_reader.cpp off_reader.cpp gltf_reader.cpp)
target_link_libraries(softlight PRIVATE nlohmann_json::nlohmann_json)
