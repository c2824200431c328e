# Tests for src/effects. The allocation tracker (shared with tests/io) shows that
# oversized texture headers are refused before pixel memory is allocated.
softlight_test(effects_test unit texture_test.cpp texturing_test.cpp ../io/allocation_tracker.cpp)
# texture_test.cpp makes the JPEGs the committed files lack (CMYK, hundreds of scans)
# with libjpeg's encoder.
target_link_libraries(effects_test PRIVATE JPEG::JPEG)
# SSAO and supersampling (src/effects/ssao.cpp, supersample.cpp) through render().
softlight_test(ssao_test unit ssao_test.cpp)
softlight_test(supersample_test unit supersample_test.cpp)
# Shadow maps through render().
softlight_test(shadow_test unit shadow_test.cpp)
