// shade() on packets of points (the points of one call) must give the same terms as
// shade_point() on each point: the kernel works in blocks of 64 points, so counts
// around multiples of 64 exercise the partial last block. Also every instruction-set
// variant of the kernel that the processor can run must agree with the portable one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/cpu.hpp"
#include "lighting/kernels.hpp"
#include "lighting/lighting.hpp"
#include "lighting_checks.hpp"

namespace softlight {

namespace {

constexpr int kPoints = 200;

// Random points in front of the eye with unit normals and RGBA colours, SoA.
struct Packet {
  std::vector<float> px, py, pz, nx, ny, nz, color[4];

  explicit Packet(int n) {
    std::mt19937 rng(20240611u);
    std::uniform_real_distribution<float> xy(-5, 5), z(-20, -1), unit(-1, 1), c01(0, 1);
    for (int i = 0; i < n; ++i) {
      px.push_back(xy(rng));
      py.push_back(xy(rng));
      pz.push_back(z(rng));
      Vec3 n3;
      do n3 = {unit(rng), unit(rng), unit(rng)};
      while (dot(n3, n3) < 0.01f || dot(n3, n3) > 1.0f);
      n3 = normalize(n3);
      nx.push_back(n3.x);
      ny.push_back(n3.y);
      nz.push_back(n3.z);
      for (auto& ch : color) ch.push_back(c01(rng));
    }
  }
  ShadePoints points(int count) const {
    ShadePoints p;
    p.px = px.data();
    p.py = py.data();
    p.pz = pz.data();
    p.nx = nx.data();
    p.ny = ny.data();
    p.nz = nz.data();
    for (int c = 0; c < 4; ++c) p.color[c] = color[c].data();
    p.count = count;
    return p;
  }
};

// Output arrays with a guard region after `count` that shade() must not touch.
struct Output {
  static constexpr int kGuard = 16;
  static constexpr float kSentinel = -12345.0f;
  int count;
  std::vector<float> a[3], d[3], s[3], alpha;

