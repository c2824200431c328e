#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "core/memory.hpp"
#include "lighting/energy.hpp"
#include "core/thread_pool.hpp"
#include "effects/sampled_texture.hpp"
#include "effects/ssao.hpp"
#include "effects/supersample.hpp"
#include "lighting/lighting.hpp"
#include "raster/frame.hpp"
#include "raster/pipeline.hpp"
#include "scene/shadow_maps.hpp"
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

// What a render asks for beyond the colour pass, decided once from the options.
struct Passes {
  // SSAO changes only the ambient term; the ao output shows the factors themselves.
  bool ambient_occlusion = false;
  // Buffers (normal, depth, ao) are not averaged: they take one sample at the centre.
  bool supersample = false;
  int count = 1;  // renders in all: the normal pass for SSAO, then one per sample
};

// Checks the options and the camera, and that the image and its buffers fit in memory;
// returns the passes the options ask for.
Passes plan_passes(const Scene& scene, const RenderOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > kMaxImageSide ||
      options.height > kMaxImageSide)
    throw LimitError("image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                     " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
  check_camera(scene.camera);
  validate_samples(options.samples);
  const RenderOutput out = options.output;
  Passes p;
  p.ambient_occlusion =
      out == RenderOutput::kAmbientOcclusion ||
      (options.ssao.enabled && (out == RenderOutput::kColor || out == RenderOutput::kAmbient));
  if (p.ambient_occlusion) validate_ssao(options.ssao);
  p.supersample = options.samples > 1 && out != RenderOutput::kNormal && out != RenderOutput::kDepth &&
                  out != RenderOutput::kAmbientOcclusion;
  p.count = (p.ambient_occlusion ? 1 : 0) + (p.supersample ? options.samples : 1);
  // Extra bytes per pixel: the float image of the normal or sample passes (16), the SSAO
  // positions, normals, coverage, factors and blur input (33), the resolve sums.
  const int extra = (p.ambient_occlusion || p.supersample ? 16 : 0) + (p.ambient_occlusion ? 33 : 0) +
                    (p.supersample ? Resolver::kBytesPerPixel : 0);
  check_render_memory(options.width, options.height, (options.format == PixelFormat::kRgba8 ? 4 : 16) + extra,
                      scene.objects);
  return p;
}

