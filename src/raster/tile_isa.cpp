// One instruction-set variant of the tile stage; SOFTLIGHT_ISA is set per compilation
// by src/raster/CMakeLists.txt.
#include "raster/tile_kernel.inl"
