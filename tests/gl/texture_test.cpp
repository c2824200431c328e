// Texturing through the GL front end (GL 2.1 section 3.8 as GL 1.1 has it): texture
// objects, the initial values of tables 6.20 to 6.23 and their queries, every error
// of the reference pages with no state changed by a failing call, the unpack state,
// internal formats, completeness, the texture environment and matrix, display lists
// and shared objects, checked on rendered pixels.
#include <algorithm>
#include <climits>
#include <cstring>
#include <functional>
#include <string>
#include <unordered_set>
#include <vector>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

using Rgba = std::array<int, 4>;

// GL_TEXTURE_3D (GL 1.2): a target GL 1.1 does not have.
constexpr GLenum kTexture3d = 0x806F;
GLint tex_param(GLenum pname) {
  GLint v = -999;
  glGetTexParameteriv(GL_TEXTURE_2D, pname, &v);
  return v;
}
GLint level_param(GLint level, GLenum pname) {
  GLint v = -999;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, level, pname, &v);
  return v;
}
GLint env_mode() {
  GLint v = -999;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
  return v;
}

// A 2x2 RGBA texture: bottom row red, green; top row blue, white.
const GLubyte kQuad[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};

struct TextureFixture : ::testing::Test {
  GlContext gl{16, 16};
  void SetUp() override {
    gl.pixel_projection();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  // A 2x2 nearest-filtered texture from `pixels`, bound to a new object.
  GLuint nearest_texture(const void* pixels, GLint internal = GL_RGBA, GLenum format = GL_RGBA) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, 2, 2, 0, format, GL_UNSIGNED_BYTE, pixels);
    return name;
  }
  // The whole window, texture coordinates 0..1 over it.
  static void window_quad(float s1 = 1, float t1 = 1) {
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glTexCoord2f(s1, 0);
    glVertex2f(16, 0);
    glTexCoord2f(0, t1);
    glVertex2f(0, 16);
    glTexCoord2f(s1, t1);
    glVertex2f(16, 16);
    glEnd();
  }
  // Texels (0, 0), (1, 0), (0, 1), (1, 1) as they show on the window quad.
  std::array<Rgba, 4> quadrants() { return {gl.rgba(4, 4), gl.rgba(12, 4), gl.rgba(4, 12), gl.rgba(12, 12)}; }
};

const Rgba kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255}, kWhite{255, 255, 255, 255};

