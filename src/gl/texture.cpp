// Texturing (GL 2.1 section 3.8, as far as GL 1.1 goes): texture objects, their
// images and parameters, the texture environment, and the engine textures that draws
// sample. Pixel data is unpacked with the glPixelStore unpack state (section 3.6.4),
// converted to RGBA, clamped to [0, 1] and reduced to the internal format's components
// (table 3.15), then kept as the RGBA floats softlight::Texture stores.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/clamp.hpp"
#include "effects/sampled_texture.hpp"
#include "gl/api.hpp"
#include "gl/commands.hpp"

namespace softlight::gl {

namespace {

// Components per pixel of an external format, 0 for one not accepted.
int format_components(GLenum format) {
  switch (format) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
      return 1;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    default:
      return 0;
  }
}

// Bytes per component of a pixel type, 0 for one not accepted.
int type_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
      return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// The base format of an internal format (GL 1.1 tables 3.15 and 3.16); false for a
// value glTexImage2D does not accept. Sized formats keep their base format and are
// stored at full (float) precision.
bool base_format_of(GLint internal_format, TextureBaseFormat& base) {
  switch (internal_format) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
      base = TextureBaseFormat::kAlpha;
      return true;
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
      base = TextureBaseFormat::kLuminance;
      return true;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
      base = TextureBaseFormat::kLuminanceAlpha;
      return true;
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
      base = TextureBaseFormat::kIntensity;
      return true;
    case 3:
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
      base = TextureBaseFormat::kRgb;
      return true;
    case 4:
    case GL_RGBA:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
      base = TextureBaseFormat::kRgba;
      return true;
    default:
      return false;
  }
}

// An RGBA value reduced to the components of `base` and expanded back to the RGBA
// layout the engine stores (texture.hpp, TextureBaseFormat).
Vec4 to_base_format(TextureBaseFormat base, Vec4 c) {
  switch (base) {
    case TextureBaseFormat::kAlpha:
      return {0, 0, 0, c.w};
    case TextureBaseFormat::kLuminance:
      return {c.x, c.x, c.x, 1};
    case TextureBaseFormat::kLuminanceAlpha:
      return {c.x, c.x, c.x, c.w};
    case TextureBaseFormat::kIntensity:
      return {c.x, c.x, c.x, c.x};
    case TextureBaseFormat::kRgb:
      return {c.x, c.y, c.z, 1};
    case TextureBaseFormat::kRgba:
      return c;
  }
  return c;
}

bool is_power_of_two_or_zero(GLsizei v) { return (v & (v - 1)) == 0; }

// One component at `p` of `type` as a float (GL 2.1 table 2.9 for the integer types).
float read_component(const unsigned char* p, GLenum type, bool swap) {
  unsigned char b[4];
  const int n = type_bytes(type);
  std::memcpy(b, p, static_cast<std::size_t>(n));
  if (swap) std::reverse(b, b + n);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return normalized(static_cast<GLubyte>(b[0]));
    case GL_BYTE:
      return normalized(static_cast<GLbyte>(b[0]));
    case GL_UNSIGNED_SHORT: {
      GLushort v;
      std::memcpy(&v, b, 2);
      return normalized(v);
    }
    case GL_SHORT: {
      GLshort v;
      std::memcpy(&v, b, 2);
      return normalized(v);
    }
    case GL_UNSIGNED_INT: {
      GLuint v;
      std::memcpy(&v, b, 4);
      return normalized(v);
    }
    case GL_INT: {
      GLint v;
      std::memcpy(&v, b, 4);
      return normalized(v);
    }
    case GL_FLOAT: {
      GLfloat v;
      std::memcpy(&v, b, 4);
      return v;
    }
    default:
      return 0.0f;
  }
}

