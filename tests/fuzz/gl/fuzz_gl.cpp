// Random GL programs against one OSMesa context: the input is a byte-coded program for
// a small interpreter over the GL, GLU and OSMesa entry points. The first bytes choose
// the buffer (format, type, depth bits, size); each following opcode byte picks an
// entry point and the bytes after it its arguments. Arguments are drawn from tables of
// meaningful and hostile values (every enum of <GL/gl.h>, NaN, infinities, FLT_MAX,
// huge and negative sizes) or taken raw, so both the validation and the drawing paths
// are reached.
//
// Pointers handed to the GL always point at buffers large enough for anything the
// interpreter can ask for: vertex arrays have at most 256 elements of at most 64 bytes
// apart (glArrayElement asks for elements 0..255, or a negative index, which the GL
// must ignore), glReadPixels at most 64x64 pixels with pack parameters below 128, and
// glTexImage2D and glTexSubImage2D read at most 64x64 pixels (larger sizes only when
// the GL must refuse them, or with no pixels) with unpack parameters below 128. So an
// out-of-bounds access found here is softlight's, not the program's.
//
// Texture images the program asks for without pixels are bounded too (kMaxNullTexels
// each, kMaxProgramTexels over the program), so that one input cannot legitimately
// fill the fuzzer's memory cap; requests the GL refuses by size are always made.
//
// So are list calls compiled into lists: a program compiles at most
// kMaxCompiledListCalls (one) list name into its lists, by glCallList or glCallLists,
// so every list it calls runs at most 64 lists (a list calling itself, to
// GL_MAX_LIST_NESTING). With two, a list calling itself twice asks for 2^64 runs,
// which the GL stops at its replay cap of 256 MiB of lists per call; that is bounded
// but can take the fuzzing build half a minute per call when the lists draw, so one
// input could legitimately exceed the timeout. Calls the GL refuses (a negative count,
// an unknown type) and calls outside list compilation are always made.
//
// After the program: glFinish, then the colour buffer must hold no NaN (float buffers)
// and the bytes past the bound image (row length x height) must be untouched.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <tuple>
#include <vector>

namespace {

constexpr GLenum kEnums[] = {
#include "gl_enums.inc"
};

constexpr float kFloats[] = {0.0f,
                             -0.0f,
                             1.0f,
                             -1.0f,
                             0.5f,
                             2.0f,
                             45.0f,
                             90.0f,
                             128.0f,
                             180.0f,
                             200.0f,
                             1e-3f,
                             1e-30f,
                             1e-45f,
                             30000.0f,
                             -30000.0f,
                             1e6f,
                             1e30f,
                             -1e30f,
                             FLT_MAX,
                             -FLT_MAX,
                             std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity(),
                             std::numeric_limits<float>::quiet_NaN(),
                             16384.0f,
                             16385.0f};

constexpr GLint kInts[] = {0,     1,     -1,    2,     3,      4,       7,        8,        16,
                           24,    32,    64,    65,    127,    128,     255,      256,      4096,
                           16384, 16385, 32767, 65535, 1 << 20, 1 << 30, INT32_MAX, INT32_MIN, -2};

constexpr GLenum kFormats[] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR};

// Texture arguments: mostly values the GL accepts, and some it must refuse.
constexpr GLint kInternalFormats[] = {1,
                                      2,
                                      3,
                                      4,
                                      GL_ALPHA,
                                      GL_LUMINANCE,
                                      GL_LUMINANCE_ALPHA,
                                      GL_INTENSITY,
                                      GL_RGB,
                                      GL_RGBA,
                                      GL_ALPHA8,
                                      GL_LUMINANCE8,
                                      GL_LUMINANCE4_ALPHA4,
                                      GL_INTENSITY16,
                                      GL_R3_G3_B2,
                                      GL_RGB5,
                                      GL_RGB8,
                                      GL_RGBA4,
                                      GL_RGB5_A1,
                                      GL_RGBA8,
                                      GL_RGB10_A2,
                                      GL_RGBA16,
                                      0,
                                      5,
                                      GL_BGRA,
                                      -1};
constexpr GLenum kPixelFormats[] = {GL_RED,  GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,   GL_LUMINANCE_ALPHA,
                                    GL_RGB,  GL_BGR,   GL_RGBA, GL_BGRA,  GL_COLOR_INDEX, GL_DEPTH_COMPONENT};
constexpr GLenum kPixelTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                  GL_UNSIGNED_INT,  GL_INT,  GL_FLOAT,          GL_BITMAP};
// Sides for calls with pixels: every accepted side is at most 64 (the pixel buffer's
// bound); the others must be refused before any pixel is read.
constexpr GLsizei kPixelSides[] = {0, 1, 2, 4, 8, 16, 32, 64};
constexpr GLsizei kRefusedSides[] = {3, 5, 63, 65, 100, -1, -64, 16385, 32768, INT32_MAX, INT32_MIN};
// Sides for calls without pixels, up to GL_MAX_TEXTURE_SIZE (8192) and beyond.
constexpr GLsizei kNullSides[] = {0, 1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 8192, 3, -1, 16384, 16385, INT32_MAX, INT32_MIN};
constexpr std::size_t kMaxNullTexels = std::size_t{1} << 16;
constexpr std::size_t kMaxProgramTexels = std::size_t{1} << 22;
constexpr int kMaxCompiledListCalls = 1;
constexpr GLenum kTexParameterNames[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER,   GL_TEXTURE_WRAP_S,
                                         GL_TEXTURE_WRAP_T,     GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY,
                                         GL_TEXTURE_RESIDENT};
