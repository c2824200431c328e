// "materials" and the materials objects name or write in place: colours, shininess and
// texture maps, with the lint findings about energy conservation.
#include "io/scene_file_parts.hpp"
#include "softlight/error.hpp"

namespace softlight::scene_schema {

namespace {

using scene_json::Kind;
using scene_json::quote;
using scene_json::short_number;

constexpr std::string_view kMaterialKeys[] = {
    "ambient",      "diffuse",   "specular",  "shininess",  "emission",       "diffuse_map",  "specular_map",
    "emission_map", "alpha_map", "normal_map", "bump_map", "bump_scale", "texture_filter", "texture_wrap"};
// The keys of kMaterialKeys that describe texture maps.
constexpr std::string_view kTextureKeys[] = {"diffuse_map", "specular_map",   "emission_map",
                                             "alpha_map",   "normal_map",     "bump_map",
                                             "bump_scale",  "texture_filter", "texture_wrap"};
// Each filter names the minifying filter; magnification has no mipmaps, so it is
// nearest for "nearest" and linear otherwise.
constexpr NamedValue<TextureFilter> kTextureFilters[] = {{"nearest", TextureFilter::kNearest},
                                                         {"linear", TextureFilter::kLinear},
                                                         {"trilinear", TextureFilter::kLinearMipmapLinear}};
constexpr NamedValue<TextureWrap> kTextureWraps[] = {{"repeat", TextureWrap::kRepeat},
                                                     {"clamp", TextureWrap::kClampToEdge},
                                                     {"mirror", TextureWrap::kMirroredRepeat}};

// "texture_filter" and "texture_wrap": how every map of the material is sampled.
SamplerState read_sampler(const Reader& r, const Node& v) {
  SamplerState sampler = TextureMap{}.sampler;
  if (const Node* n = r.find(v, "texture_filter")) {
    sampler.min_filter = r.choice(*n, "texture_filter", std::span(kTextureFilters));
    sampler.mag_filter = sampler.min_filter == TextureFilter::kNearest ? TextureFilter::kNearest : TextureFilter::kLinear;
  }
  if (const Node* n = r.find(v, "texture_wrap"))
    sampler.wrap_s = sampler.wrap_t = r.choice(*n, "texture_wrap", std::span(kTextureWraps));
  return sampler;
}

}  // namespace

void Materials::read_table(const Node& v) {
  r_.object(v, "materials");
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const Node& member = r_.child(v, i);
    const std::string_view name = r_.key(member);
    if (name.empty()) r_.fail_key(member, "a material name must not be empty");
    if (member.kind != Kind::kObject) r_.type_error(member, name, "a material object");
    table_.emplace(std::string(name), read(member, true));
    names_.push_back(name);
  }
}

MaterialEntry Materials::read(const Node& v, bool named) {
  r_.check_keys(v, kMaterialKeys, "material");
  MaterialEntry e;
  Material& m = e.material;
  if (const Node* n = r_.find(v, "ambient")) m.ambient = r_.color3(*n, "ambient");
  if (const Node* n = r_.find(v, "diffuse")) m.diffuse = r_.color34(*n, "diffuse");
  if (const Node* n = r_.find(v, "specular")) m.specular = r_.color3(*n, "specular");
  if (const Node* n = r_.find(v, "emission")) m.emission = r_.color3(*n, "emission");
  if (const Node* n = r_.find(v, "shininess")) m.shininess = r_.between(*n, "shininess", 0, 128);
  const SamplerState sampler = read_sampler(r_, v);
  auto map = [&](std::string_view key, ColorSpace space, TextureMap& out) {
    const Node* n = r_.find(v, key);
    if (!n) return;
    out.texture = texture(*n, key, space);
    out.sampler = sampler;
  };
  map("diffuse_map", files_.color_maps, e.maps.diffuse);
  map("specular_map", files_.color_maps, e.maps.specular);
  map("emission_map", files_.color_maps, e.maps.emission);
  map("alpha_map", ColorSpace::kLinear, e.maps.alpha);
  map("normal_map", ColorSpace::kLinear, e.maps.normal);
  map("bump_map", ColorSpace::kLinear, e.maps.bump);
  if (const Node* n = r_.find(v, "bump_scale"))
    e.maps.bump_scale = r_.between(*n, "bump_scale", -kMaxBumpScale, kMaxBumpScale);
  lint(v, m, named);
  return e;
}