// Validation shared by glTexImage2D and its replay from a display list: the error the
// call raises, or GL_NO_ERROR.
GLenum check_tex_image(GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height,
                       GLint border, GLenum format, GLenum type) {
  TextureBaseFormat base;
  if (target != GL_TEXTURE_2D) return GL_INVALID_ENUM;
  if (!format_components(format) || !type_bytes(type)) return GL_INVALID_ENUM;
  if (level < 0 || level > kMaxTextureLevel) return GL_INVALID_VALUE;
  if (!base_format_of(internal_format, base)) return GL_INVALID_VALUE;
  if (width < 0 || height < 0 || width > kMaxTextureSize || height > kMaxTextureSize) return GL_INVALID_VALUE;
  if (!is_power_of_two_or_zero(width) || !is_power_of_two_or_zero(height)) return GL_INVALID_VALUE;
  // Borders (border = 1) are not implemented.
  if (border != 0) return GL_INVALID_VALUE;
  if (std::size_t(width) * std::size_t(height) > kMaxTextureTexels) return GL_OUT_OF_MEMORY;
  return GL_NO_ERROR;
}

GLenum check_tex_sub_image_args(GLenum target, GLint level, GLsizei width, GLsizei height, GLenum format,
                                GLenum type) {
  if (target != GL_TEXTURE_2D) return GL_INVALID_ENUM;
  if (!format_components(format) || !type_bytes(type)) return GL_INVALID_ENUM;
  if (level < 0 || level > kMaxTextureLevel) return GL_INVALID_VALUE;
  if (width < 0 || height < 0 || width > kMaxTextureSize || height > kMaxTextureSize) return GL_INVALID_VALUE;
  return GL_NO_ERROR;
}

// Unpacks width x height pixels of `format` and `type` from client memory with the
// unpack state (GL 2.1 section 3.6.4): rows of UNPACK_ROW_LENGTH (or width) groups,
// each row starting at a multiple of UNPACK_ALIGNMENT bytes, the first row at
// UNPACK_SKIP_ROWS rows and UNPACK_SKIP_PIXELS groups in. The first row is the bottom
// of the image. Luminance becomes (L, L, L), a missing alpha 1 and missing colour
// components 0; every component is clamped to [0, 1].
std::vector<Vec4> unpack(const Context& c, GLsizei width, GLsizei height, GLenum format, GLenum type,
                         const void* pixels) {
  const std::size_t n = static_cast<std::size_t>(format_components(format));
  const std::size_t s = static_cast<std::size_t>(type_bytes(type));
  const bool swap = c.unpack[0] != 0 && s > 1;
  const std::size_t row_groups = c.unpack[2] > 0 ? std::size_t(c.unpack[2]) : std::size_t(width);
  const std::size_t align = static_cast<std::size_t>(c.unpack[5]);
  const std::size_t row_bytes =
      s >= align ? n * row_groups * s : (s * n * row_groups + align - 1) / align * align;
  const unsigned char* base = static_cast<const unsigned char*>(pixels) +
                              std::size_t(c.unpack[3]) * row_bytes + std::size_t(c.unpack[4]) * n * s;
  std::vector<Vec4> out(std::size_t(width) * std::size_t(height));
  for (GLsizei y = 0; y < height; ++y) {
    const unsigned char* row = base + std::size_t(y) * row_bytes;
    for (GLsizei x = 0; x < width; ++x) {
      const unsigned char* g = row + std::size_t(x) * n * s;
      float v[4] = {0, 0, 0, 0};
      for (std::size_t k = 0; k < n; ++k) v[k] = read_component(g + k * s, type, swap);
      Vec4 rgba{0, 0, 0, 1};
      switch (format) {
        case GL_RED:
          rgba.x = v[0];
          break;
        case GL_GREEN:
          rgba.y = v[0];
          break;
        case GL_BLUE:
          rgba.z = v[0];
          break;
        case GL_ALPHA:
          rgba = {0, 0, 0, v[0]};
          break;
        case GL_LUMINANCE:
          rgba = {v[0], v[0], v[0], 1};
          break;
        case GL_LUMINANCE_ALPHA:
          rgba = {v[0], v[0], v[0], v[1]};
          break;
        case GL_RGB:
          rgba = {v[0], v[1], v[2], 1};
          break;
        case GL_BGR:
          rgba = {v[2], v[1], v[0], 1};
          break;
        case GL_RGBA:
          rgba = {v[0], v[1], v[2], v[3]};
          break;
        case GL_BGRA:
          rgba = {v[2], v[1], v[0], v[3]};
          break;
        default:
          break;
      }
      out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = {clamp01(rgba.x), clamp01(rgba.y),
                                                                   clamp01(rgba.z), clamp01(rgba.w)};
    }
  }
  return out;
}

