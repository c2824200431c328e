// How much memory a render needs, checked against what the machine can give before
// anything large is allocated, so an oversized request fails with a message instead
// of being killed by the kernel's out-of-memory handler halfway through.
#pragma once

#include <cstdint>
#include <string>

namespace softlight {

// Bytes this process can still obtain: the smallest of
// - MemAvailable from /proc/meminfo (free memory plus reclaimable caches),
// - the address-space limit (RLIMIT_AS, as `prlimit --as` or `ulimit -v` set it) minus
//   the address space already mapped,
// - the SOFTLIGHT_MEMORY_LIMIT environment variable: bytes, or a number with a K, M or
//   G suffix (powers of 1024), for capping softlight on a shared machine.
// UINT64_MAX when none of them is known. Throws LimitError for a malformed
// SOFTLIGHT_MEMORY_LIMIT.
std::uint64_t available_memory_bytes();

// Estimated peak bytes of one render: the image and the depth buffer (4 bytes per
// pixel), plus per frame about 200 bytes per triangle (setup records, bins, clipped
// vertices) and 120 per vertex (the vertex stage's output).
std::uint64_t render_memory_bytes(int width, int height, int bytes_per_pixel, std::uint64_t triangles,
                                  std::uint64_t vertices);

// Throws LimitError("<what> needs about X GiB but only Y GiB is available") when
// `needed` exceeds available_memory_bytes().
void check_memory_available(std::uint64_t needed, const std::string& what);

// render()'s check: `objects` is any range of objects with a `mesh` pointer to
// something with triangle_count() and vertex_count() (a Scene's objects).
template <typename Objects>
void check_render_memory(int width, int height, int bytes_per_pixel, const Objects& objects) {
  std::uint64_t triangles = 0, vertices = 0;
  for (const auto& object : objects) {
    if (!object.mesh) continue;
    triangles += object.mesh->triangle_count();
    vertices += object.mesh->vertex_count();
  }
  check_memory_available(render_memory_bytes(width, height, bytes_per_pixel, triangles, vertices),
                         "render of " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
}

}  // namespace softlight
