#include "core/cpu.hpp"

#include <atomic>
#include <cstdlib>
#include <string>

#include "softlight/error.hpp"

namespace softlight {

std::string_view isa_name(Isa isa) {
  switch (isa) {
    case Isa::kGeneric: return "generic";
    case Isa::kAvx2: return "avx2";
    case Isa::kAvx512: return "avx512";
  }
  return "generic";
}

std::optional<Isa> isa_from_name(std::string_view name) {
  for (Isa isa : {Isa::kGeneric, Isa::kAvx2, Isa::kAvx512})
    if (name == isa_name(isa)) return isa;
  return std::nullopt;
}

bool cpu_supports(Isa isa) {
  __builtin_cpu_init();
  switch (isa) {
    case Isa::kGeneric: return true;
    case Isa::kAvx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Isa::kAvx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("fma");
  }
  return false;
}

namespace {

Isa best_isa() {
  if (cpu_supports(Isa::kAvx512)) return Isa::kAvx512;
  if (cpu_supports(Isa::kAvx2)) return Isa::kAvx2;
  return Isa::kGeneric;
}

void require_supported(Isa isa, std::string_view from) {
  if (!cpu_supports(isa))
    throw InputError(std::string(from) + ": this CPU does not support the instruction set '" +
                     std::string(isa_name(isa)) + "' (supported up to '" + std::string(isa_name(best_isa())) +
                     "')");
}

// The set from the environment; throws when it names none or one the CPU lacks.
Isa isa_from_environment() {
  const char* value = std::getenv("SOFTLIGHT_ISA");
  if (!value || !*value) return best_isa();
  const std::optional<Isa> isa = isa_from_name(value);
  if (!isa)
    throw InputError("SOFTLIGHT_ISA='" + std::string(value) + "': expected generic, avx2 or avx512");
  require_supported(*isa, "SOFTLIGHT_ISA=" + std::string(value));
  return *isa;
}

// -1 until decided; then the Isa's value. Relaxed: the value is decided once, the same
// by every thread that races to decide it, and guards no other data.
std::atomic<int> g_forced{-1};

}  // namespace

Isa selected_isa() {
  const int forced = g_forced.load(std::memory_order_relaxed);
  if (forced >= 0) return static_cast<Isa>(forced);
  const Isa isa = isa_from_environment();
  g_forced.store(static_cast<int>(isa), std::memory_order_relaxed);
  return isa;
}

void force_isa(Isa isa) {
  require_supported(isa, "force_isa");
  g_forced.store(static_cast<int>(isa), std::memory_order_relaxed);
}

}  // namespace softlight