TEST_F(TextureFixture, InitialState) {
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_1D), GL_FALSE);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), 0);
  EXPECT_EQ(get_int(GL_MAX_TEXTURE_SIZE), 8192);
  EXPECT_EQ(tex_param(GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  EXPECT_EQ(tex_param(GL_TEXTURE_MAG_FILTER), GL_LINEAR);
  EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_S), GL_REPEAT);
  EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_T), GL_REPEAT);
  EXPECT_EQ(tex_param(GL_TEXTURE_RESIDENT), GL_TRUE);
  GLfloat f[4] = {-1, -1, -1, -1};
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f);
  EXPECT_EQ(std::vector<float>(f, f + 4), std::vector<float>({0, 0, 0, 0}));
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, f);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_EQ(env_mode(), GL_MODULATE);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
  EXPECT_EQ(std::vector<float>(f, f + 4), std::vector<float>({0, 0, 0, 0}));
  EXPECT_EQ(level_param(0, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(level_param(0, GL_TEXTURE_HEIGHT), 0);
  EXPECT_EQ(level_param(0, GL_TEXTURE_INTERNAL_FORMAT), 1);
  EXPECT_EQ(level_param(0, GL_TEXTURE_BORDER), 0);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, EnableAndQueries) {
  glEnable(GL_TEXTURE_2D);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GL_TRUE);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_TEXTURE_2D, &b);
  EXPECT_EQ(b, GL_TRUE);
  glDisable(GL_TEXTURE_2D);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GL_FALSE);
  glEnable(GL_TEXTURE_1D);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_1D), GL_TRUE);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, ObjectNames) {
  GLuint names[3] = {0, 0, 0};
  glGenTextures(3, names);
  EXPECT_NE(names[0], 0u);
  EXPECT_NE(names[0], names[1]);
  EXPECT_NE(names[1], names[2]);
  // Generated names are textures only once bound (GL 2.1 section 3.8.12).
  EXPECT_EQ(glIsTexture(names[0]), GL_FALSE);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  EXPECT_EQ(glIsTexture(names[1]), GL_TRUE);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), static_cast<GLint>(names[1]));
  // Names not generated may be bound too.
  glBindTexture(GL_TEXTURE_2D, 1000);
  EXPECT_EQ(glIsTexture(1000), GL_TRUE);
  // Later glGenTextures skip every name in use.
  GLuint more[2] = {0, 0};
  glGenTextures(2, more);
  for (GLuint m : more)
    for (GLuint n : names) EXPECT_NE(m, n);
  EXPECT_EQ(glIsTexture(0), GL_FALSE);
  // Deleting the bound texture reverts the binding to 0; 0 and unknown names are ignored.
  const GLuint doomed[3] = {0, 1000, 123456};
  glDeleteTextures(3, doomed);
  EXPECT_EQ(glIsTexture(1000), GL_FALSE);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 0);
  glDeleteTextures(3, names);
  EXPECT_EQ(glIsTexture(names[1]), GL_FALSE);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  // Each object keeps its own parameters; binding selects them.
  glBindTexture(GL_TEXTURE_2D, 7);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glBindTexture(GL_TEXTURE_2D, 8);
  EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_S), GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 7);
  EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_S), GL_CLAMP);
  glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_S), GL_REPEAT);
}