constexpr GLenum kTexParameterValues[] = {GL_NEAREST,
                                          GL_LINEAR,
                                          GL_NEAREST_MIPMAP_NEAREST,
                                          GL_LINEAR_MIPMAP_NEAREST,
                                          GL_NEAREST_MIPMAP_LINEAR,
                                          GL_LINEAR_MIPMAP_LINEAR,
                                          GL_REPEAT,
                                          GL_CLAMP,
                                          GL_CLAMP_TO_EDGE,
                                          GL_MIRRORED_REPEAT,
                                          0,
                                          GL_TEXTURE_2D};
constexpr GLenum kTexLevelParameterNames[] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_INTERNAL_FORMAT,
                                              GL_TEXTURE_BORDER, GL_TEXTURE_RED_SIZE};
constexpr GLenum kTexEnvModes[] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, 0x0104 /* GL_ADD, GL 1.3 */};
constexpr GLenum kUnpackNames[] = {GL_UNPACK_SWAP_BYTES,  GL_UNPACK_LSB_FIRST,    GL_UNPACK_ROW_LENGTH,
                                   GL_UNPACK_SKIP_ROWS,   GL_UNPACK_SKIP_PIXELS,  GL_UNPACK_ALIGNMENT};
constexpr GLint kDepthBits[] = {0, 16, 24, 32};
constexpr int kMaxSide = 64;

const char* const kProcNames[] = {"glBegin", "glEnd", "glVertex3f", "gluSphere", "OSMesaMakeCurrent",
                                  "glTexImage2D", "", "glvertex3f", "OSMesaGetProcAddress"};

// Calls f with the arguments evaluated left to right: the elements of a braced list are
// sequenced, while a call's arguments are not (GCC evaluates them right to left, clang
// left to right), so `f(in.f(), in.f())` would read an input differently in the replay
// build than in the fuzzing build.
#define in_order(f, ...) std::apply(f, std::tuple{__VA_ARGS__})

// Byte source; exhausted input reads as zeros so every program terminates.
struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  std::uint8_t u8() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  std::uint16_t u16() {
    const std::uint8_t low = u8();
    return static_cast<std::uint16_t>(low | (u8() << 8));
  }
  std::uint32_t u32() {
    const std::uint16_t low = u16();
    return low | (static_cast<std::uint32_t>(u16()) << 16);
  }
  // Mostly a table entry; sometimes raw bits.
  GLenum e() {
    const std::uint8_t b = u8();
    if (b < 240) return kEnums[u16() % (sizeof kEnums / sizeof kEnums[0])];
    return b < 250 ? u16() : u32();
  }
  float f() {
    const std::uint8_t b = u8();
    if (b < 128) return kFloats[b % (sizeof kFloats / sizeof kFloats[0])];
    if (b < 224) return static_cast<float>(static_cast<std::int8_t>(u8())) / 16.0f;
    float v;
    const std::uint32_t bits = u32();
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  double d() { return f(); }
  GLint i() {
    const std::uint8_t b = u8();
    if (b < 128) return kInts[b % (sizeof kInts / sizeof kInts[0])];
    if (b < 240) return static_cast<std::int8_t>(u8());
    return static_cast<GLint>(u32());
  }
  // An entry of `table` for bytes below 240; above, the raw form `other` reads.
  template <typename T, std::size_t N, typename F>
  T pick(const T (&table)[N], F other) {
    const std::uint8_t b = u8();
    return b < 240 ? table[b % N] : static_cast<T>(other());
  }
  // A small count or size: 0..limit, or occasionally a negative one.
  GLint small(int limit) {
    const std::uint8_t b = u8();
    if (b >= 250) return -static_cast<GLint>(b - 249);
    return b % (limit + 1);
  }
};

struct Buffers {
  // Colour buffer: room for kMaxSide rows of kMaxSide RGBA float pixels, plus a guard
  // region checked after the program.
  static constexpr std::size_t kColorBytes = kMaxSide * kMaxSide * 16;
  static constexpr std::size_t kGuardBytes = 4096;
  alignas(16) std::uint8_t color[kColorBytes + kGuardBytes];
  // Client arrays: 256 elements, stride at most 64, element at most 4 doubles.
  alignas(16) std::uint8_t arrays[256 * 64 + 64];
  std::uint8_t idx8[256];
  std::uint16_t idx16[256];
  std::uint32_t idx32[256];
  std::uint8_t lists[16 * 4];
  // glReadPixels, and the source of glTexImage2D and glTexSubImage2D: at most
  // (127 + 64) rows of (127 + 64) pixels of 16 bytes, aligned to 8; the texture calls
  // start up to 15 bytes in.
  alignas(16) std::uint8_t pixels[(127 + 64) * ((127 + 64) * 16 + 8) + 64];
  GLuint textures[16];
  float fv[64];
  GLint iv[64];
  GLdouble dv[64];
  GLboolean bv[64];
  GLvoid* pv[8];
};

