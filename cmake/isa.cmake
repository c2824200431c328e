# softlight_isa_variants(LAYER PREFIX SOURCE): compiles SOURCE once per instruction set
# (SSE2, AVX2+FMA, AVX-512) into the engine, each inside namespace SOFTLIGHT_ISA
# (generic, avx2, avx512) and against LAYER's view of the tree; the code picks one at
# run time, so one binary runs well on any x86-64 machine.
set(SOFTLIGHT_ISA_FLAGS_generic "")
set(SOFTLIGHT_ISA_FLAGS_avx2 -mavx2 -mfma)
set(SOFTLIGHT_ISA_FLAGS_avx512 -mavx512f -mavx512dq -mavx512bw -mavx512vl -mfma -mprefer-vector-width=512)

function(softlight_isa_variants layer target source)
  foreach(isa generic avx2 avx512)
    add_library(${target}_${isa} OBJECT ${source})
    target_link_libraries(${target}_${isa} PRIVATE softlight_layer_${layer})
    target_compile_definitions(${target}_${isa} PRIVATE SOFTLIGHT_ISA=${isa})
    target_compile_options(${target}_${isa} PRIVATE -fno-math-errno -fno-trapping-math ${SOFTLIGHT_ISA_FLAGS_${isa}})
    set_property(GLOBAL APPEND PROPERTY SOFTLIGHT_ENGINE_OBJECT_LIBRARIES ${target}_${isa})
  endforeach()
endfunction()
