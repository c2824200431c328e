# Installs a built tree into a scratch prefix, then builds and runs two consumers of the
# installed files alone: one through find_package(softlight) (a C OSMesa program on
# softlight::gl and a C++ program on softlight::softlight) and one through pkg-config
# (the same C program, compiled by hand with pkg-config's flags).
#
# cmake -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DLIBDIR= -DINCLUDEDIR= -DGENERATOR=
#       -DMAKE_PROGRAM= -DC_COMPILER= -DCXX_COMPILER= -DBUILD_TYPE= -P install_test.cmake
cmake_minimum_required(VERSION 3.25)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${step} failed (${result}):\n  ${ARGN}\n${output}")
  endif()
  message(STATUS "${step}: ok")
  set(run_output "${output}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file
    ${LIBDIR}/libsoftlight-gl.so
    ${LIBDIR}/libsoftlight.a
    ${LIBDIR}/pkgconfig/softlight-gl.pc
    ${LIBDIR}/cmake/softlight/softlightConfig.cmake
    ${LIBDIR}/cmake/softlight/softlightConfigVersion.cmake
    ${LIBDIR}/cmake/softlight/softlightTargets.cmake
    ${INCLUDEDIR}/GL/gl.h
    ${INCLUDEDIR}/GL/glu.h
    ${INCLUDEDIR}/GL/osmesa.h
    ${INCLUDEDIR}/softlight/scene.hpp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "cmake --install did not install ${file}")
  endif()
endforeach()

# The consumers' programs must use softlight's library and nothing of Mesa's.
function(check_links executable)
  find_program(READELF NAMES readelf REQUIRED)
  run("readelf ${executable}" ${READELF} -d ${executable})
  if(NOT run_output MATCHES "NEEDED[^\n]*libsoftlight-gl\\.so")
    message(FATAL_ERROR "${executable} does not link libsoftlight-gl:\n${run_output}")
  endif()
  if(run_output MATCHES "NEEDED[^\n]*lib(OSMesa|GL|GLU|OpenGL)\\.so")
    message(FATAL_ERROR "${executable} links a Mesa or system GL library:\n${run_output}")
  endif()
endfunction()

# The README's C++ example: the first ```cpp block after "## The C++ API".
file(READ ${SOURCE_DIR}/README.md readme)
string(FIND "${readme}" "## The C++ API" api_at)
if(api_at EQUAL -1)
  message(FATAL_ERROR "README.md has no \"## The C++ API\" section")
endif()
string(SUBSTRING "${readme}" ${api_at} -1 readme)
string(FIND "${readme}" "```cpp\n" block_at)
if(block_at EQUAL -1)
  message(FATAL_ERROR "README.md's C++ API section has no ```cpp block")
endif()
math(EXPR block_at "${block_at} + 7")
string(SUBSTRING "${readme}" ${block_at} -1 readme)
string(FIND "${readme}" "```" block_end)
string(SUBSTRING "${readme}" 0 ${block_end} readme_example)
set(readme_example_file ${WORK_DIR}/readme_example.cpp)
file(WRITE ${readme_example_file} "${readme_example}")

# find_package(softlight)
set(consumer_build ${WORK_DIR}/cmake-consumer)
set(generator_args -G ${GENERATOR})
if(MAKE_PROGRAM)
  list(APPEND generator_args -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
run("configure the find_package consumer" ${CMAKE_COMMAND}
  -S ${SOURCE_DIR}/tests/packaging/consumer -B ${consumer_build} ${generator_args}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DREADME_EXAMPLE=${readme_example_file})
run("build the find_package consumer" ${CMAKE_COMMAND} --build ${consumer_build})
check_links(${consumer_build}/gl_consumer)
run("run gl_consumer (find_package)" ${consumer_build}/gl_consumer)
message(STATUS "${run_output}")
run("run cpp_consumer (find_package)" ${consumer_build}/cpp_consumer)
message(STATUS "${run_output}")
# The example writes sphere.png into its working folder.
file(REMOVE ${WORK_DIR}/sphere.png)
execute_process(COMMAND ${consumer_build}/readme_example WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT result EQUAL 0 OR NOT EXISTS ${WORK_DIR}/sphere.png)
  message(FATAL_ERROR "the README's C++ example failed (${result}) or wrote no sphere.png:\n${output}")
endif()
file(READ ${WORK_DIR}/sphere.png png_signature LIMIT 8 HEX)
if(NOT png_signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "the README's C++ example wrote sphere.png that is not a PNG (${png_signature})")
endif()
message(STATUS "run the README's C++ example: ok (sphere.png)")

# pkg-config, with only the scratch prefix on its path
find_program(PKG_CONFIG NAMES pkg-config pkgconf REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/${LIBDIR}/pkgconfig)
run("pkg-config" ${PKG_CONFIG} --cflags --libs softlight-gl)
string(STRIP "${run_output}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
message(STATUS "pkg-config --cflags --libs softlight-gl: ${pc_flags}")
set(include_flag_ok FALSE)
foreach(flag IN LISTS pc_flags)
  if(flag MATCHES "^-I(.*)")
    file(REAL_PATH "${CMAKE_MATCH_1}" include_dir)
    file(REAL_PATH "${prefix}/${INCLUDEDIR}" expected_include_dir)
    if(include_dir STREQUAL expected_include_dir)
      set(include_flag_ok TRUE)
    endif()
  endif()
endforeach()
if(NOT include_flag_ok)
  message(FATAL_ERROR "pkg-config's include flag does not name the scratch prefix: ${pc_flags}")
endif()
set(pc_consumer ${WORK_DIR}/pkg-config-consumer)
run("compile the pkg-config consumer" ${C_COMPILER} -std=c99 -Wall -Wextra
  -Werror=implicit-function-declaration ${SOURCE_DIR}/tests/packaging/consumer/gl_consumer.c
  -o ${pc_consumer} ${pc_flags} -lm)
check_links(${pc_consumer})
set(ENV{LD_LIBRARY_PATH} ${prefix}/${LIBDIR})
run("run the pkg-config consumer" ${pc_consumer})
message(STATUS "${run_output}")
