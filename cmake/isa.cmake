# softlight_isa_variants(PREFIX SOURCE): compiles SOURCE once per instruction set (SSE2,
# AVX2+FMA, AVX-512) into the softlight library, each inside namespace SOFTLIGHT_ISA
# (generic, avx2, avx512); the code picks one at run time, so one binary runs well on
# any x86-64 machine.
function(softlight_isa_variant target isa)
  add_library(${target}_${isa} OBJECT ${ARGN})
  target_include_directories(${target}_${isa} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${target}_${isa} PRIVATE SOFTLIGHT_ISA=${isa})
  target_compile_options(${target}_${isa} PRIVATE -fno-math-errno -fno-trapping-math ${SOFTLIGHT_ISA_FLAGS_${isa}})
  target_sources(softlight PRIVATE $<TARGET_OBJECTS:${target}_${isa}>)
endfunction()

set(SOFTLIGHT_ISA_FLAGS_generic "")
set(SOFTLIGHT_ISA_FLAGS_avx2 -mavx2 -mfma)
set(SOFTLIGHT_ISA_FLAGS_avx512 -mavx512f -mavx512dq -mavx512bw -mavx512vl -mfma -mprefer-vector-width=512)

function(softlight_isa_variants target source)
  foreach(isa generic avx2 avx512)
    softlight_isa_variant(${target} ${isa} ${source})
  endforeach()
endfunction()