  explicit Output(int n) : count(n) {
    for (int c = 0; c < 3; ++c) {
      a[c].assign(n + kGuard, kSentinel);
      d[c].assign(n + kGuard, kSentinel);
      s[c].assign(n + kGuard, kSentinel);
    }
    alpha.assign(n + kGuard, kSentinel);
  }
  ShadeTerms terms() {
    ShadeTerms t;
    for (int c = 0; c < 3; ++c) {
      t.ambient[c] = a[c].data();
      t.diffuse[c] = d[c].data();
      t.specular[c] = s[c].data();
    }
    t.alpha = alpha.data();
    return t;
  }
  PointTerms at(int i) const {
    PointTerms r;
    r.ambient = {a[0][i], a[1][i], a[2][i]};
    r.diffuse = {d[0][i], d[1][i], d[2][i]};
    r.specular = {s[0][i], s[1][i], s[2][i]};
    r.alpha = alpha[i];
    return r;
  }
  bool guard_intact() const {
    for (int i = count; i < count + kGuard; ++i) {
      for (int c = 0; c < 3; ++c)
        if (a[c][i] != kSentinel || d[c][i] != kSentinel || s[c][i] != kSentinel) return false;
      if (alpha[i] != kSentinel) return false;
    }
    return true;
  }
};

// Every kind of light at once: directional, attenuated point, spot with a cone and
// exponent, and a spot with cutoff 180; each with ambient, diffuse and specular.
LightingModel busy_model(Reflection reflection, Viewer viewer) {
  LightingModel model;
  model.scene_ambient = {0.1f, 0.15f, 0.2f};
  model.reflection = reflection;
  model.viewer = viewer;
  EyeLight sun = test::directional(normalize(Vec3{0.3f, 0.8f, 0.5f}));
  sun.ambient = {0.05f, 0.05f, 0.1f};
  sun.diffuse = {0.9f, 0.8f, 0.7f};
  sun.specular = {1.0f, 0.9f, 0.8f};
  EyeLight lamp = test::point_light({2, 3, -4}, 1, 0.1f, 0.02f);
  lamp.ambient = {0.1f, 0.0f, 0.0f};
  lamp.diffuse = {0.2f, 0.7f, 0.3f};
  lamp.specular = {0.5f, 0.5f, 0.5f};
  EyeLight spot = test::spot_light({-1, 2, 0}, normalize(Vec3{0.1f, -0.2f, -1}), 25, 8);
  spot.attenuation.linear = 0.05f;
  spot.ambient = {0.0f, 0.1f, 0.0f};
  spot.diffuse = {0.6f, 0.6f, 1.0f};
  EyeLight wide = test::spot_light({0, -3, -2}, {0, 1, 0}, 180, 5);
  wide.diffuse = {0.3f, 0.2f, 0.1f};
  model.lights = {sun, lamp, spot, wide};
  return model;
}

Material busy_material() {
  Material m;
  m.ambient = {0.3f, 0.2f, 0.1f};
  m.diffuse = {0.6f, 0.5f, 0.4f, 0.7f};
  m.specular = {0.9f, 0.8f, 0.7f};
  m.emission = {0.02f, 0.01f, 0.03f};
  m.shininess = 37.5f;
  return m;
}

// Bitwise equal, or within 1e-6 relative to the magnitude (at least 1e-6 absolute).
bool same(float packet, float single, int& bitwise_differences) {
  if (packet == single) return true;
  ++bitwise_differences;
  return std::fabs(packet - single) <= 1e-6f * std::max(1.0f, std::fabs(single));
}

TEST(LightingPacket, ShadeMatchesShadePointOnEveryPoint) {
  const Packet packet(kPoints);
  const Material material = busy_material();
  int compared = 0, bitwise_differences = 0;
  for (Reflection reflection : {Reflection::kPhong, Reflection::kBlinnPhong})
    for (Viewer viewer : {Viewer::kLocal, Viewer::kInfinite})
      for (ColorMaterial cm : {ColorMaterial::kNone, ColorMaterial::kAmbientAndDiffuse,
                               ColorMaterial::kSpecular, ColorMaterial::kEmission})
        for (int count : {1, 63, 64, 65, 127, 128, 129, kPoints}) {
          SCOPED_TRACE(::testing::Message()
                       << "reflection " << static_cast<int>(reflection) << ", viewer "
                       << static_cast<int>(viewer) << ", colour material "
                       << static_cast<int>(cm) << ", count " << count);
          const LightingModel model = busy_model(reflection, viewer);
          Output out(count);
          shade(model, material, cm, packet.points(count), out.terms());
          ASSERT_TRUE(out.guard_intact()) << "shade() wrote past the last point";
          for (int i = 0; i < count; ++i) {
            const PointTerms one = shade_point(
                model, material, {packet.px[i], packet.py[i], packet.pz[i]},
                {packet.nx[i], packet.ny[i], packet.nz[i]}, cm,
                {packet.color[0][i], packet.color[1][i], packet.color[2][i], packet.color[3][i]});
            const PointTerms many = out.at(i);
            for (int c = 0; c < 3; ++c) {
              ASSERT_TRUE(same(many.ambient[c], one.ambient[c], bitwise_differences))
                  << "ambient, point " << i << ", channel " << c;
              ASSERT_TRUE(same(many.diffuse[c], one.diffuse[c], bitwise_differences))
                  << "diffuse, point " << i << ", channel " << c;
              ASSERT_TRUE(same(many.specular[c], one.specular[c], bitwise_differences))
                  << "specular, point " << i << ", channel " << c;
            }
            ASSERT_TRUE(same(many.alpha, one.alpha, bitwise_differences)) << "point " << i;
            compared += 10;
          }
        }
  std::printf("[ measured ] %d values compared, %d not bitwise identical\n", compared,
              bitwise_differences);
  RecordProperty("bitwise_differences", bitwise_differences);
}

TEST(LightingPacket, EmptyPacketWritesNothing) {
  const Packet packet(1);
  Output out(0);
  shade(busy_model(Reflection::kBlinnPhong, Viewer::kLocal), busy_material(),
        ColorMaterial::kNone, packet.points(0), out.terms());
  EXPECT_TRUE(out.guard_intact());
}

TEST(LightingPacket, EveryInstructionSetVariantAgrees) {
  using Kernel = void (*)(const LightingModel&, const Material&, ColorMaterial,
                          const ShadePoints&, const ShadeTerms&);
  struct Variant {
    const char* name;
    Kernel kernel;
    bool available;
  };
  const Variant variants[] = {
      {"avx2", avx2::shade, cpu_supports(Isa::kAvx2)},
      {"avx512", avx512::shade, cpu_supports(Isa::kAvx512)},
  };
  const Packet packet(kPoints);
  const Material material = busy_material();
  float max_difference = 0;
  for (const Variant& v : variants) {
    if (!v.available) {
      std::printf("[ skipped  ] %s: not supported by this processor\n", v.name);
      continue;
    }
    for (Reflection reflection : {Reflection::kPhong, Reflection::kBlinnPhong})
      for (Viewer viewer : {Viewer::kLocal, Viewer::kInfinite}) {
        SCOPED_TRACE(::testing::Message() << v.name << ", reflection "
                                          << static_cast<int>(reflection) << ", viewer "
                                          << static_cast<int>(viewer));
        const LightingModel model = busy_model(reflection, viewer);
        Output want(kPoints), got(kPoints);
        generic::shade(model, material, ColorMaterial::kDiffuse, packet.points(kPoints),
                       want.terms());
        v.kernel(model, material, ColorMaterial::kDiffuse, packet.points(kPoints), got.terms());
        ASSERT_TRUE(got.guard_intact());
        for (int i = 0; i < kPoints; ++i) {
          const PointTerms a = want.at(i), b = got.at(i);
          // Fused multiply-adds may round differently; no term may move by more than
          // the lighting tests' own tolerances.
          ASSERT_TRUE(test::near_abs(b.ambient, a.ambient)) << "point " << i;
          ASSERT_TRUE(test::near_abs(b.diffuse, a.diffuse)) << "point " << i;
          ASSERT_TRUE(test::near_abs(b.specular, a.specular)) << "point " << i;
          ASSERT_EQ(b.alpha, a.alpha) << "point " << i;
          for (int c = 0; c < 3; ++c) {
            max_difference = std::max({max_difference, std::fabs(a.ambient[c] - b.ambient[c]),
                                       std::fabs(a.diffuse[c] - b.diffuse[c]),
                                       std::fabs(a.specular[c] - b.specular[c])});
          }
        }
      }
  }
  std::printf("[ measured ] largest difference from the generic kernel: %g\n", max_difference);
}

}  // namespace
}  // namespace softlight