// The draw state of one object: its materials and the options' shading, its textures
// when it has maps and coordinates, its shader.
DrawState state_of(const Object& o, const Mesh& mesh, bool bumps, const RenderOptions& options,
                   const std::shared_ptr<const LightingModel>& lighting) {
  DrawState s;
  s.lighting = lighting;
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
  s.color_material = mesh.colors.empty() ? ColorMaterial::kNone : ColorMaterial::kAmbientAndDiffuse;
  s.shader = o.shader;
  // Maps need texture coordinates, and normal and bump maps tangents.
  const bool maps = o.maps.any() && mesh.texcoords.size() == mesh.positions.size();
  if (maps && !o.shader) {
    auto bind = [](const TextureMap& m) {
      TextureBinding b;
      b.texture = texture_source(m.on() ? m.texture : nullptr);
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
  return s;
}

// The camera's frame of the scene: the lights in eye space (area lights as their
// samples, global illumination's VPLs added; returned in world space in `lights`) and
// one draw per object. Meshes without normals get smooth ones, made on a copy; the
// frame holds every mesh and tangent array its draws point into.
Frame build_frame(const Scene& scene, const RenderOptions& options, const Mat4& eye_from_world,
                  std::vector<Light>& lights) {
  Frame frame;
  frame.clip_from_eye =
      scene.camera.clip_from_eye(static_cast<float>(options.width) / static_cast<float>(options.height));
  frame.clear_color_value = options.background;
  frame.output = options.output;
  frame.tile_size = options.tile_size;
  frame.batch_bytes = options.batch_bytes;

  LightingModel model;
  model.scene_ambient = scene.ambient;
  model.reflection = options.reflection;
  model.viewer = options.viewer;
  model.clip_negative = options.clip_negative;
  // Meshes are checked before anything reads them (global illumination samples the
  // emissive ones). The light total is bounded.
  for (const Object& object : scene.objects) {
    if (!object.mesh) throw InputError("scene object has no mesh");
    object.mesh->validate();
  }
  lights = lights_to_render(scene);
  for (const Light& l : lights) model.lights.push_back(to_eye_light(l, eye_from_world));
  const auto lighting = std::make_shared<const LightingModel>(std::move(model));

  for (const Object& o : scene.objects) {
    std::shared_ptr<const Mesh> mesh = o.mesh;
    if (mesh->normals.empty()) {
      auto with_normals = std::make_shared<Mesh>(*mesh);
      generate_smooth_normals(*with_normals);
      mesh = std::move(with_normals);
    }
    const bool maps = o.maps.any() && mesh->texcoords.size() == mesh->positions.size();
    const bool bumps = maps && (o.maps.normal.on() || o.maps.bump.on()) && options.shading == ShadingMode::kPhong;
    Draw d;
    d.geometry.positions3 = mesh->positions;
    d.geometry.normals = mesh->normals;
    d.geometry.colors = mesh->colors;
    d.geometry.texcoords = mesh->texcoords;
    if (bumps) {
      auto tangents = std::make_shared<const std::vector<Vec4>>(generate_tangents(*mesh));
      d.geometry.tangents = *tangents;
      frame.resources.push_back(std::move(tangents));
    }
    d.geometry.indices = mesh->indices;
    d.eye_from_model = eye_from_world * o.world_from_model;
    d.eye_from_model_normal = normal_matrix(d.eye_from_model);
    d.state = static_cast<std::uint32_t>(frame.states.size());
    frame.states.push_back(state_of(o, *mesh, bumps, options, lighting));
    frame.draws.push_back(d);
    frame.resources.push_back(std::move(mesh));
  }
  return frame;
}

// Shadow maps of the lights that cast them, rendered with the same pipeline before the
// camera's passes and shared by every draw.
void attach_shadows(Frame& frame, const Scene& scene, const std::vector<Light>& lights,
                    const Mat4& eye_from_world, Pipeline& pipeline) {
  if (!casts_shadows(lights)) return;
  Vec3 centre;
  float radius = 0.0f;
  scene_bounds(scene, centre, radius);
  const auto shadows = std::make_shared<const LightShadows>(
      render_shadow_maps(lights, frame, eye_from_world, centre, radius, pipeline));
  for (DrawState& st : frame.states) st.shadows = shadows;
}

}  // namespace

// Pipelines (with their worker threads and per-frame memory) and every buffer a render
// needs, kept between renders.
struct Renderer::Engine {
  // Worker threads with their per-frame memory, per thread count in use, the most
  // recent first. A few are kept, so a caller alternating thread counts neither
  // restarts threads nor faults in fresh frame memory each time. The pool serves the
  // per-row loops of SSAO and supersampling.
  struct Workers {
    int threads = 0;
    std::unique_ptr<Pipeline> pipeline;
    std::unique_ptr<ThreadPool> pool;
  };
  static constexpr std::size_t kKeptWorkers = 4;
  std::vector<Workers> workers;
  std::vector<float> depth;
  // A float RGBA image for the normal pass and the sample passes, and the SSAO inputs
  // and factors.
  std::vector<float> rgba;
  SsaoBuffers ssao;
  std::vector<float> ao, ao_scratch;
  std::vector<double> resolve_sums;

  void use_threads(int n) {
    auto it = std::find_if(workers.begin(), workers.end(), [n](const Workers& w) { return w.threads == n; });
    if (it != workers.end()) {
      std::rotate(workers.begin(), it, it + 1);
      return;
    }
    if (workers.size() == kKeptWorkers) workers.pop_back();
    Workers w;
    w.threads = n;
    w.pipeline = std::make_unique<Pipeline>(n);
    workers.insert(workers.begin(), std::move(w));
  }
  Pipeline& pipeline() { return *workers.front().pipeline; }
  ThreadPool* row_pool() {
    Workers& w = workers.front();
    if (!w.pool) w.pool = std::make_unique<ThreadPool>(w.threads);
    return w.pool.get();
  }
  Image run_passes(Frame& frame, const Passes& passes, const RenderOptions& options);
};

// The normal pass for SSAO (when asked), then the colour pass or one pass per sample.
Image Renderer::Engine::run_passes(Frame& frame, const Passes& passes, const RenderOptions& options) {
  Image image(options.width, options.height, options.format);
  const RenderOutput out = options.output;
  int pass = 0;
  if (options.progress)
    frame.progress = [&options, &pass, total = passes.count](int done, int tiles) {
      options.progress((pass + static_cast<double>(done) / tiles) / total);
    };
  const std::size_t pixels = static_cast<std::size_t>(options.width) * options.height;
  depth.resize(pixels);
  ColorTarget target;
  target.width = options.width;
  target.height = options.height;
  target.clamp = false;
  // The float image the normal pass and the sample passes render into, in linear light.
  auto float_target = [&] {
    rgba.resize(pixels * 4);
    ColorTarget t = target;
    t.data = reinterpret_cast<std::uint8_t*>(rgba.data());
    t.row_stride = static_cast<std::ptrdiff_t>(options.width) * 16;
    t.format = TargetFormat::kRgba32f;
    t.gamma = Gamma::kLinear;
    return t;
  };

  if (passes.ambient_occlusion) {
    // Normals and depth first; alpha 0 marks the background.
    frame.output = RenderOutput::kNormal;
    frame.clear_color_value = {0, 0, 0, 0};
    pipeline().render(frame, float_target(), depth.data());
    ++pass;
    ssao_buffers_from_normal_pass(depth.data(), rgba.data(), options.width, options.height, frame.clip_from_eye,
                                  ssao);
    ao.resize(pixels);
    compute_ssao(ssao, options.ssao, ao.data(), row_pool(), &ao_scratch);
    if (out == RenderOutput::kAmbientOcclusion) {
      for (int y = 0; y < options.height; ++y)
        for (int x = 0; x < options.width; ++x) {
          const float a = ao[static_cast<std::size_t>(y) * options.width + x];
          image.set_pixel(x, y, {a, a, a, 1});
        }
      return image;
    }
    frame.output = out;
    frame.clear_color_value = options.background;
    frame.ambient_occlusion = ao.data();
  }

  if (!passes.supersample) {
    target.data = image.data();
    target.row_stride = static_cast<std::ptrdiff_t>(image.row_bytes());
    target.format = options.format == PixelFormat::kRgba8 ? TargetFormat::kRgba8 : TargetFormat::kRgba32f;
    target.gamma = options.gamma;
    pipeline().render(frame, target, depth.data());
    if (out == RenderOutput::kDepth) depth_to_grey(depth, frame.clip_from_eye, image);
    return image;
  }
  // One render per sample with the projection moved by its offset: each sample's depth
  // test is exact and memory does not grow with the sample count. The resolve works in
  // linear light; gamma is applied once, at the end.
  const std::vector<Vec2> offsets = sample_offsets(options.samples, options.sample_pattern);
  Resolver resolver(options.width, options.height, offsets, options.filter, resolve_sums);
  const Mat4 centre = frame.clip_from_eye;
  const ColorTarget pass_target = float_target();
  for (int i = 0; i < options.samples; ++i, ++pass) {
    frame.clip_from_eye = jitter_projection(centre, offsets[static_cast<std::size_t>(i)], options.width, options.height);
    pipeline().render(frame, pass_target, depth.data());
    resolver.add(i, rgba.data(), row_pool());
  }
  resolver.finish(image, options.gamma, row_pool());
  return image;
}

Renderer::Renderer() : engine_(std::make_unique<Engine>()) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Image Renderer::render(const Scene& scene, const RenderOptions& options) {
  const Passes passes = plan_passes(scene, options);
  const Mat4 eye_from_world = scene.camera.eye_from_world();
  std::vector<Light> lights;
  Frame frame = build_frame(scene, options, eye_from_world, lights);
  engine_->use_threads(options.threads);
  attach_shadows(frame, scene, lights, eye_from_world, engine_->pipeline());
  return engine_->run_passes(frame, passes, options);
}

Image render(const Scene& scene, const RenderOptions& options) {
  static std::mutex mutex;
  static Renderer shared;
  std::unique_lock lock(mutex, std::try_to_lock);
  if (lock.owns_lock()) return shared.render(scene, options);
  Renderer own;
  return own.render(scene, options);
}

}  // namespace softlight
