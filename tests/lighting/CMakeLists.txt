# tests for src/lighting
softlight_test(lighting_test unit
  lighting_test.cpp eye_light_test.cpp packet_test.cpp fast_pow_test.cpp directional_spot_test.cpp
  area_light_test.cpp energy_test.cpp)
