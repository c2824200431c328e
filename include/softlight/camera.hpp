// Cameras: where the scene is seen from and how it is projected.
#pragma once

#include "softlight/math.hpp"

namespace softlight {

enum class Projection { kPerspective, kOrthographic };

struct Camera {
  Projection projection = Projection::kPerspective;
  Vec3 position{0, 0, 5};  // world space
  Vec3 target{0, 0, 0};    // world-space point at the centre of the view
  Vec3 up{0, 1, 0};        // world-space up; must not be parallel to target - position
  float fov_y_degrees = 45.0f;  // perspective: vertical field of view, 0 < fov < 180
  float height = 2.0f;          // orthographic: world-space height of the view
  float near_plane = 0.1f;      // distance to the near clipping plane, > 0
  float far_plane = 100.0f;     // distance to the far clipping plane, > near

  Mat4 eye_from_world() const { return look_at(position, target, up); }
  // `aspect` is width / height of the image.
  Mat4 clip_from_eye(float aspect) const;
};

}  // namespace softlight