Buffers* buffers() {
  static Buffers* b = new Buffers;
  return b;
}

// Bytes of the colour buffer the GL may legitimately have written so far: the largest
// (row length or width) x height x bytes per pixel over every binding of the program.
std::size_t g_extent = 0;

// Texels the program's glTexImage2D calls have asked for so far.
std::size_t g_texels = 0;

// List names the program has compiled into lists so far.
int g_compiled_list_calls = 0;

void track_extent(GLenum type, GLenum format) {
  GLint w = 0, h = 0, row_length = 0;
  OSMesaGetIntegerv(OSMESA_WIDTH, &w);
  OSMesaGetIntegerv(OSMESA_HEIGHT, &h);
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &row_length);
  const int bpp = type == GL_FLOAT ? 16 : (format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4);
  const std::size_t extent = static_cast<std::size_t>(std::max(row_length, w)) * static_cast<std::size_t>(h) * bpp;
  g_extent = std::max(g_extent, extent);
}

void die(const char* what) {
  std::fprintf(stderr, "fuzz_gl: %s\n", what);
  std::abort();
}

// Reads up to 16 values into b->fv / iv / dv for the vector forms.
void fill_vectors(Bytes& in, Buffers* b) {
  for (int k = 0; k < 16; ++k) {
    b->fv[k] = in.f();
    b->dv[k] = b->fv[k];
    b->iv[k] = in.i();
  }
}

// A texture name: one glGenTextures returned, a small literal one (0 included), or
// any value.
GLuint texture_name(Bytes& in, const Buffers* b) {
  const std::uint8_t k = in.u8();
  if (k < 128) return b->textures[k % 16];
  if (k < 240) return k % 32;
  return static_cast<GLuint>(in.i());
}

GLenum texture_target(Bytes& in) { return in.u8() < 240 ? GL_TEXTURE_2D : in.e(); }
GLint texture_level(Bytes& in) {
  const std::uint8_t k = in.u8();
  return k < 240 ? k % 16 : in.i();  // 0..14 are accepted
}
// A side for a call with pixels: accepted ones are at most 64.
GLsizei pixel_side(Bytes& in) {
  const std::uint8_t k = in.u8();
  if (k < 160) return kPixelSides[k % (sizeof kPixelSides / sizeof kPixelSides[0])];
  return kRefusedSides[k % (sizeof kRefusedSides / sizeof kRefusedSides[0])];
}
// A glTexSubImage2D side: any up to 64, or one refused.
GLsizei sub_side(Bytes& in) {
  const std::uint8_t k = in.u8();
  if (k < 200) return k % 65;
  return k < 230 ? -(k % 4) - 1 : kRefusedSides[6 + k % 5];
}
GLint texture_offset(Bytes& in) {
  const std::uint8_t k = in.u8();
  return k < 240 ? static_cast<GLint>(k % 72) - 4 : in.i();
}
const void* pixel_source(Bytes& in, Buffers* b) {
  const std::uint8_t k = in.u8();
  return k == 255 ? nullptr : b->pixels + k % 16;
}
// Whether a glTexImage2D without pixels may go ahead: sizes the GL must refuse always
// do; accepted ones only within the per-call and per-program texel bounds.
bool null_image_allowed(GLsizei w, GLsizei h) {
  auto accepted = [](GLsizei s) { return s >= 0 && s <= 16384 && (s & (s - 1)) == 0; };
  if (!accepted(w) || !accepted(h)) return true;
  const std::size_t texels = std::size_t(w) * std::size_t(h);
  if (texels > (std::size_t{1} << 24)) return true;  // refused: GL_OUT_OF_MEMORY
  if (texels > kMaxNullTexels || g_texels + texels > kMaxProgramTexels) return false;
  g_texels += texels;
  return true;
}

// Whether a glCallList or glCallLists of `names` list names may go ahead: always
// outside list compilation, and while compiling within kMaxCompiledListCalls.
// Between glBegin and glEnd the GL_LIST_INDEX query fails (leaving an error the
// program never reads: the interpreter discards them) and the call counts as compiled.
bool list_calls_allowed(GLsizei names) {
  if (names <= 0) return true;
  GLint compiling = -1;
  glGetIntegerv(GL_LIST_INDEX, &compiling);
  if (compiling == 0) return true;
  if (g_compiled_list_calls + names > kMaxCompiledListCalls) return false;
  g_compiled_list_calls += names;
  return true;
}

