#include "softlight/names.hpp"

namespace softlight {

namespace {

constexpr NamedValue<ShadingMode> kShadingModes[] = {
    {"flat", ShadingMode::kFlat}, {"gouraud", ShadingMode::kGouraud}, {"phong", ShadingMode::kPhong}};
constexpr NamedValue<Reflection> kReflections[] = {{"phong", Reflection::kPhong},
                                                   {"blinn-phong", Reflection::kBlinnPhong}};
constexpr NamedValue<Viewer> kViewers[] = {{"local", Viewer::kLocal}, {"infinite", Viewer::kInfinite}};
constexpr NamedValue<Gamma> kGammas[] = {{"linear", Gamma::kLinear}, {"srgb", Gamma::kSrgb}};
constexpr NamedValue<SamplePattern> kSamplePatterns[] = {{"ordered", SamplePattern::kOrderedGrid},
                                                         {"rotated", SamplePattern::kRotatedGrid}};
constexpr NamedValue<ResolveFilter> kResolveFilters[] = {{"box", ResolveFilter::kBox},
                                                         {"tent", ResolveFilter::kTent}};
constexpr NamedValue<RenderOutput> kRenderOutputs[] = {
    {"ambient", RenderOutput::kAmbient}, {"diffuse", RenderOutput::kDiffuse},
    {"specular", RenderOutput::kSpecular}, {"normal", RenderOutput::kNormal},
    {"depth", RenderOutput::kDepth},     {"ao", RenderOutput::kAmbientOcclusion}};

}  // namespace

template <>
std::span<const NamedValue<ShadingMode>> value_names<ShadingMode>() {
  return kShadingModes;
}
template <>
std::span<const NamedValue<Reflection>> value_names<Reflection>() {
  return kReflections;
}
template <>
std::span<const NamedValue<Viewer>> value_names<Viewer>() {
  return kViewers;
}
template <>
std::span<const NamedValue<Gamma>> value_names<Gamma>() {
  return kGammas;
}
template <>
std::span<const NamedValue<SamplePattern>> value_names<SamplePattern>() {
  return kSamplePatterns;
}
template <>
std::span<const NamedValue<ResolveFilter>> value_names<ResolveFilter>() {
  return kResolveFilters;
}
template <>
std::span<const NamedValue<RenderOutput>> value_names<RenderOutput>() {
  return kRenderOutputs;
}

}  // namespace softlight