TEST_F(TextureFixture, ParametersRoundTrip) {
  glBindTexture(GL_TEXTURE_2D, 3);
  const GLenum mins[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                         GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  for (GLenum m : mins) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, m);
    EXPECT_EQ(tex_param(GL_TEXTURE_MIN_FILTER), static_cast<GLint>(m));
  }
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  EXPECT_EQ(tex_param(GL_TEXTURE_MAG_FILTER), GL_NEAREST);
  const GLenum wraps[] = {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_REPEAT};
  for (GLenum w : wraps) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, w);
    EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_T), static_cast<GLint>(w));
  }
  const GLint iv = GL_CLAMP_TO_EDGE;
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &iv);
  EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_S), GL_CLAMP_TO_EDGE);
  GLfloat f = 0;
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &f);
  EXPECT_EQ(f, static_cast<float>(GL_CLAMP_TO_EDGE));
  // Border colour: clamped to [0, 1]; integer queries map [0, 1] linearly (section 6.1.2).
  const GLfloat border[4] = {0.25f, 2.0f, -1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  GLfloat got[4];
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, got);
  EXPECT_EQ(std::vector<float>(got, got + 4), std::vector<float>({0.25f, 1, 0, 1}));
  GLint gi[4];
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, gi);
  EXPECT_EQ(gi[1], INT_MAX);
  EXPECT_EQ(gi[2], 0);
  const GLint iborder[4] = {INT_MAX, 0, INT_MAX, 0};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, iborder);
  // Integers convert as GL 2.1 table 2.9 says: (2c + 1) / (2^32 - 1), so 0 is just above 0.
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, got);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], i % 2 == 0 ? 1.0f : 0.0f, 1e-6f) << i;
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 3.0f);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &f);
  EXPECT_EQ(f, 1.0f);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, EnvironmentRoundTrip) {
  for (GLenum m : {GL_REPLACE, GL_DECAL, GL_BLEND, GL_MODULATE}) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, m);
    EXPECT_EQ(env_mode(), static_cast<GLint>(m));
  }
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  GLfloat f[4];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, f);
  EXPECT_EQ(f[0], static_cast<float>(GL_DECAL));
  const GLint mode = GL_REPLACE;
  glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(env_mode(), GL_REPLACE);
  const GLfloat color[4] = {0.5f, 1.5f, -0.5f, 0.25f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
  EXPECT_EQ(std::vector<float>(f, f + 4), std::vector<float>({0.5f, 1, 0, 0.25f}));
  GLint i[4];
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, i);
  EXPECT_EQ(i[1], INT_MAX);
  EXPECT_EQ(i[2], 0);
  const GLint icolor[4] = {0, INT_MAX, 0, INT_MAX};
  glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, icolor);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(f[k], k % 2 == 1 ? 1.0f : 0.0f, 1e-6f) << k;
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, LevelParameters) {
  glBindTexture(GL_TEXTURE_2D, 5);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  glTexImage2D(GL_TEXTURE_2D, 2, GL_LUMINANCE, 2, 1, 0, GL_LUMINANCE, GL_FLOAT, nullptr);
  EXPECT_EQ(level_param(0, GL_TEXTURE_WIDTH), 8);
  EXPECT_EQ(level_param(0, GL_TEXTURE_HEIGHT), 4);
  EXPECT_EQ(level_param(0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB8);
  EXPECT_EQ(level_param(1, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(level_param(2, GL_TEXTURE_WIDTH), 2);
  EXPECT_EQ(level_param(2, GL_TEXTURE_INTERNAL_FORMAT), GL_LUMINANCE);
  GLfloat f = 0;
  glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &f);
  EXPECT_EQ(f, 4.0f);
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

// Each call raises its error and leaves the texture state as it was.
TEST_F(TextureFixture, ErrorsChangeNothing) {
  glBindTexture(GL_TEXTURE_2D, 9);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  ASSERT_EQ(glGetError(), GL_NO_ERROR);
  const GLubyte px[64] = {};
  const GLfloat fv[4] = {0, 0, 0, 0};
  GLint iv[4];
  GLfloat out[4];
  GLuint name = 0;
  struct Case {
    const char* what;
    std::function<void()> call;
    GLenum error;
  };
  const Case cases[] = {
      {"glTexImage2D target 1D", [&] { glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexImage2D proxy format", [&] { glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_INTENSITY, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexImage2D format", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_INTENSITY, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexImage2D format depth", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px); }, GL_INVALID_ENUM},
      {"glTexImage2D type", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_BITMAP, px); }, GL_INVALID_ENUM},
      {"glTexImage2D type double", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_DOUBLE, px); }, GL_INVALID_ENUM},
      {"glTexImage2D level -1", [&] { glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D level 14", [&] { glTexImage2D(GL_TEXTURE_2D, 14, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D internal 0", [&] { glTexImage2D(GL_TEXTURE_2D, 0, 0, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D internal 5", [&] { glTexImage2D(GL_TEXTURE_2D, 0, 5, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D internal BGRA", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_BGRA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D width 3", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D height 6", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D width -2", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D width 16384", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16384, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); }, GL_INVALID_VALUE},
      {"glTexImage2D border 1", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D border 2", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexImage2D too many texels", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8192, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); }, GL_OUT_OF_MEMORY},
      {"glTexSubImage2D target", [&] { glTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexSubImage2D format", [&] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA8, GL_UNSIGNED_BYTE, px); }, GL_INVALID_ENUM},
      {"glTexSubImage2D type", [&] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_RGBA, px); }, GL_INVALID_ENUM},
      {"glTexSubImage2D level -1", [&] { glTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexSubImage2D undefined level", [&] { glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_OPERATION},
      {"glTexSubImage2D x < 0", [&] { glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexSubImage2D past width", [&] { glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexSubImage2D past height", [&] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 1, 1, 4, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexSubImage2D width < 0", [&] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }, GL_INVALID_VALUE},
      {"glTexParameteri target", [] { glTexParameteri(kTexture3d, GL_TEXTURE_MIN_FILTER, GL_NEAREST); }, GL_INVALID_ENUM},
      {"glTexParameteri pname", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, 1); }, GL_INVALID_ENUM},
      {"glTexParameteri min value", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT); }, GL_INVALID_ENUM},
      {"glTexParameteri mag mipmap", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); }, GL_INVALID_ENUM},
      {"glTexParameteri wrap value", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_NEAREST); }, GL_INVALID_ENUM},
      {"glTexParameterf fractional enum", [] { glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT + 0.5f); }, GL_INVALID_ENUM},
      {"glTexParameterf border colour", [] { glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1); }, GL_INVALID_ENUM},
      {"glTexParameterfv target", [&] { glTexParameterfv(GL_TEXTURE_ENV, GL_TEXTURE_BORDER_COLOR, fv); }, GL_INVALID_ENUM},
      {"glGetTexParameteriv target", [&] { glGetTexParameteriv(kTexture3d, GL_TEXTURE_MIN_FILTER, iv); }, GL_INVALID_ENUM},
      {"glGetTexParameterfv pname", [&] { glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, out); }, GL_INVALID_ENUM},
      {"glGetTexLevelParameteriv target", [&] { glGetTexLevelParameteriv(GL_TEXTURE_ENV, 0, GL_TEXTURE_WIDTH, iv); }, GL_INVALID_ENUM},
      {"glGetTexLevelParameteriv level -1", [&] { glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, iv); }, GL_INVALID_VALUE},
      {"glGetTexLevelParameteriv level 14", [&] { glGetTexLevelParameteriv(GL_TEXTURE_2D, 14, GL_TEXTURE_WIDTH, iv); }, GL_INVALID_VALUE},
      {"glGetTexLevelParameterfv pname", [&] { glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, out); }, GL_INVALID_ENUM},
      {"glTexEnvi target", [] { glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE); }, GL_INVALID_ENUM},
      {"glTexEnvi pname", [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_REPLACE); }, GL_INVALID_ENUM},
      {"glTexEnvi mode", [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0x0104 /* GL_ADD, GL 1.3 */); }, GL_INVALID_ENUM},
      {"glTexEnvf colour", [] { glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5f); }, GL_INVALID_ENUM},
      {"glGetTexEnviv target", [&] { glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, iv); }, GL_INVALID_ENUM},
      {"glGetTexEnvfv pname", [&] { glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_WRAP_S, out); }, GL_INVALID_ENUM},
      {"glBindTexture 2D object to 1D", [] { glBindTexture(GL_TEXTURE_1D, 9); }, GL_INVALID_OPERATION},
      {"glBindTexture 3D", [] { glBindTexture(kTexture3d, 4); }, GL_INVALID_ENUM},
      {"glBindTexture target", [] { glBindTexture(GL_TEXTURE_ENV, 4); }, GL_INVALID_ENUM},
      {"glGenTextures n < 0", [&] { glGenTextures(-1, &name); }, GL_INVALID_VALUE},
      {"glDeleteTextures n < 0", [&] { glDeleteTextures(-1, &name); }, GL_INVALID_VALUE},
      {"glTexImage2D in glBegin", [&] { glBegin(GL_POINTS); glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); glEnd(); }, GL_INVALID_OPERATION},
      {"glTexSubImage2D in glBegin", [&] { glBegin(GL_POINTS); glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); glEnd(); }, GL_INVALID_OPERATION},
      {"glBindTexture in glBegin", [] { glBegin(GL_POINTS); glBindTexture(GL_TEXTURE_2D, 4); glEnd(); }, GL_INVALID_OPERATION},
      {"glTexParameteri in glBegin", [] { glBegin(GL_POINTS); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); glEnd(); }, GL_INVALID_OPERATION},
      {"glTexEnvi in glBegin", [] { glBegin(GL_POINTS); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); glEnd(); }, GL_INVALID_OPERATION},
      {"glGenTextures in glBegin", [&] { glBegin(GL_POINTS); glGenTextures(1, &name); glEnd(); }, GL_INVALID_OPERATION},
      {"glDeleteTextures in glBegin", [] { const GLuint n9 = 9; glBegin(GL_POINTS); glDeleteTextures(1, &n9); glEnd(); }, GL_INVALID_OPERATION},
      {"glIsTexture in glBegin", [] { glBegin(GL_POINTS); (void)glIsTexture(9); glEnd(); }, GL_INVALID_OPERATION},
      {"glGetTexParameteriv in glBegin", [&] { glBegin(GL_POINTS); glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv); glEnd(); }, GL_INVALID_OPERATION},
  };
  for (const Case& k : cases) {
    k.call();
    EXPECT_EQ(glGetError(), k.error) << k.what;
    EXPECT_EQ(glGetError(), GL_NO_ERROR) << k.what;
    EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 9) << k.what;
    EXPECT_EQ(glIsTexture(9), GL_TRUE) << k.what;
    EXPECT_EQ(level_param(0, GL_TEXTURE_WIDTH), 4) << k.what;
    EXPECT_EQ(level_param(0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA) << k.what;
    EXPECT_EQ(level_param(1, GL_TEXTURE_WIDTH), 0) << k.what;
    EXPECT_EQ(tex_param(GL_TEXTURE_MIN_FILTER), GL_LINEAR) << k.what;
    EXPECT_EQ(tex_param(GL_TEXTURE_MAG_FILTER), GL_LINEAR) << k.what;
    EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_S), GL_REPEAT) << k.what;
    EXPECT_EQ(tex_param(GL_TEXTURE_WRAP_T), GL_REPEAT) << k.what;
    EXPECT_EQ(env_mode(), GL_DECAL) << k.what;
  }
}

