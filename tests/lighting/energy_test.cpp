// The energy-conserving normalisation of the specular lobe (lighting/energy.hpp).
#include "lighting/energy.hpp"

#include <gtest/gtest.h>

namespace softlight {
namespace {

TEST(EnergyConserving, NormalizationByHand) {
  // Blinn-Phong (a + 8) / (8 pi): a = 0: 1 / pi = 0.3183099; a = 32: 40 / 8pi = 1.5915494;
  // a = 128: 136 / 8pi = 5.4112682.
  EXPECT_NEAR(specular_normalization(0, Reflection::kBlinnPhong), 0.3183099f, 1e-6f);
  EXPECT_NEAR(specular_normalization(32, Reflection::kBlinnPhong), 1.5915494f, 1e-6f);
  EXPECT_NEAR(specular_normalization(128, Reflection::kBlinnPhong), 5.4112682f, 1e-6f);
  // Phong (a + 2) / (2 pi): a = 0: 1 / pi; a = 32: 34 / 2pi = 5.4112682; a = 6: 8 / 2pi = 1.2732395.
  EXPECT_NEAR(specular_normalization(0, Reflection::kPhong), 0.3183099f, 1e-6f);
  EXPECT_NEAR(specular_normalization(32, Reflection::kPhong), 5.4112682f, 1e-6f);
  EXPECT_NEAR(specular_normalization(6, Reflection::kPhong), 1.2732395f, 1e-6f);
}

TEST(EnergyConserving, ScalesOnlyTheSpecularColour) {
  Material m;
  m.ambient = {0.1f, 0.2f, 0.3f};
  m.diffuse = {0.4f, 0.5f, 0.6f, 0.7f};
  m.specular = {0.5f, 0.25f, 1.0f};
  m.emission = {0.05f, 0, 0};
  m.shininess = 24;
  // (24 + 8) / (8 pi) = 4 / pi = 1.2732395.
  const Material e = energy_conserving(m, Reflection::kBlinnPhong);
  EXPECT_NEAR(e.specular.x, 0.5f * 1.2732395f, 1e-6f);
  EXPECT_NEAR(e.specular.y, 0.25f * 1.2732395f, 1e-6f);
  EXPECT_NEAR(e.specular.z, 1.2732395f, 1e-6f);
  EXPECT_EQ(e.ambient, m.ambient);
  EXPECT_EQ(e.diffuse, m.diffuse);
  EXPECT_EQ(e.emission, m.emission);
  EXPECT_EQ(e.shininess, m.shininess);
}

}  // namespace
}  // namespace softlight