void texture_changed(Context& c, TextureObject& t, bool images) {
  if (images) t.built_valid = false;
  c.list_store->textures.generation.fetch_add(1, std::memory_order_relaxed);
  c.state_changed();
}

// The engine texture of `t` for its current minification filter, built on first use;
// null when `t` is not complete (GL 2.1 section 3.8.10: level 0 present and, for a
// mipmap filter, every level down to 1x1 with sizes halving and one base format).
// The caller holds the texture store's mutex.
std::shared_ptr<const TextureSource> complete_texture(TextureObject& t) {
  const bool mipmapped = t.min_filter != GL_NEAREST && t.min_filter != GL_LINEAR;
  if (t.built_valid && t.built_mipmapped == mipmapped) return t.built;
  t.built.reset();
  t.built_valid = true;
  t.built_mipmapped = mipmapped;
  const TextureLevelState& level0 = t.levels[0];
  if (!level0.specified()) return nullptr;
  int count = 1;
  if (mipmapped) {
    count = texture_level_count(level0.image.width, level0.image.height);
    for (int i = 1; i < count; ++i) {
      const TextureLevelState& l = t.levels[static_cast<std::size_t>(i)];
      if (l.image.width != std::max(1, level0.image.width >> i) ||
          l.image.height != std::max(1, level0.image.height >> i) || l.base != level0.base)
        return nullptr;
    }
  }
  // The level images move into the argument and back, so building copies them once.
  std::vector<TextureImage> images(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) images[std::size_t(i)] = std::move(t.levels[std::size_t(i)].image);
  auto restore = [&] {
    for (int i = 0; i < count; ++i) t.levels[std::size_t(i)].image = std::move(images[std::size_t(i)]);
  };
  try {
    t.built = texture_source(std::make_shared<const Texture>(Texture::from_levels(images, level0.base)));
  } catch (...) {
    restore();
    t.built_valid = false;
    throw;
  }
  restore();
  return t.built;
}

TextureFilter to_filter(GLenum f) {
  switch (f) {
    case GL_NEAREST:
      return TextureFilter::kNearest;
    case GL_LINEAR:
      return TextureFilter::kLinear;
    case GL_NEAREST_MIPMAP_NEAREST:
      return TextureFilter::kNearestMipmapNearest;
    case GL_LINEAR_MIPMAP_NEAREST:
      return TextureFilter::kLinearMipmapNearest;
    case GL_NEAREST_MIPMAP_LINEAR:
      return TextureFilter::kNearestMipmapLinear;
    default:
      return TextureFilter::kLinearMipmapLinear;
  }
}

// GL_CLAMP samples the border colour beyond the edge in GL; without borders the
// engine clamps to the edge texel instead (docs/gl-support.md).
TextureWrap to_wrap(GLenum w) {
  switch (w) {
    case GL_REPEAT:
      return TextureWrap::kRepeat;
    case GL_MIRRORED_REPEAT:
      return TextureWrap::kMirroredRepeat;
    default:
      return TextureWrap::kClampToEdge;
  }
}

bool is_wrap(GLenum w) {
  return w == GL_REPEAT || w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_MIRRORED_REPEAT;
}
bool is_min_filter(GLenum f) {
  return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST ||
         f == GL_LINEAR_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR;
}

