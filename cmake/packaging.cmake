# Installation and packaging: libsoftlight-gl with the GL headers, the C++ library with
# its headers, a pkg-config file (softlight-gl.pc) and a CMake package (find_package
# (softlight) gives softlight::gl and softlight::softlight); optionally the same GL
# objects as a library named like Mesa's, libOSMesa.so.8, for programs and PyOpenGL
# that load OSMesa by name. docs/osmesa-replacement.md says how to use each.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SOFTLIGHT_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/softlight)

# The C++ library: static, its headers under include/softlight.
target_include_directories(softlight PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS softlight EXPORT softlightTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/softlight
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The GL library and <GL/gl.h>, <GL/glu.h>, <GL/osmesa.h>.
if(TARGET softlight_gl)
  set_target_properties(softlight_gl PROPERTIES EXPORT_NAME gl)
  install(TARGETS softlight_gl EXPORT softlightTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/GL
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

  # pkg-config: relocatable, the prefix derived from the .pc file's own directory.
  set(pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  file(RELATIVE_PATH SOFTLIGHT_PC_RELATIVE_PREFIX /prefix/${pc_dir} /prefix)
  string(REGEX REPLACE "/$" "" SOFTLIGHT_PC_RELATIVE_PREFIX "${SOFTLIGHT_PC_RELATIVE_PREFIX}")
  configure_file(${CMAKE_CURRENT_LIST_DIR}/softlight-gl.pc.in
    ${PROJECT_BINARY_DIR}/softlight-gl.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/softlight-gl.pc DESTINATION ${pc_dir})
endif()

# The package's dependencies, from what the static library links: an imported
# X::Y target is found again with find_dependency(X); a header-only one (an INTERFACE
# target with include directories that links nothing) is optional, since linking needs
# nothing of it, so consumers need not install it. Imported targets are visible only in
# the directory that found them, so each package is looked up here once more.
set(SOFTLIGHT_CONFIG_DEPENDENCIES "")
get_target_property(softlight_links softlight LINK_LIBRARIES)
get_target_property(softlight_interface_links softlight INTERFACE_LINK_LIBRARIES)
set(packages_seen)
foreach(item IN LISTS softlight_links softlight_interface_links)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
  if(NOT item MATCHES "^([A-Za-z0-9_]+)::")
    continue()
  endif()
  set(package ${CMAKE_MATCH_1})
  if(package STREQUAL "softlight" OR package IN_LIST packages_seen)
    continue()
  endif()
  list(APPEND packages_seen ${package})
  if(NOT TARGET ${item})
    find_package(${package} QUIET)
  endif()
  set(header_only FALSE)
  if(TARGET ${item})
    get_target_property(type ${item} TYPE)
    get_target_property(item_links ${item} INTERFACE_LINK_LIBRARIES)
    get_target_property(item_options ${item} INTERFACE_LINK_OPTIONS)
    get_target_property(item_includes ${item} INTERFACE_INCLUDE_DIRECTORIES)
    if(type STREQUAL "INTERFACE_LIBRARY" AND NOT item_links AND NOT item_options
       AND item_includes)
      set(header_only TRUE)
    endif()
  endif()
  if(header_only)
    string(APPEND SOFTLIGHT_CONFIG_DEPENDENCIES
      "find_package(${package} QUIET)\n"
      "if(NOT TARGET ${item})\n"
      "  add_library(${item} INTERFACE IMPORTED)\n"
      "endif()\n")
  else()
    string(APPEND SOFTLIGHT_CONFIG_DEPENDENCIES "find_dependency(${package})\n")
  endif()
endforeach()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/softlightConfig.cmake.in
  ${PROJECT_BINARY_DIR}/softlightConfig.cmake
  INSTALL_DESTINATION ${SOFTLIGHT_CMAKE_PACKAGE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/softlightConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/softlightConfig.cmake
  ${PROJECT_BINARY_DIR}/softlightConfigVersion.cmake
  DESTINATION ${SOFTLIGHT_CMAKE_PACKAGE_DIR})
install(EXPORT softlightTargets NAMESPACE softlight::
  DESTINATION ${SOFTLIGHT_CMAKE_PACKAGE_DIR})

# libOSMesa.so.8: the GL objects once more, linked exactly as libsoftlight-gl is (same
# export map, so the same symbols), under Mesa's file name and soname. It lives in a
# directory of its own, in the build tree and when installed, so it replaces Mesa only
# for a process that asks for it through LD_LIBRARY_PATH.
option(SOFTLIGHT_OSMESA_SONAME
  "Also build the GL library as libOSMesa.so.8 (in <build>/osmesa) for OSMesa binaries, PyOpenGL"
  ON)
set(SOFTLIGHT_OSMESA_DIR ${PROJECT_BINARY_DIR}/osmesa)
if(SOFTLIGHT_OSMESA_SONAME AND TARGET softlight_layer_gl)
  add_library(softlight_osmesa SHARED $<TARGET_OBJECTS:softlight_layer_gl>)
  set_target_properties(softlight_osmesa PROPERTIES
    OUTPUT_NAME OSMesa
    VERSION 8.0.0
    SOVERSION 8
    LIBRARY_OUTPUT_DIRECTORY ${SOFTLIGHT_OSMESA_DIR})
  if(SOFTLIGHT_GL_EXPORT_MAP)
    set_target_properties(softlight_osmesa PROPERTIES LINK_DEPENDS ${SOFTLIGHT_GL_EXPORT_MAP})
  endif()
  target_link_libraries(softlight_osmesa PRIVATE softlight::softlight)
  target_link_options(softlight_osmesa PRIVATE ${SOFTLIGHT_GL_LINK_OPTIONS})
  install(TARGETS softlight_osmesa
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/softlight/osmesa)
endif()

if(SOFTLIGHT_BUILD_TESTS AND TARGET softlight_gl)
  # Installs into a scratch prefix and builds and runs a find_package consumer and a
  # pkg-config consumer against it.
  add_test(NAME packaging.install
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${PROJECT_BINARY_DIR}/test-output/install
      -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
      -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
      -DGENERATOR=${CMAKE_GENERATOR}
      -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
      -DC_COMPILER=${CMAKE_C_COMPILER}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
      -P ${PROJECT_SOURCE_DIR}/tests/packaging/install_test.cmake)
  set_tests_properties(packaging.install PROPERTIES LABELS gl TIMEOUT 600 RUN_SERIAL ON
    ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")

  if(TARGET softlight_osmesa)
    add_test(NAME packaging.osmesa_exports
      COMMAND ${CMAKE_COMMAND}
        -DREFERENCE=$<TARGET_FILE:softlight_gl>
        -DCANDIDATE=$<TARGET_FILE:softlight_osmesa>
        -P ${PROJECT_SOURCE_DIR}/tests/packaging/compare_exports.cmake)
    set_tests_properties(packaging.osmesa_exports PROPERTIES LABELS gl
      ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")

    # PyOpenGL's osmesa platform, once on libOSMesa.so.8 from this build and once on
    # Mesa's, when the Mesa comparison tests are on (they require Mesa).
    if(SOFTLIGHT_MESA_TESTS)
      set(python_candidates)
      if(SOFTLIGHT_PYTHON)
        list(APPEND python_candidates ${SOFTLIGHT_PYTHON})
      endif()
      # Debian's python3-opengl is installed for /usr/bin/python3; a python3 found
      # first on PATH (a virtual environment, pyenv) often lacks it.
      list(APPEND python_candidates /usr/bin/python3)
      find_program(path_python NAMES python3)
      if(path_python)
        list(APPEND python_candidates ${path_python})
      endif()
      set(opengl_python "")
      foreach(candidate IN LISTS python_candidates)
        if(EXISTS ${candidate})
          execute_process(COMMAND ${candidate} -c "import OpenGL"
            RESULT_VARIABLE import_result OUTPUT_QUIET ERROR_QUIET)
          if(import_result EQUAL 0)
            set(opengl_python ${candidate})
            break()
          endif()
        endif()
      endforeach()
      if(NOT opengl_python)
        message(FATAL_ERROR
          "The PyOpenGL test needs a python3 that can import OpenGL (tried: "
          "${python_candidates}). Install it with: apt-get install python3-opengl "
          "(scripts/setup.sh does), point -DSOFTLIGHT_PYTHON= at an interpreter that has "
          "it, or configure with -DSOFTLIGHT_MESA_TESTS=OFF.")
      endif()
      set(env_args)
      foreach(assignment IN LISTS SOFTLIGHT_MESA_ENV)
        list(APPEND env_args --mesa-env ${assignment})
      endforeach()

      # Every comparison program as built against Mesa (libOSMesa and libGLU from the
      # system), run unchanged on this libOSMesa.so.8 through LD_LIBRARY_PATH.
      get_property(mesa_programs GLOBAL PROPERTY SOFTLIGHT_MESA_PROGRAMS)
      foreach(program IN LISTS mesa_programs)
        add_test(NAME mesa.soname.${program}
          COMMAND mesa_compare --name soname.${program}
            --mesa $<TARGET_FILE:mesa_${program}_with_mesa>
            --softlight $<TARGET_FILE:mesa_${program}_with_mesa>
            --softlight-env LD_LIBRARY_PATH=$<TARGET_FILE_DIR:softlight_osmesa>
            --out ${PROJECT_BINARY_DIR}/test-output/mesa ${env_args})
        set_tests_properties(mesa.soname.${program} PROPERTIES LABELS "mesa;gl" TIMEOUT 120
          ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")
      endforeach()

      add_test(NAME mesa.pyopengl_osmesa
        COMMAND ${opengl_python} ${PROJECT_SOURCE_DIR}/tests/mesa/pyopengl_osmesa.py
          --softlight-dir $<TARGET_FILE_DIR:softlight_osmesa>
          --out ${PROJECT_BINARY_DIR}/test-output/mesa ${env_args})
      set_tests_properties(mesa.pyopengl_osmesa PROPERTIES LABELS "mesa;gl" TIMEOUT 300
        ENVIRONMENT "${SOFTLIGHT_TEST_ENVIRONMENT}")
    endif()
  elseif(SOFTLIGHT_MESA_TESTS)
    message(STATUS "SOFTLIGHT_OSMESA_SONAME is OFF: no PyOpenGL test, no libOSMesa.so.8 tests")
  endif()
endif()
