// "image", "shading" and "global_illumination": the render settings of a scene file.
#include <cmath>

#include "io/scene_file_parts.hpp"

namespace softlight::scene_schema {

namespace {

constexpr std::string_view kImageKeys[] = {"width",   "height",         "background", "gamma",
                                           "samples", "sample_pattern", "filter",     "ssao"};
constexpr std::string_view kSsaoKeys[] = {"enabled", "radius", "samples", "strength", "blur"};
constexpr std::string_view kShadingKeys[] = {"mode",       "reflection",        "viewer",
                                             "two_sided",  "separate_specular", "cull",
                                             "flat_point", "energy_conserving"};
constexpr std::string_view kGlobalIlluminationKeys[] = {"enabled", "vpl_count", "clamp", "bounce", "seed"};

constexpr NamedValue<CullMode> kCullModes[] = {
    {"none", CullMode::kNone}, {"back", CullMode::kBack}, {"front", CullMode::kFront}};
constexpr NamedValue<FlatPoint> kFlatPoints[] = {{"centroid", FlatPoint::kCentroid},
                                                 {"provoking", FlatPoint::kProvokingVertex}};

void read_ssao(const Reader& r, const Node& v, SsaoOptions& o) {
  r.object(v, "ssao");
  r.check_keys(v, kSsaoKeys, "ssao");
  // An "ssao" object turns SSAO on unless it says "enabled": false.
  o.enabled = true;
  if (const Node* n = r.find(v, "enabled")) o.enabled = r.boolean(*n, "enabled");
  if (const Node* n = r.find(v, "radius")) o.radius = r.positive(*n, "radius");
  if (const Node* n = r.find(v, "samples")) o.samples = r.integer(*n, "samples", 1, kMaxSsaoSamples);
  if (const Node* n = r.find(v, "strength")) o.strength = r.between(*n, "strength", 0, kMaxSsaoStrength);
  if (const Node* n = r.find(v, "blur")) o.blur = r.boolean(*n, "blur");
}

}  // namespace

void read_image(const Reader& r, const Node& v, RenderOptions& options) {
  r.object(v, "image");
  r.check_keys(v, kImageKeys, "image");
  if (const Node* n = r.find(v, "width")) options.width = r.integer(*n, "width", 1, kMaxImageSide);
  if (const Node* n = r.find(v, "height")) options.height = r.integer(*n, "height", 1, kMaxImageSide);
  if (const Node* n = r.find(v, "background")) options.background = r.color34(*n, "background");
  if (const Node* n = r.find(v, "gamma")) options.gamma = r.choice(*n, "gamma", value_names<Gamma>());
  if (const Node* n = r.find(v, "samples")) {
    options.samples = r.integer(*n, "samples", 1, 16);
    if (options.samples != 1 && options.samples != 4 && options.samples != 8 && options.samples != 16)
      r.fail(*n, "\"samples\" must be 1, 4, 8 or 16 (got " + r.describe(*n) + ")");
  }
  if (const Node* n = r.find(v, "sample_pattern"))
    options.sample_pattern = r.choice(*n, "sample_pattern", value_names<SamplePattern>());
  if (const Node* n = r.find(v, "filter")) options.filter = r.choice(*n, "filter", value_names<ResolveFilter>());
  if (const Node* n = r.find(v, "ssao")) read_ssao(r, *n, options.ssao);
}

void read_shading(const Reader& r, const Node& v, RenderOptions& o) {
  r.object(v, "shading");
  r.check_keys(v, kShadingKeys, "shading");
  if (const Node* n = r.find(v, "mode")) o.shading = r.choice(*n, "mode", value_names<ShadingMode>());
  if (const Node* n = r.find(v, "reflection")) o.reflection = r.choice(*n, "reflection", value_names<Reflection>());
  if (const Node* n = r.find(v, "viewer")) o.viewer = r.choice(*n, "viewer", value_names<Viewer>());
  if (const Node* n = r.find(v, "two_sided")) o.two_sided = r.boolean(*n, "two_sided");
  if (const Node* n = r.find(v, "separate_specular")) o.separate_specular = r.boolean(*n, "separate_specular");
  if (const Node* n = r.find(v, "cull")) o.cull = r.choice(*n, "cull", std::span(kCullModes));
  if (const Node* n = r.find(v, "flat_point")) o.flat_point = r.choice(*n, "flat_point", std::span(kFlatPoints));
  if (const Node* n = r.find(v, "energy_conserving")) o.energy_conserving = r.boolean(*n, "energy_conserving");
}

GlobalIllumination read_global_illumination(const Reader& r, const Node& v) {
  r.object(v, "global_illumination");
  r.check_keys(v, kGlobalIlluminationKeys, "global_illumination");
  GlobalIllumination gi;
  gi.enabled = true;
  if (const Node* n = r.find(v, "enabled")) gi.enabled = r.boolean(*n, "enabled");
  if (const Node* n = r.find(v, "vpl_count")) gi.vpl_count = r.integer(*n, "vpl_count", 1, kMaxVplCount);
  if (const Node* n = r.find(v, "clamp")) {
    gi.clamp = r.positive(*n, "clamp");
    if (!std::isfinite(gi.clamp * gi.clamp)) r.fail(*n, "\"clamp\" is too large (got " + r.describe(*n) + ")");
  }
  if (const Node* n = r.find(v, "bounce")) gi.bounce = r.boolean(*n, "bounce");
  if (const Node* n = r.find(v, "seed")) gi.seed = r.seed(*n);
  return gi;
}

}  // namespace softlight::scene_schema
