# A project that uses an installed softlight through its CMake package only.
cmake_minimum_required(VERSION 3.25)
project(softlight_consumer LANGUAGES C CXX)

find_package(softlight 0.1 REQUIRED)
if(NOT TARGET softlight::gl OR NOT TARGET softlight::softlight)
  message(FATAL_ERROR
    "find_package(softlight) did not define softlight::gl and softlight::softlight")
endif()

add_executable(gl_consumer gl_consumer.c)
set_target_properties(gl_consumer PROPERTIES C_STANDARD 99)
target_link_libraries(gl_consumer PRIVATE softlight::gl m)

add_executable(cpp_consumer cpp_consumer.cpp)
set_target_properties(cpp_consumer PROPERTIES CXX_STANDARD 20)
target_link_libraries(cpp_consumer PRIVATE softlight::softlight)
