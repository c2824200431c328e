// Replaces the global operator new/delete of the gl_errors_test binary. Kept in a file
// of its own: with the replacement visible, GCC's -Wmismatched-new-delete misreads
// every inlined delete of a new'd pointer as a malloc/free mismatch.
#include "allocation_fault.hpp"

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>

namespace {
constexpr std::size_t kDisarmed = std::numeric_limits<std::size_t>::max();
std::atomic<std::size_t> g_min_bytes{kDisarmed};
std::atomic<softlight::test::AllocationFault> g_fault{softlight::test::AllocationFault::kBadAlloc};
}  // namespace

void* operator new(std::size_t size) {
  std::size_t armed = g_min_bytes.load(std::memory_order_acquire);
  // Exactly one request takes the fault: the one that disarms it.
  if (size >= armed && g_min_bytes.compare_exchange_strong(armed, kDisarmed)) {
    if (g_fault.load() == softlight::test::AllocationFault::kOutOfRange)
      throw std::out_of_range("test fault");
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(size != 0 ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace softlight::test {

void fail_next_allocation(std::size_t min_bytes, AllocationFault fault) {
  g_fault.store(fault);
  g_min_bytes.store(min_bytes, std::memory_order_release);
}

}  // namespace softlight::test
