# Custom shading examples: each renders the standard equation next to its shader. The
# shaders themselves (shaders/*.hpp, header-only, over the public SurfaceShader hook)
# are a library of their own, which the command's custom-shading demo shows too.
add_library(softlight_example_shaders INTERFACE)
target_include_directories(softlight_example_shaders INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(softlight_example_shaders INTERFACE softlight::softlight)

foreach(example rim_light toon)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE softlight_example_shaders softlight_tools)
endforeach()