// ---- Rendering

TEST_F(TextureFixture, ReplaceNearestShowsEachTexel) {
  nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glColor3f(0.5f, 0.5f, 0.5f);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, ModulateMultipliesTheColour) {
  nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glColor4ub(255, 128, 255, 255);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, Rgba{0, 128, 0, 255}, kBlue, Rgba{255, 128, 255, 255}}));
}

TEST_F(TextureFixture, DisabledOrIncompleteDrawsUntextured) {
  nearest_texture(kQuad);
  glColor3f(0, 0, 1);
  window_quad();  // GL_TEXTURE_2D off
  EXPECT_EQ(gl.rgba(12, 12), kBlue);
  glEnable(GL_TEXTURE_2D);
  // The default minification filter needs mipmaps: level 0 alone is incomplete.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glColor3f(0, 1, 0);
  window_quad();
  EXPECT_EQ(gl.rgba(4, 4), kGreen);
  // Completing the chain (level 1 is 1x1) turns texturing on.
  const GLubyte one[4] = {255, 0, 0, 255};
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one);
  glColor3f(1, 1, 1);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 12), kWhite);  // magnified: level 0
  // A level of the wrong size, or another base format, makes it incomplete again.
  glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one);
  glColor3f(0, 0, 1);
  window_quad();
  EXPECT_EQ(gl.rgba(4, 4), kBlue);
  // The default texture (object 0) works like any other.
  glBindTexture(GL_TEXTURE_2D, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kQuad);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
}

