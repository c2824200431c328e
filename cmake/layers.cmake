# The engine's layers (DESIGN.md, "Layers and data flow"; docs/architecture.md), each an
# OBJECT library (softlight_layer_NAME) that may include its own headers and those of the layers above it in
# this order, and nothing else:
#
#   core <- lighting <- geometry <- raster <- effects <- scene <- io <- gl
#
# A layer compiles against a view of the source tree made for it in the build folder,
# <build>/layers/NAME, which holds links to its own folder (src/NAME, included as
# "NAME/...") and to the public headers it owns (include/softlight/..., include/GL/...).
# Each layer links the one above it PUBLIC, so it sees every view above its own; a
# header of a layer below it is simply not there, and including one fails to compile.
# The static library softlight (the C++ API) is made of every layer's objects; tests
# and tools see the whole public include/ folder.

set(SOFTLIGHT_LAYERS core lighting geometry raster effects scene io gl)
set(SOFTLIGHT_LAYER_VIEWS ${PROJECT_BINARY_DIR}/layers)
# Views are made anew at every configure, so a header that moves between layers never
# stays visible where it was.
file(REMOVE_RECURSE ${SOFTLIGHT_LAYER_VIEWS})

# Every public header belongs to exactly one layer.
set(SOFTLIGHT_HEADERS_core softlight/error.hpp softlight/image.hpp softlight/math.hpp)
set(SOFTLIGHT_HEADERS_lighting softlight/light.hpp softlight/material.hpp softlight/shader.hpp
  softlight/shading.hpp)
set(SOFTLIGHT_HEADERS_geometry softlight/mesh.hpp)
set(SOFTLIGHT_HEADERS_raster softlight/raster.hpp softlight/sampler.hpp)
set(SOFTLIGHT_HEADERS_effects softlight/antialiasing.hpp softlight/ssao.hpp softlight/texture.hpp)
set(SOFTLIGHT_HEADERS_scene softlight/camera.hpp softlight/global_illumination.hpp softlight/render.hpp
  softlight/scene.hpp)
set(SOFTLIGHT_HEADERS_io softlight/mesh_io.hpp softlight/names.hpp softlight/png.hpp softlight/scene_file.hpp
  softlight/texture_file.hpp)
set(SOFTLIGHT_HEADERS_gl GL/gl.h GL/glu.h GL/osmesa.h)

file(GLOB softlight_public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/softlight/* ${PROJECT_SOURCE_DIR}/include/GL/*)
set(softlight_owned_headers)
foreach(layer IN LISTS SOFTLIGHT_LAYERS)
  list(APPEND softlight_owned_headers ${SOFTLIGHT_HEADERS_${layer}})
endforeach()
foreach(header IN LISTS softlight_public_headers)
  list(FIND softlight_owned_headers ${header} index)
  if(index EQUAL -1)
    message(FATAL_ERROR "include/${header} belongs to no layer: add it to a SOFTLIGHT_HEADERS_ list "
      "in cmake/layers.cmake")
  endif()
endforeach()

# softlight_layer(NAME SOURCES...): the layer's object library softlight_layer_NAME, linked to
# the layer above it (the previous one in SOFTLIGHT_LAYERS).
function(softlight_layer name)
  set(view ${SOFTLIGHT_LAYER_VIEWS}/${name})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${name} ${view}/${name} SYMBOLIC)
  foreach(header IN LISTS SOFTLIGHT_HEADERS_${name})
    get_filename_component(folder ${view}/${header} DIRECTORY)
    file(MAKE_DIRECTORY ${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/${header} ${view}/${header} SYMBOLIC)
  endforeach()
  add_library(softlight_layer_${name} OBJECT ${ARGN})
  target_include_directories(softlight_layer_${name} PUBLIC $<BUILD_INTERFACE:${view}>)
  # The renderer's floating-point code never reads errno from math functions nor
  # enables floating-point traps; saying so lets loops with sqrt, division and selects
  # vectorize.
  target_compile_options(softlight_layer_${name} PRIVATE -fno-math-errno -fno-trapping-math)
  list(FIND SOFTLIGHT_LAYERS ${name} index)
  if(index GREATER 0)
    math(EXPR above "${index} - 1")
    list(GET SOFTLIGHT_LAYERS ${above} above_layer)
    target_link_libraries(softlight_layer_${name} PUBLIC softlight_layer_${above_layer})
  endif()
  if(NOT name STREQUAL "gl")
    set_property(GLOBAL APPEND PROPERTY SOFTLIGHT_ENGINE_OBJECT_LIBRARIES softlight_layer_${name})
  endif()
endfunction()
