find_package(CLI11 REQUIRED)
add_executable(softlight_cli main.cpp)
set_target_properties(softlight_cli PROPERTIES OUTPUT_NAME softlight)
target_link_libraries(softlight_cli PRIVATE softlight::softlight CLI11::CLI11)
