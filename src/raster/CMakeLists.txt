target_sources(softlight PRIVATE pipeline.cpp shadow.cpp)
softlight_isa_variants(softlight_tile tile_isa.cpp)
