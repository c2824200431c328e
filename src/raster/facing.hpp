// A polygon's facing as triangle setup decides it, for a front end that needs it
// before the pipeline runs: GL's glPolygonMode draws a polygon's edges or vertices by
// the mode of the side it faces, and the pipeline gives edges and points no facing.
#pragma once

#include <span>

#include "raster/frame.hpp"

namespace softlight {

// Where clip space lands: a frame's viewport (a side of 0 means the target's) in a
// target of target_width x target_height pixels.
struct WindowMapping {
  Viewport viewport;
  int target_width = 0, target_height = 0;
};

// Whether the polygon with the clip-space vertices `clip`, in order, faces front;
// `front_ccw`: a counter-clockwise winding in GL's window space (y up) is the front.
//
// Setup's rule: each vertex is mapped to the window as setup maps it and rounded to
// its fixed point (1 / 2^kSubpixelBits pixel); the sign of the polygon's signed area
// there gives the winding. For a triangle that is exactly the value setup culls and
// lights two-sided by. Zero area counts as clockwise. Vertices billions of pixels out,
// beyond the fixed-point range, take the sign of the unrounded area instead (setup
// clips such polygons at the guard band first, which keeps their winding). A polygon
// with a vertex at or behind the eye plane (w <= 0) or not finite has no window area
// before clipping and counts as front-facing.
bool faces_front(std::span<const Vec4> clip, const WindowMapping& window, bool front_ccw);

}  // namespace softlight
