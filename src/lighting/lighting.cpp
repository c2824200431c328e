#include "lighting/lighting.hpp"

#include "core/cpu.hpp"
#include "lighting/fast_pow.hpp"
#include "lighting/kernels.hpp"
#include "softlight/error.hpp"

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
  float px = p.x, py = p.y, pz = p.z, nx = n.x, ny = n.y, nz = n.z;
  float cr = color.x, cg = color.y, cb = color.z, ca = color.w;
  ShadePoints pts;
  pts.px = &px;
  pts.py = &py;
  pts.pz = &pz;
  pts.nx = &nx;
  pts.ny = &ny;
  pts.nz = &nz;
  pts.color[0] = &cr;
  pts.color[1] = &cg;
  pts.color[2] = &cb;
  pts.color[3] = &ca;
  pts.count = 1;
  PointTerms r;
  ShadeTerms t;
  t.ambient[0] = &r.ambient.x;
  t.ambient[1] = &r.ambient.y;
  t.ambient[2] = &r.ambient.z;
  t.diffuse[0] = &r.diffuse.x;
  t.diffuse[1] = &r.diffuse.y;
  t.diffuse[2] = &r.diffuse.z;
  t.specular[0] = &r.specular.x;
  t.specular[1] = &r.specular.y;
  t.specular[2] = &r.specular.z;
  t.alpha = &r.alpha;
  shade(model, material, color_material, pts, t);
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
    set_attenuation(e, l.attenuation);
    return e;
  }
  EyeLight operator()(const SpotLight& l) const {
    EyeLight e;
    e.position = to_vec4(eye_from_world.transform_point(l.position), 1.0f);
    e.spot_direction = normalize(eye_from_world.transform_vector(l.direction));
    e.spot_cutoff_degrees = l.cutoff_degrees;
    e.spot_exponent = l.exponent;
    set_colors(e, l.color);
    set_attenuation(e, l.attenuation);
    return e;
  }
  // An area light is many lights: render() replaces it by its samples first
  // (expand_area_lights); one EyeLight cannot stand for it.
  EyeLight operator()(const AreaLight&) const {
    throw InputError(
        "an area light must be expanded into its samples (expand_area_lights) before to_eye_light");
  }
  static void set_colors(EyeLight& e, const LightColors& c) {
    e.ambient = c.ambient;
    e.diffuse = c.diffuse;
    e.specular = c.specular;
  }
  static void set_attenuation(EyeLight& e, const Attenuation& a) {
    e.k0 = a.constant;
    e.k1 = a.linear;
    e.k2 = a.quadratic;
  }
};
}  // namespace

EyeLight to_eye_light(const Light& light, const Mat4& eye_from_world) {
  return std::visit(EyeLightBuilder{eye_from_world}, light);
}

}  // namespace softlight

namespace softlight {

void ShaderInput::standard_terms(float* const ambient[3], float* const diffuse[3], float* const specular[3],
                                 float* alpha) const {
  if (!model || !material) return;
  ShadePoints p;
  p.px = px;
  p.py = py;
  p.pz = pz;
  p.nx = nx;
  p.ny = ny;
  p.nz = nz;
  p.count = count;
  ShadeTerms t;
  for (int c = 0; c < 3; ++c) {
    t.ambient[c] = ambient[c];
    t.diffuse[c] = diffuse[c];
    t.specular[c] = specular[c];
  }
  std::vector<float> scratch;
  if (!alpha) {
    scratch.resize(static_cast<std::size_t>(count));
    alpha = scratch.data();
  }
  t.alpha = alpha;
  shade(*model, *material, ColorMaterial::kNone, p, t);
}

void shade_or_hook(const SurfaceShader* shader, const LightingModel& model, const Material& material,
                   ColorMaterial color_material, const ShadePoints& points, const ShadeTerms& terms) {
  if (!shader) {
    shade(model, material, color_material, points, terms);
    return;
  }
  ShaderInput in;
  in.count = points.count;
  in.px = points.px;
  in.py = points.py;
  in.pz = points.pz;
  in.nx = points.nx;
  in.ny = points.ny;
  in.nz = points.nz;
  in.material = &material;
  in.lights = model.lights;
  in.scene_ambient = model.scene_ambient;
  in.viewer = model.viewer;
  in.reflection = model.reflection;
  in.model = &model;
  shader->shade(in, ShaderOutput{terms.ambient[0], terms.ambient[1], terms.ambient[2], terms.alpha});
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < points.count; ++i) terms.diffuse[c][i] = terms.specular[c][i] = 0.0f;
}

}  // namespace softlight
