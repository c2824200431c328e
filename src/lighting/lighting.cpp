#include "lighting/lighting.hpp"

#include <stdexcept>

#include "core/cpu.hpp"
#include "lighting/fast_pow.hpp"
#include "lighting/kernels.hpp"

namespace softlight {

namespace {
using ShadeFn = void (*)(const LightingModel&, const Material&, ColorMaterial, const ShadePoints&,
                         const ShadeTerms&);

ShadeFn kernel_for(Isa isa) {
  switch (isa) {
    case Isa::kAvx512: return avx512::shade;
    case Isa::kAvx2: return avx2::shade;
    case Isa::kGeneric: break;
  }
  return generic::shade;
}
}  // namespace

void shade(const LightingModel& model, const Material& material, ColorMaterial color_material,
           const ShadePoints& points, const ShadeTerms& terms) {
  kernel_for(selected_isa())(model, material, color_material, points, terms);
}

PointTerms shade_point(const LightingModel& model, const Material& material, Vec3 p, Vec3 n,
                       ColorMaterial color_material, Vec4 color) {
  struct OnePoint {
    float px[1], py[1], pz[1], nx[1], ny[1], nz[1], col[4][1];
    float amb[3][1], dif[3][1], spe[3][1], alpha[1];
  } one{{p.x}, {p.y}, {p.z}, {n.x}, {n.y}, {n.z}, {{color.x}, {color.y}, {color.z}, {color.w}}, {}, {}, {}, {}};
  shade(model, material, color_material, points_of(one, 1), terms_of(one));
  PointTerms r;
  r.ambient = {one.amb[0][0], one.amb[1][0], one.amb[2][0]};
  r.diffuse = {one.dif[0][0], one.dif[1][0], one.dif[2][0]};
  r.specular = {one.spe[0][0], one.spe[1][0], one.spe[2][0]};
  r.alpha = one.alpha[0];
  return r;
}

float fast_pow(float x, float a) { return detail::fast_pow(x, a); }

namespace {
struct EyeLightBuilder {
  const Mat4& eye_from_world;
  EyeLight operator()(const DirectionalLight& l) const {
    EyeLight e;
    Vec3 to_light = normalize(eye_from_world.transform_vector(-l.direction));
    e.position = to_vec4(to_light, 0.0f);
    set_colors(e, l.color);
    return e;
  }
  EyeLight operator()(const PointLight& l) const {
    EyeLight e;
    e.position = to_vec4(eye_from_world.transform_point(l.position), 1.0f);
    set_colors(e, l.color);
    e.attenuation = l.attenuation;
    return e;
  }
  EyeLight operator()(const SpotLight& l) const {
    EyeLight e;
    e.position = to_vec4(eye_from_world.transform_point(l.position), 1.0f);
    e.spot_direction = normalize(eye_from_world.transform_vector(l.direction));
    e.spot_cutoff_degrees = l.cutoff_degrees;
    e.spot_exponent = l.exponent;
    set_colors(e, l.color);
    e.attenuation = l.attenuation;
    return e;
  }
  // An area light is many lights: render() replaces it by its samples first
  // (expand_area_lights); one EyeLight cannot stand for it. Reaching this is a broken
  // precondition of the caller, not bad input.
  EyeLight operator()(const AreaLight&) const {
    throw std::logic_error(
        "an area light must be expanded into its samples (expand_area_lights) before to_eye_light");
  }
  static void set_colors(EyeLight& e, const LightColors& c) {
    e.ambient = c.ambient;
    e.diffuse = c.diffuse;
    e.specular = c.specular;
  }
};
}  // namespace

EyeLight to_eye_light(const Light& light, const Mat4& eye_from_world) {
  return std::visit(EyeLightBuilder{eye_from_world}, light);
}

}  // namespace softlight

namespace softlight {

// The renderer's access to ShaderInput's private model (a friend of ShaderInput).
struct ShaderInputAccess {
  static void set_model(ShaderInput& in, const LightingModel* model) { in.model_ = model; }
};

void ShaderInput::standard_terms(float* const ambient[3], float* const diffuse[3], float* const specular[3],
                                 float* alpha) const {
  if (!model_ || !material) return;
  std::vector<float> scratch;
  if (!alpha) {
    scratch.resize(static_cast<std::size_t>(count));
    alpha = scratch.data();
  }
  const ShadeTerms t{{ambient[0], ambient[1], ambient[2]},
                     {diffuse[0], diffuse[1], diffuse[2]},
                     {specular[0], specular[1], specular[2]},
                     alpha};
  shade(*model_, *material, ColorMaterial::kNone, points_of(*this, count), t);
}

void shade_or_hook(const SurfaceShader* shader, const LightingModel& model, const Material& material,
                   ColorMaterial color_material, const ShadePoints& points, const ShadeTerms& terms) {
  if (!shader) {
    shade(model, material, color_material, points, terms);
    return;
  }
  ShaderInput in;
  in.count = points.count;
  copy_positions_and_normals(in, points);
  in.material = &material;
  in.lights = model.lights;
  in.scene_ambient = model.scene_ambient;
  in.viewer = model.viewer;
  in.reflection = model.reflection;
  ShaderInputAccess::set_model(in, &model);
  shader->shade(in, ShaderOutput{terms.ambient[0], terms.ambient[1], terms.ambient[2], terms.alpha});
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < points.count; ++i) terms.diffuse[c][i] = terms.specular[c][i] = 0.0f;
}

}  // namespace softlight
