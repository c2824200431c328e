// The instruction set the per-ISA kernels run (cmake/isa.cmake compiles the lighting
// kernel and the tile stage once per set): the best one this CPU supports, or the one
// the environment variable SOFTLIGHT_ISA forces (generic, avx2 or avx512), so the
// variants can be compared on one machine (docs/performance.md).
#pragma once

#include <optional>
#include <string_view>

namespace softlight {

// kGeneric: SSE2, every x86-64 CPU; kAvx2: AVX2 and FMA; kAvx512: AVX-512 F, DQ, BW
// and VL (the flags of cmake/isa.cmake).
enum class Isa { kGeneric, kAvx2, kAvx512 };

// The name SOFTLIGHT_ISA takes for the set: "generic", "avx2", "avx512".
std::string_view isa_name(Isa isa);
std::optional<Isa> isa_from_name(std::string_view name);

// Whether this CPU runs the set's kernels.
bool cpu_supports(Isa isa);

// The set the kernels use. Decided on the first call from SOFTLIGHT_ISA (unset or
// empty: the best set the CPU supports) and kept for the process. Throws InputError,
// on this and every later call, when SOFTLIGHT_ISA names no set or one this CPU lacks:
// a forced set is never silently replaced by another.
Isa selected_isa();

// Forces a set for the rest of the process, as SOFTLIGHT_ISA would (tests compare the
// variants this way). Throws InputError when the CPU lacks the set. Not for use while
// another thread renders: a frame must run one set throughout.
void force_isa(Isa isa);

}  // namespace softlight
