// One-dimensional textures (GL 1.1 section 3.8: glTexImage1D, glTexSubImage1D, the
// GL_TEXTURE_1D target of the texture commands and queries) and the copy commands
// (section 3.8.2: glCopyTexImage1D/2D, glCopyTexSubImage1D/2D): values, errors with no
// state changed by a failing call, display lists, and rendered pixels.
#include <functional>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

using Rgba = std::array<int, 4>;
const Rgba kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255}, kWhite{255, 255, 255, 255},
    kBlack{0, 0, 0, 255};

// Four texels: red, green, blue, white.
const GLubyte kRow[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};

GLint level_param(GLenum target, GLint level, GLenum pname) { return tex_level_parameter_of(target, level, pname); }
GLint tex_param(GLenum target, GLenum pname) { return tex_parameter_of(target, pname); }

struct Texture1dFixture : ::testing::Test {
  GlContext gl{16, 16};
  void SetUp() override {
    gl.pixel_projection();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  }
  // kRow as a nearest-filtered 1D texture of a new object.
  GLuint row_texture() {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_1D, name);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRow);
    return name;
  }
  // The whole window with s from 0 to 1 left to right and t from t0 at the bottom to t1
  // at the top.
  void window_quad(float t0, float t1) {
    glBegin(GL_QUADS);
    glTexCoord2f(0, t0);
    glVertex2f(0, 0);
    glTexCoord2f(1, t0);
    glVertex2f(16, 0);
    glTexCoord2f(1, t1);
    glVertex2f(16, 16);
    glTexCoord2f(0, t1);
    glVertex2f(0, 16);
    glEnd();
  }
  // The texel columns of the window (one pixel each, on rows 1 and 14).
  void expect_columns(const Rgba (&want)[4], const char* what) {
    for (int row : {1, 14})
      for (int i = 0; i < 4; ++i) EXPECT_EQ(gl.rgba(4 * i + 2, row), want[i]) << what << " row " << row;
  }
};

TEST_F(Texture1dFixture, InitialStateAndBinding) {
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), 0);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_1D), GL_FALSE);
  EXPECT_EQ(tex_param(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  EXPECT_EQ(tex_param(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S), GL_REPEAT);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);
  const GLuint name = row_texture();
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), static_cast<GLint>(name));
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(glIsTexture(name), GL_TRUE);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 4);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT), 1);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_BORDER), 0);
  // The 1D and 2D bindings and parameters are separate.
  EXPECT_EQ(tex_param(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER), GL_NEAREST);
  EXPECT_EQ(tex_param(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  // A name first bound as 1D stays 1D (GL 2.1 section 3.8.12).
  glBindTexture(GL_TEXTURE_2D, name);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 0);
  // Deleting a bound 1D texture binds 0.
  glDeleteTextures(1, &name);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), 0);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// The texture is sampled by s alone: t, however far it runs, and t's wrap mode change
// nothing for a one-texel-high image.
TEST_F(Texture1dFixture, SamplesBySAloneForAnyTAndWrapT) {
  row_texture();
  glEnable(GL_TEXTURE_1D);
  for (GLenum wrap : {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT}) {
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, wrap);
    window_quad(-3.3f, 7.7f);
    expect_columns({kRed, kGreen, kBlue, kWhite}, "wrap t");
  }
  // Linear filtering between the same texels whatever t is: the middle of the first
  // two columns under GL_LINEAR is the same with t = 0.5 and t = 0.9.
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  window_quad(0.5f, 0.5f);
  const Rgba mid = gl.rgba(4, 8);
  window_quad(0.9f, 0.9f);
  EXPECT_EQ(gl.rgba(4, 8), mid);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// GL 1.1 section 3.8.10: with both enabled, the 2D texture is used; an incomplete 2D
