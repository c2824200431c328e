target_sources(softlight PRIVATE lighting.cpp area_light.cpp energy.cpp)
softlight_isa_variants(softlight_shade shade_isa.cpp)
