// A ready-to-render scene for a mesh file: what `softlight render MODEL.obj` shows.
#pragma once

#include "softlight/mesh_io.hpp"
#include "softlight/scene.hpp"

namespace softlight {

// Frames the model's bounding sphere from the front, a little to the right and above
// (the model's +y is up, +z faces the viewer), with a 35-degree vertical field of view
// widened for narrow images, and lights it with a three-light rig fixed to the camera:
// a key light from the upper left (0.8), a fill from the right (0.3, no highlight) and a
// rim light from behind (0.45), all directional, with scene ambient 0.1. Each part keeps
// its material and texture maps (colour maps loaded in `color_maps`: kSrgb for an sRGB
// output). `aspect` is width / height. Throws InputError for an empty model and for a
// texture file that cannot be loaded.
Scene scene_for_model(const Model& model, float aspect, ColorSpace color_maps = ColorSpace::kLinear);

}  // namespace softlight