TEST_F(TextureFixture, UnpackAlignmentRowLengthAndSkips) {
  // RGB rows of 2 pixels are 6 bytes, padded to 8 at the default alignment of 4.
  const GLubyte padded[16] = {255, 0, 0, 0, 255, 0, 9, 9, 0, 0, 255, 255, 255, 255, 9, 9};
  nearest_texture(padded, GL_RGB, GL_RGB);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  // Alignment 1: tight rows.
  const GLubyte tight[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, tight);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  // The 2x2 block at (1, 1) of a 3-pixel-wide RGBA image.
  std::vector<GLubyte> big(4 * 3 * 3, 7);
  auto put = [&](int x, int y, const GLubyte* rgba) { std::memcpy(&big[4 * (3 * y + x)], rgba, 4); };
  put(1, 1, kQuad);
  put(2, 1, kQuad + 4);
  put(1, 2, kQuad + 8);
  put(2, 2, kQuad + 12);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, big.data());
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, FormatsAndTypes) {
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  // BGRA bytes.
  const GLubyte bgra[16] = {0, 0, 255, 255, 0, 255, 0, 255, 255, 0, 0, 255, 255, 255, 255, 255};
  nearest_texture(bgra, GL_RGBA8, GL_BGRA);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  // Floats, clamped to [0, 1].
  const GLfloat f[16] = {2, -1, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
  glTexImage2D(GL_TEXTURE_2D, 0, 4, 2, 2, 0, GL_RGBA, GL_FLOAT, f);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  // Luminance from RGB takes the red component (GL 2.1 table 3.15); REPLACE keeps
  // the fragment's alpha.
  const GLubyte lum[4] = {0, 64, 128, 255};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
  glColor4f(1, 1, 1, 1);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 4), (Rgba{64, 64, 64, 255}));
  // Intensity with MODULATE scales every channel including alpha.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY8, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  window_quad();
  EXPECT_EQ(gl.rgba(4, 12), (Rgba{128, 128, 128, 128}));
  // Alpha textures leave the colour and scale alpha.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 2, 2, 0, GL_ALPHA, GL_UNSIGNED_BYTE, lum);
  glColor4f(0, 1, 0, 1);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 12), kGreen);
  EXPECT_EQ(gl.rgba(12, 4), (Rgba{0, 255, 0, 64}));
  // Luminance-alpha pairs.
  const GLubyte la[8] = {255, 0, 255, 64, 0, 255, 128, 128};
  glTexImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
  glColor4f(1, 1, 1, 1);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 12), (Rgba{128, 128, 128, 128}));
  // Unsigned shorts.
  const GLushort rgb16[12] = {65535, 0, 0, 0, 65535, 0, 0, 0, 65535, 65535, 65535, 65535};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT, rgb16);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, SubImageReplacesTexels) {
  nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 12), kWhite);
  const GLubyte red[4] = {255, 0, 0, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, red);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kRed}));
}

