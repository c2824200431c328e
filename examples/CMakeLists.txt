# Custom shading examples: each renders the standard equation next to its shader.
foreach(example rim_light toon)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE softlight::softlight softlight_tools)
  target_include_directories(example_${example} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
