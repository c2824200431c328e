// Procedural benchmark scenes shared by the benchmarks (the same content as the Mesa
// comparison's S1..S8, built through the C++ API).
#pragma once

#include <cmath>
#include <memory>

#include "softlight/scene.hpp"

namespace softlight::bench {

// S1: four overlapping spheres of about 9k triangles each that fill the screen, lit by
// `lights` lights (directional, point and spot in turn).
inline Scene fill_scene(int lights = 8) {
  Scene s;
  s.camera.position = {0, 0, 3.2f};
  s.camera.fov_y_degrees = 60;
  s.ambient = {0.05f, 0.05f, 0.05f};
  Material m;
  m.ambient = {0.2f, 0.2f, 0.2f};
  m.diffuse = {0.6f, 0.5f, 0.4f, 1};
  m.specular = {0.5f, 0.5f, 0.5f};
  m.shininess = 32;
  const Vec3 at[4] = {{-0.9f, 0.5f, 0}, {0.9f, 0.5f, 0}, {-0.9f, -0.5f, 0.2f}, {0.9f, -0.5f, 0.2f}};
  for (Vec3 p : at) s.add(make_uv_sphere(1.3f, 96, 48), m, translate(p));
  for (int i = 0; i < lights; ++i) {
    float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(lights > 0 ? lights : 1);
    Vec3 pos{3 * std::cos(a), 2 * std::sin(a), 3};
    LightColors c;
    c.diffuse = {0.25f, 0.25f, 0.25f};
    c.specular = {0.3f, 0.3f, 0.3f};
    if (i % 3 == 0) {
      DirectionalLight d;
      d.direction = -pos;
      d.color = c;
      s.lights.push_back(d);
    } else if (i % 3 == 1) {
      PointLight p;
      p.position = pos;
      p.color = c;
      p.attenuation = {1, 0.05f, 0.01f};
      s.lights.push_back(p);
    } else {
      SpotLight sp;
      sp.position = pos;
      sp.direction = -pos;
      sp.cutoff_degrees = 40;
      sp.exponent = 4;
      sp.color = c;
      s.lights.push_back(sp);
    }
  }
  return s;
}

// S3: a 20 x 20 grid of spheres, 3.7M triangles in all.
inline Scene grid_scene(int lights = 8) {
  Scene s = fill_scene(lights);
  s.objects.clear();
  s.camera.position = {0, 0, 24};
  s.camera.fov_y_degrees = 50;
  Material m;
  m.diffuse = {0.5f, 0.6f, 0.7f, 1};
  m.specular = {0.4f, 0.4f, 0.4f};
  m.shininess = 24;
  auto mesh = std::make_shared<const Mesh>(make_uv_sphere(0.45f, 96, 48));
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      Object o;
      o.mesh = mesh;
      o.material = m;
      o.world_from_model = translate({-9.5f + i, -9.5f + j, 0});
      s.objects.push_back(o);
    }
  return s;
}

}  // namespace softlight::bench
