// Demo scenes defined outside demo.cpp, listed in its table.
#pragma once

#include "tools/demo.hpp"

namespace softlight {

// Procedural diffuse, normal and bump maps on a sphere and a floor, one map more in
// each panel (demo_textures.cpp).
DemoScene textures_demo();

// Shadow maps of each light type (demo_shadows.cpp).
DemoScene shadows_demo();

// Custom shaders of examples/shaders next to the standard equation (demo_custom.cpp).
DemoScene custom_shading_demo();

}  // namespace softlight
