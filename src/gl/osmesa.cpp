// OSMesa contexts: creation from a format and buffer sizes, binding to a buffer in
// the program's memory, and the queries Mesa's osmesa.h documents. Bad calls fail the
// way Mesa's do: a null context, GL_FALSE, or nothing at all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/cpu.hpp"
#include "gl/api.hpp"
#include "softlight/error.hpp"

namespace softlight::gl {

namespace {

Context* from_handle(OSMesaContext c) { return reinterpret_cast<Context*>(c); }
OSMesaContext to_handle(Context* c) { return reinterpret_cast<OSMesaContext>(c); }

bool color_format(GLenum format, ColorFormat& out) {
  switch (format) {
    case OSMESA_RGBA: out = ColorFormat::kRgba; return true;
    case OSMESA_BGRA: out = ColorFormat::kBgra; return true;
    case OSMESA_ARGB: out = ColorFormat::kArgb; return true;
    case OSMESA_RGB: out = ColorFormat::kRgb; return true;
    case OSMESA_BGR: out = ColorFormat::kBgr; return true;
    default: return false;  // colour index and 5-6-5 are not supported
  }
}

GLenum osmesa_format(ColorFormat f) {
  switch (f) {
    case ColorFormat::kRgba: return OSMESA_RGBA;
    case ColorFormat::kBgra: return OSMESA_BGRA;
    case ColorFormat::kArgb: return OSMESA_ARGB;
    case ColorFormat::kRgb: return OSMESA_RGB;
    case ColorFormat::kBgr: return OSMESA_BGR;
  }
  return OSMESA_RGBA;
}

// Depth buffers come in 16, 24 or 32 bits, as Mesa rounds requests up.
int depth_buffer_bits(GLint requested) {
  if (requested <= 0) return 0;
  if (requested <= 16) return 16;
  if (requested <= 24) return 24;
  return 32;
}

OSMesaContext create(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits, OSMesaContext share) {
  ColorFormat f;
  if (!color_format(format, f)) return nullptr;
  // The kernels' instruction set is decided once per process; a SOFTLIGHT_ISA this CPU
  // cannot run (or that names no set) makes every context fail, with the reason, as
  // a program expects a context it cannot have to fail.
  try {
    selected_isa();
  } catch (const InputError& e) {
    std::fprintf(stderr, "softlight-gl: %s\n", e.what());
    return nullptr;
  }
  std::shared_ptr<ListStore> lists = share ? from_handle(share)->list_store : std::make_shared<ListStore>();
  auto* c = new Context(f, depth_buffer_bits(depth_bits), std::max(stencil_bits, 0), std::max(accum_bits, 0),
                        std::move(lists));
  return to_handle(c);
}

}  // namespace

namespace api {

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  // Mesa's defaults for this call: a 24-bit depth buffer and an 8-bit stencil buffer.
  return create(format, 24, 8, 0, sharelist);
}

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                     OSMesaContext sharelist) {
  return create(format, depthBits, stencilBits, accumBits, sharelist);
}

OSMesaContext OSMesaCreateContextAttribs(const int* attribList, OSMesaContext sharelist) {
  GLenum format = OSMESA_RGBA;
  int depth = 0, stencil = 0, accum = 0, major = 1, minor = 0;
  int profile = OSMESA_COMPAT_PROFILE;
  for (int i = 0; attribList && attribList[i]; i += 2) {
    const int value = attribList[i + 1];
    switch (attribList[i]) {
      case OSMESA_FORMAT: format = static_cast<GLenum>(value); break;
      case OSMESA_DEPTH_BITS: depth = value; break;
      case OSMESA_STENCIL_BITS: stencil = value; break;
      case OSMESA_ACCUM_BITS: accum = value; break;
      case OSMESA_PROFILE: profile = value; break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = value; break;
      case OSMESA_CONTEXT_MINOR_VERSION: minor = value; break;
      default: return nullptr;  // Mesa rejects unknown attributes
    }
  }
  // Only the fixed-function compatibility API up to the version glGetString reports.
  if (profile != OSMESA_COMPAT_PROFILE) return nullptr;
  if (major < 1 || major > 1 || minor < 0 || minor > 1) return nullptr;
  return create(format, depth, stencil, accum, sharelist);
}

void OSMesaDestroyContext(OSMesaContext handle) {
  Context* c = from_handle(handle);
  if (!c) return;
  if (current_context() == c) set_current_context(nullptr);
  delete c;
}

