# Effects that add to the pipeline. Textures: texture.cpp (storage, mip chains,
# sampling, the RGBA8-to-texel conversion of texture_rgba8.hpp), texture_load.cpp
# (files, format checks), jpeg_decode.cpp (JPEG through Debian's libjpeg-turbo, linked
# in CMakeLists.txt), stb_image_decode.cpp (BMP through the stb_image header of Debian's
# libstb-dev, compiled here with our limits; docs/textures.md says why it is not linked
# from libstb.so and why it no longer reads JPEG). SSAO: ssao.cpp; supersampling
# (sample patterns, resolve filters): supersample.cpp.
find_path(SOFTLIGHT_STB_INCLUDE_DIR NAMES stb/stb_image.h
  DOC "folder holding stb/stb_image.h (Debian: libstb-dev)" REQUIRED)
target_sources(softlight PRIVATE texture.cpp texture_load.cpp jpeg_decode.cpp stb_image_decode.cpp ssao.cpp
  supersample.cpp)
target_include_directories(softlight PRIVATE ${SOFTLIGHT_STB_INCLUDE_DIR})
