target_sources(softlight PRIVATE lighting.cpp)

# The kernel is compiled once per instruction set; lighting.cpp dispatches at run time
# so one binary uses AVX-512 or AVX2 where the processor has it.
function(softlight_isa_variant name)
  add_library(softlight_shade_${name} OBJECT shade_isa.cpp)
  target_include_directories(softlight_shade_${name} PRIVATE
    ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(softlight_shade_${name} PRIVATE SOFTLIGHT_ISA=${name})
  target_compile_options(softlight_shade_${name} PRIVATE -fno-math-errno ${ARGN})
  target_sources(softlight PRIVATE $<TARGET_OBJECTS:softlight_shade_${name}>)
endfunction()
softlight_isa_variant(generic)
softlight_isa_variant(avx2 -mavx2 -mfma)
softlight_isa_variant(avx512 -mavx512f -mavx512dq -mavx512bw -mavx512vl -mfma -mprefer-vector-width=512)