// texture then disables texturing rather than falling back to the 1D one.
TEST_F(Texture1dFixture, TwoDimensionalWinsOverOneDimensional) {
  row_texture();
  glEnable(GL_TEXTURE_1D);
  GLuint name2d = 0;
  glGenTextures(1, &name2d);
  glBindTexture(GL_TEXTURE_2D, name2d);
  const GLubyte blue[4] = {0, 0, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 1, 1);
  // The default mipmap filter makes the 1x1 2D texture complete only at level 0: it is.
  window_quad(0, 1);
  expect_columns({kBlue, kBlue, kBlue, kBlue}, "2D complete");
  // A 2x2 level 0 without its 1x1 level is incomplete: texturing is off.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glColor3f(0, 0, 0);
  window_quad(0, 1);
  expect_columns({kBlack, kBlack, kBlack, kBlack}, "2D incomplete");
  glDisable(GL_TEXTURE_2D);
  window_quad(0, 1);
  expect_columns({kRed, kGreen, kBlue, kWhite}, "1D only");
  glDisable(GL_TEXTURE_1D);
  glColor3f(1, 1, 1);
  window_quad(0, 1);
  expect_columns({kWhite, kWhite, kWhite, kWhite}, "none");
}

// Enabling or disabling GL_TEXTURE_1D, and changing the 1D texture, between two draws
// of one frame changes the second draw only.
TEST_F(Texture1dFixture, ChangesBetweenDrawsOfOneFrameApplyToTheNextDraw) {
  row_texture();
  glColor3f(1, 1, 1);
  auto column_quad = [](float x0) {
    glBegin(GL_QUADS);
    glTexCoord1f(0);
    glVertex2f(x0, 0);
    glTexCoord1f(0);
    glVertex2f(x0 + 4, 0);
    glTexCoord1f(0);
    glVertex2f(x0 + 4, 16);
    glTexCoord1f(0);
    glVertex2f(x0, 16);
    glEnd();
  };
  column_quad(0);  // untextured: white
  glEnable(GL_TEXTURE_1D);
  column_quad(4);  // texel 0: red
  const GLubyte green[4] = {0, 255, 0, 255};
  glTexSubImage1D(GL_TEXTURE_1D, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, green);
  column_quad(8);  // texel 0 is now green
  glDisable(GL_TEXTURE_1D);
  column_quad(12);  // white again
  EXPECT_EQ(gl.rgba(2, 8), kWhite);
  EXPECT_EQ(gl.rgba(6, 8), kRed);
  EXPECT_EQ(gl.rgba(10, 8), kGreen);
  EXPECT_EQ(gl.rgba(14, 8), kWhite);
}

