# The layers are enforced by the build (cmake/layers.cmake): code of a layer that
# includes a header of a layer below it, internal or public, does not compile, and the
# command's helpers see only the public API. Each case is a one-line source built, on
# demand, against the view of one layer; the test builds it and expects the compiler
# to say that the header does not exist. Allowed includes are built the same way and
# must compile, so a refusal is the layer's and not a broken setup.
set(architecture_refused
  "core|softlight/light.hpp"
  "lighting|raster/frame.hpp"
  "geometry|raster/pipeline.hpp"
  "raster|softlight/texture.hpp"
  "raster|effects/ssao.hpp"
  "effects|scene/shadow_maps.hpp"
  "effects|softlight/texture_file.hpp"
  "scene|io/scene_json.hpp"
  "io|gl/context.hpp"
  "tools|raster/frame.hpp")
set(architecture_allowed
  "raster|lighting/lighting.hpp"
  "raster|softlight/sampler.hpp"
  "gl|raster/pipeline.hpp"
  "tools|softlight/scene.hpp")

function(architecture_case kind entry)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 layer)
  list(GET parts 1 header)
  string(MAKE_C_IDENTIFIER "${layer}_includes_${header}" id)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${id}.cpp)
  file(WRITE ${source} "#include \"${header}\"\n")
  add_library(architecture_${id} OBJECT EXCLUDE_FROM_ALL ${source})
  if(layer STREQUAL "tools")
    target_link_libraries(architecture_${id} PRIVATE softlight_tools)
  else()
    target_link_libraries(architecture_${id} PRIVATE softlight_layer_${layer})
  endif()
  set(test_name architecture.${kind}.${layer}_includes_${header})
  add_test(NAME ${test_name}
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target architecture_${id})
  # Builds in the one build tree take turns.
  set_tests_properties(${test_name} PROPERTIES LABELS unit RESOURCE_LOCK build_tree TIMEOUT 120)
  if(kind STREQUAL "refused")
    # The compiler's words for a header it cannot find: GCC's, then clang's (the
    # sanitizer builds use clang).
    string(REPLACE "." "\\." pattern "${header}")
    set_tests_properties(${test_name} PROPERTIES
      PASS_REGULAR_EXPRESSION "${pattern}: No such file or directory;'${pattern}' file not found")
  endif()
endfunction()

foreach(entry IN LISTS architecture_refused)
  architecture_case(refused "${entry}")
endforeach()
foreach(entry IN LISTS architecture_allowed)
  architecture_case(allowed "${entry}")
endforeach()

add_test(NAME architecture.no_relative_includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/no_relative_includes.cmake)
set_tests_properties(architecture.no_relative_includes PROPERTIES LABELS unit)
