# Files: PNG (libpng), the scene file (nlohmann_json, whose SAX interface lets
# scene_json record the line and column of every value; scene_reader reads typed values
# with their positions, scene_file_*.cpp one part of the schema each, scene_names the
# names of the setting enums), mesh files (OBJ/MTL, PLY, STL and OFF readers of our own
# and a glTF reader over nlohmann_json; docs/mesh-formats.md says why neither Assimp
# nor tinyobjloader), and texture files: texture_file.cpp (format checks, the cache),
# jpeg_decode.cpp (JPEG through Debian's libjpeg-turbo) and stb_image_decode.cpp (BMP
# through the stb_image header of Debian's libstb-dev, compiled here with our limits;
# docs/textures.md says why it is not linked from libstb.so and why it no longer reads
# JPEG).
find_path(SOFTLIGHT_STB_INCLUDE_DIR NAMES stb/stb_image.h
  DOC "folder holding stb/stb_image.h (Debian: libstb-dev)" REQUIRED)
softlight_layer(io png.cpp
  scene_file.cpp scene_json.cpp scene_names.cpp scene_reader.cpp scene_file_options.cpp
  scene_file_camera.cpp scene_file_lights.cpp scene_file_materials.cpp scene_file_shapes.cpp
  scene_file_objects.cpp scene_file_transform.cpp
  mesh_import.cpp mesh_common.cpp obj_reader.cpp ply_reader.cpp stl_reader.cpp off_reader.cpp gltf_reader.cpp
  texture_file.cpp jpeg_decode.cpp stb_image_decode.cpp)
target_link_libraries(softlight_layer_io PRIVATE nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG)
target_include_directories(softlight_layer_io PRIVATE ${SOFTLIGHT_STB_INCLUDE_DIR})
