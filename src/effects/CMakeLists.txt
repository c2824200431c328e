# Effects that add to the pipeline. Textures: texture.cpp (storage, mip chains,
# sampling), texture_load.cpp (files, format checks), stb_image_decode.cpp (JPEG and BMP
# through the stb_image header of Debian's libstb-dev, compiled here with our limits;
# docs/textures.md says why it is not linked from libstb.so). SSAO: ssao.cpp; supersampling
# (sample patterns, resolve filters): supersample.cpp.
find_path(SOFTLIGHT_STB_INCLUDE_DIR NAMES stb/stb_image.h
  DOC "folder holding stb/stb_image.h (Debian: libstb-dev)" REQUIRED)
target_sources(softlight PRIVATE texture.cpp texture_load.cpp stb_image_decode.cpp ssao.cpp supersample.cpp)
target_include_directories(softlight PRIVATE ${SOFTLIGHT_STB_INCLUDE_DIR})
# stb_image's JPEG bit reader, once a corrupt scan has run out of data, keeps "adding"
# zero bytes with a shift count of 32 or more (stbi__grow_buffer_unsafe after its bit
# count went negative; it only goes negative after the end-of-data marker, when every
# byte added is 0). That is undefined behaviour without effect on the result, which
# the sanitizer builds would report on fuzzed files; every other check stays on.
set_source_files_properties(stb_image_decode.cpp TARGET_DIRECTORY softlight PROPERTIES
  COMPILE_OPTIONS -fno-sanitize=shift-exponent)
