// One instruction-set variant of the lighting kernel; SOFTLIGHT_ISA is set per
// compilation by src/lighting/CMakeLists.txt.
#include "lighting/shade_kernel.inl"