// An enum passed as a float parameter; 0 when it is not an integer.
GLenum as_enum(float v) {
  if (!(v >= 0.0f && v < 4294967296.0f) || v != std::floor(v)) return 0;
  return static_cast<GLenum>(v);
}

}  // namespace

bool Context::texturing() {
  if (!texture_2d) return false;
  std::lock_guard<std::mutex> lock(list_store->mutex);
  return complete_texture(texture_2d_object()) != nullptr;
}

void Context::attach_textures(DrawState& s) {
  if (!texture_2d) return;
  std::lock_guard<std::mutex> lock(list_store->mutex);
  TextureObject& t = texture_2d_object();
  std::shared_ptr<const TextureSource> built = complete_texture(t);
  if (!built) return;  // an incomplete texture turns texturing off (section 3.8.10)
  // The draw shares the texture, so deleting or respecifying the object before the
  // frame is rendered leaves what it samples alone.
  s.textures.color.texture = std::move(built);
  s.textures.color.sampler.wrap_s = to_wrap(t.wrap_s);
  s.textures.color.sampler.wrap_t = to_wrap(t.wrap_t);
  s.textures.color.sampler.min_filter = to_filter(t.min_filter);
  s.textures.color.sampler.mag_filter = to_filter(t.mag_filter);
  // GL_BLEND (constant-colour blending) is not in the engine: it draws as GL_MODULATE.
  s.textures.color_env = tex_env_mode == GL_REPLACE ? TexEnvMode::kReplace
                         : tex_env_mode == GL_DECAL ? TexEnvMode::kDecal
                                                    : TexEnvMode::kModulate;
}

void bind_texture(Context& c, GLenum target, GLuint name) {
  if (target != GL_TEXTURE_2D) return c.set_error(GL_INVALID_ENUM);
  if (name == 0) {
    c.bound_texture.reset();
  } else {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    TextureStore& store = c.list_store->textures;
    std::shared_ptr<TextureObject>& slot = store.objects[name];
    if (!slot) {
      slot = std::make_shared<TextureObject>();
      slot->name = name;
    }
    slot->bound = true;
    store.reserved.erase(name);
    c.bound_texture = slot;
  }
  c.state_changed();
}

void tex_image_2d(Context& c, GLenum target, GLint level, GLint internal_format, GLsizei width,
                  GLsizei height, GLint border, GLenum format, GLenum type, const Vec4* rgba) {
  if (GLenum e = check_tex_image(target, level, internal_format, width, height, border, format, type))
    return c.set_error(e);
  TextureBaseFormat base;
  base_format_of(internal_format, base);
  TextureLevelState next;
  next.internal_format = internal_format;
  next.base = base;
  next.image.width = width;
  next.image.height = height;
  const std::size_t count = std::size_t(width) * std::size_t(height);
  // Without pixels the contents are undefined; they read as zero components.
  next.image.texels.assign(count, to_base_format(base, {0, 0, 0, 0}));
  if (rgba)
    for (std::size_t i = 0; i < count; ++i) next.image.texels[i] = to_base_format(base, rgba[i]);
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  TextureObject& t = c.texture_2d_object();
  t.levels[static_cast<std::size_t>(level)] = std::move(next);
  texture_changed(c, t, true);
}

void tex_sub_image_2d(Context& c, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                      GLsizei height, GLenum format, GLenum type, const Vec4* rgba) {
  if (GLenum e = check_tex_sub_image_args(target, level, width, height, format, type)) return c.set_error(e);
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  TextureObject& t = c.texture_2d_object();
  TextureLevelState& l = t.levels[static_cast<std::size_t>(level)];
  if (!l.specified()) return c.set_error(GL_INVALID_OPERATION);
  if (xoffset < 0 || yoffset < 0 || std::int64_t(xoffset) + width > l.image.width ||
      std::int64_t(yoffset) + height > l.image.height)
    return c.set_error(GL_INVALID_VALUE);
  if (!rgba || width == 0 || height == 0) return;
  for (GLsizei y = 0; y < height; ++y)
    for (GLsizei x = 0; x < width; ++x)
      l.image.texels[std::size_t(yoffset + y) * std::size_t(l.image.width) + std::size_t(xoffset + x)] =
          to_base_format(l.base, rgba[std::size_t(y) * std::size_t(width) + std::size_t(x)]);
  texture_changed(c, t, true);
}