GLboolean OSMesaMakeCurrent(OSMesaContext handle, void* buffer, GLenum type, GLsizei width, GLsizei height) {
  Context* c = from_handle(handle);
  if (!c && !buffer) {
    // Mesa: OSMesaMakeCurrent(NULL, NULL, ...) releases the current context.
    if (Context* old = current_context()) old->flush();
    set_current_context(nullptr);
    return GL_TRUE;
  }
  if (!c || !buffer || width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    return GL_FALSE;
  if (type != GL_UNSIGNED_BYTE && !(type == GL_FLOAT && c->format == ColorFormat::kRgba)) return GL_FALSE;
  if (Context* old = current_context(); old && old != c) old->flush();
  // Rendering issued for the previous buffer goes there before the switch.
  if (c->buffer != buffer || c->buffer_type != type || c->width != width || c->height != height) {
    c->flush();
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    if (c->depth.size() != pixels || c->width != width || c->height != height) c->depth.assign(pixels, 1.0f);
  }
  c->buffer = buffer;
  c->buffer_type = type;
  c->width = width;
  c->height = height;
  // The first binding sets the viewport and scissor box to the buffer (GL 2.1
  // section 2.11.1, section 4.1.2).
  if (!c->ever_current) {
    c->ever_current = true;
    c->viewport[0] = c->viewport[1] = 0;
    c->viewport[2] = width;
    c->viewport[3] = height;
    c->scissor[0] = c->scissor[1] = 0;
    c->scissor[2] = width;
    c->scissor[3] = height;
  }
  set_current_context(c);
  return GL_TRUE;
}

OSMesaContext OSMesaGetCurrentContext() { return to_handle(current_context()); }

void OSMesaPixelStore(GLint pname, GLint value) {
  Context* c = current_context();
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return c->set_error(GL_INVALID_VALUE);
      c->flush();
      c->row_length = value;
      break;
    case OSMESA_Y_UP:
      c->flush();
      c->y_up = value != 0;
      break;
    default: return c->set_error(GL_INVALID_ENUM);
  }
}

void OSMesaGetIntegerv(GLint pname, GLint* value) {
  Context* c = current_context();
  if (!value) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; break;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; break;
    case OSMESA_FORMAT: *value = c ? static_cast<GLint>(osmesa_format(c->format)) : 0; break;
    case OSMESA_TYPE: *value = c ? static_cast<GLint>(c->buffer_type) : 0; break;
    case OSMESA_ROW_LENGTH: *value = c ? c->row_length : 0; break;
    case OSMESA_Y_UP: *value = c ? (c->y_up ? 1 : 0) : 0; break;
    case OSMESA_MAX_WIDTH: *value = kMaxImageSide; break;
    case OSMESA_MAX_HEIGHT: *value = kMaxImageSide; break;
    default:
      if (c) c->set_error(GL_INVALID_ENUM);
      break;
  }
}

GLboolean OSMesaGetDepthBuffer(OSMesaContext handle, GLint* width, GLint* height, GLint* bytesPerValue,
                               void** buffer) {
  Context* c = from_handle(handle);
  auto none = [&] {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytesPerValue) *bytesPerValue = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  };
  if (!c || c->depth_bits == 0 || !c->buffer) return none();
  c->flush();
  // Like Mesa's: row 0 is the bottom of the picture; 16-bit buffers hold 16-bit
  // values, deeper ones 32-bit words holding depth * (2^bits - 1).
  const int bytes = c->depth_bits == 16 ? 2 : 4;
  const double scale = c->depth_bits == 32 ? 4294967295.0 : double((1ull << c->depth_bits) - 1);
  const std::size_t pixels = std::size_t(c->width) * std::size_t(c->height);
  c->depth_export.resize(pixels * std::size_t(bytes));
  for (int y = 0; y < c->height; ++y) {
    const float* src = c->depth.data() + std::size_t(c->height - 1 - y) * c->width;
    for (int x = 0; x < c->width; ++x) {
      const double d = std::clamp(static_cast<double>(src[x]), 0.0, 1.0);
      const std::size_t i = std::size_t(y) * c->width + x;
      if (bytes == 2) {
        const auto v = static_cast<std::uint16_t>(std::lround(d * scale));
        std::memcpy(c->depth_export.data() + 2 * i, &v, 2);
      } else {
        const auto v = static_cast<std::uint32_t>(std::llround(d * scale));
        std::memcpy(c->depth_export.data() + 4 * i, &v, 4);
      }
    }
  }
  if (width) *width = c->width;
  if (height) *height = c->height;
  if (bytesPerValue) *bytesPerValue = bytes;
  if (buffer) *buffer = c->depth_export.data();
  return GL_TRUE;
}

GLboolean OSMesaGetColorBuffer(OSMesaContext handle, GLint* width, GLint* height, GLint* format, void** buffer) {
  Context* c = from_handle(handle);
  if (!c || !c->buffer) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  c->flush();
  if (width) *width = c->width;
  if (height) *height = c->height;
  if (format) *format = static_cast<GLint>(osmesa_format(c->format));
  if (buffer) *buffer = c->buffer;
  return GL_TRUE;
}

void OSMesaColorClamp(GLboolean enable) {
  Context* c = current_context();
  if (!c) return;
  c->flush();
  c->clamp_float = enable != GL_FALSE;
}

}  // namespace api
}  // namespace softlight::gl
