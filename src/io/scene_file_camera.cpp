// "camera": the projection, and a view that look_at can build.
#include <cmath>

#include "io/scene_file_parts.hpp"

namespace softlight::scene_schema {

namespace {

constexpr std::string_view kCameraKeys[] = {"type", "position", "target", "up", "fov_y", "height", "near", "far"};
constexpr NamedValue<Projection> kProjections[] = {{"perspective", Projection::kPerspective},
                                                   {"orthographic", Projection::kOrthographic}};

// "near" and "far" positive, far beyond near; reported at "far" when both are given.
void read_depth_range(const Reader& r, const Node& v, Camera& c) {
  const Node* near_node = r.find(v, "near");
  const Node* far_node = r.find(v, "far");
  if (near_node) c.near_plane = r.positive(*near_node, "near");
  if (far_node) c.far_plane = r.positive(*far_node, "far");
  if (c.far_plane > c.near_plane) return;
  if (far_node)
    r.fail(*far_node, "\"far\" must be greater than \"near\" (got " + scene_json::format_number(c.far_plane) +
                          ", near " + scene_json::format_number(c.near_plane) + ")");
  r.fail(*near_node, "\"near\" must be less than \"far\" (got " + scene_json::format_number(c.near_plane) +
                         ", far " + scene_json::format_number(c.far_plane) + ")");
}

// The view direction must have a length and "up" must not be parallel to it, or
// look_at has no basis. Reported at "up" when given, else at the view's last key.
void check_view(const Reader& r, const Node& v, const Camera& c, const Node* position, const Node* target,
                const Node* up) {
  using scene_json::format_number;
  // In double, so huge but finite coordinates do not overflow the test.
  const double dx = double(c.target.x) - c.position.x, dy = double(c.target.y) - c.position.y,
               dz = double(c.target.z) - c.position.z;
  const double view_length = std::sqrt(dx * dx + dy * dy + dz * dz);
  const Node& view_node = target ? *target : (position ? *position : v);
  if (!(view_length > 0))
    r.fail(view_node, "camera \"target\" must differ from \"position\" (both are [" + format_number(c.position.x) +
                          ", " + format_number(c.position.y) + ", " + format_number(c.position.z) + "])");
  if (!std::isfinite(length(c.target - c.position)))
    r.fail(view_node, "camera \"target\" is too far from \"position\" for float arithmetic");
  const double ux = c.up.x, uy = c.up.y, uz = c.up.z;
  const double up_length = std::sqrt(ux * ux + uy * uy + uz * uz);
  const double cx = dy * uz - dz * uy, cy = dz * ux - dx * uz, cz = dx * uy - dy * ux;
  const double sine = std::sqrt(cx * cx + cy * cy + cz * cz) / (view_length * up_length);
  // sin(angle) below 1e-6: parallel to within float precision; look_at would fail.
  if (!(up_length > 0) || !(sine > 1e-6) || length(cross(c.target - c.position, c.up)) == 0.0f) {
    if (up) r.fail(*up, "\"up\" must not be zero or parallel to the view direction (from \"position\" to \"target\")");
    r.fail(view_node, "the view direction is parallel to the default \"up\" [0, 1, 0]; give the camera an \"up\"");
  }
}

}  // namespace

Camera read_camera(const Reader& r, const Node& v) {
  r.object(v, "camera");
  r.check_keys(v, kCameraKeys, "camera");
  Camera c;
  if (const Node* n = r.find(v, "type")) c.projection = r.choice(*n, "type", std::span(kProjections));
  const Node* position = r.find(v, "position");
  const Node* target = r.find(v, "target");
  const Node* up = r.find(v, "up");
  if (position) c.position = r.vec3(*position, "position");
  if (target) c.target = r.vec3(*target, "target");
  if (up) c.up = r.vec3(*up, "up");
  if (const Node* n = r.find(v, "fov_y")) {
    if (c.projection != Projection::kPerspective) r.fail_key(*n, "\"fov_y\" applies only to a perspective camera");
    c.fov_y_degrees = r.real(*n, "fov_y");
    if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
      r.fail(*n, "\"fov_y\" must be greater than 0 and less than 180 (got " + r.describe(*n) + ")");
  }
  if (const Node* n = r.find(v, "height")) {
    if (c.projection != Projection::kOrthographic)
      r.fail_key(*n, "\"height\" applies only to an orthographic camera");
    c.height = r.positive(*n, "height");
  }
  read_depth_range(r, v, c);
  check_view(r, v, c, position, target, up);
  return c;
}

}  // namespace softlight::scene_schema
