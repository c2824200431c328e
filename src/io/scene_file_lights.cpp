// "lights": directional, point, spot and area lights, their attenuation and shadows.
#include <cmath>

#include "io/scene_file_parts.hpp"
#include "scene/shadow_maps.hpp"

namespace softlight::scene_schema {

namespace {

using scene_json::Keys;
using scene_json::Kind;
using scene_json::quote;

// The light types, in the order of the key tables below.
constexpr std::string_view kTypes[] = {"directional", "point", "spot", "area"};
constexpr std::string_view kDirectionalKeys[] = {"type", "direction", "ambient", "diffuse", "specular", "shadow"};
constexpr std::string_view kPointKeys[] = {"type",     "position",    "ambient", "diffuse",
                                           "specular", "attenuation", "shadow"};
constexpr std::string_view kSpotKeys[] = {"type",    "position", "direction", "cutoff",      "exponent",
                                          "ambient", "diffuse",  "specular",  "attenuation", "shadow"};
constexpr std::string_view kAreaKeys[] = {"type",        "shape",   "position", "half_u",  "half_v",
                                          "normal",      "radius",  "ambient",  "diffuse", "specular",
                                          "attenuation", "samples", "seed",     "shadow"};
constexpr Keys kKeysOfType[] = {kDirectionalKeys, kPointKeys, kSpotKeys, kAreaKeys};
// Every key any light takes, for "does not apply" messages.
constexpr std::string_view kAllLightKeys[] = {
    "type",        "position", "direction", "cutoff", "exponent", "ambient", "diffuse",
    "specular",    "attenuation", "shape",  "half_u", "half_v",   "normal",  "radius",
    "samples",     "seed",     "shadow"};
constexpr std::string_view kShadowKeys[] = {"enabled", "resolution", "bias", "slope_bias", "normal_offset", "pcf"};
constexpr std::string_view kAttenuationKeys[] = {"linear", "inverse_square"};
constexpr NamedValue<AreaShape> kAreaShapes[] = {{"rectangle", AreaShape::kRectangle}, {"disc", AreaShape::kDisc}};

// The member `key` of light `v`, which a light of kind `kind` must have.
const Node& required(const Reader& r, const Node& v, std::string_view key, std::string_view kind) {
  const Node* n = r.find(v, key);
  if (!n) r.fail(v, "a " + std::string(kind) + " light needs " + quote(key));
  return *n;
}

// [k0, k1, k2], "none", {"linear": range} or {"inverse_square": range}.
Attenuation read_attenuation(const Reader& r, const Node& v) {
  constexpr std::string_view kForms[] = {"[k0, k1, k2]", "\"none\"", "{\"linear\": range}",
                                         "{\"inverse_square\": range}"};
  if (v.kind == Kind::kString) {
    if (r.text(v) == "none") return Attenuation::none();
    r.fail(v, "\"attenuation\" must be " + scene_json::join(kForms) + " (got " + r.describe(v) + ")");
  }
  if (v.kind == Kind::kObject) {
    r.check_keys(v, kAttenuationKeys, "attenuation");
    if (v.count != 1) r.fail(v, "\"attenuation\" needs exactly one of \"linear\" or \"inverse_square\"");
    const Node& member = r.child(v, 0);
    const bool linear = r.key(member) == "linear";
    const std::string_view what = linear ? "linear" : "inverse_square";
    const float range = r.positive(member, what);
    const Attenuation a = linear ? Attenuation::linear_falloff(range) : Attenuation::inverse_square(range);
    // 1 / range or 1 / range^2 must be a float too.
    if (!std::isfinite(a.linear) || !std::isfinite(a.quadratic))
      r.fail(member, quote(what) + " range is too small (got " + r.describe(member) + ")");
    return a;
  }
  if (v.kind != Kind::kArray)
    r.fail(v, "\"attenuation\" must be " + scene_json::join(kForms) + " (got " + r.describe(v) + ")");
  const auto e = r.numbers(v, "attenuation", 3, 3, "an array of 3 numbers [k0, k1, k2]");
  for (const Node* k : e)
    if (!(k->number >= 0)) r.fail(*k, "\"attenuation\" coefficients must be >= 0 (got " + r.describe(*k) + ")");
  const Attenuation a{static_cast<float>(e[0]->number), static_cast<float>(e[1]->number),
                      static_cast<float>(e[2]->number)};
  if (a.constant == 0 && a.linear == 0 && a.quadratic == 0) r.fail(v, "\"attenuation\" must not be all zero");
  return a;
}

// "shadow": true, false, or an object of settings (enabled unless it says otherwise).
Shadow read_shadow(const Reader& r, const Node& n) {
  Shadow shadow;
  if (n.kind == Kind::kBoolean) {
    shadow.enabled = r.boolean(n, "shadow");
    return shadow;
  }
  if (n.kind != Kind::kObject) r.type_error(n, "shadow", "true, false or a shadow object");
  r.check_keys(n, kShadowKeys, "shadow");
  shadow.enabled = true;
  if (const Node* e = r.find(n, "enabled")) shadow.enabled = r.boolean(*e, "enabled");
  if (const Node* e = r.find(n, "resolution"))
    shadow.resolution = r.integer(*e, "resolution", kMinShadowResolution, kMaxShadowResolution);
  if (const Node* e = r.find(n, "bias")) shadow.bias = r.between(*e, "bias", 0, 1e6);
  if (const Node* e = r.find(n, "slope_bias")) shadow.slope_bias = r.between(*e, "slope_bias", 0, 1e6);
  if (const Node* e = r.find(n, "normal_offset")) shadow.normal_offset = r.between(*e, "normal_offset", 0, 1e6);
  if (const Node* e = r.find(n, "pcf")) {
    shadow.pcf = r.integer(*e, "pcf", 1, 7);
    if (shadow.pcf % 2 == 0) r.fail(*e, "\"pcf\" must be 1, 3, 5 or 7 (got " + r.describe(*e) + ")");
  }
  return shadow;
}

// The index of the light's "type" in kTypes, after checking that every key of `v`
// applies to that type.
std::size_t read_type(const Reader& r, const Node& v) {
  if (v.kind != Kind::kObject) r.fail(v, "each of \"lights\" must be an object (got " + r.describe(v) + ")");
  const Node* type = r.find(v, "type");
  if (!type) r.fail(v, "light has no \"type\" (" + scene_json::list_quoted(kTypes) + ")");
  const std::size_t t = r.choice(*type, "type", kTypes);
  const Keys allowed = kKeysOfType[t];
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const Node& member = r.child(v, i);
    const std::string_view key = r.key(member);
    if (scene_json::contains(allowed, key)) continue;
    if (scene_json::contains(kAllLightKeys, key))
      r.fail_key(member, quote(key) + " does not apply to a " + std::string(kTypes[t]) + " light");
    r.fail_key(member, Reader::unknown_key_message(key, allowed, "light"));
  }
  return t;
}

AreaLight read_area_light(const Reader& r, const Node& v, const LightColors& colors,
                          const Attenuation& attenuation) {
  AreaLight l;
  if (const Node* n = r.find(v, "shape")) l.shape = r.choice(*n, "shape", std::span(kAreaShapes));
  const bool disc = l.shape == AreaShape::kDisc;
  const std::string_view kind = disc ? "disc area" : "rectangle area";
  // The keys of the other shape would be silently unused.
  constexpr std::string_view kRectangleOnly[] = {"half_u", "half_v"}, kDiscOnly[] = {"normal", "radius"};
  for (std::string_view key : disc ? Keys(kRectangleOnly) : Keys(kDiscOnly))
    if (const Node* n = r.find(v, key)) r.fail_key(*n, quote(key) + " does not apply to a " + std::string(kind) + " light");
  l.center = r.vec3(required(r, v, "position", kind), "position");
  if (disc) {
    l.normal = r.direction(required(r, v, "normal", kind), "normal");
    l.radius = r.positive(required(r, v, "radius", kind), "radius");
  } else {
    const Node& u = required(r, v, "half_u", kind);
    const Node& w = required(r, v, "half_v", kind);
    l.half_u = r.vec3(u, "half_u");
    l.half_v = r.vec3(w, "half_v");
    const Vec3 n = cross(l.half_u, l.half_v);
    const float scale = length(l.half_u) * length(l.half_v);
    if (!(scale > 0) || !(length(n) > 1e-6f * scale) || !std::isfinite(length(n)))
      r.fail(w, "\"half_u\" and \"half_v\" must be non-zero and not parallel");
  }
  const auto samples = r.pair_param(
      v, "samples", 8, "an integer or an array [u, v] of 2 integers",
      [&](const Node& e, std::string_view k) { return r.integer(e, k, 1, kMaxAreaLightSamplesPerSide); });
  l.samples_u = samples.first;
  l.samples_v = samples.second;
  if (const Node* n = r.find(v, "seed")) l.seed = r.seed(*n);
  l.color = colors;
  l.attenuation = attenuation;
  return l;
}

// The light without its "shadow".
Light read_light_itself(const Reader& r, const Node& v) {
  const std::size_t t = read_type(r, v);
  const std::string_view kind = kTypes[t];
  LightColors colors;
  if (const Node* n = r.find(v, "ambient")) colors.ambient = r.color3(*n, "ambient");
  if (const Node* n = r.find(v, "diffuse")) colors.diffuse = r.color3(*n, "diffuse");
  if (const Node* n = r.find(v, "specular")) colors.specular = r.color3(*n, "specular");

  if (t == 0) {
    DirectionalLight l;
    l.direction = r.direction(required(r, v, "direction", kind), "direction");
    l.color = colors;
    return l;
  }
  Attenuation attenuation;
  if (const Node* n = r.find(v, "attenuation")) attenuation = read_attenuation(r, *n);
  if (t == 3) return read_area_light(r, v, colors, attenuation);
  if (t == 1) {
    PointLight l;
    l.position = r.vec3(required(r, v, "position", kind), "position");
    l.color = colors;
    l.attenuation = attenuation;
    return l;
  }
  SpotLight l;
  l.position = r.vec3(required(r, v, "position", kind), "position");
  l.direction = r.direction(required(r, v, "direction", kind), "direction");
  if (const Node* n = r.find(v, "cutoff")) {
    l.cutoff_degrees = r.real(*n, "cutoff");
    if (!((l.cutoff_degrees >= 0.0f && l.cutoff_degrees <= 90.0f) || l.cutoff_degrees == 180.0f))
      r.fail(*n, "\"cutoff\" must be between 0 and 90, or 180 (got " + r.describe(*n) + ")");
  }
  if (const Node* n = r.find(v, "exponent")) l.exponent = r.between(*n, "exponent", 0, 128);
  l.color = colors;
  l.attenuation = attenuation;
  return l;
}

}  // namespace

void read_lights(const Reader& r, const Node& v, Scene& scene) {
  if (v.kind != Kind::kArray) r.type_error(v, "lights", "an array");
  if (v.count > kMaxSceneLights)
    r.fail(r.child(v, kMaxSceneLights), "more than " + std::to_string(kMaxSceneLights) + " lights");
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const Node& entry = r.child(v, i);
    Light light = read_light_itself(r, entry);
    if (const Node* n = r.find(entry, "shadow")) {
      const Shadow shadow = read_shadow(r, *n);
      std::visit([&](auto& l) { l.shadow = shadow; }, light);
    }
    scene.lights.push_back(std::move(light));
  }
}

}  // namespace softlight::scene_schema