void tex_parameter(Context& c, GLenum target, GLenum pname, const float* v, bool vector) {
  if (target != GL_TEXTURE_2D) return c.set_error(GL_INVALID_ENUM);
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  TextureObject& t = c.texture_2d_object();
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: {
      const GLenum f = as_enum(v[0]);
      if (!is_min_filter(f)) return c.set_error(GL_INVALID_ENUM);
      t.min_filter = f;
      break;
    }
    case GL_TEXTURE_MAG_FILTER: {
      const GLenum f = as_enum(v[0]);
      if (f != GL_NEAREST && f != GL_LINEAR) return c.set_error(GL_INVALID_ENUM);
      t.mag_filter = f;
      break;
    }
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T: {
      const GLenum w = as_enum(v[0]);
      if (!is_wrap(w)) return c.set_error(GL_INVALID_ENUM);
      (pname == GL_TEXTURE_WRAP_S ? t.wrap_s : t.wrap_t) = w;
      break;
    }
    case GL_TEXTURE_BORDER_COLOR:
      if (!vector) return c.set_error(GL_INVALID_ENUM);
      t.border_color = {clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])};
      break;
    case GL_TEXTURE_PRIORITY:
      t.priority = clamp01(v[0]);
      break;
    default:
      return c.set_error(GL_INVALID_ENUM);
  }
  texture_changed(c, t, false);
}

void tex_env(Context& c, GLenum target, GLenum pname, const float* v, bool vector) {
  if (target != GL_TEXTURE_ENV) return c.set_error(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
      const GLenum m = as_enum(v[0]);
      if (m != GL_MODULATE && m != GL_DECAL && m != GL_BLEND && m != GL_REPLACE)
        return c.set_error(GL_INVALID_ENUM);
      c.tex_env_mode = m;
      break;
    }
    case GL_TEXTURE_ENV_COLOR:
      if (!vector) return c.set_error(GL_INVALID_ENUM);
      c.tex_env_color = {clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])};
      break;
    default:
      return c.set_error(GL_INVALID_ENUM);
  }
  c.state_changed();
}

namespace {

// GL 2.1 section 6.1.2: colours convert linearly to integers, other values round.
GLint color_to_int(float v) {
  const double d = std::nearbyint((4294967295.0 * v - 1.0) / 2.0);
  return d >= 2147483647.0 ? 2147483647 : d <= -2147483648.0 ? -2147483647 - 1 : static_cast<GLint>(d);
}

// A texture parameter as up to four floats; `color` says whether integer queries
// convert it as a colour. False for an unknown target or parameter.
bool tex_parameter_values(Context& c, GLenum target, GLenum pname, float* out, int& count, bool& color) {
  if (target != GL_TEXTURE_2D) return false;
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  const TextureObject& t = c.texture_2d_object();
  count = 1;
  color = false;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      out[0] = static_cast<float>(t.min_filter);
      break;
    case GL_TEXTURE_MAG_FILTER:
      out[0] = static_cast<float>(t.mag_filter);
      break;
    case GL_TEXTURE_WRAP_S:
      out[0] = static_cast<float>(t.wrap_s);
      break;
    case GL_TEXTURE_WRAP_T:
      out[0] = static_cast<float>(t.wrap_t);
      break;
    case GL_TEXTURE_BORDER_COLOR:
      out[0] = t.border_color.x, out[1] = t.border_color.y, out[2] = t.border_color.z,
      out[3] = t.border_color.w;
      count = 4;
      color = true;
      break;
    case GL_TEXTURE_PRIORITY:
      out[0] = t.priority;
      break;
    case GL_TEXTURE_RESIDENT:
      out[0] = 1.0f;
      break;
    default:
      return false;
  }
  return true;
}

