target_sources(softlight PRIVATE facing.cpp pipeline.cpp shadow.cpp)
softlight_isa_variants(softlight_tile tile_isa.cpp)
