# Effects that add to the pipeline. Textures: texture.cpp (storage, mip chains,
# sampling, the RGBA8-to-texel conversion of texture_rgba8.hpp) and sampled_texture.cpp
# (a Texture behind the raster layer's TextureSource). SSAO: ssao.cpp; supersampling
# (sample patterns, resolve filters): supersample.cpp.
softlight_layer(effects texture.cpp sampled_texture.cpp ssao.cpp supersample.cpp)
