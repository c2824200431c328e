# Mesa comparison tests: every program in programs/ is built twice, against Mesa's
# libOSMesa and libGLU with the system headers, and against libsoftlight-gl with the
# project's own headers, and mesa_compare runs both in separate processes and compares
# the images (see mesa_compare.cpp for the criterion, docs/mesa-comparison.md for the
# figures). Mesa is the reference: it is never linked into softlight.
option(SOFTLIGHT_MESA_TESTS
  "Compare GL programs rendered by Mesa and by softlight (needs libosmesa6-dev, libglu1-mesa-dev)"
  ON)
if(NOT SOFTLIGHT_MESA_TESTS)
  message(STATUS "Mesa comparison tests disabled (SOFTLIGHT_MESA_TESTS=OFF)")
  return()
endif()

# The project's own include/GL/osmesa.h must never stand in for Mesa's: search the
# system, and refuse a result inside the source tree.
find_path(SOFTLIGHT_MESA_INCLUDE_DIR GL/osmesa.h NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH
  DOC "Directory holding Mesa's GL/osmesa.h")
find_library(SOFTLIGHT_MESA_OSMESA_LIBRARY NAMES OSMesa DOC "Mesa's libOSMesa")
find_library(SOFTLIGHT_MESA_GLU_LIBRARY NAMES GLU DOC "Mesa's libGLU")
if(NOT EXISTS "${SOFTLIGHT_MESA_INCLUDE_DIR}/GL/osmesa.h"
   OR NOT EXISTS "${SOFTLIGHT_MESA_OSMESA_LIBRARY}"
   OR NOT EXISTS "${SOFTLIGHT_MESA_GLU_LIBRARY}")
  message(FATAL_ERROR
    "The Mesa comparison tests need Mesa's libOSMesa and libGLU with their headers "
    "(found: GL/osmesa.h in '${SOFTLIGHT_MESA_INCLUDE_DIR}', "
    "libOSMesa '${SOFTLIGHT_MESA_OSMESA_LIBRARY}', libGLU '${SOFTLIGHT_MESA_GLU_LIBRARY}'). "
    "Install them with: apt-get install libosmesa6-dev libglu1-mesa-dev "
    "(scripts/setup.sh does), or configure with -DSOFTLIGHT_MESA_TESTS=OFF to build "
    "without these tests.")
endif()
cmake_path(IS_PREFIX PROJECT_SOURCE_DIR "${SOFTLIGHT_MESA_INCLUDE_DIR}" header_in_tree)
if(header_in_tree)
  message(FATAL_ERROR "GL/osmesa.h was found in the source tree "
    "(${SOFTLIGHT_MESA_INCLUDE_DIR}); set SOFTLIGHT_MESA_INCLUDE_DIR to Mesa's include directory")
endif()

# Mesa's renderer for the reference images: the software rasterizer, always, whatever
# GPU a machine has. llvmpipe is what users of OSMesa get by default and what they would
# compare with; its output does not depend on its thread count (checked in
# docs/mesa-comparison.md).
set(SOFTLIGHT_MESA_ENV LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
  CACHE STRING "Environment (VAR=VALUE list) of the Mesa process in the comparison tests")

set(mesa_programs
  sphere_lit
  evaluators
  light_directional
  light_point
  light_spot
  local_viewer
  two_sided
  color_material_ambient_diffuse
  color_material_diffuse_specular
  separate_specular
  flat_polygons
  flat_quads
  flat_strips_fans
  smooth_primitives
  display_lists
  vertex_arrays
  normalize_scale
  scale_unnormalized
  lights8
  ortho_frustum
  depth_overlap
  unlit_colors
  points_lines
  texture_checker_nearest
  texture_sphere_mipmap
  texture_decal_matrix
  polygon_offset
  rect_interleaved_edges
  push_attrib
  texture_1d_strip
  glu_build_mipmaps_npot
  glu_pick_matrix
  copy_tex_image
  quadrics_textured
)

add_executable(mesa_compare mesa_compare.cpp)
target_link_libraries(mesa_compare PRIVATE softlight::softlight)

