// GLU 1.3 utilities: gluErrorString, gluGetString, gluCheckExtension (section 2),
// gluPickMatrix (section 4.1), gluScaleImage and gluBuild1D/2DMipmaps (section 3).
// The error strings are also compared with Mesa's libGLU in a separate process
// (tests/mesa, glu_strings).
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

std::string str(const GLubyte* s) { return s ? reinterpret_cast<const char*>(s) : "(null)"; }
const GLubyte* u(const char* s) { return reinterpret_cast<const GLubyte*>(s); }

TEST(GluStrings, ErrorStrings) {
  EXPECT_EQ(str(gluErrorString(GL_NO_ERROR)), "no error");
  EXPECT_EQ(str(gluErrorString(GL_INVALID_ENUM)), "invalid enumerant");
  EXPECT_EQ(str(gluErrorString(GL_INVALID_VALUE)), "invalid value");
  EXPECT_EQ(str(gluErrorString(GL_INVALID_OPERATION)), "invalid operation");
  EXPECT_EQ(str(gluErrorString(GL_STACK_OVERFLOW)), "stack overflow");
  EXPECT_EQ(str(gluErrorString(GL_STACK_UNDERFLOW)), "stack underflow");
  EXPECT_EQ(str(gluErrorString(GL_OUT_OF_MEMORY)), "out of memory");
  EXPECT_EQ(str(gluErrorString(0x0506)), "invalid framebuffer operation");
  EXPECT_EQ(str(gluErrorString(0x8031)), "table too large");
  EXPECT_EQ(str(gluErrorString(GLU_INVALID_ENUM)), "invalid enumerant");
  EXPECT_EQ(str(gluErrorString(GLU_INVALID_VALUE)), "invalid value");
  EXPECT_EQ(str(gluErrorString(GLU_OUT_OF_MEMORY)), "out of memory");
  EXPECT_EQ(str(gluErrorString(GLU_INCOMPATIBLE_GL_VERSION)), "incompatible gl version");
  EXPECT_EQ(str(gluErrorString(GLU_INVALID_OPERATION)), "invalid operation");
  EXPECT_EQ(str(gluErrorString(100151)), "gluTessBeginPolygon() must precede a gluTessEndPolygon()");  // GLU_TESS_ERROR1
  EXPECT_EQ(str(gluErrorString(100156)), "need combine callback");                                     // GLU_TESS_ERROR6
  EXPECT_EQ(str(gluErrorString(100251)), "spline order un-supported");                                 // GLU_NURBS_ERROR1
  EXPECT_EQ(str(gluErrorString(100287)), "duplicate point on piecewise linear trimming curve");        // GLU_NURBS_ERROR37
  for (GLenum unknown : {1u, 0x0507u, 100150u, 100157u, 100250u, 100288u, 100905u})
    EXPECT_EQ(gluErrorString(unknown), nullptr) << unknown;
}

TEST(GluStrings, GetString) {
  EXPECT_EQ(str(gluGetString(GLU_VERSION)), "1.3");
  EXPECT_EQ(str(gluGetString(GLU_EXTENSIONS)), "");
  EXPECT_EQ(gluGetString(GL_VERSION), nullptr);
  EXPECT_EQ(gluGetString(0), nullptr);
}

// A name matches only a whole space-separated word of the list.
TEST(GluStrings, CheckExtension) {
  const GLubyte* list = u("GL_EXT_bgra GL_EXT_rescale_normal GL_WIN_phong_shading");
  EXPECT_EQ(gluCheckExtension(u("GL_EXT_bgra"), list), GL_TRUE);
  EXPECT_EQ(gluCheckExtension(u("GL_EXT_rescale_normal"), list), GL_TRUE);
  EXPECT_EQ(gluCheckExtension(u("GL_WIN_phong_shading"), list), GL_TRUE);
  EXPECT_EQ(gluCheckExtension(u("GL_EXT"), list), GL_FALSE);          // a prefix
  EXPECT_EQ(gluCheckExtension(u("EXT_bgra"), list), GL_FALSE);        // a suffix
  EXPECT_EQ(gluCheckExtension(u("GL_EXT_bgra_x"), list), GL_FALSE);   // longer
  EXPECT_EQ(gluCheckExtension(u("GL_EXT_bgra GL_EXT_rescale_normal"), list), GL_FALSE);
  EXPECT_EQ(gluCheckExtension(u(""), list), GL_FALSE);
  EXPECT_EQ(gluCheckExtension(u("a"), u("")), GL_FALSE);
  EXPECT_EQ(gluCheckExtension(u("a"), u("  a  ")), GL_TRUE);           // spaces around
  EXPECT_EQ(gluCheckExtension(nullptr, list), GL_FALSE);
  EXPECT_EQ(gluCheckExtension(u("a"), nullptr), GL_FALSE);
}