bool tex_level_parameter_value(Context& c, GLenum target, GLint level, GLenum pname, GLint& out) {
  if (target != GL_TEXTURE_2D) {
    c.set_error(GL_INVALID_ENUM);
    return false;
  }
  if (level < 0 || level > kMaxTextureLevel) {
    c.set_error(GL_INVALID_VALUE);
    return false;
  }
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  const TextureLevelState& l = c.texture_2d_object().levels[static_cast<std::size_t>(level)];
  switch (pname) {
    case GL_TEXTURE_WIDTH:
      out = l.image.width;
      return true;
    case GL_TEXTURE_HEIGHT:
      out = l.image.height;
      return true;
    case GL_TEXTURE_INTERNAL_FORMAT:
      out = l.internal_format;
      return true;
    case GL_TEXTURE_BORDER:
      out = 0;
      return true;
    default:
      c.set_error(GL_INVALID_ENUM);
      return false;
  }
}

bool tex_env_values(Context& c, GLenum target, GLenum pname, float* out, int& count) {
  if (target != GL_TEXTURE_ENV) return false;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      out[0] = static_cast<float>(c.tex_env_mode);
      count = 1;
      return true;
    case GL_TEXTURE_ENV_COLOR:
      out[0] = c.tex_env_color.x, out[1] = c.tex_env_color.y, out[2] = c.tex_env_color.z,
      out[3] = c.tex_env_color.w;
      count = 4;
      return true;
    default:
      return false;
  }
}

}  // namespace

namespace api {

void glGenTextures(Context& c, GLsizei n, GLuint* textures) {
  if (n < 0) return c.set_error(GL_INVALID_VALUE);
  if (n == 0 || !textures) return;
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  TextureStore& store = c.list_store->textures;
  // Any unused name will do (section 3.8.12). The search starts past the last name
  // given and wraps from 2^32 - 1 to 1 (0 is never a name), so each name in use is
  // stepped over about once per lap instead of once per call.
  auto in_use = [&](GLuint name) {
    return store.objects.count(name) != 0 || store.reserved.count(name) != 0;
  };
  auto after = [](GLuint name) { return name == std::numeric_limits<GLuint>::max() ? 1u : name + 1; };
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = store.next_name;
    while (in_use(name)) {
      name = after(name);
      if (name == store.next_name) {  // a full lap: every name is in use
        for (GLsizei k = 0; k < i; ++k) store.reserved.erase(textures[k]);
        return c.set_error(GL_OUT_OF_MEMORY);
      }
    }
    store.reserved.insert(name);
    textures[i] = name;
    store.next_name = after(name);
  }
}

void glDeleteTextures(Context& c, GLsizei n, const GLuint* textures) {
  if (n < 0) return c.set_error(GL_INVALID_VALUE);
  if (n == 0 || !textures) return;
  bool unbound = false;
  {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    TextureStore& store = c.list_store->textures;
    for (GLsizei i = 0; i < n; ++i) {
      const GLuint name = textures[i];
      if (name == 0) continue;  // silently ignored
      // A deleted texture that is bound reverts the binding to 0 (section 3.8.12).
      if (c.bound_texture && c.bound_texture->name == name) {
        c.bound_texture.reset();
        unbound = true;
      }
      store.objects.erase(name);
      store.reserved.erase(name);
    }
    store.generation.fetch_add(1, std::memory_order_relaxed);
  }
  if (unbound) c.state_changed();
}

void glBindTexture(Context& c, GLenum target, GLuint texture) {
  SL_RECORD(Op::kBindTexture, W(target), W(texture));
  bind_texture(c, target, texture);
}

