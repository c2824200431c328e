#include "softlight/mesh.hpp"

#include <string>

#include "softlight/error.hpp"

namespace softlight {

namespace {

void check_attribute_size(std::size_t count, std::size_t positions, const char* what) {
  if (count != 0 && count != positions) {
    throw InputError("mesh has " + std::to_string(count) + " " + what + " for " +
                     std::to_string(positions) + " positions");
  }
}

}  // namespace

// Positions themselves are not checked: non-finite coordinates are legal input here and
// the rasterizer's clipping decides what to do with them.
void Mesh::validate() const {
  const std::size_t n = positions.size();
  check_attribute_size(normals.size(), n, "normals");
  check_attribute_size(texcoords.size(), n, "texcoords");
  check_attribute_size(colors.size(), n, "colors");
  if (indices.size() % 3 != 0) {
    throw InputError("index count " + std::to_string(indices.size()) + " is not a multiple of 3");
  }
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= n) {
      throw InputError("triangle " + std::to_string(i / 3) + " uses vertex " +
                       std::to_string(indices[i]) + " but the mesh has " + std::to_string(n) +
                       " vertices");
    }
  }
}

}  // namespace softlight
