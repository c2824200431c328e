# Lights, materials, the lighting equation (shade_kernel.inl, once per instruction set).
softlight_layer(lighting lighting.cpp area_light.cpp energy.cpp)
softlight_isa_variants(lighting softlight_shade shade_isa.cpp)
