// Makes one operator new request of the test binary fail, so tests can show what a GL
// entry point reports when an allocation deep inside it fails or an internal error
// escapes it. libsoftlight-gl takes operator new from the program, so the replacement
// reaches into the library.
#pragma once

#include <cstddef>

namespace softlight::test {

enum class AllocationFault {
  kBadAlloc,    // std::bad_alloc: memory ran out
  kOutOfRange,  // std::out_of_range("test fault"): stands for any internal error (a bug)
};

// The next request of at least `min_bytes`, from any thread, throws `fault`; later
// requests are served again.
void fail_next_allocation(std::size_t min_bytes, AllocationFault fault);

}  // namespace softlight::test
