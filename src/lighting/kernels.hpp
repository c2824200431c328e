// The instruction-set variants of the lighting kernel (shade_kernel.inl compiled once
// per ISA). shade() in lighting.cpp picks one at run time; tests compare them.
#pragma once

#include "lighting/lighting.hpp"

namespace softlight {

#define SOFTLIGHT_DECLARE_KERNEL(isa)                                                      \
  namespace isa {                                                                          \
  void shade(const LightingModel&, const Material&, ColorMaterial, const ShadePoints&,    \
             const ShadeTerms&);                                                           \
  }
SOFTLIGHT_DECLARE_KERNEL(generic)
SOFTLIGHT_DECLARE_KERNEL(avx2)
SOFTLIGHT_DECLARE_KERNEL(avx512)
#undef SOFTLIGHT_DECLARE_KERNEL

}  // namespace softlight
