# Tests for src/io. png_test builds its palette, grey and 16-bit inputs with libpng
# itself, so it links PNG::PNG directly.
softlight_test(io_test unit png_test.cpp golden_harness_test.cpp allocation_tracker.cpp)
target_link_libraries(io_test PRIVATE softlight_golden PNG::PNG)
# The scene file format: parse_scene on inline JSON, load_scene_file on tests/data/scenes.
softlight_test(scene_file_test unit scene_file_test.cpp scene_file_lights_test.cpp)
# Scene files with mesh objects, loaded through load_model.
softlight_test(scene_mesh_test unit scene_mesh_test.cpp)
# Mesh import on tests/data/meshes and generated hostile inputs; the allocation tracker
# shows oversized counts are refused before allocating, and nlohmann_json edits glTF
# test inputs.
softlight_test(mesh_import_test unit mesh_import_test.cpp allocation_tracker.cpp)
target_link_libraries(mesh_import_test PRIVATE nlohmann_json::nlohmann_json)
# Texture maps from scene and MTL files.
softlight_test(scene_textures_test unit scene_textures_test.cpp)
# Light shadows in scene files.
softlight_test(scene_shadows_test unit scene_shadows_test.cpp)
