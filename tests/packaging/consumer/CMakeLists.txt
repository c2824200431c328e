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

# Neither C++ program sets a language standard: softlight::softlight asks for the one
# its headers need.
add_executable(cpp_consumer cpp_consumer.cpp)
target_link_libraries(cpp_consumer PRIVATE softlight::softlight)

# The README's C++ example, verbatim (install_test.cmake copies it out of README.md).
if(NOT README_EXAMPLE)
  message(FATAL_ERROR "README_EXAMPLE (the README's C++ example as a file) is not set")
endif()
add_executable(readme_example ${README_EXAMPLE})
target_link_libraries(readme_example PRIVATE softlight::softlight)
