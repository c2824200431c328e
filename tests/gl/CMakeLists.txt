# GL conformance tests: every entry point's values, state queries, errors and that a
# failing call changes nothing; rendering through OSMesa buffers. c_usage.c is
# compiled as C to prove the headers work from C.
softlight_test(gl_test gl
  attrib_test.cpp
  evaluators_test.cpp
  c_usage.c
  conformance_test.cpp
  glu_test.cpp
  lists_test.cpp
  osmesa_test.cpp
  polygon_offset_test.cpp
  render_test.cpp
  retained_lists_test.cpp
  texture_1d_copy_test.cpp
  texture_test.cpp
  vertex_specification_test.cpp)
target_link_libraries(gl_test PRIVATE softlight::gl)

# What an entry point reports when an allocation inside it fails or an internal error
# escapes it; replaces operator new, so it is a binary of its own.
softlight_test(gl_errors_test gl errors_test.cpp allocation_fault.cpp)
target_link_libraries(gl_errors_test PRIVATE softlight::gl)

# Internals of the GL front end that no entry point shows, linked from its objects.
softlight_test(gl_internal_test gl retained_merge_test.cpp)
target_sources(gl_internal_test PRIVATE $<TARGET_OBJECTS:softlight_layer_gl>)

# A SOFTLIGHT_ISA the CPU cannot run (docs/performance.md) makes contexts fail, with
# the reason on standard error: once checked by the exit status, once by the message.
add_executable(gl_isa_refused isa_refused.c)
target_link_libraries(gl_isa_refused PRIVATE softlight::gl)
add_test(NAME gl.isa_refused.no_context COMMAND gl_isa_refused)
add_test(NAME gl.isa_refused.says_why COMMAND gl_isa_refused)
set_tests_properties(gl.isa_refused.no_context gl.isa_refused.says_why PROPERTIES
  LABELS gl ENVIRONMENT "SOFTLIGHT_ISA=sse9")
set_tests_properties(gl.isa_refused.says_why PROPERTIES
  PASS_REGULAR_EXPRESSION "softlight-gl: [^\n]*SOFTLIGHT_ISA")
