#include "lighting/energy.hpp"

#include <numbers>

namespace softlight {

float specular_normalization(float shininess, Reflection reflection) {
  constexpr float kPi = std::numbers::pi_v<float>;
  return reflection == Reflection::kBlinnPhong ? (shininess + 8) / (8 * kPi) : (shininess + 2) / (2 * kPi);
}

Material energy_conserving(Material material, Reflection reflection) {
  material.specular *= specular_normalization(material.shininess, reflection);
  return material;
}

}  // namespace softlight
