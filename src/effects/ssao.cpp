#include "effects/ssao.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/thread_pool.hpp"
#include "softlight/error.hpp"

namespace softlight {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Lowest elevation of a hemisphere sample: sin(elevation) >= 0.1, so no sample lies in
// the tangent plane, where depth quantization would let the surface occlude itself.
constexpr float kMinSampleCosine = 0.1f;
// An occluder must stand this far above the tangent plane of the shaded point, and
// the sample this far behind it, in units of the radius: the tolerance for the
// difference between a sample and the surface at the pixel it projects to.
constexpr float kBias = 0.02f;

// Normals with a cosine to the viewer below this are taken for back faces.
constexpr float kBackFacing = -0.5f;

// The 4x4 ordered-dither (Bayer) matrix: each 4x4 block of pixels holds the 16
// rotations once, so a blur whose footprint weighs each position of that block equally
// averages the rotation pattern away entirely on flat ground.
constexpr int kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

// The 5x5 blur's weight per offset along an axis: offsets -2 and +2 are the same
// position in the 4x4 rotation block and share one weight between them.
constexpr float kBlurTap[5] = {0.5f, 1.0f, 1.0f, 1.0f, 0.5f};

// Van der Corput radical inverse in base 2 of i.
float radical_inverse2(unsigned i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return static_cast<float>(static_cast<double>(i) / 4294967296.0);
}

// The kernel in the frame (t, b, n) of a unit normal n = z: `count` points inside the
// unit hemisphere. Directions are cosine-weighted (a uniform point of the unit disc
// lifted onto the hemisphere: the projected-solid-angle measure ambient occlusion
// integrates), azimuths spaced by the golden angle; distances from the centre grow as
// the square of a radical inverse so more samples test close geometry.
std::vector<Vec3> make_kernel(int count) {
  std::vector<Vec3> kernel;
  kernel.reserve(static_cast<std::size_t>(count));
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  const double max_disc = 1.0 - double(kMinSampleCosine) * kMinSampleCosine;
  for (int i = 0; i < count; ++i) {
    const double u = (i + 0.5) / count * max_disc;  // squared disc radius
    const double r = std::sqrt(u), z = std::sqrt(1.0 - u);
    const double phi = golden_angle * i;
    const double s = radical_inverse2(static_cast<unsigned>(i) + 1);
    const double scale = 0.1 + 0.9 * s * s;
    kernel.push_back({static_cast<float>(r * std::cos(phi) * scale),
                      static_cast<float>(r * std::sin(phi) * scale), static_cast<float>(z * scale)});
  }
  return kernel;
}

// Rotation of the kernel about the normal at pixel (x, y): a function of the pixel
// coordinates alone, so every thread count computes the same value.
struct Rotation {
  float c, s;
};
std::array<Rotation, 16> make_rotations() {
  std::array<Rotation, 16> r{};
  for (int i = 0; i < 16; ++i) {
    const double angle = 2.0 * kPi * (i + 0.5) / 16.0;
    r[static_cast<std::size_t>(i)] = {static_cast<float>(std::cos(angle)),
                                      static_cast<float>(std::sin(angle))};
  }
  return r;
}

// Two unit vectors completing the unit normal n to an orthonormal frame.
void tangent_frame(Vec3 n, Vec3& t, Vec3& b) {
  const Vec3 a = std::fabs(n.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  t = normalize(cross(a, n));
  b = cross(n, t);
}

}  // namespace

void validate_ssao(const SsaoOptions& o) {
  if (!(o.radius >= kMinSsaoRadius) || !std::isfinite(o.radius)) {
    char got[32];
    std::snprintf(got, sizeof got, "%g", static_cast<double>(o.radius));
    throw InputError("ssao radius must be a finite number >= 1e-6 (got " + std::string(got) + ")");
  }
  if (o.samples < 1 || o.samples > kMaxSsaoSamples)
    throw InputError("ssao samples must be between 1 and " + std::to_string(kMaxSsaoSamples) + " (got " +
                     std::to_string(o.samples) + ")");
  if (!(o.strength >= 0.0f && o.strength <= kMaxSsaoStrength))
    throw InputError("ssao strength must be between 0 and " +
                     std::to_string(static_cast<int>(kMaxSsaoStrength)) + " (got " +
                     std::to_string(o.strength) + ")");
}

void ssao_buffers_from_normal_pass(const float* depth, const float* normal_rgba, int width, int height,
                                   const Mat4& clip_from_eye, SsaoBuffers& out) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.width = width;
  out.height = height;
  out.clip_from_eye = clip_from_eye;
  out.positions.assign(n, Vec3{0, 0, 0});
  out.normals.assign(n, Vec3{0, 0, 1});
  out.covered.assign(n, 0);
  Mat4 eye_from_clip;
  if (!invert(clip_from_eye, eye_from_clip)) return;  // nothing can be unprojected: no occlusion
  // Under a perspective projection clip w depends on eye z and the viewer is at the
  // origin; under a parallel one the viewer is at +z infinitely far away.
  const bool perspective =
      clip_from_eye.m[2][3] != 0.0f || clip_from_eye.m[0][3] != 0.0f || clip_from_eye.m[1][3] != 0.0f;
  const auto& m = eye_from_clip.m;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      const float* c = normal_rgba + 4 * i;
      if (!(c[3] > 0.0f)) continue;
      const double nx = 2.0 * (x + 0.5) / width - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / height;
      const double nz = 2.0 * std::clamp(double(depth[i]), 0.0, 1.0) - 1.0;
      double e[4];
      for (int r = 0; r < 4; ++r) e[r] = m[0][r] * nx + m[1][r] * ny + m[2][r] * nz + m[3][r];
      if (!(e[3] != 0.0)) continue;
      const Vec3 p{static_cast<float>(e[0] / e[3]), static_cast<float>(e[1] / e[3]),
                   static_cast<float>(e[2] / e[3])};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      Vec3 normal{2.0f * c[0] - 1.0f, 2.0f * c[1] - 1.0f, 2.0f * c[2] - 1.0f};
      const float len = length(normal);
      if (!(len > 0.5f)) continue;  // no usable normal (a degenerate one was written as 0)
      normal = normal * (1.0f / len);
      // A surface seen from its back without two-sided lighting has its normal pointing
      // away; turn it round. Interpolated normals along silhouettes lean slightly away
      // from the viewer on front faces too: those must stay, or their hemisphere would
      // point into the object, which then occludes it completely.
      const Vec3 to_viewer = perspective ? normalize(Vec3{-p.x, -p.y, -p.z}) : Vec3{0, 0, 1};
      if (dot(normal, to_viewer) < kBackFacing) normal = normal * -1.0f;
      out.positions[i] = p;
      out.normals[i] = normal;
      out.covered[i] = 1;
    }
}