// glTexParameter and glTexEnv values: mostly meaningful ones, or any int or float.
GLint texture_int(Bytes& in) {
  const std::uint8_t k = in.u8();
  if (k < 160) return static_cast<GLint>(kTexParameterValues[k % (sizeof kTexParameterValues / sizeof kTexParameterValues[0])]);
  if (k < 200) return static_cast<GLint>(kTexEnvModes[k % (sizeof kTexEnvModes / sizeof kTexEnvModes[0])]);
  return in.i();
}

// The parameter vectors of glTexParameter*v / glTexEnv*v: hostile values, or (half the
// time) a meaningful first value, as an integer and as a float.
void texture_parameter_vectors(Bytes& in, Buffers* b) {
  fill_vectors(in, b);
  if (in.u8() & 1) {
    b->iv[0] = texture_int(in);
    b->fv[0] = static_cast<float>(b->iv[0]);
  }
}
float texture_float(Bytes& in) { return in.u8() < 200 ? static_cast<float>(texture_int(in)) : in.f(); }

// With SOFTLIGHT_FUZZ_VERBOSE set, each opcode is printed with the error it left (the
// glGetError call clears it, so programs behave differently: for reading seeds only).
const bool g_verbose = std::getenv("SOFTLIGHT_FUZZ_VERBOSE") != nullptr;