TEST_F(TextureFixture, DecalWithRgbaBlendsByTexelAlpha) {
  const GLubyte half[16] = {255, 0, 0, 0, 255, 0, 0, 255, 0, 0, 255, 128, 0, 0, 255, 128};
  nearest_texture(half);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glColor4f(0, 1, 0, 0.5f);
  window_quad();
  EXPECT_EQ(gl.rgba(4, 4), (Rgba{0, 255, 0, 128}));    // alpha 0: the fragment
  EXPECT_EQ(gl.rgba(12, 4), (Rgba{255, 0, 0, 128}));   // alpha 1: the texel, fragment alpha
  const Rgba mixed = gl.rgba(4, 12);                    // alpha 1/2: half and half
  EXPECT_NEAR(mixed[1], 127, 1);
  EXPECT_NEAR(mixed[2], 128, 1);
}

TEST_F(TextureFixture, TextureMatrixTransformsCoordinates) {
  nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_TEXTURE);
  glScalef(0.5f, 0.5f, 1);  // the quad now spans texel (0, 0) only
  glMatrixMode(GL_MODELVIEW);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kRed, kRed, kRed}));
  // The matrix is taken per draw: changing it between draws affects only later ones.
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0, 0);
  glMatrixMode(GL_MODELVIEW);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kGreen, kRed, kWhite, kBlue}));
}

TEST_F(TextureFixture, RepeatAndClamp) {
  nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  window_quad(2, 1);  // s in [0, 2]: the texture twice across
  EXPECT_EQ(gl.rgba(2, 4), kRed);
  EXPECT_EQ(gl.rgba(6, 4), kGreen);
  EXPECT_EQ(gl.rgba(10, 4), kRed);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  window_quad(2, 1);
  EXPECT_EQ(gl.rgba(10, 4), kGreen);
  EXPECT_EQ(gl.rgba(14, 4), kGreen);
}