GLboolean glIsTexture(Context& c, GLuint texture) {
  if (texture == 0) return GL_FALSE;
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  auto it = c.list_store->textures.objects.find(texture);
  return it != c.list_store->textures.objects.end() && it->second->bound ? GL_TRUE : GL_FALSE;
}

void glTexImage2D(Context& c, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  // The pixels are unpacked once, with the unpack state current now, for the list
  // being compiled and for executing (GL 2.1 section 5.4).
  std::shared_ptr<const std::vector<Vec4>> rgba;
  if (pixels && width > 0 && height > 0 &&
      check_tex_image(target, level, internalformat, width, height, border, format, type) == GL_NO_ERROR)
    rgba = std::make_shared<const std::vector<Vec4>>(unpack(c, width, height, format, type, pixels));
  if (c.recording()) {
    const std::uint32_t image = record_image(c, rgba);
    record(c, Op::kTexImage2D,
           {W(target), W(static_cast<std::uint32_t>(level)), W(static_cast<std::uint32_t>(internalformat)),
            W(static_cast<std::uint32_t>(width)), W(static_cast<std::uint32_t>(height)),
            W(static_cast<std::uint32_t>(border)), W(format), W(type), W(image)});
    if (!c.executing()) return;
  }
  tex_image_2d(c, target, level, internalformat, width, height, border, format, type,
               rgba ? rgba->data() : nullptr);
}

void glTexSubImage2D(Context& c, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                     GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  std::shared_ptr<const std::vector<Vec4>> rgba;
  if (pixels && width > 0 && height > 0 &&
      check_tex_sub_image_args(target, level, width, height, format, type) == GL_NO_ERROR &&
      std::size_t(width) * std::size_t(height) <= kMaxTextureTexels)
    rgba = std::make_shared<const std::vector<Vec4>>(unpack(c, width, height, format, type, pixels));
  if (c.recording()) {
    const std::uint32_t image = record_image(c, rgba);
    record(c, Op::kTexSubImage2D,
           {W(target), W(static_cast<std::uint32_t>(level)), W(static_cast<std::uint32_t>(xoffset)),
            W(static_cast<std::uint32_t>(yoffset)), W(static_cast<std::uint32_t>(width)),
            W(static_cast<std::uint32_t>(height)), W(format), W(type), W(image)});
    if (!c.executing()) return;
  }
  tex_sub_image_2d(c, target, level, xoffset, yoffset, width, height, format, type,
                   rgba ? rgba->data() : nullptr);
}

namespace {
void tex_parameter_call(Context& c, GLenum target, GLenum pname, const float* v, bool vector) {
  const float four[4] = {v[0], vector ? v[1] : 0.0f, vector ? v[2] : 0.0f, vector ? v[3] : 0.0f};
  SL_RECORD(Op::kTexParameter, W(target), W(pname), W(vector ? 1u : 0u), W(four[0]), W(four[1]), W(four[2]),
            W(four[3]));
  tex_parameter(c, target, pname, four, vector);
}
void tex_env_call(Context& c, GLenum target, GLenum pname, const float* v, bool vector) {
  const float four[4] = {v[0], vector ? v[1] : 0.0f, vector ? v[2] : 0.0f, vector ? v[3] : 0.0f};
  SL_RECORD(Op::kTexEnv, W(target), W(pname), W(vector ? 1u : 0u), W(four[0]), W(four[1]), W(four[2]),
            W(four[3]));
  tex_env(c, target, pname, four, vector);
}
// Integer vectors: colours convert as GL 2.1 table 2.9 says, anything else as is.
void int_params(GLenum pname, GLenum color_pname, const GLint* params, float* v) {
  const int n = pname == color_pname ? 4 : 1;
  for (int i = 0; i < n; ++i)
    v[i] = pname == color_pname ? normalized(params[i]) : static_cast<float>(params[i]);
}
}  // namespace

