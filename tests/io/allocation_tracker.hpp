// Records the largest single operator new request in this test binary, so tests can
// show that a decoder refused a huge image before allocating it (Image keeps its
// pixels in a std::vector, whose storage comes from operator new).
#pragma once

#include <cstddef>

namespace softlight::test {

void reset_largest_allocation();
std::size_t largest_allocation();  // bytes, since the last reset

}  // namespace softlight::test