void run_program(Bytes& in, GLUquadric* quad, GLenum type, GLenum format, int width_cap, int height_cap) {
  Buffers* b = buffers();
  int ops = 0;
  std::uint8_t op = 0;
  while (!in.empty() && ++ops < 4096) {
    if (g_verbose && ops > 1) std::fprintf(stderr, "op %u: error 0x%x\n", op % 120u, glGetError());
    op = in.u8();
    switch (op % 120) {
      case 0: glEnable(in.e()); break;
      case 1: glDisable(in.e()); break;
      case 2: (void)glIsEnabled(in.e()); break;
      case 3: (void)glGetError(); break;
      case 4: glGetBooleanv(in.e(), b->bv); break;
      case 5: glGetIntegerv(in.e(), b->iv); break;
      case 6: glGetFloatv(in.e(), b->fv); break;
      case 7: glGetDoublev(in.e(), b->dv); break;
      case 8: {
        const GLenum light = in.e(), pname = in.e();
        glGetLightfv(light, pname, b->fv);
        glGetLightiv(light, pname, b->iv);
        break;
      }
      case 9: {
        const GLenum face = in.e(), pname = in.e();
        glGetMaterialfv(face, pname, b->fv);
        glGetMaterialiv(face, pname, b->iv);
        break;
      }
      case 10: glGetPointerv(in.e(), b->pv); break;
      case 11: {
        const GLubyte* s = glGetString(in.e());
        if (s != nullptr && std::strlen(reinterpret_cast<const char*>(s)) > 1u << 16) die("runaway string");
        break;
      }
      case 12: in_order(glHint, in.e(), in.e()); break;
      case 13: in_order(glLightf, in.e(), in.e(), in.f()); break;
      case 14: in_order(glLighti, in.e(), in.e(), in.i()); break;
      case 15: {
        const GLenum light = in.e(), pname = in.e();
        fill_vectors(in, b);
        glLightfv(light, pname, b->fv);
        glLightiv(light, pname, b->iv);
        break;
      }
      case 16: in_order(glLightModelf, in.e(), in.f()); break;
      case 17: {
        const GLenum pname = in.e();
        fill_vectors(in, b);
        glLightModelfv(pname, b->fv);
        glLightModeliv(pname, b->iv);
        break;
      }
      case 18: in_order(glMaterialf, in.e(), in.e(), in.f()); break;
      case 19: {
        const GLenum face = in.e(), pname = in.e();
        fill_vectors(in, b);
        glMaterialfv(face, pname, b->fv);
        glMaterialiv(face, pname, b->iv);
        break;
      }
      case 20: in_order(glColorMaterial, in.e(), in.e()); break;
      case 21: glShadeModel(in.e()); break;
      case 22: glBegin(in.u8() % 12); break;
      case 23: glBegin(in.e()); break;
      case 24: glEnd(); break;
      case 25:
      case 26:
      case 27: in_order(glVertex3f, in.f(), in.f(), in.f()); break;
      case 28: in_order(glVertex2f, in.f(), in.f()); break;
      case 29: in_order(glVertex4f, in.f(), in.f(), in.f(), in.f()); break;
      case 30: in_order(glVertex3i, in.i(), in.i(), in.i()); break;
      case 31: in_order(glVertex2s, static_cast<GLshort>(in.u16()), static_cast<GLshort>(in.u16())); break;
      case 32: {
        fill_vectors(in, b);
        glVertex4dv(b->dv);
        break;
      }
      case 33: in_order(glNormal3f, in.f(), in.f(), in.f()); break;
      case 34: in_order(glNormal3b, static_cast<GLbyte>(in.u8()), static_cast<GLbyte>(in.u8()), static_cast<GLbyte>(in.u8())); break;
      case 35: in_order(glColor3f, in.f(), in.f(), in.f()); break;
      case 36: in_order(glColor4ub, in.u8(), in.u8(), in.u8(), in.u8()); break;
      case 37: in_order(glColor4f, in.f(), in.f(), in.f(), in.f()); break;
      case 38: in_order(glColor3ui, in.u32(), in.u32(), in.u32()); break;
      case 39: in_order(glTexCoord2f, in.f(), in.f()); break;
      case 40: in_order(glTexCoord4d, in.d(), in.d(), in.d(), in.d()); break;
      case 41: glEnableClientState(in.u8() & 1 ? in.e() : GL_VERTEX_ARRAY + (in.u8() % 8)); break;
      case 42: glDisableClientState(in.u8() & 1 ? in.e() : GL_VERTEX_ARRAY + (in.u8() % 8)); break;
      case 43: {
        // Array contents: a run of input bytes at an offset.
        const std::size_t at = in.u16() % sizeof b->arrays;
        const std::size_t len = std::min<std::size_t>(in.u8(), sizeof b->arrays - at);
        for (std::size_t k = 0; k < len; ++k) b->arrays[at + k] = in.u8();
        break;
      }
      case 44: in_order(glVertexPointer, in.small(5), in.e(), in.small(64), b->arrays + in.u8() % 64); break;
      case 45: in_order(glNormalPointer, in.e(), in.small(64), b->arrays + in.u8() % 64); break;
      case 46: in_order(glColorPointer, in.small(5), in.e(), in.small(64), b->arrays + in.u8() % 64); break;
      case 47: in_order(glTexCoordPointer, in.small(5), in.e(), in.small(64), b->arrays + in.u8() % 64); break;
      case 48: {
        const GLenum mode = in.u8() % 12;
        const GLint first_byte = in.u8() % 128;
        const GLint first = first_byte - (in.u8() == 255 ? 129 : 0);
        const GLsizei count = in.small(128);
        glDrawArrays(mode, first, count);
        break;
      }
      case 49: {
        const GLenum mode = in.u8() % 12;
        const GLsizei count = in.small(255);
        const std::uint8_t which = in.u8();
        for (int k = 0; k < 8; ++k) {
          const std::uint8_t v = in.u8();
          const int at = in.u8();
          b->idx8[at] = v;
          b->idx16[at] = v;
          b->idx32[at] = v;
        }
        switch (which % 4) {
          case 0: glDrawElements(mode, count, GL_UNSIGNED_BYTE, b->idx8); break;
          case 1: glDrawElements(mode, count, GL_UNSIGNED_SHORT, b->idx16); break;
          case 2: glDrawElements(mode, count, GL_UNSIGNED_INT, b->idx32); break;
          default: glDrawElements(mode, count, in.e(), b->idx32); break;
        }
        break;
      }
      // Elements 0..255 of the arrays, or a negative index (which the GL must ignore);
      // larger ones would be outside the program's arrays.
      case 50: glArrayElement(in.u8() & 0x80 ? -1 - static_cast<GLint>(in.u8()) : in.u8()); break;
      case 51: (void)glGenLists(in.small(8)); break;
      case 52: in_order(glNewList, in.u8() % 16, in.u8() & 1 ? GL_COMPILE : (in.u8() & 1 ? GL_COMPILE_AND_EXECUTE : in.e())); break;
      case 53: glEndList(); break;
      case 54: {
        const GLuint list = in.u8() % 20;
        if (list_calls_allowed(1)) glCallList(list);
        break;
      }
      case 55: {
        const GLsizei n = in.small(16);
        for (auto& x : b->lists) x = in.u8() % 20;
        static constexpr GLenum kTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                            GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};
        const std::uint8_t t = in.u8();
        const GLenum type = t < 200 ? kTypes[t % 10] : in.e();
        const bool known = std::find(std::begin(kTypes), std::end(kTypes), type) != std::end(kTypes);
        if (!known || list_calls_allowed(n)) glCallLists(n, type, b->lists);
        break;
      }
      case 56: in_order(glDeleteLists, in.u8() % 20, in.small(30)); break;
      case 57: (void)glIsList(in.u8() % 20); break;
      case 58: glListBase(in.u8() & 1 ? in.u8() % 20 : static_cast<GLuint>(in.i())); break;
      case 59: glMatrixMode(in.u8() & 1 ? GL_MODELVIEW + in.u8() % 3 : in.e()); break;
      case 60: glLoadIdentity(); break;
      case 61: {
        fill_vectors(in, b);
        glLoadMatrixf(b->fv);
        break;
      }
      case 62: {
        fill_vectors(in, b);
        glMultMatrixd(b->dv);
        break;
      }
      case 63: glPushMatrix(); break;
      case 64: glPopMatrix(); break;
      case 65: in_order(glTranslatef, in.f(), in.f(), in.f()); break;
      case 66: in_order(glRotatef, in.f(), in.f(), in.f(), in.f()); break;
      case 67: in_order(glScalef, in.f(), in.f(), in.f()); break;
      case 68: in_order(glFrustum, in.d(), in.d(), in.d(), in.d(), in.d(), in.d()); break;
      case 69: in_order(glOrtho, in.d(), in.d(), in.d(), in.d(), in.d(), in.d()); break;
      case 70: in_order(glViewport, in.i(), in.i(), in.i(), in.i()); break;
      case 71: in_order(glDepthRange, in.d(), in.d()); break;
      case 72: in_order(glClearColor, in.f(), in.f(), in.f(), in.f()); break;
      case 73: glClearDepth(in.d()); break;
      case 74: glClear(in.u8() & 1 ? (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) : in.u32()); break;
      case 75: glDepthFunc(in.u8() & 1 ? GL_NEVER + in.u8() % 8 : in.e()); break;
      case 76: glDepthMask(in.u8() & 1); break;
      case 77: glCullFace(in.e()); break;
      case 78: glFrontFace(in.e()); break;
      case 79: in_order(glPolygonMode, in.e(), in.u8() & 1 ? GL_POINT + in.u8() % 3 : in.e()); break;
      case 80: in_order(glScissor, in.i(), in.i(), in.i(), in.i()); break;
      case 81: glPointSize(in.f()); break;
      case 82: glLineWidth(in.f()); break;
      case 83: {
        const GLint x = in.i(), y = in.i();
        const GLsizei w = in.small(kMaxSide), h = in.small(kMaxSide);
        const GLenum format = in.e(), t = in.u8() & 1 ? GL_FLOAT : GL_UNSIGNED_BYTE;
        glReadPixels(x, y, w, h, format, t, b->pixels);
        break;
      }
      case 84: {
        // Pack and unpack parameters stay below 128 (see the buffer sizes above).
        const GLenum pname = in.e();
        const GLint value = static_cast<std::int8_t>(in.u8());
        if (in.u8() & 1)
          glPixelStorei(pname, value);
        else
          glPixelStoref(pname, static_cast<GLfloat>(value) + 0.25f);
        break;
      }
      case 85: glFlush(); break;
      case 86: glFinish(); break;
      case 87: in_order(gluPerspective, in.d(), in.d(), in.d(), in.d()); break;
      case 88: in_order(gluLookAt, in.d(), in.d(), in.d(), in.d(), in.d(), in.d(), in.d(), in.d(), in.d()); break;
      case 89: in_order(gluOrtho2D, in.d(), in.d(), in.d(), in.d()); break;
      case 90: {
        fill_vectors(in, b);
        GLdouble proj[16], wx, wy, wz;
        for (int k = 0; k < 16; ++k) proj[k] = in.d();
        const GLint view[4] = {in.i(), in.i(), in.i(), in.i()};
        if (in.u8() & 1)
          (void)in_order(gluProject, in.d(), in.d(), in.d(), b->dv, proj, view, &wx, &wy, &wz);
        else
          (void)in_order(gluUnProject, in.d(), in.d(), in.d(), b->dv, proj, view, &wx, &wy, &wz);
        break;
      }
      case 91: {
        const GLubyte* s = in.u8() & 1 ? gluErrorString(in.e()) : gluGetString(in.e());
        if (s != nullptr) (void)std::strlen(reinterpret_cast<const char*>(s));
        break;
      }
      case 92: {
        switch (in.u8() % 5) {
          case 0: gluQuadricNormals(quad, in.e()); break;
          case 1: gluQuadricOrientation(quad, in.e()); break;
          case 2: gluQuadricDrawStyle(quad, in.e()); break;
          case 3: gluQuadricTexture(quad, in.u8() & 1); break;
          default: gluQuadricCallback(quad, in.e(), nullptr); break;
        }
        break;
      }
      case 93: {
        // Slices and stacks below 48 keep one input's vertex count modest.
        switch (in.u8() % 4) {
          case 0: in_order(gluSphere, quad, in.d(), in.small(48), in.small(48)); break;
          case 1: in_order(gluCylinder, quad, in.d(), in.d(), in.d(), in.small(48), in.small(48)); break;
          case 2: in_order(gluDisk, quad, in.d(), in.d(), in.small(48), in.small(48)); break;
          default: in_order(gluPartialDisk, quad, in.d(), in.d(), in.small(48), in.small(48), in.d(), in.d()); break;
        }
        break;
      }
      case 94: {
        switch (in.u8() % 5) {
          case 0:
            in_order(OSMesaPixelStore, in.u8() & 1 ? OSMESA_Y_UP : OSMESA_ROW_LENGTH, in.small(kMaxSide));
            track_extent(type, format);
            break;
          case 1: {
            GLint value = 0;
            OSMesaGetIntegerv(static_cast<GLint>(in.u8() & 1 ? 0x20 + in.u8() % 6 : in.e()), &value);
            break;
          }
          case 2: {
            GLint w = 0, h = 0, bytes = 0;
            void* depth = nullptr;
            (void)OSMesaGetDepthBuffer(OSMesaGetCurrentContext(), &w, &h, &bytes, &depth);
            break;
          }
          case 3: {
            GLint w = 0, h = 0, format = 0;
            void* color = nullptr;
            (void)OSMesaGetColorBuffer(OSMesaGetCurrentContext(), &w, &h, &format, &color);
            break;
          }
          default: OSMesaColorClamp(in.u8() & 1); break;
        }
        break;
      }
      case 95: {
        switch (in.u8() % 3) {
          case 0: {
            // Rebind the same context to a different size within the buffer.
            // Sizes the buffer cannot hold but the GL would accept are skipped: writing
            // there would be the program's bug. Invalid ones (<= 0, > 16384) are kept.
            const GLsizei w = in.u8() & 0x80 ? in.i() : 1 + in.u8() % width_cap;
            const GLsizei h = in.u8() & 0x80 ? in.i() : 1 + in.u8() % height_cap;
            auto fits = [](GLsizei s) { return s <= kMaxSide || s > 16384; };
            if (fits(w) && fits(h)) (void)OSMesaMakeCurrent(OSMesaGetCurrentContext(), b->color, type, w, h);
            track_extent(type, format);
            break;
          }
          case 1: (void)OSMesaGetProcAddress(kProcNames[in.u8() % (sizeof kProcNames / sizeof kProcNames[0])]); break;
          default: glLineWidth(in.f()); break;
        }
        break;
      }
      // Textures.
      case 96: glGenTextures(in.small(16), b->textures); break;
      case 97: {
        const GLenum target = texture_target(in);
        glBindTexture(target, texture_name(in, b));
        break;
      }
      case 98: {
        const GLsizei n = in.small(16);
        glDeleteTextures(n, b->textures);
        break;
      }
      case 99: (void)glIsTexture(texture_name(in, b)); break;
      case 100: glEnable(GL_TEXTURE_2D); break;
      case 101: glDisable(GL_TEXTURE_2D); break;
      case 102: {
        const GLenum target = texture_target(in);
        const GLint level = texture_level(in);
        const GLint internal_format = in.pick(kInternalFormats, [&] { return in.i(); });
        const GLsizei w = pixel_side(in), h = pixel_side(in);
        const GLint border = in.u8() < 224 ? 0 : in.i();
        const GLenum format = in.pick(kPixelFormats, [&] { return in.e(); });
        const GLenum type = in.pick(kPixelTypes, [&] { return in.e(); });
        glTexImage2D(target, level, internal_format, w, h, border, format, type, pixel_source(in, b));
        break;
      }
      case 103: {
        const GLenum target = texture_target(in);
        const GLint level = texture_level(in);
        const GLint internal_format = in.pick(kInternalFormats, [&] { return in.i(); });
        const GLsizei w = in.pick(kNullSides, [&] { return in.i(); });
        const GLsizei h = in.pick(kNullSides, [&] { return in.i(); });
        const GLint border = in.u8() < 224 ? 0 : in.i();
        const GLenum format = in.pick(kPixelFormats, [&] { return in.e(); });
        const GLenum type = in.pick(kPixelTypes, [&] { return in.e(); });
        if (null_image_allowed(w, h)) glTexImage2D(target, level, internal_format, w, h, border, format, type, nullptr);
        break;
      }
      case 104: {
        const GLenum target = texture_target(in);
        const GLint level = texture_level(in);
        const GLint x = texture_offset(in), y = texture_offset(in);
        const GLsizei w = sub_side(in), h = sub_side(in);
        const GLenum format = in.pick(kPixelFormats, [&] { return in.e(); });
        const GLenum type = in.pick(kPixelTypes, [&] { return in.e(); });
        glTexSubImage2D(target, level, x, y, w, h, format, type, pixel_source(in, b));
        break;
      }
      case 105: {
        const GLenum target = texture_target(in);
        const GLenum pname = in.pick(kTexParameterNames, [&] { return in.e(); });
        if (in.u8() & 1)
          glTexParameteri(target, pname, texture_int(in));
        else
          glTexParameterf(target, pname, texture_float(in));
        break;
      }
      case 106: {
        const GLenum target = texture_target(in);
        const GLenum pname = in.pick(kTexParameterNames, [&] { return in.e(); });
        const bool as_float = in.u8() & 1;
        texture_parameter_vectors(in, b);
        if (as_float)
          glTexParameterfv(target, pname, b->fv);
        else
          glTexParameteriv(target, pname, b->iv);
        break;
      }
      case 107: {
        const GLenum target = in.u8() < 240 ? GL_TEXTURE_ENV : in.e();
        const GLenum pname = in.u8() & 1 ? GL_TEXTURE_ENV_MODE : (in.u8() & 1 ? GL_TEXTURE_ENV_COLOR : in.e());
        if (in.u8() & 1)
          glTexEnvi(target, pname, texture_int(in));
        else
          glTexEnvf(target, pname, texture_float(in));
        break;
      }
      case 108: {
        const GLenum target = in.u8() < 240 ? GL_TEXTURE_ENV : in.e();
        const GLenum pname = in.u8() & 1 ? GL_TEXTURE_ENV_COLOR : (in.u8() & 1 ? GL_TEXTURE_ENV_MODE : in.e());
        const bool as_float = in.u8() & 1;
        texture_parameter_vectors(in, b);
        if (as_float)
          glTexEnvfv(target, pname, b->fv);
        else
          glTexEnviv(target, pname, b->iv);
        break;
      }
      case 109: {
        const GLenum target = texture_target(in);
        const GLenum pname = in.pick(kTexParameterNames, [&] { return in.e(); });
        glGetTexParameteriv(target, pname, b->iv);
        glGetTexParameterfv(target, pname, b->fv);
        break;
      }
      case 110: {
        const GLenum target = texture_target(in);
        const GLint level = texture_level(in);
        const GLenum pname = in.pick(kTexLevelParameterNames, [&] { return in.e(); });
        glGetTexLevelParameteriv(target, level, pname, b->iv);
        glGetTexLevelParameterfv(target, level, pname, b->fv);
        break;
      }
      case 111: {
        const GLenum target = in.u8() < 240 ? GL_TEXTURE_ENV : in.e();
        const GLenum pname = in.u8() & 1 ? GL_TEXTURE_ENV_MODE : (in.u8() & 1 ? GL_TEXTURE_ENV_COLOR : in.e());
        glGetTexEnviv(target, pname, b->iv);
        glGetTexEnvfv(target, pname, b->fv);
        break;
      }
      case 112: {
        // Pixel contents: a run of input bytes at an offset.
        const std::size_t at = in.u16() % sizeof b->pixels;
        const std::size_t len = std::min<std::size_t>(in.u8(), sizeof b->pixels - at);
        for (std::size_t k = 0; k < len; ++k) b->pixels[at + k] = in.u8();
        break;
      }
      case 113: {
        // Unpack parameters, below 128 like case 84's.
        const GLenum pname = in.pick(kUnpackNames, [&] { return in.e(); });
        const std::uint8_t k = in.u8();
        glPixelStorei(pname, k < 64 ? k % 9 : k < 192 ? k - 64 : 191 - k);
        break;
      }
      case 114: {
        // A textured quad (or other primitive) of four vertices.
        glBegin(in.u8() % 10);
        for (int k = 0; k < 4; ++k) {
          in_order(glTexCoord2f, in.f(), in.f());
          in_order(glVertex2f, in.f(), in.f());
        }
        glEnd();
        break;
      }
      case 115: glTexCoord1f(in.f()); break;
      case 116: in_order(glTexCoord3f, in.f(), in.f(), in.f()); break;
      case 117: in_order(glTexCoord2s, static_cast<GLshort>(in.u16()), static_cast<GLshort>(in.u16())); break;
      case 118: {
        fill_vectors(in, b);
        glTexCoord4fv(b->fv);
        break;
      }
      default: (void)glIsEnabled(GL_TEXTURE_2D); break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  Buffers* b = buffers();
  const GLenum format = kFormats[in.u8() % 5];
  const GLenum type = (in.u8() & 1) && format == OSMESA_RGBA ? GL_FLOAT : GL_UNSIGNED_BYTE;
  const GLint depth_bits = kDepthBits[in.u8() % 4];
  const int width = 1 + in.u8() % kMaxSide, height = 1 + in.u8() % kMaxSide;
  const std::uint8_t canary = 0xA5;
  std::memset(b->color, canary, sizeof b->color);

  OSMesaContext ctx = OSMesaCreateContextExt(format, depth_bits, 0, 0, nullptr);
  if (ctx == nullptr) die("OSMesaCreateContextExt failed for a supported format");
  if (!OSMesaMakeCurrent(ctx, b->color, type, width, height)) die("OSMesaMakeCurrent failed");
  GLUquadric* quad = gluNewQuadric();
  g_extent = 0;
  g_texels = 0;
  g_compiled_list_calls = 0;
  std::memset(b->textures, 0, sizeof b->textures);
  track_extent(type, format);
  run_program(in, quad, type, format, width, height);
  // GL_OUT_OF_MEMORY is allowed (display lists beyond their cap); the context must
  // still render afterwards.
  (void)glGetError();
  glFinish();

  // What is bound now (the program may have rebound to another size).
  GLint w = 0, h = 0, row_length = 0, bound_format = 0;
  void* color = nullptr;
  if (OSMesaGetColorBuffer(ctx, &w, &h, &bound_format, &color)) {
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &row_length);
    const int bpp = type == GL_FLOAT ? 16 : (format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4);
    track_extent(type, format);
    const std::size_t used = g_extent;
    if (color != b->color) die("colour buffer is not the program's");
    if (used <= sizeof b->color) {
      for (std::size_t k = used; k < sizeof b->color; ++k)
        if (b->color[k] != canary) {
          std::fprintf(stderr, "fuzz_gl: byte %zu changed; bound %dx%d, row length %d, %d bytes per pixel\n", k, w, h,
                       row_length, bpp);
          die("write past the bound colour buffer");
        }
    }
    if (type == GL_FLOAT) {
      const float* px = reinterpret_cast<const float*>(b->color);
      for (std::size_t k = 0; k < std::min(used, Buffers::kColorBytes) / 4; ++k)
        if (std::isnan(px[k])) die("NaN in the float colour buffer");
    }
  }
  gluDeleteQuadric(quad);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return 0;
}
