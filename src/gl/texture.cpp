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
#include "gl/pixel_formats.hpp"

namespace softlight::gl {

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

ClientImageLayout client_image_layout(const int store[6], GLsizei width, GLenum format, GLenum type) {
  ClientImageLayout l;
  const std::size_t n = static_cast<std::size_t>(format_components(format));
  l.component_bytes = static_cast<std::size_t>(type_bytes(type));
  l.group_bytes = n * l.component_bytes;
  l.swap = store[0] != 0 && l.component_bytes > 1;
  // A row holds ROW_LENGTH groups (or width) and starts at a multiple of the alignment.
  const std::size_t row_groups = store[2] > 0 ? std::size_t(store[2]) : std::size_t(width);
  const std::size_t align = static_cast<std::size_t>(store[5]);
  l.row_bytes = (row_groups * l.group_bytes + align - 1) / align * align;
  l.first_byte = std::size_t(store[3]) * l.row_bytes + std::size_t(store[4]) * l.group_bytes;
  return l;
}

namespace {
// The bytes of one component in native order.
template <class T>
T load(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}
template <class T>
void store_bytes(unsigned char* p, bool swap, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  std::memcpy(p, b, sizeof(T));
}
// The nearest value of integer type T to v (halfway rounds up), clamped to T's range.
// Values computed through normalized ones miss halfway by rounding error: within a
// relative 1e-12 counts as halfway.
template <class T>
T round_to(double v) {
  const double r = std::floor(v + 0.5 + std::fabs(v) * 1e-12);
  if (!(r >= double(std::numeric_limits<T>::min()))) return std::numeric_limits<T>::min();
  if (r >= double(std::numeric_limits<T>::max())) return std::numeric_limits<T>::max();
  return static_cast<T>(r);
}
}  // namespace

double read_raw_component(const unsigned char* p, GLenum type, bool swap) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return *p;
    case GL_BYTE: return static_cast<GLbyte>(*p);
    case GL_UNSIGNED_SHORT: return load<GLushort>(p, swap);
    case GL_SHORT: return load<GLshort>(p, swap);
    case GL_UNSIGNED_INT: return load<GLuint>(p, swap);
    case GL_INT: return load<GLint>(p, swap);
    case GL_FLOAT: return load<GLfloat>(p, swap);
    default: return 0.0;
  }
}

void write_raw_component(unsigned char* p, GLenum type, bool swap, double value) {
  switch (type) {
    case GL_UNSIGNED_BYTE: *p = round_to<GLubyte>(value); break;
    case GL_BYTE: *p = static_cast<unsigned char>(round_to<GLbyte>(value)); break;
    case GL_UNSIGNED_SHORT: store_bytes(p, swap, round_to<GLushort>(value)); break;
    case GL_SHORT: store_bytes(p, swap, round_to<GLshort>(value)); break;
    case GL_UNSIGNED_INT: store_bytes(p, swap, round_to<GLuint>(value)); break;
    case GL_INT: store_bytes(p, swap, round_to<GLint>(value)); break;
    case GL_FLOAT: store_bytes(p, swap, static_cast<GLfloat>(value)); break;
    default: break;
  }
}

namespace {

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
  const double v = read_raw_component(p, type, swap);
  switch (type) {
    case GL_UNSIGNED_BYTE: return normalized(static_cast<GLubyte>(v));
    case GL_BYTE: return normalized(static_cast<GLbyte>(v));
    case GL_UNSIGNED_SHORT: return normalized(static_cast<GLushort>(v));
    case GL_SHORT: return normalized(static_cast<GLshort>(v));
    case GL_UNSIGNED_INT: return normalized(static_cast<GLuint>(v));
    case GL_INT: return normalized(static_cast<GLint>(v));
    default: return static_cast<float>(v);
  }
}

