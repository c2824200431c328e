// Client pixel data as glTexImage, glReadPixels and GLU's image functions see it: the
// external formats and component types the GL layer accepts, and where rows lie in
// memory under a pack or unpack state (GL 2.1 sections 3.6.4 and 4.3.2).
#pragma once

#include <GL/gl.h>

#include <cstddef>

namespace softlight::gl {

// Components per pixel of an external format, 0 for one not accepted.
int format_components(GLenum format);

// Bytes per component of a pixel type, 0 for one not accepted.
int type_bytes(GLenum type);

// Where the pixels of a width-wide image of `format` and `type` lie under a pixel store
// state `store` (swap bytes, lsb first, row length, skip rows, skip pixels, alignment, as
// Context::pack and Context::unpack hold them): the first pixel `first_byte` bytes in,
// each row `row_bytes` after the one before (a multiple of the alignment), each pixel
// `group_bytes` after the one before. Both arguments must be accepted values.
struct ClientImageLayout {
  std::size_t first_byte = 0, row_bytes = 0, group_bytes = 0, component_bytes = 0;
  bool swap = false;  // multi-byte components are stored byte-reversed
};
ClientImageLayout client_image_layout(const int store[6], GLsizei width, GLenum format, GLenum type);

// One component at `p` as the integer (or float) value it holds, before any
// normalization; the same stored by write_raw_component, rounded to the nearest value of
// an integer type and clamped to its range.
double read_raw_component(const unsigned char* p, GLenum type, bool swap);
void write_raw_component(unsigned char* p, GLenum type, bool swap, double value);

}  // namespace softlight::gl
