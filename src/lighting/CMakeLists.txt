target_sources(softlight PRIVATE lighting.cpp)
softlight_isa_variants(softlight_shade shade_isa.cpp)
