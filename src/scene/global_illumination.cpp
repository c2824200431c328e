#include "scene/global_illumination.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "lighting/area_light.hpp"
#include "lighting/lighting.hpp"
#include "softlight/error.hpp"

namespace softlight {

namespace {

// Streams of hash_uniform: which triangle, and two for the point inside it; the bounce
// VPLs use the next three.
constexpr std::uint32_t kEmissionStream = 0, kBounceStream = 3;

bool non_zero(Vec3 c) { return c.x > 0 || c.y > 0 || c.z > 0; }

struct TriangleRef {
  std::uint32_t object, triangle;
};

// A point drawn uniformly by area over a set of triangles (the scene's emitters, or its
// diffuse surfaces), in world space, with what the VPL needs to know there.
struct SurfacePoint {
  Vec3 position, normal;  // unit normal of the front side
  Vec3 diffuse;           // the surface's diffuse colour (vertex colour where it has one)
  Vec3 emission;
};

class AreaSampler {
 public:
  // Triangles of the objects that `keep` accepts, weighted by their world-space area.
  template <typename Keep>
  AreaSampler(const Scene& scene, Keep keep) : scene_(scene) {
    for (std::uint32_t o = 0; o < scene.objects.size(); ++o) {
      const Object& object = scene.objects[o];
      if (!object.mesh || !keep(object)) continue;
      const Mesh& mesh = *object.mesh;
      for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
        const double a = world_area(object, t);
        if (!(a > 0) || !std::isfinite(a)) continue;
        total_ += a;
        cdf_.push_back(total_);
        refs_.push_back({o, t});
      }
    }
  }

  bool empty() const { return refs_.empty(); }
  double area() const { return total_; }

  // The point for (u, a, b) in [0, 1)^3: u picks a triangle through the area CDF, (a, b)
  // a uniform point inside it (barycentrics 1 - sqrt(a), sqrt(a) (1 - b), sqrt(a) b).
  SurfacePoint at(float u, float a, float b) const {
    const double target = static_cast<double>(u) * total_;
    std::size_t k =
        static_cast<std::size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin());
    k = std::min(k, refs_.size() - 1);
    const Object& object = scene_.objects[refs_[k].object];
    const Mesh& mesh = *object.mesh;
    const std::uint32_t* idx = &mesh.indices[3 * static_cast<std::size_t>(refs_[k].triangle)];
    const float r = std::sqrt(a);
    const float w[3] = {1 - r, r * (1 - b), r * b};
    const Mat4& m = object.world_from_model;
    const Vec3 p0 = m.transform_point(mesh.positions[idx[0]]);
    const Vec3 p1 = m.transform_point(mesh.positions[idx[1]]);
    const Vec3 p2 = m.transform_point(mesh.positions[idx[2]]);
    SurfacePoint s;
    s.position = p0 * w[0] + p1 * w[1] + p2 * w[2];
    // The front is the counter-clockwise side; vertex normals, where the mesh has them,
    // give the shading normal (a mirroring transform flips the winding, not them).
    Vec3 n = normalize(cross(p1 - p0, p2 - p0));
    if (!mesh.normals.empty()) {
      const Mat3 to_world = normal_matrix(m);
      const Vec3 shading = normalize(to_world * (mesh.normals[idx[0]] * w[0] + mesh.normals[idx[1]] * w[1] +
                                                 mesh.normals[idx[2]] * w[2]));
      if (!(shading == Vec3{0, 0, 0})) n = shading;
    }
    s.normal = n;
    const Vec4 d = object.material.diffuse;
    s.diffuse = {d.x, d.y, d.z};
    if (!mesh.colors.empty()) {
      const Vec4 c = mesh.colors[idx[0]] * w[0] + mesh.colors[idx[1]] * w[1] + mesh.colors[idx[2]] * w[2];
      s.diffuse = {c.x, c.y, c.z};
    }
    s.emission = object.material.emission;
    return s;
  }

 private:
  static double world_area(const Object& object, std::uint32_t t) {
    const Mesh& mesh = *object.mesh;
    const std::uint32_t* idx = &mesh.indices[3 * static_cast<std::size_t>(t)];
    const Vec3 p0 = object.world_from_model.transform_point(mesh.positions[idx[0]]);
    const Vec3 p1 = object.world_from_model.transform_point(mesh.positions[idx[1]]);
    const Vec3 p2 = object.world_from_model.transform_point(mesh.positions[idx[2]]);
    const Vec3 c = cross(p1 - p0, p2 - p0);
    return 0.5 * std::sqrt(double(c.x) * c.x + double(c.y) * c.y + double(c.z) * c.z);
  }

  const Scene& scene_;
  std::vector<double> cdf_;  // running sum of areas
  std::vector<TriangleRef> refs_;
  double total_ = 0;
};

void validate(const GlobalIllumination& gi) {
  if (gi.vpl_count < 1 || gi.vpl_count > kMaxVplCount)
    throw InputError("global illumination vpl_count " + std::to_string(gi.vpl_count) + " is outside 1.." +
                     std::to_string(kMaxVplCount));
  if (!(gi.clamp > 0) || !std::isfinite(gi.clamp * gi.clamp))
    throw InputError("global illumination clamp must be positive and finite");
}