TEST_F(Texture1dFixture, SubImageAndMipmaps) {
  row_texture();
  glEnable(GL_TEXTURE_1D);
  const GLubyte two[8] = {0, 0, 0, 255, 255, 255, 0, 255};
  glTexSubImage1D(GL_TEXTURE_1D, 0, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, two);
  window_quad(0, 1);
  expect_columns({kRed, kBlack, Rgba{255, 255, 0, 255}, kWhite}, "sub image");
  // A mipmap filter needs levels 1 (2 wide) and 2 (1 wide), each 1 high.
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexImage1D(GL_TEXTURE_1D, 1, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRow);
  glTexImage1D(GL_TEXTURE_1D, 2, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRow + 8);
  // s from 0 to 4 over 4 pixels: 4 texels of level 0 per pixel, so level 2 (blue).
  glBegin(GL_QUADS);
  glTexCoord1f(0);
  glVertex2f(0, 0);
  glTexCoord1f(4);
  glVertex2f(4, 0);
  glTexCoord1f(4);
  glVertex2f(4, 16);
  glTexCoord1f(0);
  glVertex2f(0, 16);
  glEnd();
  EXPECT_EQ(gl.rgba(2, 8), kBlue);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(Texture1dFixture, DisplayListsCompileTheOneDimensionalCommands) {
  GLuint name = 0;
  glGenTextures(1, &name);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBindTexture(GL_TEXTURE_1D, name);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRow);
  const GLubyte black[4] = {0, 0, 0, 255};
  glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, black);
  glEndList();
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), 0);  // compiled, not executed
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);
  glCallList(list);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), static_cast<GLint>(name));
  glEnable(GL_TEXTURE_1D);
  window_quad(0, 1);
  expect_columns({kRed, kGreen, kBlue, kBlack}, "list");
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// Each call raises its error (GL 1.1 reference pages) and leaves the 1D texture as it
// was.
TEST_F(Texture1dFixture, ErrorsChangeNothing) {
  const GLuint name = row_texture();
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  const GLubyte px[64] = {};
  struct Case {
    const char* what;
    std::function<void()> call;
    GLenum error;
  };
  const Case cases[] = {
      {"glTexImage1D target 2D", [&] { glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexImage1D proxy 2D", [&] { glTexImage1D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexImage1D proxy width 3", [&] { glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glGetTexParameteriv proxy", [] { GLint v; glGetTexParameteriv(GL_PROXY_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, &v); }, GL_INVALID_ENUM},
      {"glCopyTexImage1D proxy", [] { glCopyTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 0); }, GL_INVALID_ENUM},
      {"glTexImage1D format", [&] { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_INTENSITY, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexImage1D type", [&] { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_BITMAP, px); }, GL_INVALID_ENUM},
      {"glTexImage1D level -1", [&] { glTexImage1D(GL_TEXTURE_1D, -1, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage1D level 14", [&] { glTexImage1D(GL_TEXTURE_1D, 14, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage1D internal 5", [&] { glTexImage1D(GL_TEXTURE_1D, 0, 5, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage1D width 3", [&] { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage1D width -1", [&] { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage1D width 16384", [&] { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); }, GL_INVALID_VALUE},
      {"glTexImage1D border 1", [&] { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexSubImage1D target", [&] { glTexSubImage1D(GL_TEXTURE_2D, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexSubImage1D format", [&] { glTexSubImage1D(GL_TEXTURE_1D, 0, 0, 1, GL_RGBA8, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexSubImage1D undefined level", [&] { glTexSubImage1D(GL_TEXTURE_1D, 1, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_OPERATION},
      {"glTexSubImage1D x < 0", [&] { glTexSubImage1D(GL_TEXTURE_1D, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexSubImage1D past width", [&] { glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexSubImage1D width < 0", [&] { glTexSubImage1D(GL_TEXTURE_1D, 0, 0, -1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexParameteri 1D min value", [] { glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_REPEAT); }, GL_INVALID_ENUM},
      {"glGetTexLevelParameteriv 1D level 14", [] { GLint v; glGetTexLevelParameteriv(GL_TEXTURE_1D, 14, GL_TEXTURE_WIDTH, &v); }, GL_INVALID_VALUE},
      {"glCopyTexImage1D target", [] { glCopyTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 0); }, GL_INVALID_ENUM},
      {"glCopyTexImage1D width 3", [] { glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 3, 0); }, GL_INVALID_VALUE},
      {"glCopyTexImage1D internal", [] { glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_BGRA, 0, 0, 4, 0); }, GL_INVALID_VALUE},
      {"glCopyTexImage1D border", [] { glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 1); }, GL_INVALID_VALUE},
      {"glCopyTexImage1D level", [] { glCopyTexImage1D(GL_TEXTURE_1D, -1, GL_RGBA, 0, 0, 4, 0); }, GL_INVALID_VALUE},
      {"glCopyTexSubImage1D target", [] { glCopyTexSubImage1D(GL_TEXTURE_2D, 0, 0, 0, 0, 1); }, GL_INVALID_ENUM},
      {"glCopyTexSubImage1D undefined level", [] { glCopyTexSubImage1D(GL_TEXTURE_1D, 1, 0, 0, 0, 1); }, GL_INVALID_OPERATION},
      {"glCopyTexSubImage1D past width", [] { glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 0, 0, 3); }, GL_INVALID_VALUE},
      {"glCopyTexSubImage1D x offset < 0", [] { glCopyTexSubImage1D(GL_TEXTURE_1D, 0, -1, 0, 0, 1); }, GL_INVALID_VALUE},
      {"glCopyTexImage2D target", [] { glCopyTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 4, 0); }, GL_INVALID_ENUM},
      {"glCopyTexSubImage2D target", [] { glCopyTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 0, 0, 1, 1); }, GL_INVALID_ENUM},
      {"glTexImage1D in glBegin", [&] { glBegin(GL_POINTS); glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); glEnd(); }, GL_INVALID_OPERATION},
      {"glCopyTexImage1D in glBegin", [] { glBegin(GL_POINTS); glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 0); glEnd(); }, GL_INVALID_OPERATION},
      {"glCopyTexSubImage2D in glBegin", [] { glBegin(GL_POINTS); glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1); glEnd(); }, GL_INVALID_OPERATION},
  };
  for (const Case& k : cases) {
    k.call();
    EXPECT_EQ(glGetError(), k.error) << k.what;
    EXPECT_EQ(glGetError(), GL_NO_ERROR) << k.what;
    EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), static_cast<GLint>(name)) << k.what;
    EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 4) << k.what;
    EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA) << k.what;
    EXPECT_EQ(level_param(GL_TEXTURE_1D, 1, GL_TEXTURE_WIDTH), 0) << k.what;
    EXPECT_EQ(tex_param(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER), GL_NEAREST) << k.what;
  }
  glEnable(GL_TEXTURE_1D);
  window_quad(0, 1);
  expect_columns({kRed, kGreen, kBlue, kWhite}, "after the errors");
}

// GL 1.1 section 3.8.1: a proxy request records only sizes and format, leaves the
// textures alone, sets all to 0 for an image too large (with no error), and is executed
// at once while a list is compiled.
TEST_F(Texture1dFixture, ProxyTextures) {
  const GLuint name = row_texture();
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 2, GL_RGB8, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_1D, 2, GL_TEXTURE_WIDTH), 64);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_1D, 2, GL_TEXTURE_HEIGHT), 1);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_1D, 2, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB8);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8192, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);  // 2^26 texels: too many
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), 0);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16384, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);  // past GL_MAX_TEXTURE_SIZE
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4096, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4096);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glEndList();
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 32);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 16);
  // The real textures are untouched.
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), static_cast<GLint>(name));
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 4);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 2, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// ---- glCopyTexImage / glCopyTexSubImage

