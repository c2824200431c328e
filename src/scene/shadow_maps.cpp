#include "scene/shadow_maps.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/memory.hpp"
#include "softlight/error.hpp"

namespace softlight {

namespace {

// Spot lights with wider cones get a cube: one map over a cone much wider than this
// spreads its texels too thinly (at 90 degrees the field of view would be 180).
constexpr float kMaxSpotMapCutoff = 60.0f;

// Point lights, and spot lights too wide for one map, get a cube of six maps.
bool needs_cube(const Light& l) {
  if (std::holds_alternative<PointLight>(l)) return true;
  const auto* spot = std::get_if<SpotLight>(&l);
  return spot && spot->cutoff_degrees > kMaxSpotMapCutoff;
}

const Shadow& shadow_of(const Light& light) {
  return std::visit([](const auto& l) -> const Shadow& { return l.shadow; }, light);
}

// Renders the frame's draws from a light: `light_from_world` and `projection` make the
// map's clip space. Returns the map with its clip_from_eye in the camera's eye space.
ShadowMap render_map(const Frame& camera_frame, const Mat4& world_from_eye, const Mat4& light_from_world,
                     const Mat4& projection, int size, float slope_bias, Pipeline& pipeline) {
  Frame f;
  f.depth_only = true;
  f.clear_color = false;
  f.clip_from_eye = projection;
  f.tile_size = camera_frame.tile_size;
  f.batch_bytes = camera_frame.batch_bytes;
  DrawState state;
  state.lit = false;
  state.shading = ShadingMode::kGouraud;
  state.cull = CullMode::kNone;
  state.polygon_offset_factor = slope_bias;
  state.polygon_offset_units = 4.0f;
  f.states.push_back(state);
  const Mat4 light_from_eye = light_from_world * world_from_eye;
  for (const Draw& d : camera_frame.draws) {
    Draw sd;
    sd.geometry = d.geometry;
    sd.geometry.normals = {};
    sd.geometry.colors = {};
    sd.geometry.texcoords = {};
    sd.geometry.tangents = {};
    sd.eye_from_model = light_from_eye * d.eye_from_model;
    sd.eye_from_model_normal = Mat3{};
    sd.state = 0;
    // Points and lines cast no shadows.
    if (sd.geometry.primitive != Primitive::kTriangles) continue;
    f.draws.push_back(sd);
  }
  ShadowMap m;
  m.size = size;
  m.depth.assign(static_cast<std::size_t>(size) * size, 1.0f);
  ColorTarget target;
  target.width = target.height = size;
  pipeline.render(f, target, m.depth.data());
  m.clip_from_eye = projection * light_from_eye;
  return m;
}

// An up vector not parallel to `dir`.
Vec3 up_for(Vec3 dir) { return std::fabs(dir.y) < 0.99f * length(dir) ? Vec3{0, 1, 0} : Vec3{1, 0, 0}; }

}  // namespace

void validate_shadow(const Shadow& s) {
  if (s.resolution < kMinShadowResolution || s.resolution > kMaxShadowResolution)
    throw InputError("shadow resolution " + std::to_string(s.resolution) + " is outside " +
                     std::to_string(kMinShadowResolution) + ".." + std::to_string(kMaxShadowResolution));
  if (s.pcf != 1 && s.pcf != 3 && s.pcf != 5 && s.pcf != 7)
    throw InputError("shadow pcf must be 1, 3, 5 or 7 (got " + std::to_string(s.pcf) + ")");
  for (float v : {s.bias, s.slope_bias, s.normal_offset})
    if (!(v >= 0.0f && v <= 1e6f)) throw InputError("shadow biases must be finite and >= 0");
}

LightShadows render_shadow_maps(const std::vector<Light>& lights, const Frame& frame,
                                const Mat4& eye_from_world, Vec3 centre, float radius, Pipeline& pipeline) {
  LightShadows out(lights.size());
  std::uint64_t bytes = 0;
  for (const Light& l : lights) {
    const Shadow& s = shadow_of(l);
    if (!s.enabled) continue;
    validate_shadow(s);
    const bool cube = needs_cube(l);
    bytes += std::uint64_t(s.resolution) * s.resolution * 4 * (cube ? 6 : 1);
  }
  if (bytes == 0) return out;
  check_memory_available(bytes, "shadow maps");
  Mat4 world_from_eye;
  if (!invert(eye_from_world, world_from_eye)) throw InputError("camera matrix cannot be inverted");
  radius = std::max(radius, 1e-6f);

  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    const Shadow& s = shadow_of(l);
    if (!s.enabled) continue;
    auto shadow = std::make_shared<LightShadow>();
    shadow->bias = s.bias;
    shadow->bias_texels = s.bias == 0.0f ? 1.0f : 0.0f;
    shadow->normal_offset = s.normal_offset;
    shadow->pcf = s.pcf;
    const int size = s.resolution;
    if (const auto* d = std::get_if<DirectionalLight>(&l)) {
      // An orthographic box around the scene's bounding sphere, looking along the light.
      const Vec3 dir = normalize(d->direction);
      const Mat4 view = look_at(centre - dir * (2.0f * radius), centre, up_for(dir));
      const Mat4 proj = orthographic(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
      ShadowMap m = render_map(frame, world_from_eye, view, proj, size, s.slope_bias, pipeline);
      m.perspective = false;
      m.near_plane = radius * 0.5f;
      m.far_plane = radius * 3.5f;
      m.texel_world = 2.0f * radius / static_cast<float>(size);
      shadow->maps.push_back(std::move(m));
    } else {
      Vec3 position, direction{0, 0, -1};
      float cutoff = 180.0f;
      if (const auto* p = std::get_if<PointLight>(&l)) position = p->position;
      if (const auto* sp = std::get_if<SpotLight>(&l)) {
        position = sp->position;
        direction = normalize(sp->direction);
        cutoff = sp->cutoff_degrees;
      }
      const float dist = length(centre - position);
      const float far_plane = std::max(dist + radius, 1e-3f) * 1.01f;
      const float near_plane = std::max(far_plane * 1e-4f, (dist - radius) * 0.9f);
      if (!needs_cube(l)) {
        // One perspective map over the cone (with a margin for the filter).
        const float fov = std::min(2.0f * cutoff + 4.0f, 179.0f);
        const Mat4 view = look_at(position, position + direction, up_for(direction));
        const Mat4 proj = perspective(fov, 1.0f, near_plane, far_plane);
        ShadowMap m = render_map(frame, world_from_eye, view, proj, size, s.slope_bias, pipeline);
        m.perspective = true;
        m.near_plane = near_plane;
        m.far_plane = far_plane;
        m.tan_half_fov = std::tan(fov * 0.5f * 0.017453292519943295f);
        shadow->maps.push_back(std::move(m));
      } else {
        // A cube of six maps. Each face sees a little more than 90 degrees so that the
        // filter's taps near a face's edge still fall inside it: no seams.
        const float margin = static_cast<float>(s.pcf / 2 + 2) * 2.0f / static_cast<float>(size);
        const float tan_half = 1.0f + margin;
        const float fov = 2.0f * std::atan(tan_half) * 57.29577951308232f;
        const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        const Vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
        const Mat4 proj = perspective(fov, 1.0f, near_plane, far_plane);
        for (int f = 0; f < 6; ++f) {
          const Mat4 view = look_at(position, position + axes[f], ups[f]);
          ShadowMap m = render_map(frame, world_from_eye, view, proj, size, s.slope_bias, pipeline);
          m.perspective = true;
          m.near_plane = near_plane;
          m.far_plane = far_plane;
          m.tan_half_fov = tan_half;
          shadow->maps.push_back(std::move(m));
          const Vec4 a = eye_from_world * Vec4{axes[f].x, axes[f].y, axes[f].z, 0.0f};
          shadow->axes[f] = {a.x, a.y, a.z};
        }
        const Vec4 pe = eye_from_world * Vec4{position.x, position.y, position.z, 1.0f};
        shadow->position_eye = {pe.x, pe.y, pe.z};
      }
    }
    out[i] = std::move(shadow);
  }
  return out;
}

}  // namespace softlight
