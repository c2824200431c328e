// Small makers for the demo scenes: materials, lights, a scene's camera and ambient
// light, the panels' render options, and panels of one scene under several settings.
// Every parameter left out keeps the default of the struct it fills (Material,
// LightColors, Attenuation, Shadow, Camera), so a demo names only what it changes.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "tools/demo.hpp"

namespace softlight {

// Light colours default to white, as LightColors' diffuse and specular do.
inline constexpr Vec3 kWhite{1, 1, 1};

// The grey {v, v, v}.
constexpr Vec3 gray(float v) { return {v, v, v}; }

// A material with the given reflection colours and no emission. The defaults of
// `specular` and `shininess` are Material's (no highlight); ambient and diffuse are
// always given, since the demos always choose them.
Material material(Vec3 ambient, Vec4 diffuse, Vec3 specular = {}, float shininess = 0.0f);

// `base` in another colour: its specular colour, shininess and emission kept.
Material recolored(Material base, Vec3 ambient, Vec4 diffuse);

// Lights with no ambient part (LightColors' default) and, for positional lights, no
// attenuation unless one is given.
DirectionalLight directional(Vec3 direction, Vec3 diffuse = kWhite, Vec3 specular = kWhite);
PointLight point_light(Vec3 position, Vec3 diffuse = kWhite, Vec3 specular = kWhite,
                       Attenuation attenuation = {});
// A spot light along `direction`, and one aimed from `position` at `target`.
SpotLight spot_light(Vec3 position, Vec3 direction, float cutoff_degrees, float exponent,
                     Vec3 diffuse = kWhite);
SpotLight spot_light_at(Vec3 position, Vec3 target, float cutoff_degrees, float exponent,
                        Vec3 diffuse = kWhite);
// A rectangular area light (see AreaLight::rectangle) of samples_u x samples_v samples.
AreaLight rectangle_light(Vec3 center, Vec3 half_u, Vec3 half_v, int samples_u, int samples_v,
                          Vec3 diffuse = kWhite, Vec3 specular = kWhite, Attenuation attenuation = {});

// `light` casting shadows from maps of `resolution` texels a side.
template <typename L>
L shadowed(L light, int resolution = Shadow{}.resolution) {
  light.shadow.enabled = true;
  light.shadow.resolution = resolution;
  return light;
}

// An empty scene seen from `camera_position` looking at `camera_target` (a perspective
// camera of `fov_y_degrees`), under the scene ambient light `ambient`.
Scene stage(Vec3 camera_position, Vec3 camera_target, Vec3 ambient,
            float fov_y_degrees = Camera{}.fov_y_degrees);

// `scene` with its lights replaced by `lights`.
Scene lit_by(Scene scene, std::vector<Light> lights);

// What every demo panel renders with: its size in pixels on the demos' near-black
// background, all else RenderOptions' defaults.
RenderOptions panel_options(int width, int height);

// One panel: a label and what it changes in the demo's options (nothing when empty).
struct OptionsPanel {
  std::string label;
  std::function<void(RenderOptions&)> change;
};
// One panel: a label and the scene it shows.
struct ScenePanel {
  std::string label;
  Scene scene;
};

// Adds a panel of `scene` per entry, each rendered with `options` as its entry changes
// them (each change starts again from `options`).
void add_panels(DemoScene& demo, const Scene& scene, const RenderOptions& options,
                std::initializer_list<OptionsPanel> panels);
// Adds a panel per scene, all rendered with `options`.
void add_panels(DemoScene& demo, const RenderOptions& options, std::initializer_list<ScenePanel> panels);

}  // namespace softlight