function(mesa_program_target target source)
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
  # A call the headers do not declare is an error, not an implicit int function that
  # links against whatever symbol happens to exist.
  target_compile_options(${target} PRIVATE -Werror=implicit-function-declaration)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/programs)
endfunction()

set(mesa_output_dir ${PROJECT_BINARY_DIR}/test-output/mesa)
foreach(program IN LISTS mesa_programs)
  set(source programs/${program}.c)

  mesa_program_target(mesa_${program}_with_mesa ${source})
  target_include_directories(mesa_${program}_with_mesa PRIVATE ${SOFTLIGHT_MESA_INCLUDE_DIR})
  target_link_libraries(mesa_${program}_with_mesa PRIVATE
    ${SOFTLIGHT_MESA_GLU_LIBRARY} ${SOFTLIGHT_MESA_OSMESA_LIBRARY} m)

  set(softlight_args)
  if(TARGET softlight_gl)
    mesa_program_target(mesa_${program}_with_softlight ${source})
    # The project's headers first, so a GL program sees exactly what softlight declares.
    target_include_directories(mesa_${program}_with_softlight BEFORE PRIVATE
      ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(mesa_${program}_with_softlight PRIVATE softlight_gl m)
    set(softlight_args --softlight $<TARGET_FILE:mesa_${program}_with_softlight>)
  endif()

  set(env_args)
  foreach(assignment IN LISTS SOFTLIGHT_MESA_ENV)
    list(APPEND env_args --mesa-env ${assignment})
  endforeach()
  add_test(NAME mesa.${program}
    COMMAND mesa_compare --name ${program} --mesa $<TARGET_FILE:mesa_${program}_with_mesa>
      ${softlight_args} --out ${mesa_output_dir} ${env_args})
  set_tests_properties(mesa.${program} PROPERTIES LABELS mesa TIMEOUT 120
    ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")
endforeach()

# gluErrorString and gluGetString as text: the program built against Mesa's libGLU and
# the one built against softlight must print the same lines.
mesa_program_target(mesa_glu_strings_with_mesa programs/glu_strings.c)
target_include_directories(mesa_glu_strings_with_mesa PRIVATE ${SOFTLIGHT_MESA_INCLUDE_DIR})
target_link_libraries(mesa_glu_strings_with_mesa PRIVATE ${SOFTLIGHT_MESA_GLU_LIBRARY})
if(TARGET softlight_gl)
  mesa_program_target(mesa_glu_strings_with_softlight programs/glu_strings.c)
  target_include_directories(mesa_glu_strings_with_softlight BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(mesa_glu_strings_with_softlight PRIVATE softlight_gl)
  add_test(NAME mesa.glu_strings
    COMMAND ${CMAKE_COMMAND} -DMESA=$<TARGET_FILE:mesa_glu_strings_with_mesa>
      -DSOFTLIGHT=$<TARGET_FILE:mesa_glu_strings_with_softlight> -DOUT=${mesa_output_dir}/glu_strings
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_output.cmake)
  set_tests_properties(mesa.glu_strings PROPERTIES LABELS mesa TIMEOUT 60
    ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")
endif()

# cmake/packaging.cmake runs the programs built against Mesa once more on the
# libOSMesa.so.8 it builds, as an unchanged OSMesa binary would run.
set_property(GLOBAL PROPERTY SOFTLIGHT_MESA_PROGRAMS ${mesa_programs})

# All comparison programs and the driver, for building just these tests.
set(mesa_targets mesa_compare mesa_glu_strings_with_mesa)
if(TARGET softlight_gl)
  list(APPEND mesa_targets mesa_glu_strings_with_softlight)
endif()
foreach(program IN LISTS mesa_programs)
  list(APPEND mesa_targets mesa_${program}_with_mesa)
  if(TARGET softlight_gl)
    list(APPEND mesa_targets mesa_${program}_with_softlight)
  endif()
endforeach()
add_custom_target(mesa_comparison DEPENDS ${mesa_targets})