struct GluFixture : ::testing::Test {
  GlContext gl{16, 16};
  std::array<double, 16> projection() {
    std::array<double, 16> m{};
    glGetDoublev(GL_PROJECTION_MATRIX, m.data());
    return m;
  }
  static GLint level_param(GLenum target, GLint level, GLenum pname) {
    return tex_level_parameter_of(target, level, pname);
  }
};

// GLU 1.3 section 4.1: translate by ((vw - 2 (x - vx)) / dx, (vh - 2 (y - vy)) / dy, 0),
// then scale by (vw / dx, vh / dy, 1). With viewport (10, 20, 100, 50) and a 10 x 5
// region at (40, 40): translation (4, 2, 0), scale (10, 10, 1).
TEST_F(GluFixture, PickMatrix) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  GLint viewport[4] = {10, 20, 100, 50};
  gluPickMatrix(40, 40, 10, 5, viewport);
  const std::array<double, 16> want = {10, 0, 0, 0, 0, 10, 0, 0, 0, 0, 1, 0, 4, 2, 0, 1};
  EXPECT_EQ(projection(), want);
  // The region's centre maps to the centre of clip space, its corners to the corners.
  const double corner_x = 10 * ((35 - 10) / 50.0 - 1) + 4, corner_y = 10 * ((37.5 - 20) / 25.0 - 1) + 2;
  EXPECT_NEAR(corner_x, -1, 1e-12);
  EXPECT_NEAR(corner_y, -1, 1e-12);
  // It multiplies the current matrix.
  glLoadIdentity();
  glScaled(2, 2, 2);
  gluPickMatrix(40, 40, 10, 5, viewport);
  EXPECT_EQ(projection()[0], 20);
  EXPECT_EQ(projection()[12], 8);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// A region of no positive size changes nothing and raises no error.
TEST_F(GluFixture, PickMatrixWithNonPositiveSizesChangesNothing) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glTranslated(1, 2, 3);
  const std::array<double, 16> before = projection();
  GLint viewport[4] = {0, 0, 16, 16};
  gluPickMatrix(8, 8, 0, 4, viewport);
  gluPickMatrix(8, 8, 4, -1, viewport);
  gluPickMatrix(8, 8, -4, -4, viewport);
  gluPickMatrix(8, 8, std::nan(""), 4, viewport);
  gluPickMatrix(8, 8, 4, 4, nullptr);
  EXPECT_EQ(projection(), before);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// Shrinking averages the boxes under each output pixel; magnifying interpolates between
// source pixel centres (the first and last output pixels lie past the outer centres and
// take the edge values); equal sizes copy.
TEST_F(GluFixture, ScaleImageFilters) {
  const GLubyte in[4] = {0, 100, 200, 255};
  GLubyte out[8] = {};
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 4, 1, GL_UNSIGNED_BYTE, in, 2, 1, GL_UNSIGNED_BYTE, out), 0);
  EXPECT_EQ(out[0], 50);
  EXPECT_EQ(out[1], 228);  // (200 + 255) / 2 = 227.5, rounded to nearest
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 4, 1, GL_UNSIGNED_BYTE, in, 1, 1, GL_UNSIGNED_BYTE, out), 0);
  EXPECT_EQ(out[0], 139);  // 555 / 4 = 138.75
  const GLubyte two[2] = {0, 100};
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 2, 1, GL_UNSIGNED_BYTE, two, 4, 1, GL_UNSIGNED_BYTE, out), 0);
  // Output centres at source x = 0.25, 0.75, 1.25, 1.75; source centres at 0.5, 1.5.
  EXPECT_EQ(std::vector<int>(out, out + 4), (std::vector<int>{0, 25, 75, 100}));
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 4, 1, GL_UNSIGNED_BYTE, in, 4, 1, GL_UNSIGNED_BYTE, out), 0);
  EXPECT_EQ(std::vector<int>(out, out + 4), (std::vector<int>{0, 100, 200, 255}));
  // Both dimensions: a 2x2 RGB image to 1x1 is the average of its four pixels.
  const GLubyte rgb[12] = {0, 0, 0, 40, 80, 120, 80, 160, 240, 120, 240, 0};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  ASSERT_EQ(gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, rgb, 1, 1, GL_UNSIGNED_BYTE, out), 0);
  EXPECT_EQ(std::vector<int>(out, out + 3), (std::vector<int>{60, 120, 90}));
}