struct CopyFixture : Texture1dFixture {
  // Quadrants drawn (and not yet flushed): bottom left red, bottom right green, top
  // left blue, top right white.
  void draw_quadrants() {
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_1D);
    const float colors[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    for (int q = 0; q < 4; ++q) {
      const float x = 8.0f * float(q % 2), y = 8.0f * float(q / 2);
      glColor3fv(colors[q]);
      glRectf_like(x, y, x + 8, y + 8);
    }
  }
  static void glRectf_like(float x0, float y0, float x1, float y1) {
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
  }
  // The bound 2D texture over the whole window, nearest, replacing the colour.
  void draw_texture_2d() {
    glClear(GL_COLOR_BUFFER_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    window_quad(0, 1);
    glDisable(GL_TEXTURE_2D);
  }
  std::array<Rgba, 4> quadrants() { return {gl.rgba(4, 4), gl.rgba(12, 4), gl.rgba(4, 12), gl.rgba(12, 12)}; }
};

// The copy reads what was drawn before it, although nothing flushed it.
TEST_F(CopyFixture, CopyTexImage2DReadsPendingDraws) {
  draw_quadrants();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 16, 16, 0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 16);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 16);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB);
  draw_texture_2d();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  // A window rectangle away from the origin: the top right quarter, magnified.
  draw_quadrants();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 8, 8, 0);
  draw_texture_2d();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kWhite, kWhite, kWhite, kWhite}));
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(CopyFixture, CopyTexImageTakesTheInternalFormatsComponents) {
  draw_quadrants();
  // Luminance is the red component (GL 1.1 table 3.15).
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 16, 16, 0);
  draw_texture_2d();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kWhite, kBlack, kBlack, kWhite}));
}