void glTexParameteri(Context& c, GLenum target, GLenum pname, GLint param) {
  const float v[1] = {static_cast<float>(param)};
  tex_parameter_call(c, target, pname, v, false);
}
void glTexParameterf(Context& c, GLenum target, GLenum pname, GLfloat param) {
  const float v[1] = {param};
  tex_parameter_call(c, target, pname, v, false);
}
void glTexParameteriv(Context& c, GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  float v[4] = {0, 0, 0, 0};
  int_params(pname, GL_TEXTURE_BORDER_COLOR, params, v);
  tex_parameter_call(c, target, pname, v, true);
}
void glTexParameterfv(Context& c, GLenum target, GLenum pname, const GLfloat* params) {
  if (!params) return;
  float v[4] = {params[0], 0, 0, 0};
  if (pname == GL_TEXTURE_BORDER_COLOR) std::copy(params, params + 4, v);
  tex_parameter_call(c, target, pname, v, true);
}

void glGetTexParameteriv(Context& c, GLenum target, GLenum pname, GLint* params) {
  float v[4];
  int count = 0;
  bool color = false;
  if (!tex_parameter_values(c, target, pname, v, count, color)) return c.set_error(GL_INVALID_ENUM);
  if (!params) return;
  for (int i = 0; i < count; ++i)
    params[i] = color ? color_to_int(v[i]) : static_cast<GLint>(std::lround(v[i]));
}
void glGetTexParameterfv(Context& c, GLenum target, GLenum pname, GLfloat* params) {
  float v[4];
  int count = 0;
  bool color = false;
  if (!tex_parameter_values(c, target, pname, v, count, color)) return c.set_error(GL_INVALID_ENUM);
  if (params) std::copy(v, v + count, params);
}

void glGetTexLevelParameteriv(Context& c, GLenum target, GLint level, GLenum pname, GLint* params) {
  GLint v = 0;
  if (tex_level_parameter_value(c, target, level, pname, v) && params) *params = v;
}
void glGetTexLevelParameterfv(Context& c, GLenum target, GLint level, GLenum pname, GLfloat* params) {
  GLint v = 0;
  if (tex_level_parameter_value(c, target, level, pname, v) && params) *params = static_cast<GLfloat>(v);
}

void glTexEnvi(Context& c, GLenum target, GLenum pname, GLint param) {
  const float v[1] = {static_cast<float>(param)};
  tex_env_call(c, target, pname, v, false);
}
void glTexEnvf(Context& c, GLenum target, GLenum pname, GLfloat param) {
  const float v[1] = {param};
  tex_env_call(c, target, pname, v, false);
}
void glTexEnviv(Context& c, GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  float v[4] = {0, 0, 0, 0};
  int_params(pname, GL_TEXTURE_ENV_COLOR, params, v);
  tex_env_call(c, target, pname, v, true);
}
void glTexEnvfv(Context& c, GLenum target, GLenum pname, const GLfloat* params) {
  if (!params) return;
  float v[4] = {params[0], 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR) std::copy(params, params + 4, v);
  tex_env_call(c, target, pname, v, true);
}

void glGetTexEnviv(Context& c, GLenum target, GLenum pname, GLint* params) {
  float v[4];
  int count = 0;
  if (!tex_env_values(c, target, pname, v, count)) return c.set_error(GL_INVALID_ENUM);
  if (!params) return;
  for (int i = 0; i < count; ++i)
    params[i] = pname == GL_TEXTURE_ENV_COLOR ? color_to_int(v[i]) : static_cast<GLint>(std::lround(v[i]));
}
void glGetTexEnvfv(Context& c, GLenum target, GLenum pname, GLfloat* params) {
  float v[4];
  int count = 0;
  if (!tex_env_values(c, target, pname, v, count)) return c.set_error(GL_INVALID_ENUM);
  if (params) std::copy(v, v + count, params);
}

}  // namespace api
}  // namespace softlight::gl
