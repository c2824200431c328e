# The pipeline: vertices, clipping, setup, binning (pipeline.cpp) and the tile stage
# (tile_kernel.inl, once per instruction set); shadow-map lookups; the facing rule that
# setup applies, for front ends that need it (facing.cpp).
softlight_layer(raster facing.cpp pipeline.cpp shadow_lookup.cpp)
softlight_isa_variants(raster softlight_tile tile_isa.cpp)
