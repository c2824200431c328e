# The command's own helpers, a library over the public API (no engine internals): the
# demo scenes, contact sheets and their bitmap font, --vary, the scene that frames a
# mesh file, and the flags that override a scene's settings. Included as "tools/...".
set(view ${PROJECT_BINARY_DIR}/layers/tools)
file(MAKE_DIRECTORY ${view})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${view}/tools SYMBOLIC)
add_library(softlight_tools STATIC
  demo.cpp demo_builder.cpp demo_custom.cpp demo_shadows.cpp demo_textures.cpp
  model_scene.cpp render_overrides.cpp scene_vary.cpp sheet.cpp text.cpp)
target_include_directories(softlight_tools PUBLIC $<BUILD_INTERFACE:${view}>)
# The custom-shading demo shows the example shaders (examples/shaders).
target_link_libraries(softlight_tools PUBLIC softlight::softlight
  PRIVATE softlight_example_shaders nlohmann_json::nlohmann_json)

find_package(CLI11 REQUIRED)
add_executable(softlight_cli main.cpp)
set_target_properties(softlight_cli PROPERTIES OUTPUT_NAME softlight)
target_compile_definitions(softlight_cli PRIVATE SOFTLIGHT_VERSION="${PROJECT_VERSION}")
target_link_libraries(softlight_cli PRIVATE softlight_tools CLI11::CLI11)
