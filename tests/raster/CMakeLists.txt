softlight_test(raster_test unit raster_test.cpp primitives_test.cpp batch_test.cpp facing_test.cpp)
