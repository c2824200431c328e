# softlight_compare: softlight's GL library against Mesa's llvmpipe (OSMesa), both
# loaded at run time with dlopen, plus the C++ API (docs/performance.md). Neither GL
# library is linked: the program reaches them through dlsym only, so their gl* symbols
# never meet. softlight's library is found at the path compiled in below (the build
# tree) or given with --softlight; Mesa's by its soname, libOSMesa.so.8.

# The scenes S1-S8 on their own, so other benchmarks can draw exactly the same content.
add_library(softlight_bench_scenes STATIC scenes.cpp)
target_include_directories(softlight_bench_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(softlight_bench_scenes PUBLIC softlight::softlight)

add_executable(softlight_compare
  main.cpp
  gl_api.cpp
  gl_scene.cpp
  api_scene.cpp)
target_link_libraries(softlight_compare PRIVATE softlight_bench_scenes softlight::softlight ${CMAKE_DL_LIBS})
target_compile_definitions(softlight_compare PRIVATE
  COMPARE_DEFAULT_SOFTLIGHT_GL="$<TARGET_FILE:softlight_gl>")
# Built together so the default path above exists; not a link dependency.
add_dependencies(softlight_compare softlight_gl)