// A texture file named by `v`, loaded through the scene's one cache.
std::shared_ptr<const Texture> Materials::texture(const Node& v, std::string_view key, ColorSpace space) {
  const std::string_view path = r_.string(v, key);
  if (path.empty()) r_.fail(v, quote(key) + " must not be empty");
  try {
    return files_.textures.load(files_.resolve(path), space);
  } catch (const Error& e) {
    r_.fail(v, "cannot load texture " + quote(path) + ": " + e.what());
  }
}

MaterialEntry Materials::ref(const Node& v, std::string_view what) {
  if (v.kind == Kind::kObject) return read(v, false);
  if (v.kind != Kind::kString) r_.type_error(v, what, "a material name or a material object");
  const std::string name(r_.text(v));
  const auto it = table_.find(name);
  if (it != table_.end()) return it->second;
  std::string message = "unknown material " + quote(name);
  if (table_.empty()) {
    message += " (the scene has no \"materials\")";
  } else {
    const std::string suggestion = scene_json::closest(name, names_);
    if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
  }
  r_.fail(v, message);
}

// Map keys written in place are refused at the key, before any file is loaded; a
// named material with maps at the name.
MaterialEntry Materials::back_ref(const Node& v) {
  constexpr std::string_view kBothSides = "texture maps apply to both sides; give them in \"material\"";
  if (v.kind == Kind::kObject) {
    for (std::uint32_t i = 0; i < v.count; ++i) {
      const Node& member = r_.child(v, i);
      const std::string_view key = r_.key(member);
      if (scene_json::contains(kTextureKeys, key))
        r_.fail_key(member, quote(key) + " in \"back_material\": " + std::string(kBothSides));
    }
  }
  MaterialEntry e = ref(v, "back_material");
  if (e.maps.any())
    r_.fail(v, "\"back_material\" " + quote(r_.text(v)) + " has texture maps: " + std::string(kBothSides));
  return e;
}

// Findings about a material `v` (a member: a named entry of "materials", or an
// object's "material" or "back_material" written in place), reported at its key.
void Materials::lint(const Node& v, const Material& m, bool named) const {
  const std::string what = named ? "material " + quote(r_.key(v)) : "inline " + std::string(r_.key(v));
  constexpr const char* kChannels[] = {"red", "green", "blue"};
  std::string over;
  int count = 0;
  const Vec3 d{m.diffuse.x, m.diffuse.y, m.diffuse.z};
  for (int c = 0; c < 3; ++c) {
    const double sum = double(m.ambient[c]) + d[c] + m.specular[c];
    if (!(sum > 1.0 + 1e-6)) continue;  // 0.3 + 0.5 + 0.2 in float is 1 + 1e-8
    over += std::string(count++ > 0 ? ", " : "") + kChannels[c] + " " + short_number(sum);
  }
  if (count > 0)
    r_.warn(v, what + " reflects more light than it receives: ambient + diffuse + specular exceeds 1 in " + over);
  if (m.shininess == 0 && (m.specular.x > 0 || m.specular.y > 0 || m.specular.z > 0)) {
    const Node* shininess = r_.find(v, "shininess");
    r_.warn(shininess ? *shininess : v,
            what +
                " has a specular colour with shininess 0: max(X, 0)^0 = 1 adds the "
                "whole specular colour wherever the light reaches");
  }
}

}  // namespace softlight::scene_schema
