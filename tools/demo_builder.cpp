#include "tools/demo_builder.hpp"

#include <utility>

namespace softlight {

Material material(Vec3 ambient, Vec4 diffuse, Vec3 specular, float shininess) {
  Material m;
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = specular;
  m.shininess = shininess;
  return m;
}

Material recolored(Material base, Vec3 ambient, Vec4 diffuse) {
  base.ambient = ambient;
  base.diffuse = diffuse;
  return base;
}

namespace {

LightColors light_colors(Vec3 diffuse, Vec3 specular) {
  LightColors c;
  c.diffuse = diffuse;
  c.specular = specular;
  return c;
}

}  // namespace

DirectionalLight directional(Vec3 direction, Vec3 diffuse, Vec3 specular) {
  DirectionalLight l;
  l.direction = direction;
  l.color = light_colors(diffuse, specular);
  return l;
}

PointLight point_light(Vec3 position, Vec3 diffuse, Vec3 specular, Attenuation attenuation) {
  PointLight l;
  l.position = position;
  l.color = light_colors(diffuse, specular);
  l.attenuation = attenuation;
  return l;
}

SpotLight spot_light(Vec3 position, Vec3 direction, float cutoff_degrees, float exponent, Vec3 diffuse) {
  SpotLight l;
  l.position = position;
  l.direction = direction;
  l.cutoff_degrees = cutoff_degrees;
  l.exponent = exponent;
  l.color.diffuse = diffuse;
  return l;
}

SpotLight spot_light_at(Vec3 position, Vec3 target, float cutoff_degrees, float exponent, Vec3 diffuse) {
  return spot_light(position, target - position, cutoff_degrees, exponent, diffuse);
}

AreaLight rectangle_light(Vec3 center, Vec3 half_u, Vec3 half_v, int samples_u, int samples_v, Vec3 diffuse,
                          Vec3 specular, Attenuation attenuation) {
  AreaLight l = AreaLight::rectangle(center, half_u, half_v);
  l.samples_u = samples_u;
  l.samples_v = samples_v;
  l.color = light_colors(diffuse, specular);
  l.attenuation = attenuation;
  return l;
}

Scene stage(Vec3 camera_position, Vec3 camera_target, Vec3 ambient, float fov_y_degrees) {
  Scene s;
  s.camera.position = camera_position;
  s.camera.target = camera_target;
  s.camera.fov_y_degrees = fov_y_degrees;
  s.ambient = ambient;
  return s;
}

Scene lit_by(Scene scene, std::vector<Light> lights) {
  scene.lights = std::move(lights);
  return scene;
}

RenderOptions panel_options(int width, int height) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.background = {0.02f, 0.02f, 0.03f, 1.0f};
  return o;
}

void add_panels(DemoScene& demo, const Scene& scene, const RenderOptions& options,
                std::initializer_list<OptionsPanel> panels) {
  for (const OptionsPanel& p : panels) {
    RenderOptions o = options;
    if (p.change) p.change(o);
    demo.panels.push_back({p.label, scene, o});
  }
}

void add_panels(DemoScene& demo, const RenderOptions& options, std::initializer_list<ScenePanel> panels) {
  for (const ScenePanel& p : panels) demo.panels.push_back({p.label, p.scene, options});
}

}  // namespace softlight
