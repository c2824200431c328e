# Runs MESA and SOFTLIGHT (two builds of one program) and fails unless both exit 0
# and print the same standard output. Both outputs are kept as OUT.mesa.txt and
# OUT.softlight.txt.
foreach(side MESA SOFTLIGHT)
  execute_process(COMMAND ${${side}} RESULT_VARIABLE status OUTPUT_VARIABLE output_${side})
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${${side}} exited with ${status}")
  endif()
endforeach()
get_filename_component(out_dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
file(WRITE "${OUT}.mesa.txt" "${output_MESA}")
file(WRITE "${OUT}.softlight.txt" "${output_SOFTLIGHT}")
if(NOT output_MESA STREQUAL output_SOFTLIGHT)
  message(FATAL_ERROR "outputs differ: compare ${OUT}.mesa.txt and ${OUT}.softlight.txt")
endif()