// Types convert through the values they stand for (GL 2.1 table 2.9).
TEST_F(GluFixture, ScaleImageConvertsTypes) {
  const GLubyte in[2] = {255, 51};
  GLfloat f[2] = {};
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 2, 1, GL_UNSIGNED_BYTE, in, 2, 1, GL_FLOAT, f), 0);
  EXPECT_FLOAT_EQ(f[0], 1.0f);
  EXPECT_FLOAT_EQ(f[1], 0.2f);
  GLushort us[2] = {};
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 2, 1, GL_UNSIGNED_BYTE, in, 2, 1, GL_UNSIGNED_SHORT, us), 0);
  EXPECT_EQ(us[0], 65535);
  EXPECT_EQ(us[1], 13107);
  const GLfloat big[2] = {2.0f, -1.0f};
  GLubyte b[2] = {};
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 2, 1, GL_FLOAT, big, 2, 1, GL_UNSIGNED_BYTE, b), 0);
  EXPECT_EQ(b[0], 255);  // clamped to the type's range
  EXPECT_EQ(b[1], 0);
  // Signed bytes: 127 is 1, -128 is -1.
  const GLbyte sb[2] = {127, -128};
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 2, 1, GL_BYTE, sb, 2, 1, GL_FLOAT, f), 0);
  EXPECT_FLOAT_EQ(f[0], 1.0f);
  EXPECT_FLOAT_EQ(f[1], -1.0f);
}

// Input rows follow the unpack state, output rows the pack state; swapped bytes too.
TEST_F(GluFixture, ScaleImageUsesPixelStore) {
  // Rows of 3 bytes padded to 4, one row skipped, one pixel skipped.
  const GLubyte in[12] = {9, 9, 9, 0, 9, 10, 20, 0, 9, 30, 40, 0};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 3);
  GLubyte out[6];
  std::memset(out, 0xEE, sizeof out);
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 2, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out), 0);
  EXPECT_EQ(std::vector<int>(out, out + 6), (std::vector<int>{10, 20, 0xEE, 30, 40, 0xEE}));
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  const GLushort one = 0x1234;
  GLushort swapped = 0;
  ASSERT_EQ(gluScaleImage(GL_LUMINANCE, 1, 1, GL_UNSIGNED_SHORT, &one, 1, 1, GL_UNSIGNED_SHORT, &swapped), 0);
  EXPECT_EQ(swapped, 0x3412);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(GluFixture, ScaleImageErrors) {
  GLubyte in[16] = {}, out[16];
  std::memset(out, 0xEE, sizeof out);
  EXPECT_EQ(gluScaleImage(GL_RGBA, -1, 1, GL_UNSIGNED_BYTE, in, 1, 1, GL_UNSIGNED_BYTE, out), GLU_INVALID_VALUE);
  EXPECT_EQ(gluScaleImage(GL_RGBA, 1, 1, GL_UNSIGNED_BYTE, in, 1, -1, GL_UNSIGNED_BYTE, out), GLU_INVALID_VALUE);
  EXPECT_EQ(gluScaleImage(GL_INTENSITY, 1, 1, GL_UNSIGNED_BYTE, in, 1, 1, GL_UNSIGNED_BYTE, out), GLU_INVALID_ENUM);
  EXPECT_EQ(gluScaleImage(GL_RGBA, 1, 1, GL_DOUBLE, in, 1, 1, GL_UNSIGNED_BYTE, out), GLU_INVALID_ENUM);
  EXPECT_EQ(gluScaleImage(GL_RGBA, 1, 1, GL_UNSIGNED_BYTE, in, 1, 1, GL_BITMAP, out), GLU_INVALID_ENUM);
  // Nothing to scale: success, nothing written.
  EXPECT_EQ(gluScaleImage(GL_RGBA, 0, 1, GL_UNSIGNED_BYTE, in, 1, 1, GL_UNSIGNED_BYTE, out), 0);
  EXPECT_EQ(gluScaleImage(GL_RGBA, 1, 1, GL_UNSIGNED_BYTE, in, 1, 0, GL_UNSIGNED_BYTE, out), 0);
  for (GLubyte b : out) EXPECT_EQ(b, 0xEE);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);  // GLU errors are returned, not raised in GL
}

