// The names of the rendering settings' values, as the scene file format
// (docs/scene-format.md) and the softlight command's flags spell them. Both read them
// from these tables, so a file and a flag accept exactly the same words.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "softlight/image.hpp"
#include "softlight/render.hpp"

namespace softlight {

template <typename Enum>
struct NamedValue {
  std::string_view name;
  Enum value;
};

// Every name of `Enum`, in the order the documentation lists them (and messages that
// list the choices). Defined for ShadingMode, Reflection, Viewer, Gamma, SamplePattern,
// ResolveFilter and RenderOutput; RenderOutput's names are the extra buffers only
// (kColor, the image itself, has none).
template <typename Enum>
std::span<const NamedValue<Enum>> value_names();

template <>
std::span<const NamedValue<ShadingMode>> value_names<ShadingMode>();
template <>
std::span<const NamedValue<Reflection>> value_names<Reflection>();
template <>
std::span<const NamedValue<Viewer>> value_names<Viewer>();
template <>
std::span<const NamedValue<Gamma>> value_names<Gamma>();
template <>
std::span<const NamedValue<SamplePattern>> value_names<SamplePattern>();
template <>
std::span<const NamedValue<ResolveFilter>> value_names<ResolveFilter>();
template <>
std::span<const NamedValue<RenderOutput>> value_names<RenderOutput>();

// The value named `name` in `names` (case-sensitive), or nothing.
template <typename Enum>
std::optional<Enum> value_from_name(std::span<const NamedValue<Enum>> names, std::string_view name) {
  for (const NamedValue<Enum>& n : names)
    if (n.name == name) return n.value;
  return std::nullopt;
}

template <typename Enum>
std::optional<Enum> value_from_name(std::string_view name) {
  return value_from_name(value_names<Enum>(), name);
}

}  // namespace softlight
