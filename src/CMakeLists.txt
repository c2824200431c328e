# Each folder is a layer (cmake/layers.cmake, docs/architecture.md), built in this order.
foreach(layer core lighting geometry raster effects scene io)
  add_subdirectory(${layer})
endforeach()

# The C++ library: every engine layer's objects in one static archive, with the public
# headers of include/ and C++20 as usage requirements (softlight/shader.hpp uses
# std::span).
get_property(engine_objects GLOBAL PROPERTY SOFTLIGHT_ENGINE_OBJECT_LIBRARIES)
add_library(softlight STATIC)
add_library(softlight::softlight ALIAS softlight)
foreach(objects IN LISTS engine_objects)
  target_sources(softlight PRIVATE $<TARGET_OBJECTS:${objects}>)
endforeach()
target_include_directories(softlight PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_features(softlight PUBLIC cxx_std_20)
target_link_libraries(softlight PUBLIC Threads::Threads PRIVATE PNG::PNG JPEG::JPEG)

add_subdirectory(gl)
