# Benchmarks (Google Benchmark). They print figures; nothing here asserts a time.
find_package(benchmark REQUIRED)
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE softlight_tools benchmark::benchmark)
add_subdirectory(compare)
