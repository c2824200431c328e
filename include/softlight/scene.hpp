// A scene built in code: camera, lights, ambient light and objects. render.hpp (included
// here) renders it.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "softlight/camera.hpp"
#include "softlight/global_illumination.hpp"
#include "softlight/image.hpp"
#include "softlight/light.hpp"
#include "softlight/material.hpp"
#include "softlight/mesh.hpp"
#include "softlight/render.hpp"
#include "softlight/shader.hpp"
#include "softlight/texture.hpp"

namespace softlight {

// A texture as a material uses it. Texels are linear values: colour maps loaded for an
// sRGB output are decoded from sRGB (ColorSpace::kSrgb), data maps never are.
struct TextureMap {
  std::shared_ptr<const Texture> texture;  // null: no map
  // Repeat, trilinear filtering by default.
  SamplerState sampler{TextureWrap::kRepeat, TextureWrap::kRepeat, TextureFilter::kLinearMipmapLinear,
                       TextureFilter::kLinear};
  bool on() const { return texture && !texture->empty(); }
};

// Largest |bump_scale| the scene and MTL readers accept. Not a physical limit: at this
// scale the smallest height step of an 8-bit map (1/255 between the two neighbours of
// a central difference) tilts the normal by atan(500 / 255), about 63 degrees, so
// larger values are taken for mistakes rather than rendered as noise.
constexpr float kMaxBumpScale = 1000.0f;

// Texture maps of a material (docs/textures.md). Texture coordinates come from the
// mesh; a mesh without them is drawn without its maps.
//   diffuse:  modulates the lit colour before the specular term is added (GL_MODULATE
//             with separate specular; a textured material always keeps specular apart)
//   specular: multiplies the specular term (RGB)
//   emission: multiplies the emission colour
//   alpha:    multiplies alpha by its red channel
//   normal:   tangent-space normals, 8-bit (128, 128, 255) being the unperturbed normal
//   bump:     heights in the red channel; bump_scale times the difference of heights one
//             texel apart tilts the normal
// Normal and bump maps need per-pixel (Phong) shading; Gouraud and flat shading light
// the mesh's own normals and ignore them.
struct MaterialMaps {
  TextureMap diffuse, specular, emission, alpha, normal, bump;
  float bump_scale = 1.0f;  // -kMaxBumpScale..kMaxBumpScale in scene and MTL files
  bool any() const {
    return diffuse.on() || specular.on() || emission.on() || alpha.on() || normal.on() || bump.on();
  }
};

struct Object {
  std::shared_ptr<const Mesh> mesh;
  Material material;
  // Material of back faces when RenderOptions::two_sided is set; `material` otherwise.
  std::optional<Material> back_material;
  MaterialMaps maps;  // both sides
  // Replaces the lighting equation for this object (softlight/shader.hpp); null: the
  // equation. Maps, shadows and ambient occlusion do not apply to a hooked object.
  std::shared_ptr<const SurfaceShader> shader;
  Mat4 world_from_model = Mat4::identity();
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  Vec3 ambient{0.2f, 0.2f, 0.2f};  // a_scene (GL_LIGHT_MODEL_AMBIENT), linear RGB
  std::vector<Object> objects;
  GlobalIllumination global_illumination;  // off by default

  Object& add(Mesh mesh, const Material& material, const Mat4& world_from_model = Mat4::identity());
};

// Most lights one render evaluates: the scene's lights with each area light counted as
// its samples and global illumination's virtual point lights (every pixel loops over
// all of them). More is a LimitError.
constexpr std::size_t kMaxRenderLights = 65536;

}  // namespace softlight
