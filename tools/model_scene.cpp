#include "tools/model_scene.hpp"

#include <algorithm>
#include <cmath>

#include "softlight/error.hpp"

namespace softlight {

Scene scene_for_model(const Model& model, float aspect, ColorSpace color_maps) {
  if (model.parts.empty()) throw InputError("model has no triangles");
  Scene s;
  const Vec3 centre = (model.bounds_min + model.bounds_max) * 0.5f;
  // The bounding sphere about the box centre that holds every vertex: tighter than the
  // box's own sphere, so round models fill the frame.
  float radius2 = 0.0f;
  for (const MeshPart& part : model.parts)
    for (const Vec3& p : part.mesh.positions) radius2 = std::max(radius2, dot(p - centre, p - centre));
  float radius = std::sqrt(radius2);
  if (!(radius > 0.0f) || !std::isfinite(radius)) radius = 1.0f;

  const float fov_y = 35.0f;
  // The sphere must fit the narrower of the two fields of view.
  const float half_y = radians(fov_y) * 0.5f;
  const float half_x = std::atan(std::tan(half_y) * aspect);
  const float half = std::min(half_y, half_x);
  const float distance = radius / std::sin(half) * 1.05f;
  const Vec3 view_dir = normalize({0.45f, 0.35f, 1.0f});  // from the centre towards the eye
  s.camera.position = centre + view_dir * distance;
  s.camera.target = centre;
  s.camera.up = {0, 1, 0};
  s.camera.fov_y_degrees = fov_y;
  s.camera.near_plane = std::max(distance - radius * 1.5f, distance * 1e-3f);
  s.camera.far_plane = distance + radius * 1.5f;
  s.ambient = {0.1f, 0.1f, 0.1f};

  // Camera basis, to fix the rig to the view: right, up, towards the viewer.
  const Vec3 back = view_dir;
  const Vec3 right = normalize(cross(s.camera.up, back));
  const Vec3 up = cross(back, right);
  auto from_camera = [&](Vec3 to_light) {
    Vec3 w = right * to_light.x + up * to_light.y + back * to_light.z;
    return -normalize(w);  // DirectionalLight::direction is where the light travels
  };
  DirectionalLight key;
  key.direction = from_camera({-0.6f, 0.7f, 0.8f});
  key.color.diffuse = {0.8f, 0.8f, 0.78f};
  key.color.specular = {0.8f, 0.8f, 0.8f};
  DirectionalLight fill;
  fill.direction = from_camera({0.9f, 0.1f, 0.5f});
  fill.color.diffuse = {0.3f, 0.31f, 0.34f};
  fill.color.specular = {0, 0, 0};
  DirectionalLight rim;
  rim.direction = from_camera({0.2f, 0.6f, -1.0f});
  rim.color.diffuse = {0.45f, 0.45f, 0.45f};
  rim.color.specular = {0.3f, 0.3f, 0.3f};
  s.lights = {key, fill, rim};

  TextureCache textures;  // one per model: materials naming one file share its texture
  for (const MeshPart& part : model.parts) {
    Object o;
    o.mesh = std::make_shared<const Mesh>(part.mesh);
    o.material = part.material;
    o.maps = load_part_maps(part, color_maps, &textures);
    s.objects.push_back(std::move(o));
  }
  return s;
}

}  // namespace softlight
