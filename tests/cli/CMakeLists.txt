softlight_test(cli_test unit cli_test.cpp)
target_compile_definitions(cli_test PRIVATE SOFTLIGHT_CLI="$<TARGET_FILE:softlight_cli>")
add_dependencies(cli_test softlight_cli)