// A 3x5 image becomes 4x4 (the nearest powers of two), then 2x2 and 1x1, each level an
// average of the one before; the unpack state is restored after.
TEST_F(GluFixture, Build2DMipmapsScalesToPowersOfTwoAndHalves) {
  std::vector<GLubyte> image(3 * 5 * 3);
  for (std::size_t i = 0; i < image.size(); i += 3) image[i] = 200, image[i + 1] = 100, image[i + 2] = 50;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 3, 5, GL_RGB, GL_UNSIGNED_BYTE, image.data()), 0);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(get_int(GL_UNPACK_ALIGNMENT), 1);
  const int sizes[3][2] = {{4, 4}, {2, 2}, {1, 1}};
  for (int level = 0; level < 3; ++level) {
    EXPECT_EQ(level_param(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH), sizes[level][0]) << level;
    EXPECT_EQ(level_param(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT), sizes[level][1]) << level;
    EXPECT_EQ(level_param(GL_TEXTURE_2D, level, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB) << level;
  }
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH), 0);
  // The default minification filter is a mipmap one: the texture is complete and the
  // constant colour comes through every level.
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 16, 0, 16, -1, 1);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(0, 0);
  glTexCoord2f(8, 0);
  glVertex2f(16, 0);
  glTexCoord2f(8, 8);
  glVertex2f(16, 16);
  glTexCoord2f(0, 8);
  glVertex2f(0, 16);
  glEnd();
  EXPECT_EQ(gl.rgba(8, 8), (std::array<int, 4>{200, 100, 50, 255}));
}

// Nearest powers of two, halfway rounding up: 5 -> 4, 6 -> 8, 7 -> 8, 12 -> 16, 1 -> 1;
// never past GL_MAX_TEXTURE_SIZE.
TEST_F(GluFixture, Build1DMipmapsSizes) {
  const std::pair<int, int> cases[] = {{1, 1}, {2, 2}, {3, 4}, {5, 4}, {6, 8}, {7, 8}, {12, 16}, {13, 16}, {9000, 8192}, {12289, 8192}};
  for (const auto& [width, want] : cases) {
    std::vector<GLubyte> row(std::size_t(width), 77);
    ASSERT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_LUMINANCE, width, GL_LUMINANCE, GL_UNSIGNED_BYTE, row.data()), 0);
    EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), want) << width;
    int levels = 0;
    while (levels < 14 && level_param(GL_TEXTURE_1D, levels, GL_TEXTURE_WIDTH) > 0) ++levels;
    EXPECT_EQ(1 << (levels - 1), want) << width;  // down to 1 wide
    EXPECT_EQ(glGetError(), GL_NO_ERROR) << width;
  }
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// Each level halves the one before with a box filter (2 texels into 1 for 1D).
TEST_F(GluFixture, Build1DMipmapsHalvesLevels) {
  const GLubyte row[4] = {0, 100, 200, 255};
  ASSERT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_LUMINANCE, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, row), 0);
  // Level 2 alone, sampled: ((0 + 100) / 2 + (200 + 255) / 2) / 2 = (50 + 228) / 2 = 139.
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 16, 0, 16, -1, 1);
  glEnable(GL_TEXTURE_1D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord1f(0);
  glVertex2f(0, 0);
  glTexCoord1f(16);
  glVertex2f(16, 0);
  glTexCoord1f(16);
  glVertex2f(16, 16);
  glTexCoord1f(0);
  glVertex2f(0, 16);
  glEnd();
  EXPECT_EQ(gl.rgba(8, 8), (std::array<int, 4>{139, 139, 139, 255}));
}

TEST_F(GluFixture, BuildMipmapsErrors) {
  const GLubyte px[16] = {};
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 1, 1, GL_INTENSITY, GL_UNSIGNED_BYTE, px), GLU_INVALID_ENUM);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 1, 1, GL_RGBA, GL_BITMAP, px), GLU_INVALID_ENUM);
  EXPECT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 1, GL_RGBA, GL_DOUBLE, px), GLU_INVALID_ENUM);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);
  // What GLU does not check, GL does: a wrong target or internal format is a GL error.
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_1D, GL_RGBA, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px), 0);
  EXPECT_EQ(glGetError(), GL_INVALID_ENUM);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, 7, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px), 0);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
}

}  // namespace
}  // namespace softlight::test
