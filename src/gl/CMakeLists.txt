# The OpenGL 1.x / GLU / OSMesa front end (libsoftlight-gl). The objects are built once
# and linked into libsoftlight-gl here and, by the packaging, into a library with
# Mesa's soname libOSMesa.so.8; both export only gl*, glu* and OSMesa* symbols.
softlight_layer(gl
  attrib.cpp
  dispatch.cpp
  evaluators.cpp
  flush.cpp
  get.cpp
  glu.cpp
  glu_mipmap.cpp
  glu_quadrics.cpp
  lists.cpp
  matrix.cpp
  osmesa.cpp
  state.cpp
  texture.cpp
  vertex.cpp)
# Internals are hidden; the GLAPI declarations of <GL/*.h> give the entry points
# default visibility.
set_target_properties(softlight_layer_gl PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# Linker flags for a shared library made of these objects: nothing of the static
# engine or of the C++ runtime is exported, only what exports.map names.
set(SOFTLIGHT_GL_EXPORT_MAP ${CMAKE_CURRENT_SOURCE_DIR}/exports.map CACHE INTERNAL "")
set(SOFTLIGHT_GL_LINK_OPTIONS
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map"
  "LINKER:--exclude-libs,ALL"
  "LINKER:--no-undefined"
  CACHE INTERNAL "")

add_library(softlight_gl SHARED $<TARGET_OBJECTS:softlight_layer_gl>)
add_library(softlight::gl ALIAS softlight_gl)
set_target_properties(softlight_gl PROPERTIES
  OUTPUT_NAME softlight-gl
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_include_directories(softlight_gl PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(softlight_gl PRIVATE softlight::softlight)
target_link_options(softlight_gl PRIVATE ${SOFTLIGHT_GL_LINK_OPTIONS})