// Places `count` VPLs over the sampler's surfaces, stratified: VPL k draws its triangle
// with u in the k-th of `count` equal slices of [0, 1), so each holds an equal share
// of the area. `colour(point)` is the VPL's intensity per unit area (see below).
template <typename Colour>
void place(const AreaSampler& sampler, const GlobalIllumination& gi, std::uint32_t stream, Colour colour,
           std::vector<SpotLight>& out) {
  const int count = gi.vpl_count;
  const double area_each = sampler.area() / count;
  // Far below the spacing of the VPLs, so it only keeps a VPL off its own surface.
  const float offset = 1e-3f * static_cast<float>(std::sqrt(area_each));
  SpotLight vpl;
  vpl.cutoff_degrees = 90;
  vpl.exponent = 1;
  vpl.color.ambient = {0, 0, 0};
  vpl.color.specular = {0, 0, 0};
  vpl.attenuation = {gi.clamp * gi.clamp, 0, 1};
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::uint32_t>(k);
    const float u =
        std::min((static_cast<float>(k) + hash_uniform(gi.seed, stream, i)) / static_cast<float>(count),
                 std::nextafter(1.0f, 0.0f));
    const SurfacePoint p =
        sampler.at(u, hash_uniform(gi.seed, stream + 1, i), hash_uniform(gi.seed, stream + 2, i));
    vpl.position = p.position + p.normal * offset;
    vpl.direction = p.normal;
    vpl.color.diffuse = colour(p) * static_cast<float>(area_each);
    out.push_back(vpl);
  }
}

}  // namespace

// Units. A diffuse surface's pixel value is d_m E, E = sum att spot (N.L) d_i the
// "irradiance" the lighting equation uses, so pixel values are exitances (pi times
// radiance) and a light's colour is an intensity. A patch of area A with exitance B
// has radiance B / pi and sends B A cos(theta) / pi towards a direction theta off its
// normal: a cosine spot of colour B A / pi. So an emissive VPL standing for area A
// has colour e A / pi, and its power (pi times the colour, for a cosine lobe) is e A;
// a bounce VPL has colour d_m E A / pi. With this, a white floor under a large
// emitter of emission e shows e, as energy balance requires.
std::vector<SpotLight> virtual_point_lights(const Scene& scene, std::span<const Light> direct_lights) {
  const GlobalIllumination& gi = scene.global_illumination;
  std::vector<SpotLight> out;
  if (!gi.enabled) return out;
  validate(gi);
  constexpr float kInvPi = std::numbers::inv_pi_v<float>;

  const AreaSampler emitters(scene, [](const Object& o) { return non_zero(o.material.emission); });
  if (!emitters.empty())
    place(
        emitters, gi, kEmissionStream, [&](const SurfacePoint& p) { return p.emission * kInvPi; }, out);

  if (gi.bounce) {
    // The direct light at a point, in world space: the diffuse term of the equation for
    // a white material with no ambient, specular or emission.
    LightingModel world;
    world.scene_ambient = {0, 0, 0};
    for (const Light& l : direct_lights) world.lights.push_back(to_eye_light(l, Mat4::identity()));
    Material white;
    white.ambient = {0, 0, 0};
    white.diffuse = {1, 1, 1, 1};
    white.specular = {0, 0, 0};
    white.emission = {0, 0, 0};
    const AreaSampler surfaces(scene, [](const Object& o) {
      const Vec4 d = o.material.diffuse;
      return non_zero({d.x, d.y, d.z}) || !o.mesh->colors.empty();
    });
    if (!surfaces.empty())
      place(
          surfaces, gi, kBounceStream,
          [&](const SurfacePoint& p) {
            const Vec3 irradiance = shade_point(world, white, p.position, p.normal).diffuse;
            return p.diffuse * irradiance * kInvPi;
          },
          out);
  }
  return out;
}

std::vector<Light> lights_to_render(const Scene& scene) {
  // Counted before anything is expanded, so an oversized request allocates nothing.
  std::size_t expanded = 0;
  for (const Light& l : scene.lights) {
    const auto* area = std::get_if<AreaLight>(&l);
    expanded += area ? std::size_t(std::max(area->samples_u, 1)) * std::size_t(std::max(area->samples_v, 1)) : 1;
  }
  const GlobalIllumination& gi = scene.global_illumination;
  if (gi.enabled) expanded += std::size_t(std::max(gi.vpl_count, 0)) * (gi.bounce ? 2 : 1);
  if (expanded > kMaxRenderLights)
    throw LimitError("the scene has " + std::to_string(expanded) +
                     " lights once area lights are sampled and global illumination is added; at most " +
                     std::to_string(kMaxRenderLights) + " are rendered");
  std::vector<Light> lights = expand_area_lights(scene.lights);
  const std::vector<SpotLight> vpls = virtual_point_lights(scene, lights);
  lights.insert(lights.end(), vpls.begin(), vpls.end());
  return lights;
}

}  // namespace softlight
