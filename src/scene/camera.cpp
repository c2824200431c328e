#include "softlight/camera.hpp"

namespace softlight {

Mat4 Camera::clip_from_eye(float aspect) const {
  if (projection == Projection::kOrthographic) {
    float half_h = height * 0.5f, half_w = half_h * aspect;
    return orthographic(-half_w, half_w, -half_h, half_h, near_plane, far_plane);
  }
  return perspective(fov_y_degrees, aspect, near_plane, far_plane);
}

}  // namespace softlight