TEST_F(TextureFixture, VertexArrayTexCoords) {
  nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const GLfloat pos[8] = {0, 0, 16, 0, 0, 16, 16, 16};
  const GLshort tc[8] = {0, 0, 1, 0, 0, 1, 1, 1};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glTexCoordPointer(2, GL_SHORT, 0, tc);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
}

TEST_F(TextureFixture, DeletingOrRespecifyingBeforeTheFlushKeepsWhatWasDrawn) {
  GLuint name = nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_TRIANGLES);  // lower-right half of the window
  glTexCoord2f(0, 0);
  glVertex2f(0, 0);
  glTexCoord2f(1, 0);
  glVertex2f(16, 0);
  glTexCoord2f(1, 1);
  glVertex2f(16, 16);
  glEnd();
  const GLubyte blue[16] = {0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
  glBegin(GL_TRIANGLES);  // upper-left half
  glTexCoord2f(0, 0);
  glVertex2f(0, 0);
  glTexCoord2f(1, 1);
  glVertex2f(16, 16);
  glTexCoord2f(0, 1);
  glVertex2f(0, 16);
  glEnd();
  glDeleteTextures(1, &name);
  EXPECT_EQ(gl.rgba(12, 2), kGreen);
  EXPECT_EQ(gl.rgba(2, 12), kBlue);
  // The binding reverted to the (empty) default texture: untextured now.
  glColor3f(1, 0, 0);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 12), kRed);
}

TEST_F(TextureFixture, DisplayListsCopyPixelsAtCompileTime) {
  std::vector<GLubyte> pixels(kQuad, kQuad + 16);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, 42);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glEndList();
  // Compiling executed nothing.
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(glIsTexture(42), GL_FALSE);
  EXPECT_EQ(env_mode(), GL_MODULATE);
  std::fill(pixels.begin(), pixels.end(), 0);
  glCallList(list);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 42);
  EXPECT_EQ(tex_param(GL_TEXTURE_MAG_FILTER), GL_NEAREST);
  EXPECT_EQ(env_mode(), GL_REPLACE);
  window_quad();
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
  // glTexSubImage2D is compiled too; glGenTextures and glDeleteTextures execute.
  const GLubyte red[4] = {255, 0, 0, 255};
  GLuint names[1] = {0};
  glNewList(list, GL_COMPILE);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, red);
  glGenTextures(1, names);
  glEndList();
  EXPECT_NE(names[0], 0u);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 12), kWhite);
  glCallList(list);
  window_quad();
  EXPECT_EQ(gl.rgba(12, 12), kRed);
  // Errors of compiled commands are raised when the list runs.
  glNewList(list, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glEndList();
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  glCallList(list);
  EXPECT_EQ(glGetError(), GL_INVALID_VALUE);
  EXPECT_EQ(level_param(0, GL_TEXTURE_WIDTH), 2);
}

TEST_F(TextureFixture, RetainedListGeometryTakesTheCurrentTexCoord) {
  nearest_texture(kQuad);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);  // no texture coordinates of its own
  glBegin(GL_TRIANGLE_STRIP);
  glVertex2f(0, 0);
  glVertex2f(16, 0);
  glVertex2f(0, 16);
  glVertex2f(16, 16);
  glEnd();
  glEndList();
  glNewList(list + 1, GL_COMPILE);  // with them
  window_quad();
  glEndList();
  glTexCoord2f(0.75f, 0.75f);
  glCallList(list);
  EXPECT_EQ(gl.rgba(4, 4), kWhite);
  glCallList(list + 1);
  EXPECT_EQ(quadrants(), (std::array<Rgba, 4>{kRed, kGreen, kBlue, kWhite}));
}

TEST_F(TextureFixture, ManySingleNameGenerationsGiveDistinctUnusedNames) {
  // One name per call, as programs that create textures one by one do: every name is
  // nonzero, none repeats while still in use, and none is yet a texture.
  constexpr int kCount = 20000;
  std::unordered_set<GLuint> seen;
  for (int i = 0; i < kCount; ++i) {
    GLuint name = 0;
    glGenTextures(1, &name);
    ASSERT_NE(name, 0u);
    ASSERT_TRUE(seen.insert(name).second) << "name " << name << " returned twice";
  }
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  for (GLuint name : {1u, 777u, 20000u}) {
    if (seen.count(name)) {
      EXPECT_EQ(glIsTexture(name), GL_FALSE);
    }
  }
}