void compute_ssao(const SsaoBuffers& in, const SsaoOptions& options, float* factors, ThreadPool* pool,
                  std::vector<float>* scratch) {
  validate_ssao(options);
  const int width = in.width, height = in.height;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::vector<Vec3> kernel = make_kernel(options.samples);
  const std::array<Rotation, 16> rotations = make_rotations();
  const float radius = options.radius;
  const float bias = kBias * radius;
  const float inv_count = 1.0f / static_cast<float>(options.samples);
  const Mat4& clip = in.clip_from_eye;
  std::vector<float> own;
  std::vector<float>& raw = scratch ? *scratch : own;
  float* occlusion = factors;
  if (options.blur) {
    raw.resize(n);
    occlusion = raw.data();
  }

  for_rows(height, pool, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        if (!in.covered[i]) {
          occlusion[i] = 1.0f;
          continue;
        }
        const Vec3 p = in.positions[i], normal = in.normals[i];
        Vec3 t0, b0;
        tangent_frame(normal, t0, b0);
        const Rotation rot = rotations[static_cast<std::size_t>(kBayer4[y & 3][x & 3])];
        const Vec3 t = t0 * rot.c + b0 * rot.s;
        const Vec3 b = cross(normal, t);
        float occluded = 0.0f;
        for (const Vec3& k : kernel) {
          const Vec3 s = p + (t * k.x + b * k.y + normal * k.z) * radius;
          const Vec4 c = clip * Vec4{s.x, s.y, s.z, 1.0f};
          if (!(c.w > 0.0f)) continue;
          const float sx = (c.x / c.w + 1.0f) * 0.5f * static_cast<float>(width);
          const float sy = (1.0f - c.y / c.w) * 0.5f * static_cast<float>(height);
          if (!(sx >= 0.0f && sy >= 0.0f && sx < static_cast<float>(width) &&
                sy < static_cast<float>(height)))
            continue;  // off screen: nothing known, counted as open
          const std::size_t j = static_cast<std::size_t>(sy) * width + static_cast<std::size_t>(sx);
          if (!in.covered[j]) continue;
          const Vec3 q = in.positions[j];
          // The surface seen through the sample's pixel must be in front of the sample
          // (nearer the viewer, larger eye z) and above the tangent plane of p, so a
          // surface does not occlude itself.
          if (!(q.z > s.z + bias)) continue;
          const Vec3 v = q - p;
          if (!(dot(v, normal) > bias)) continue;
          // Range check: occluders within the radius count fully, fading to nothing at
          // twice the radius, so a far foreground object does not darken the ground.
          const float distance = length(v);
          occluded += std::clamp(2.0f - distance / radius, 0.0f, 1.0f);
        }
        occlusion[i] = std::clamp(1.0f - options.strength * occluded * inv_count, 0.0f, 1.0f);
      }
  });
  if (!options.blur) return;

  // Edge-preserving blur: the 5x5 footprint weighs every position of the 4x4 rotation
  // block equally (kBlurTap); a neighbour counts only as far as it lies near the
  // tangent plane of the centre pixel and its normal agrees, so nothing leaks across
  // depth edges or creases and the background is left out.
  const float plane_tolerance = 0.1f * radius;
  for_rows(height, pool, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        if (!in.covered[i]) {
          factors[i] = 1.0f;
          continue;
        }
        const Vec3 p = in.positions[i], normal = in.normals[i];
        float sum = 0.0f, weight = 0.0f;
        for (int dy = -2; dy <= 2; ++dy) {
          const int qy = y + dy;
          if (qy < 0 || qy >= height) continue;
          for (int dx = -2; dx <= 2; ++dx) {
            const int qx = x + dx;
            if (qx < 0 || qx >= width) continue;
            const std::size_t j = static_cast<std::size_t>(qy) * width + qx;
            if (!in.covered[j]) continue;
            const float off_plane = std::fabs(dot(in.positions[j] - p, normal));
            const float w_plane = std::max(0.0f, 1.0f - off_plane / plane_tolerance);
            const float agree = std::max(0.0f, dot(in.normals[j], normal));
            const float agree2 = agree * agree;
            const float w = kBlurTap[dy + 2] * kBlurTap[dx + 2] * w_plane * (agree2 * agree2);
            sum += w * occlusion[j];
            weight += w;
          }
        }
        // The centre has weight 1 for any radius validate_ssao accepts; the test keeps
        // a NaN from ever reaching the image should that change. For a constant field
        // sum == weight exactly (each term is w * 1 in the same order), so a plane
        // stays at 1.
        factors[i] = weight > 0.0f ? std::clamp(sum / weight, 0.0f, 1.0f) : occlusion[i];
      }
  });
}

}  // namespace softlight