TEST_F(CopyFixture, CopyTexSubImage2DReplacesARectangle) {
  const GLubyte black[4 * 16 * 16] = {};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, black);
  draw_quadrants();
  // The window's top right quarter into the texture's bottom left quarter.
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 8, 8, 8);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  draw_texture_2d();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kWhite, Rgba{0, 0, 0, 0}, Rgba{0, 0, 0, 0}, Rgba{0, 0, 0, 0}}));
  // Errors: a level never specified, a rectangle outside it; nothing is copied.
  glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, 1, 1);
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 12, 0, 0, 0, 8, 8);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, -1, 0, 0, 8, 8);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, -1, 8);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  draw_texture_2d();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kWhite, Rgba{0, 0, 0, 0}, Rgba{0, 0, 0, 0}, Rgba{0, 0, 0, 0}}));
}

TEST_F(CopyFixture, CopyTexImage2DErrorsChangeNothing) {
  const GLubyte blue[4] = {0, 0, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
  draw_quadrants();
  const std::pair<std::function<void()>, GLenum> cases[] = {
      {[] { glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 3, 4, 0); }, GL_INVALID_VALUE},
      {[] { glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, -4, 0); }, GL_INVALID_VALUE},
      {[] { glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 1); }, GL_INVALID_VALUE},
      {[] { glCopyTexImage2D(GL_TEXTURE_2D, 14, GL_RGBA, 0, 0, 1, 1, 0); }, GL_INVALID_VALUE},
      {[] { glCopyTexImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 0); }, GL_INVALID_VALUE},
      {[] { glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0); }, GL_INVALID_ENUM},
  };
  for (const auto& [call, error] : cases) {
    call();
    EXPECT_EQ(glGetError(), error);
    EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 1);
  }
  draw_texture_2d();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kBlue, kBlue, kBlue, kBlue}));
}

TEST_F(CopyFixture, CopyTexImage1DAndSubImage1DReadARow) {
  draw_quadrants();
  // Row 4 from x = 4: red, red, red, red, green, green, green, green.
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 8, 0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 8);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT), 1);
  // Its last two texels from row 12 at x = 2: blue.
  glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 6, 2, 12, 2);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  glClear(GL_COLOR_BUFFER_BIT);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_1D);
  window_quad(0, 1);
  for (int i = 0; i < 8; ++i) {
    const Rgba want = i < 4 ? kRed : i < 6 ? kGreen : kBlue;
    EXPECT_EQ(gl.rgba(2 * i + 1, 8), want) << "texel " << i;
  }
}

// Compiled into a list, the copy reads the framebuffer when the list runs.
TEST_F(CopyFixture, DisplayListsCompileCopies) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 16, 16, 0);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 8, 8, 8);  // blue into the bottom left
  glEndList();
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  draw_quadrants();
  glCallList(list);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  draw_texture_2d();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kBlue, kGreen, kBlue, kWhite}));
}

// Pixels outside the window, whose values GL leaves undefined, read as zero; those
// inside are copied to their place.
TEST_F(CopyFixture, CopyingPastTheWindowKeepsPixelsInPlace) {
  draw_quadrants();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -8, -8, 32, 32, 0);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  glClear(GL_COLOR_BUFFER_BIT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  // Texels 8..23 of the 32 hold the window: s and t from 0.25 to 0.75.
  glBegin(GL_QUADS);
  glTexCoord2f(0.25f, 0.25f);
  glVertex2f(0, 0);
  glTexCoord2f(0.75f, 0.25f);
  glVertex2f(16, 0);
  glTexCoord2f(0.75f, 0.75f);
  glVertex2f(16, 16);
  glTexCoord2f(0.25f, 0.75f);
  glVertex2f(0, 16);
  glEnd();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
}

}  // namespace
}  // namespace softlight::test