TEST_F(TextureFixture, GeneratedNamesSkipNamesInUseAndReuseOnlyDeletedOnes) {
  GLuint first[4] = {0, 0, 0, 0};
  glGenTextures(4, first);
  // Names bound without glGenTextures are in use too, ahead of the names given so far.
  std::unordered_set<GLuint> in_use(first, first + 4);
  const GLuint max_first = *std::max_element(first, first + 4);
  for (GLuint k = 1; k <= 3; ++k) {
    glBindTexture(GL_TEXTURE_2D, max_first + k);
    in_use.insert(max_first + k);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  std::vector<GLuint> more(50);
  glGenTextures(static_cast<GLsizei>(more.size()), more.data());
  for (GLuint m : more) {
    EXPECT_NE(m, 0u);
    EXPECT_TRUE(in_use.insert(m).second) << "name " << m << " is in use";
  }
  // Delete every other name: the rest stay in use (reserved or textures), and later
  // names never repeat them; a deleted name may come back, as a new, unbound name.
  std::vector<GLuint> deleted;
  for (std::size_t i = 0; i < more.size(); i += 2) deleted.push_back(more[i]);
  glDeleteTextures(static_cast<GLsizei>(deleted.size()), deleted.data());
  for (GLuint d : deleted) in_use.erase(d);
  for (int i = 0; i < 100; ++i) {
    GLuint name = 0;
    glGenTextures(1, &name);
    EXPECT_NE(name, 0u);
    EXPECT_TRUE(in_use.insert(name).second) << "name " << name << " is in use";
    EXPECT_EQ(glIsTexture(name), GL_FALSE);
  }
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
}

TEST_F(TextureFixture, NamesAreUniqueAcrossSharingContexts) {
  OSMesaContext other = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, gl.ctx);
  ASSERT_NE(other, nullptr);
  std::vector<GLubyte> buffer(16 * 16 * 4, 0);
  std::unordered_set<GLuint> seen;
  for (int round = 0; round < 10; ++round) {
    const bool on_other = round % 2 == 1;
    if (on_other) ASSERT_TRUE(OSMesaMakeCurrent(other, buffer.data(), GL_UNSIGNED_BYTE, 16, 16));
    else ASSERT_TRUE(gl.make_current());
    for (int i = 0; i < 10; ++i) {
      GLuint name = 0;
      glGenTextures(1, &name);
      EXPECT_TRUE(seen.insert(name).second) << "name " << name << " returned twice";
    }
  }
  ASSERT_TRUE(gl.make_current());
  OSMesaDestroyContext(other);
}

TEST(TextureSharing, SharedContextsSeeOneAnothersTextures) {
  GlContext a{16, 16};
  OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, a.ctx);
  ASSERT_NE(b, nullptr);
  std::vector<GLubyte> buffer(16 * 16 * 4, 0);
  glBindTexture(GL_TEXTURE_2D, 11);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kQuad);
  ASSERT_TRUE(OSMesaMakeCurrent(b, buffer.data(), GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_EQ(glIsTexture(11), GL_TRUE);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_2D), 0);  // bindings are per context
  glBindTexture(GL_TEXTURE_2D, 11);
  EXPECT_EQ(tex_param(GL_TEXTURE_MIN_FILTER), GL_NEAREST);
  EXPECT_EQ(level_param(0, GL_TEXTURE_WIDTH), 2);
  // The default texture 0 is each context's own.
  glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(level_param(0, GL_TEXTURE_WIDTH), 0);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(b);
  // Unrelated contexts have their own objects.
  GlContext c{16, 16};
  EXPECT_EQ(glIsTexture(11), GL_FALSE);
}

}  // namespace
}  // namespace softlight::test
