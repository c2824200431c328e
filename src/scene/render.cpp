#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include "core/memory.hpp"
#include "lighting/energy.hpp"
#include "core/thread_pool.hpp"
#include "effects/ssao.hpp"
#include "effects/supersample.hpp"
#include "lighting/lighting.hpp"
#include "raster/frame.hpp"
#include "raster/pipeline.hpp"
#include "scene/shadows.hpp"
#include "scene/global_illumination.hpp"
#include "softlight/error.hpp"
#include "softlight/scene.hpp"

namespace softlight {

Object& Scene::add(Mesh mesh, const Material& material, const Mat4& world_from_model) {
  Object o;
  o.mesh = std::make_shared<const Mesh>(std::move(mesh));
  o.material = material;
  o.world_from_model = world_from_model;
  objects.push_back(std::move(o));
  return objects.back();
}

namespace {

void check_camera(const Camera& c) {
  auto finite = [](Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite(c.position) || !finite(c.target) || !finite(c.up))
    throw InputError("camera position, target and up must be finite");
  if (length(cross(c.target - c.position, c.up)) == 0.0f)
    throw InputError("camera up must not be parallel to the view direction (or zero)");
  if (!(c.near_plane > 0.0f) || !(c.far_plane > c.near_plane) || !std::isfinite(c.far_plane))
    throw InputError("camera needs 0 < near < far");
  if (c.projection == Projection::kPerspective && !(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
    throw InputError("camera fov_y must be between 0 and 180 degrees");
  if (c.projection == Projection::kOrthographic && !(c.height > 0.0f && std::isfinite(c.height)))
    throw InputError("orthographic camera height must be positive");
}


// Pipelines (with their worker threads and per-frame memory) and depth buffers are
// kept between render() calls, so repeated renders neither start threads nor fault in
// fresh memory. Concurrent calls each take their own.
struct Renderer {
  std::unique_ptr<Pipeline> pipeline;
  std::vector<float> depth;
  int threads = 0;
  // For SSAO and supersampling: a pool for their per-row loops, a float RGBA image for
  // the normal pass and the sample passes, and the SSAO inputs and factors.
  std::unique_ptr<ThreadPool> pool;
  std::vector<float> rgba;
  SsaoBuffers ssao;
  std::vector<float> ao, ao_scratch;
  std::vector<double> resolve_sums;
};

std::mutex renderers_mutex;
std::vector<Renderer> idle_renderers;
constexpr std::size_t kMaxIdleRenderers = 4;

Renderer take_renderer(int threads) {
  {
    std::lock_guard lock(renderers_mutex);
    for (std::size_t i = 0; i < idle_renderers.size(); ++i)
      if (idle_renderers[i].threads == threads) {
        Renderer r = std::move(idle_renderers[i]);
        idle_renderers.erase(idle_renderers.begin() + static_cast<std::ptrdiff_t>(i));
        return r;
      }
  }
  Renderer r;
  r.pipeline = std::make_unique<Pipeline>(threads);
  r.threads = threads;
  return r;
}

void give_back(Renderer r) {
  std::lock_guard lock(renderers_mutex);
  if (idle_renderers.size() < kMaxIdleRenderers) idle_renderers.push_back(std::move(r));
}

// Replaces the image with linear eye-space depth as grey, normalized over the covered
// pixels: black at the nearest surface, white at the farthest and for the background.
// (Window depth itself is hyperbolic under perspective and would show nearly white.)
void depth_to_grey(const std::vector<float>& depth, const Mat4& clip_from_eye, Image& image) {
  Mat4 eye_from_clip;
  if (!invert(clip_from_eye, eye_from_clip)) return;
  // Eye z of window depth d on the view axis: unproject (0, 0, 2d - 1, 1).
  auto eye_distance = [&](float d) {
    Vec4 e = eye_from_clip * Vec4{0, 0, 2 * d - 1, 1};
    return e.w != 0 ? -e.z / e.w : 0.0f;
  };
  // Depths outside [0, 1] (rounding under extreme projective matrices) count as the
  // nearest or farthest value; non-finite distances are left out of the range.
  auto covered = [](float d) { return d < 1.0f; };
  float lo = INFINITY, hi = -INFINITY;
  for (float d : depth)
    if (covered(d)) {
      float z = eye_distance(std::max(d, 0.0f));
      if (!std::isfinite(z)) continue;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  const float span = hi > lo ? hi - lo : 1.0f;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      float d = depth[static_cast<std::size_t>(y) * image.width() + x];
      float g = covered(d) ? (eye_distance(std::max(d, 0.0f)) - lo) / span : 1.0f;
      g = g >= 0.0f ? std::min(g, 1.0f) : (g < 0.0f ? 0.0f : 1.0f);  // NaN: as far
      image.set_pixel(x, y, {g, g, g, 1});
    }
}

bool casts_shadows(const std::vector<Light>& lights) {
  for (const Light& l : lights)
    if (std::visit([](const auto& x) { return x.shadow.enabled; }, l)) return true;
  return false;
}

// A sphere holding every vertex of the scene, in world space.
void scene_bounds(const Scene& scene, Vec3& centre, float& radius) {
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Object& o : scene.objects)
    for (const Vec3& p : o.mesh->positions) {
      const Vec4 w = o.world_from_model * Vec4{p.x, p.y, p.z, 1.0f};
      if (!(w.w != 0.0f)) continue;
      const Vec3 q{w.x / w.w, w.y / w.w, w.z / w.w};
      if (!std::isfinite(q.x + q.y + q.z)) continue;
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
  if (!(lo.x <= hi.x)) {
    centre = {0, 0, 0};
    radius = 1.0f;
    return;
  }
  centre = (lo + hi) * 0.5f;
  radius = length(hi - centre);
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > kMaxImageSide ||
      options.height > kMaxImageSide)
    throw LimitError("image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                     " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
  check_camera(scene.camera);
  validate_samples(options.samples);
  const RenderOutput out = options.output;
  // SSAO changes only the ambient term; the ao output shows the factors themselves.
  const bool want_ao =
      out == RenderOutput::kAmbientOcclusion ||
      (options.ssao.enabled && (out == RenderOutput::kColor || out == RenderOutput::kAmbient));
  if (want_ao) validate_ssao(options.ssao);
  // Buffers (normal, depth, ao) are not averaged: they take one sample at the centre.
  const bool supersample = options.samples > 1 && out != RenderOutput::kNormal &&
                           out != RenderOutput::kDepth && out != RenderOutput::kAmbientOcclusion;
  // Extra bytes per pixel: the float image of the normal or sample passes (16), the SSAO
  // positions, normals, coverage, factors and blur input (33), the resolve sums.
  const int extra =
      (want_ao || supersample ? 16 : 0) + (want_ao ? 33 : 0) + (supersample ? Resolver::kBytesPerPixel : 0);
  check_render_memory(options.width, options.height, (options.format == PixelFormat::kRgba8 ? 4 : 16) + extra,
                      scene.objects);
  Image image(options.width, options.height, options.format);

  const Mat4 eye_from_world = scene.camera.eye_from_world();
  Frame frame;
  frame.clip_from_eye =
      scene.camera.clip_from_eye(static_cast<float>(options.width) / static_cast<float>(options.height));
  frame.clear_color_value = options.background;
  frame.output = options.output;
  frame.tile_size = options.tile_size;
  frame.batch_bytes = options.batch_bytes;
  // Passes: the normal pass for SSAO, then one colour pass per sample.
  const int passes = (want_ao ? 1 : 0) + (supersample ? options.samples : 1);
  int pass = 0;
  if (options.progress)
    frame.progress = [&options, &pass, passes](int done, int total) {
      options.progress((pass + static_cast<double>(done) / total) / passes);
    };

  LightingModel model;
  model.scene_ambient = scene.ambient;
  model.reflection = options.reflection;
  model.viewer = options.viewer;
  model.clip_negative = options.clip_negative;
  // Meshes are checked before anything reads them (global illumination samples the
  // emissive ones). Area lights become their samples and global illumination adds its
  // VPLs here; the total is bounded.
  for (const Object& object : scene.objects) {
    if (!object.mesh) throw InputError("scene object has no mesh");
    object.mesh->validate();
  }
  const std::vector<Light> lights = lights_to_render(scene);
  for (const Light& l : lights) model.lights.push_back(to_eye_light(l, eye_from_world));

  const auto shared_model = std::make_shared<const LightingModel>(std::move(model));
  // Meshes without normals get smooth ones, made here on a copy.
  std::vector<std::shared_ptr<const Mesh>> generated;
  std::vector<std::shared_ptr<std::vector<Vec4>>> tangents;
  for (const Object& object : scene.objects) {
    const Mesh* mesh = object.mesh.get();
    if (mesh->normals.empty()) {
      auto with_normals = std::make_shared<Mesh>(*mesh);
      generate_smooth_normals(*with_normals);
      generated.push_back(with_normals);
      mesh = with_normals.get();
    }
    const Object& o = object;
    // Maps need texture coordinates, and normal and bump maps tangents.
    const bool maps = o.maps.any() && mesh->texcoords.size() == mesh->positions.size();
    const bool bumps = maps && (o.maps.normal.on() || o.maps.bump.on()) && options.shading == ShadingMode::kPhong;
    if (bumps) tangents.push_back(std::make_shared<std::vector<Vec4>>(generate_tangents(*mesh)));
    DrawState s;
    s.lighting = shared_model;
    s.front = o.material;
    s.back = o.back_material.value_or(o.material);
    if (options.energy_conserving) {
      s.front = energy_conserving(s.front, options.reflection);
      s.back = energy_conserving(s.back, options.reflection);
    }
    s.shading = options.shading;
    s.flat_point = options.flat_point;
    s.two_sided = options.two_sided;
    s.separate_specular = options.separate_specular;
    s.cull = options.cull;
    s.normalize_normals = options.normalize_normals;
    s.color_material = mesh->colors.empty() ? ColorMaterial::kNone : ColorMaterial::kAmbientAndDiffuse;
    s.shader = o.shader.get();
    if (maps && !o.shader) {
      auto bind = [](const TextureMap& m) {
        TextureBinding b;
        b.texture = m.on() ? m.texture.get() : nullptr;
        b.sampler = m.sampler;
        return b;
      };
      s.textures.color = bind(o.maps.diffuse);
      s.textures.color_env = TexEnvMode::kModulate;
      s.textures.specular = bind(o.maps.specular);
      s.textures.emission = bind(o.maps.emission);
      s.textures.alpha = bind(o.maps.alpha);
      if (bumps) {
        s.textures.normal = bind(o.maps.normal);
        s.textures.bump = bind(o.maps.bump);
        s.textures.bump_scale = o.maps.bump_scale;
      }
      s.separate_specular = true;
    }
    Draw d;
    d.geometry.positions3 = mesh->positions;
    d.geometry.normals = mesh->normals;
    d.geometry.colors = mesh->colors;
    d.geometry.texcoords = mesh->texcoords;
    if (bumps) d.geometry.tangents = *tangents.back();
    d.geometry.indices = mesh->indices;
    d.eye_from_model = eye_from_world * o.world_from_model;
    d.eye_from_model_normal = normal_matrix(d.eye_from_model);
    d.state = static_cast<std::uint32_t>(frame.states.size());
    frame.states.push_back(std::move(s));
    frame.draws.push_back(d);
  }

  Renderer renderer = take_renderer(options.threads);
  // Shadow maps, rendered with the same pipeline before the camera's passes.
  std::vector<std::unique_ptr<LightShadow>> shadows;
  if (casts_shadows(lights)) {
    Vec3 centre;
    float radius = 0.0f;
    scene_bounds(scene, centre, radius);
    shadows = render_shadow_maps(lights, frame, eye_from_world, centre, radius, *renderer.pipeline);
    auto per_light = std::make_shared<std::vector<const LightShadow*>>();
    for (const auto& sh : shadows) per_light->push_back(sh.get());
    for (DrawState& st : frame.states) st.shadows = per_light;
  }
  const std::size_t pixels = static_cast<std::size_t>(options.width) * options.height;
  std::vector<float>& depth = renderer.depth;
  depth.resize(pixels);
  ColorTarget target;
  target.width = options.width;
  target.height = options.height;
  target.clamp = false;
  // The float image the normal pass and the sample passes render into, in linear light.
  auto float_target = [&] {
    renderer.rgba.resize(pixels * 4);
    ColorTarget t = target;
    t.data = reinterpret_cast<std::uint8_t*>(renderer.rgba.data());
    t.row_stride = static_cast<std::ptrdiff_t>(options.width) * 16;
    t.format = TargetFormat::kRgba32f;
    t.gamma = Gamma::kLinear;
    return t;
  };
  if ((want_ao || supersample) && !renderer.pool)
    renderer.pool = std::make_unique<ThreadPool>(options.threads);

  if (want_ao) {
    // Normals and depth first; alpha 0 marks the background.
    frame.output = RenderOutput::kNormal;
    frame.clear_color_value = {0, 0, 0, 0};
    renderer.pipeline->render(frame, float_target(), depth.data());
    ++pass;
    ssao_buffers_from_normal_pass(depth.data(), renderer.rgba.data(), options.width, options.height,
                                  frame.clip_from_eye, renderer.ssao);
    renderer.ao.resize(pixels);
    compute_ssao(renderer.ssao, options.ssao, renderer.ao.data(), renderer.pool.get(), &renderer.ao_scratch);
    if (out == RenderOutput::kAmbientOcclusion) {
      for (int y = 0; y < options.height; ++y)
        for (int x = 0; x < options.width; ++x) {
          const float a = renderer.ao[static_cast<std::size_t>(y) * options.width + x];
          image.set_pixel(x, y, {a, a, a, 1});
        }
      give_back(std::move(renderer));
      return image;
    }
    frame.output = out;
    frame.clear_color_value = options.background;
    frame.ambient_occlusion = renderer.ao.data();
  }

  if (!supersample) {
    target.data = image.data();
    target.row_stride = static_cast<std::ptrdiff_t>(image.row_bytes());
    target.format = options.format == PixelFormat::kRgba8 ? TargetFormat::kRgba8 : TargetFormat::kRgba32f;
    target.gamma = options.gamma;
    renderer.pipeline->render(frame, target, depth.data());
    if (out == RenderOutput::kDepth) depth_to_grey(depth, frame.clip_from_eye, image);
  } else {
    // One render per sample with the projection moved by its offset: each sample's
    // depth test is exact and memory does not grow with the sample count. The resolve
    // works in linear light; gamma is applied once, at the end.
    const std::vector<Vec2> offsets = sample_offsets(options.samples, options.sample_pattern);
    Resolver resolver(options.width, options.height, offsets, options.filter, renderer.resolve_sums);
    const Mat4 centre = frame.clip_from_eye;
    const ColorTarget pass_target = float_target();
    for (int i = 0; i < options.samples; ++i, ++pass) {
      frame.clip_from_eye =
          jitter_projection(centre, offsets[static_cast<std::size_t>(i)], options.width, options.height);
      renderer.pipeline->render(frame, pass_target, depth.data());
      resolver.add(i, renderer.rgba.data(), renderer.pool.get());
    }
    resolver.finish(image, options.gamma, renderer.pool.get());
  }
  give_back(std::move(renderer));
  return image;
}

}  // namespace softlight

namespace softlight {

void RenderOverrides::apply_to(RenderOptions& o) const {
  if (width) o.width = *width;
  if (height) o.height = *height;
  if (shading) o.shading = *shading;
  if (reflection) o.reflection = *reflection;
  if (viewer) o.viewer = *viewer;
  if (threads) o.threads = *threads;
  if (tile_size) o.tile_size = *tile_size;
  if (batch_bytes) o.batch_bytes = *batch_bytes;
  if (background) o.background = *background;
  if (gamma) o.gamma = *gamma;
  if (two_sided) o.two_sided = *two_sided;
  if (energy_conserving) o.energy_conserving = *energy_conserving;
  if (samples) o.samples = *samples;
  if (sample_pattern) o.sample_pattern = *sample_pattern;
  if (filter) o.filter = *filter;
  if (ssao) o.ssao.enabled = *ssao;
  if (ssao_radius) o.ssao.radius = *ssao_radius;
  if (ssao_samples) o.ssao.samples = *ssao_samples;
  if (ssao_strength) o.ssao.strength = *ssao_strength;
  if (ssao_blur) o.ssao.blur = *ssao_blur;
}

}  // namespace softlight