// The one target glTexImage{1,2}D and the other commands of `dims` dimensions accept.
GLenum target_of(int dims) { return dims == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D; }
// The proxy target glTexImage{1,2}D also accepts.
GLenum proxy_target_of(int dims) { return dims == 1 ? GL_PROXY_TEXTURE_1D : GL_PROXY_TEXTURE_2D; }

// Validation shared by glTexImage1D/2D, glCopyTexImage1D/2D and their replay from a
// display list: the error the call raises, or GL_NO_ERROR. 1D calls pass height 1.
GLenum check_tex_image(int dims, GLenum target, GLint level, GLint internal_format, GLsizei width,
                       GLsizei height, GLint border, GLenum format, GLenum type) {
  TextureBaseFormat base;
  if (target != target_of(dims)) return GL_INVALID_ENUM;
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

GLenum check_tex_sub_image_args(int dims, GLenum target, GLint level, GLsizei width, GLsizei height,
                                GLenum format, GLenum type) {
  if (target != target_of(dims)) return GL_INVALID_ENUM;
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
  const ClientImageLayout layout = client_image_layout(c.unpack, width, format, type);
  const std::size_t s = layout.component_bytes;
  const unsigned char* base = static_cast<const unsigned char*>(pixels) + layout.first_byte;
  std::vector<Vec4> out(std::size_t(width) * std::size_t(height));
  for (GLsizei y = 0; y < height; ++y) {
    const unsigned char* row = base + std::size_t(y) * layout.row_bytes;
    for (GLsizei x = 0; x < width; ++x) {
      const unsigned char* g = row + std::size_t(x) * n * s;
      float v[4] = {0, 0, 0, 0};
      for (std::size_t k = 0; k < n; ++k) v[k] = read_component(g + k * s, type, layout.swap);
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

// GL 1.1 section 3.8.1: a proxy target's glTexImage checks the request as for the
// texture target and records only the sizes and format, or 0 for all of them when the
// image would not fit (larger than GL_MAX_TEXTURE_SIZE or the texel limit), which is
// not an error.
void proxy_tex_image(Context& c, int dims, GLint level, GLint internal_format, GLsizei width, GLsizei height,
                     GLint border, GLenum format, GLenum type) {
  const bool fits = width <= kMaxTextureSize && height <= kMaxTextureSize &&
                    std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0)) <= kMaxTextureTexels;
  if (GLenum e = check_tex_image(dims, target_of(dims), level, internal_format, fits ? width : 1,
                                 fits ? height : 1, border, format, type))
    return c.set_error(e);
  TextureLevelState& l = c.proxy_levels[dims - 1][static_cast<std::size_t>(level)];
  l = TextureLevelState{};
  l.internal_format = 0;
  if (!fits) return;
  l.image.width = width;
  l.image.height = height;
  l.internal_format = internal_format;
  base_format_of(internal_format, l.base);
}

// Whether the rectangle of a glTexSubImage or glCopyTexSubImage lies within the level.
bool inside_level(const TextureLevelState& l, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height) {
  return xoffset >= 0 && yoffset >= 0 && std::int64_t(xoffset) + width <= l.image.width &&
         std::int64_t(yoffset) + height <= l.image.height;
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
  TextureObject* t = enabled_texture();
  if (!t) return false;
  std::lock_guard<std::mutex> lock(list_store->mutex);
  return complete_texture(*t) != nullptr;
}

void Context::attach_textures(DrawState& s) {
  TextureObject* enabled = enabled_texture();
  if (!enabled) return;
  std::lock_guard<std::mutex> lock(list_store->mutex);
  TextureObject& t = *enabled;
  // An incomplete texture turns texturing off (section 3.8.10), even when the other
  // target's is complete: the enabled target of highest dimension decides.
  std::shared_ptr<const TextureSource> built = complete_texture(t);
  if (!built) return;
  // The draw shares the texture, so deleting or respecifying the object before the
  // frame is rendered leaves what it samples alone.
  s.textures.color.texture = std::move(built);
  s.textures.color.sampler.wrap_s = to_wrap(t.wrap_s);
  // A 1D texture is one row: clamping t to it reads that row for any t, which is
  // sampling by s alone (the same row for every wrap mode of a height-1 image).
  s.textures.color.sampler.wrap_t = texture_2d ? to_wrap(t.wrap_t) : TextureWrap::kClampToEdge;
  s.textures.color.sampler.min_filter = to_filter(t.min_filter);
  s.textures.color.sampler.mag_filter = to_filter(t.mag_filter);
  // GL_BLEND (constant-colour blending) is not in the engine: it draws as GL_MODULATE.
  s.textures.color_env = tex_env_mode == GL_REPLACE ? TexEnvMode::kReplace
                         : tex_env_mode == GL_DECAL ? TexEnvMode::kDecal
                                                    : TexEnvMode::kModulate;
}

void bind_texture(Context& c, GLenum target, GLuint name) {
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return c.set_error(GL_INVALID_ENUM);
  std::shared_ptr<TextureObject>& binding = target == GL_TEXTURE_1D ? c.bound_texture_1d : c.bound_texture;
  if (name == 0) {
    binding.reset();
  } else {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    TextureStore& store = c.list_store->textures;
    auto it = store.objects.find(name);
    if (it != store.objects.end() && it->second->target != 0 && it->second->target != target)
      return c.set_error(GL_INVALID_OPERATION);
    std::shared_ptr<TextureObject>& slot = store.objects[name];
    if (!slot) {
      slot = std::make_shared<TextureObject>();
      slot->name = name;
    }
    slot->bound = true;
    slot->target = target;
    store.reserved.erase(name);
    binding = slot;
  }
  c.state_changed();
}

void tex_image(Context& c, int dims, GLenum target, GLint level, GLint internal_format, GLsizei width,
               GLsizei height, GLint border, GLenum format, GLenum type, const Vec4* rgba) {
  if (target == proxy_target_of(dims)) return proxy_tex_image(c, dims, level, internal_format, width, height,
                                                                border, format, type);
  if (GLenum e = check_tex_image(dims, target, level, internal_format, width, height, border, format, type))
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
  TextureObject& t = *c.texture_object(target);
  t.levels[static_cast<std::size_t>(level)] = std::move(next);
  texture_changed(c, t, true);
}

void tex_sub_image(Context& c, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                   GLsizei width, GLsizei height, GLenum format, GLenum type, const Vec4* rgba) {
  if (GLenum e = check_tex_sub_image_args(dims, target, level, width, height, format, type))
    return c.set_error(e);
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  TextureObject& t = *c.texture_object(target);
  TextureLevelState& l = t.levels[static_cast<std::size_t>(level)];
  if (!l.specified()) return c.set_error(GL_INVALID_OPERATION);
  if (!inside_level(l, xoffset, yoffset, width, height)) return c.set_error(GL_INVALID_VALUE);
  if (!rgba || width == 0 || height == 0) return;
  for (GLsizei y = 0; y < height; ++y)
    for (GLsizei x = 0; x < width; ++x)
      l.image.texels[std::size_t(yoffset + y) * std::size_t(l.image.width) + std::size_t(xoffset + x)] =
          to_base_format(l.base, rgba[std::size_t(y) * std::size_t(width) + std::size_t(x)]);
  texture_changed(c, t, true);
}

void copy_tex_image(Context& c, int dims, GLenum target, GLint level, GLint internal_format, GLint x, GLint y,
                    GLsizei width, GLsizei height, GLint border) {
  // The framebuffer is read only for a call that succeeds; its pixels are RGBA, so
  // format and type are those of a valid read.
  if (GLenum e = check_tex_image(dims, target, level, internal_format, width, height, border, GL_RGBA, GL_FLOAT))
    return c.set_error(e);
  const std::vector<Vec4> rgba = read_framebuffer(c, x, y, width, height);
  tex_image(c, dims, target, level, internal_format, width, height, border, GL_RGBA, GL_FLOAT, rgba.data());
}

void copy_tex_sub_image(Context& c, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                        GLint y, GLsizei width, GLsizei height) {
  if (GLenum e = check_tex_sub_image_args(dims, target, level, width, height, GL_RGBA, GL_FLOAT))
    return c.set_error(e);
  {
    // The destination is checked before the framebuffer is read (and flushed).
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    const TextureLevelState& l = c.texture_object(target)->levels[static_cast<std::size_t>(level)];
    if (!l.specified()) return c.set_error(GL_INVALID_OPERATION);
    if (!inside_level(l, xoffset, yoffset, width, height)) return c.set_error(GL_INVALID_VALUE);
  }
  if (width == 0 || height == 0) return;
  const std::vector<Vec4> rgba = read_framebuffer(c, x, y, width, height);
  tex_sub_image(c, dims, target, level, xoffset, yoffset, width, height, GL_RGBA, GL_FLOAT, rgba.data());
}

void tex_parameter(Context& c, GLenum target, GLenum pname, const float* v, bool vector) {
  TextureObject* object = c.texture_object(target);
  if (!object) return c.set_error(GL_INVALID_ENUM);
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  TextureObject& t = *object;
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
  const TextureObject* object = c.texture_object(target);
  if (!object) return false;
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  const TextureObject& t = *object;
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
  const bool proxy = target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D;
  const TextureObject* object = c.texture_object(target);
  if (!object && !proxy) {
    c.set_error(GL_INVALID_ENUM);
    return false;
  }
  if (level < 0 || level > kMaxTextureLevel) {
    c.set_error(GL_INVALID_VALUE);
    return false;
  }
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  const TextureLevelState& l = proxy ? c.proxy_levels[target == GL_PROXY_TEXTURE_1D ? 0 : 1][std::size_t(level)]
                                     : object->levels[static_cast<std::size_t>(level)];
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
      for (std::shared_ptr<TextureObject>* binding : {&c.bound_texture, &c.bound_texture_1d})
        if (*binding && (*binding)->name == name) {
          binding->reset();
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

namespace {

// glTexImage1D/2D: the pixels are unpacked once, with the unpack state current now,
// for the list being compiled and for executing (GL 2.1 section 5.4).
void tex_image_call(Context& c, int dims, GLenum target, GLint level, GLint internalformat, GLsizei width,
                    GLsizei height, GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  std::shared_ptr<const std::vector<Vec4>> rgba;
  if (pixels && width > 0 && height > 0 &&
      check_tex_image(dims, target, level, internalformat, width, height, border, format, type) == GL_NO_ERROR)
    rgba = std::make_shared<const std::vector<Vec4>>(unpack(c, width, height, format, type, pixels));
  // A proxy request executes at once, even while a list is compiled (GL 1.1 section 5.4).
  if (c.recording() && target != proxy_target_of(dims)) {
    const std::uint32_t image = record_image(c, rgba);
    record(c, dims == 1 ? Op::kTexImage1D : Op::kTexImage2D,
           {W(target), W(static_cast<std::uint32_t>(level)), W(static_cast<std::uint32_t>(internalformat)),
            W(static_cast<std::uint32_t>(width)), W(static_cast<std::uint32_t>(height)),
            W(static_cast<std::uint32_t>(border)), W(format), W(type), W(image)});
    if (!c.executing()) return;
  }
  tex_image(c, dims, target, level, internalformat, width, height, border, format, type,
            rgba ? rgba->data() : nullptr);
}

void tex_sub_image_call(Context& c, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                        GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  std::shared_ptr<const std::vector<Vec4>> rgba;
  if (pixels && width > 0 && height > 0 &&
      check_tex_sub_image_args(dims, target, level, width, height, format, type) == GL_NO_ERROR &&
      std::size_t(width) * std::size_t(height) <= kMaxTextureTexels)
    rgba = std::make_shared<const std::vector<Vec4>>(unpack(c, width, height, format, type, pixels));
  if (c.recording()) {
    const std::uint32_t image = record_image(c, rgba);
    record(c, dims == 1 ? Op::kTexSubImage1D : Op::kTexSubImage2D,
           {W(target), W(static_cast<std::uint32_t>(level)), W(static_cast<std::uint32_t>(xoffset)),
            W(static_cast<std::uint32_t>(yoffset)), W(static_cast<std::uint32_t>(width)),
            W(static_cast<std::uint32_t>(height)), W(format), W(type), W(image)});
    if (!c.executing()) return;
  }
  tex_sub_image(c, dims, target, level, xoffset, yoffset, width, height, format, type,
                rgba ? rgba->data() : nullptr);
}

}  // namespace

void glTexImage1D(Context& c, GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                  GLenum format, GLenum type, const GLvoid* pixels) {
  tex_image_call(c, 1, target, level, internalformat, width, 1, border, format, type, pixels);
}
void glTexImage2D(Context& c, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  tex_image_call(c, 2, target, level, internalformat, width, height, border, format, type, pixels);
}
void glTexSubImage1D(Context& c, GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                     GLenum type, const GLvoid* pixels) {
  tex_sub_image_call(c, 1, target, level, xoffset, 0, width, 1, format, type, pixels);
}
void glTexSubImage2D(Context& c, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                     GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  tex_sub_image_call(c, 2, target, level, xoffset, yoffset, width, height, format, type, pixels);
}

void glCopyTexImage1D(Context& c, GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                      GLsizei width, GLint border) {
  SL_RECORD(Op::kCopyTexImage, W(1u), W(target), W(static_cast<std::uint32_t>(level)), W(internalformat),
            W(static_cast<std::uint32_t>(x)), W(static_cast<std::uint32_t>(y)),
            W(static_cast<std::uint32_t>(width)), W(1u), W(static_cast<std::uint32_t>(border)));
  copy_tex_image(c, 1, target, level, static_cast<GLint>(internalformat), x, y, width, 1, border);
}
void glCopyTexImage2D(Context& c, GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                      GLsizei width, GLsizei height, GLint border) {
  SL_RECORD(Op::kCopyTexImage, W(2u), W(target), W(static_cast<std::uint32_t>(level)), W(internalformat),
            W(static_cast<std::uint32_t>(x)), W(static_cast<std::uint32_t>(y)),
            W(static_cast<std::uint32_t>(width)), W(static_cast<std::uint32_t>(height)),
            W(static_cast<std::uint32_t>(border)));
  copy_tex_image(c, 2, target, level, static_cast<GLint>(internalformat), x, y, width, height, border);
}
void glCopyTexSubImage1D(Context& c, GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                         GLsizei width) {
  SL_RECORD(Op::kCopyTexSubImage, W(1u), W(target), W(static_cast<std::uint32_t>(level)),
            W(static_cast<std::uint32_t>(xoffset)), W(0u), W(static_cast<std::uint32_t>(x)),
            W(static_cast<std::uint32_t>(y)), W(static_cast<std::uint32_t>(width)), W(1u));
  copy_tex_sub_image(c, 1, target, level, xoffset, 0, x, y, width, 1);
}
void glCopyTexSubImage2D(Context& c, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                         GLint y, GLsizei width, GLsizei height) {
  SL_RECORD(Op::kCopyTexSubImage, W(2u), W(target), W(static_cast<std::uint32_t>(level)),
            W(static_cast<std::uint32_t>(xoffset)), W(static_cast<std::uint32_t>(yoffset)),
            W(static_cast<std::uint32_t>(x)), W(static_cast<std::uint32_t>(y)),
            W(static_cast<std::uint32_t>(width)), W(static_cast<std::uint32_t>(height)));
  copy_tex_sub_image(c, 2, target, level, xoffset, yoffset, x, y, width, height);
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
