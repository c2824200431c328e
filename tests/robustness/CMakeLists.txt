# Robustness tests (docs/robustness.md).
#   robustness_cli_test      the softlight command: hostile corpus, limits, signals,
#                            determinism of every demo scene, and every instruction set
#                            (SOFTLIGHT_ISA) giving the same images
#   robustness_api_test      geometry that breaks rasterizers through render(), exact
#                            coverage against the fixed-point edge functions, limits
#   robustness_gl_test       the same geometry through the GL API, viewport borders,
#                            display-list memory, read-back offsets
#   robustness_threads_test  concurrent render() calls and GL contexts (also run under
#                            ThreadSanitizer: label threads)
softlight_test(robustness_cli_test unit cli_robustness_test.cpp isa_agreement_test.cpp)
target_compile_definitions(robustness_cli_test PRIVATE SOFTLIGHT_CLI="$<TARGET_FILE:softlight_cli>")
add_dependencies(robustness_cli_test softlight_cli)

softlight_test(robustness_api_test unit geometry_test.cpp extreme_outputs_test.cpp limits_test.cpp
               ../io/allocation_tracker.cpp)

if(TARGET softlight_gl)
  softlight_test(robustness_gl_test gl gl_geometry_test.cpp)
  target_link_libraries(robustness_gl_test PRIVATE softlight::gl)
  softlight_test(robustness_threads_test threads threads_test.cpp)
  target_link_libraries(robustness_threads_test PRIVATE softlight::gl)
endif()
