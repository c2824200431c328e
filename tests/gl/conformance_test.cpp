// Conformance of the GL state machine: the initial values of the GL 2.1 state tables
// (chapter 6), state queries and their conversions, and the error rules: each bad
// call raises the error the specification or reference page gives and changes no
// state; glGetError returns the first error and clears it.
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <tuple>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

std::vector<float> get_floats(GLenum pname, int n) {
  std::vector<float> v(16, -999.0f);
  glGetFloatv(pname, v.data());
  v.resize(n);
  return v;
}
std::vector<float> light(GLenum l, GLenum pname, int n) {
  std::vector<float> v(4, -999.0f);
  glGetLightfv(l, pname, v.data());
  v.resize(n);
  return v;
}
std::vector<float> material(GLenum face, GLenum pname, int n) {
  std::vector<float> v(4, -999.0f);
  glGetMaterialfv(face, pname, v.data());
  v.resize(n);
  return v;
}
using V = std::vector<float>;
const V kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

TEST(GlDefaults, LightsFollowTable611) {
  GlContext gl;
  // Light 0 is white, lights 1..7 black; all share position, spot and attenuation.
  EXPECT_EQ(light(GL_LIGHT0, GL_AMBIENT, 4), (V{0, 0, 0, 1}));
  EXPECT_EQ(light(GL_LIGHT0, GL_DIFFUSE, 4), (V{1, 1, 1, 1}));
  EXPECT_EQ(light(GL_LIGHT0, GL_SPECULAR, 4), (V{1, 1, 1, 1}));
  for (GLenum l = GL_LIGHT1; l <= GL_LIGHT7; ++l) {
    EXPECT_EQ(light(l, GL_DIFFUSE, 4), (V{0, 0, 0, 1}));
    EXPECT_EQ(light(l, GL_SPECULAR, 4), (V{0, 0, 0, 1}));
  }
  EXPECT_EQ(light(GL_LIGHT3, GL_POSITION, 4), (V{0, 0, 1, 0}));
  EXPECT_EQ(light(GL_LIGHT3, GL_SPOT_DIRECTION, 3), (V{0, 0, -1}));
  EXPECT_EQ(light(GL_LIGHT3, GL_SPOT_EXPONENT, 1), (V{0}));
  EXPECT_EQ(light(GL_LIGHT3, GL_SPOT_CUTOFF, 1), (V{180}));
  EXPECT_EQ(light(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 1), (V{1}));
  EXPECT_EQ(light(GL_LIGHT3, GL_LINEAR_ATTENUATION, 1), (V{0}));
  EXPECT_EQ(light(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 1), (V{0}));
  for (GLenum l = GL_LIGHT0; l <= GL_LIGHT7; ++l) EXPECT_FALSE(glIsEnabled(l));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlDefaults, MaterialAndLightModelFollowTables610And69) {
  GlContext gl;
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    EXPECT_EQ(material(face, GL_AMBIENT, 4), (V{0.2f, 0.2f, 0.2f, 1}));
    EXPECT_EQ(material(face, GL_DIFFUSE, 4), (V{0.8f, 0.8f, 0.8f, 1}));
    EXPECT_EQ(material(face, GL_SPECULAR, 4), (V{0, 0, 0, 1}));
    EXPECT_EQ(material(face, GL_EMISSION, 4), (V{0, 0, 0, 1}));
    EXPECT_EQ(material(face, GL_SHININESS, 1), (V{0}));
  }
  EXPECT_EQ(get_floats(GL_LIGHT_MODEL_AMBIENT, 4), (V{0.2f, 0.2f, 0.2f, 1}));
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_LOCAL_VIEWER), GL_FALSE);
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_TWO_SIDE), GL_FALSE);
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SINGLE_COLOR);
  EXPECT_EQ(get_int(GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_EQ(get_int(GL_COLOR_MATERIAL_FACE), GL_FRONT_AND_BACK);
  EXPECT_EQ(get_int(GL_COLOR_MATERIAL_PARAMETER), GL_AMBIENT_AND_DIFFUSE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlDefaults, EnablesTransformsAndRasterization) {
  GlContext gl(40, 30);
  for (GLenum cap : {GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_DEPTH_TEST, GL_COLOR_MATERIAL, GL_CULL_FACE,
                     GL_SCISSOR_TEST, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY})
    EXPECT_FALSE(glIsEnabled(cap)) << std::hex << cap;
  EXPECT_TRUE(glIsEnabled(GL_DITHER));
  EXPECT_EQ(get_int(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(get_floats(GL_MODELVIEW_MATRIX, 16), kIdentity);
  EXPECT_EQ(get_floats(GL_PROJECTION_MATRIX, 16), kIdentity);
  EXPECT_EQ(get_floats(GL_TEXTURE_MATRIX, 16), kIdentity);
  EXPECT_EQ(get_int(GL_MODELVIEW_STACK_DEPTH), 1);
  EXPECT_EQ(get_int(GL_PROJECTION_STACK_DEPTH), 1);
  EXPECT_EQ(get_int(GL_TEXTURE_STACK_DEPTH), 1);
  // The first OSMesaMakeCurrent sets the viewport and scissor box to the buffer.
  GLint box[4];
  glGetIntegerv(GL_VIEWPORT, box);
  EXPECT_EQ(std::vector<GLint>(box, box + 4), (std::vector<GLint>{0, 0, 40, 30}));
  glGetIntegerv(GL_SCISSOR_BOX, box);
  EXPECT_EQ(std::vector<GLint>(box, box + 4), (std::vector<GLint>{0, 0, 40, 30}));
  EXPECT_EQ(get_floats(GL_DEPTH_RANGE, 2), (V{0, 1}));
  EXPECT_EQ(get_floats(GL_COLOR_CLEAR_VALUE, 4), (V{0, 0, 0, 0}));
  EXPECT_EQ(get_floats(GL_DEPTH_CLEAR_VALUE, 1), (V{1}));
  EXPECT_EQ(get_floats(GL_CURRENT_COLOR, 4), (V{1, 1, 1, 1}));
  EXPECT_EQ(get_floats(GL_CURRENT_NORMAL, 3), (V{0, 0, 1}));
  EXPECT_EQ(get_floats(GL_CURRENT_TEXTURE_COORDS, 4), (V{0, 0, 0, 1}));
  EXPECT_EQ(get_int(GL_CULL_FACE_MODE), GL_BACK);
  EXPECT_EQ(get_int(GL_FRONT_FACE), GL_CCW);
  GLint modes[2];
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[0], GL_FILL);
  EXPECT_EQ(modes[1], GL_FILL);
  EXPECT_EQ(get_floats(GL_POINT_SIZE, 1), (V{1}));
  EXPECT_EQ(get_floats(GL_LINE_WIDTH, 1), (V{1}));
  EXPECT_EQ(get_int(GL_DEPTH_FUNC), GL_LESS);
  EXPECT_EQ(get_int(GL_DEPTH_WRITEMASK), GL_TRUE);
  EXPECT_EQ(get_int(GL_PACK_ALIGNMENT), 4);
  EXPECT_EQ(get_int(GL_UNPACK_ALIGNMENT), 4);
  EXPECT_EQ(get_int(GL_PACK_ROW_LENGTH), 0);
  EXPECT_EQ(get_int(GL_LIST_BASE), 0);
  EXPECT_EQ(get_int(GL_LIST_INDEX), 0);
  EXPECT_EQ(get_int(GL_LIST_MODE), 0);
  EXPECT_EQ(get_int(GL_PERSPECTIVE_CORRECTION_HINT), GL_DONT_CARE);
  EXPECT_EQ(get_int(GL_VERTEX_ARRAY_SIZE), 4);
  EXPECT_EQ(get_int(GL_VERTEX_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(get_int(GL_COLOR_ARRAY_SIZE), 4);
  EXPECT_EQ(get_int(GL_NORMAL_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlDefaults, ImplementationLimits) {
  GlContext gl;
  EXPECT_EQ(get_int(GL_MAX_LIGHTS), 8);
  EXPECT_EQ(get_int(GL_MAX_LIST_NESTING), 64);
  EXPECT_EQ(get_int(GL_MAX_MODELVIEW_STACK_DEPTH), 32);
  EXPECT_EQ(get_int(GL_MAX_PROJECTION_STACK_DEPTH), 32);
  EXPECT_EQ(get_int(GL_MAX_TEXTURE_STACK_DEPTH), 10);
  EXPECT_EQ(get_int(GL_MAX_ATTRIB_STACK_DEPTH), 16);
  EXPECT_EQ(get_int(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), 16);
  GLint dims[2];
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  EXPECT_EQ(dims[0], 16384);
  EXPECT_EQ(dims[1], 16384);
  EXPECT_EQ(get_int(GL_DEPTH_BITS), 24);
  EXPECT_EQ(get_int(GL_RED_BITS), 8);
  EXPECT_EQ(get_int(GL_ALPHA_BITS), 8);
}

TEST(GlStrings, VendorRendererVersionExtensions) {
  GlContext gl;
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "softlight");
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_RENDERER)), "softlight CPU");
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VERSION)), "1.1 softlight 0.1");
  const std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(ext.find("GL_WIN_phong_shading"), std::string::npos);
  EXPECT_EQ(glGetString(0x1234), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST(GlQueries, TypeConversionsOfSection612) {
  GlContext gl;
  glColor4f(1.0f, 0.0f, -1.0f, 0.5f);
  // Colours map [-1, 1] linearly onto the integer range.
  GLint ci[4];
  glGetIntegerv(GL_CURRENT_COLOR, ci);
  EXPECT_EQ(ci[0], 2147483647);
  EXPECT_EQ(ci[1], 0);
  EXPECT_EQ(ci[2], -2147483647 - 1);
  EXPECT_NEAR(ci[3], 1073741823, 1);
  GLboolean b[4];
  glGetBooleanv(GL_CURRENT_COLOR, b);
  EXPECT_EQ(b[0], GL_TRUE);
  EXPECT_EQ(b[1], GL_FALSE);
  GLdouble d[4];
  glGetDoublev(GL_CURRENT_COLOR, d);
  EXPECT_DOUBLE_EQ(d[3], 0.5);
  // Other floats round to the nearest integer.
  glLineWidth(2.6f);
  EXPECT_EQ(get_int(GL_LINE_WIDTH), 3);
  glEnable(GL_LIGHTING);
  GLboolean lit = GL_FALSE;
  glGetBooleanv(GL_LIGHTING, &lit);
  EXPECT_EQ(lit, GL_TRUE);
  EXPECT_EQ(get_int(GL_LIGHTING), 1);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlQueries, IntegerForms) {
  GlContext gl;
  const GLint color[4] = {2147483647, 0, 2147483647, 2147483647};
  glLightiv(GL_LIGHT1, GL_DIFFUSE, color);
  EXPECT_EQ(light(GL_LIGHT1, GL_DIFFUSE, 4), (V{1, static_cast<float>(1.0 / 4294967295.0), 1, 1}));
  glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
  EXPECT_EQ(light(GL_LIGHT1, GL_SPOT_CUTOFF, 1), (V{45}));
  GLint iv[4];
  glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, iv);
  EXPECT_EQ(iv[0], 45);
  glMateriali(GL_FRONT, GL_SHININESS, 64);
  glGetMaterialiv(GL_FRONT, GL_SHININESS, iv);
  EXPECT_EQ(iv[0], 64);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_TWO_SIDE), 1);
  glColor3ub(255, 0, 51);
  EXPECT_EQ(get_floats(GL_CURRENT_COLOR, 4), (V{1, 0, 0.2f, 1}));
  glNormal3b(127, 0, -128);
  EXPECT_EQ(get_floats(GL_CURRENT_NORMAL, 3), (V{1, 1.0f / 255.0f, -1}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlLighting, PositionsAndDirectionsAreStoredInEyeSpace) {
  GlContext gl;
  glTranslatef(1, 2, 3);
  const GLfloat point[4] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, point);
  EXPECT_EQ(light(GL_LIGHT0, GL_POSITION, 4), (V{1, 2, 3, 1}));
  // Directions ignore the translation: w = 0 positions and spot directions.
  const GLfloat dir[4] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT1, GL_POSITION, dir);
  EXPECT_EQ(light(GL_LIGHT1, GL_POSITION, 4), (V{0, 0, 1, 0}));
  glLoadIdentity();
  glRotatef(90, 0, 1, 0);
  const GLfloat spot[3] = {0, 0, -2};
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot);
  const V s = light(GL_LIGHT1, GL_SPOT_DIRECTION, 3);
  // Stored as transformed, not normalized: R_y(90) (0, 0, -2) = (-2, 0, 0).
  EXPECT_NEAR(s[0], -2, 1e-6);
  EXPECT_NEAR(s[1], 0, 1e-6);
  EXPECT_NEAR(s[2], 0, 1e-6);
  // Later modelview changes do not move a light already set.
  glLoadIdentity();
  EXPECT_EQ(light(GL_LIGHT0, GL_POSITION, 4), (V{1, 2, 3, 1}));
}

TEST(GlLighting, ColorMaterialTracksTheCurrentColor) {
  GlContext gl;
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  // Enabling applies the current colour at once (GL 2.1 section 2.14.3).
  EXPECT_EQ(material(GL_FRONT, GL_DIFFUSE, 4), (V{0.1f, 0.2f, 0.3f, 0.4f}));
  EXPECT_EQ(material(GL_BACK, GL_DIFFUSE, 4), (V{0.8f, 0.8f, 0.8f, 1}));
  glColor3f(1, 0, 0);
  EXPECT_EQ(material(GL_FRONT, GL_DIFFUSE, 4), (V{1, 0, 0, 1}));
  EXPECT_EQ(material(GL_FRONT, GL_AMBIENT, 4), (V{0.2f, 0.2f, 0.2f, 1}));
  glDisable(GL_COLOR_MATERIAL);
  glColor3f(0, 1, 0);
  EXPECT_EQ(material(GL_FRONT, GL_DIFFUSE, 4), (V{1, 0, 0, 1}));
}

// ---------------------------------------------------------------------------------------
// Errors: every bad call raises its error and leaves the state as it was.

struct BadCall {
  const char* what;
  std::function<void()> call;
  GLenum error;
};

// A snapshot of much of the state, to compare before and after a failing call.
std::vector<double> snapshot() {
  std::vector<double> s;
  auto add = [&](GLenum pname, int n) {
    double v[16];
    glGetDoublev(pname, v);
    s.insert(s.end(), v, v + n);
  };
  for (GLenum p : {GL_LIGHTING, GL_LIGHT0, GL_DEPTH_TEST, GL_CULL_FACE, GL_NORMALIZE, GL_COLOR_MATERIAL,
                   GL_SHADE_MODEL, GL_MATRIX_MODE, GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH,
                   GL_DEPTH_FUNC, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_POINT_SIZE, GL_LINE_WIDTH,
                   GL_PACK_ALIGNMENT, GL_LIGHT_MODEL_COLOR_CONTROL, GL_COLOR_MATERIAL_PARAMETER, GL_LIST_INDEX,
                   GL_VERTEX_ARRAY_SIZE, GL_COLOR_ARRAY_SIZE, GL_PERSPECTIVE_CORRECTION_HINT, GL_CURRENT_INDEX,
                   GL_EDGE_FLAG, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_STRIDE,
                   GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_VERTEX_ARRAY_STRIDE,
                   GL_ATTRIB_STACK_DEPTH, GL_CLIENT_ATTRIB_STACK_DEPTH})
    add(p, 1);
  add(GL_MODELVIEW_MATRIX, 16);
  add(GL_PROJECTION_MATRIX, 16);
  add(GL_VIEWPORT, 4);
  add(GL_SCISSOR_BOX, 4);
  add(GL_POLYGON_MODE, 2);
  add(GL_LIGHT_MODEL_AMBIENT, 4);
  for (GLenum pname : {GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                       GL_QUADRATIC_ATTENUATION}) {
    float v;
    glGetLightfv(GL_LIGHT0, pname, &v);
    s.push_back(v);
  }
  float a[4];
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, a);
  s.insert(s.end(), a, a + 4);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, a);
  s.insert(s.end(), a, a + 4);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, a);
  s.push_back(a[0]);
  return s;
}

TEST(GlErrors, EachBadCallRaisesItsErrorAndChangesNothing) {
  GlContext gl;
  const GLfloat four[4] = {0.5f, 0.5f, 0.5f, 1};
  const std::vector<BadCall> calls = {
      {"glEnable(bad)", [] { glEnable(0x1234); }, GL_INVALID_ENUM},
      {"glDisable(bad)", [] { glDisable(GL_LIGHT0 + 8); }, GL_INVALID_ENUM},
      {"glLightf exponent > 128", [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f); }, GL_INVALID_VALUE},
      {"glLightf exponent < 0", [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1); }, GL_INVALID_VALUE},
      {"glLightf cutoff 91", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91); }, GL_INVALID_VALUE},
      {"glLightf cutoff -1", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1); }, GL_INVALID_VALUE},
      {"glLightf cutoff NaN", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, NAN); }, GL_INVALID_VALUE},
      {"glLightf attenuation < 0", [] { glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.5f); }, GL_INVALID_VALUE},
      {"glLighti attenuation < 0", [] { glLighti(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1); }, GL_INVALID_VALUE},
      {"glLightf(vector pname)", [] { glLightf(GL_LIGHT0, GL_AMBIENT, 1); }, GL_INVALID_ENUM},
      {"glLightfv(bad light)", [&] { glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, four); }, GL_INVALID_ENUM},
      {"glLightfv(bad pname)", [&] { glLightfv(GL_LIGHT0, GL_SHININESS, four); }, GL_INVALID_ENUM},
      {"glLightModelf(ambient)", [] { glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1); }, GL_INVALID_ENUM},
      {"glLightModeli(color control)", [] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT); },
       GL_INVALID_ENUM},
      {"glLightModelf(bad)", [] { glLightModelf(0x1234, 1); }, GL_INVALID_ENUM},
      {"glMaterialf shininess > 128", [] { glMaterialf(GL_FRONT, GL_SHININESS, 129); }, GL_INVALID_VALUE},
      {"glMaterialf shininess < 0", [] { glMaterialf(GL_FRONT, GL_SHININESS, -0.01f); }, GL_INVALID_VALUE},
      {"glMaterialf(diffuse)", [] { glMaterialf(GL_FRONT, GL_DIFFUSE, 1); }, GL_INVALID_ENUM},
      {"glMaterialfv(bad face)", [&] { glMaterialfv(GL_CCW, GL_DIFFUSE, four); }, GL_INVALID_ENUM},
      {"glMaterialfv(bad pname)", [&] { glMaterialfv(GL_FRONT, GL_POSITION, four); }, GL_INVALID_ENUM},
      {"glGetMaterialfv(front and back)", [] { float v[4]; glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v); },
       GL_INVALID_ENUM},
      {"glGetLightfv(bad)", [] { float v[4]; glGetLightfv(GL_LIGHT0, GL_SHININESS, v); }, GL_INVALID_ENUM},
      {"glColorMaterial(bad mode)", [] { glColorMaterial(GL_FRONT, GL_POSITION); }, GL_INVALID_ENUM},
      {"glColorMaterial(bad face)", [] { glColorMaterial(GL_CCW, GL_DIFFUSE); }, GL_INVALID_ENUM},
      {"glShadeModel(bad)", [] { glShadeModel(GL_LINE); }, GL_INVALID_ENUM},
      {"glHint(bad target)", [] { glHint(0x1234, GL_NICEST); }, GL_INVALID_ENUM},
      {"glHint(bad mode)", [] { glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FLAT); }, GL_INVALID_ENUM},
      {"glMatrixMode(bad)", [] { glMatrixMode(GL_LIGHTING); }, GL_INVALID_ENUM},
      {"glPopMatrix underflow", [] { glPopMatrix(); }, GL_STACK_UNDERFLOW},
      {"glFrustum near 0", [] { glFrustum(-1, 1, -1, 1, 0, 10); }, GL_INVALID_VALUE},
      {"glFrustum far < 0", [] { glFrustum(-1, 1, -1, 1, 1, -10); }, GL_INVALID_VALUE},
      {"glFrustum left == right", [] { glFrustum(1, 1, -1, 1, 1, 10); }, GL_INVALID_VALUE},
      {"glFrustum near == far", [] { glFrustum(-1, 1, -1, 1, 2, 2); }, GL_INVALID_VALUE},
      {"glOrtho bottom == top", [] { glOrtho(-1, 1, 2, 2, -1, 1); }, GL_INVALID_VALUE},
      {"glViewport negative", [] { glViewport(0, 0, -1, 10); }, GL_INVALID_VALUE},
      {"glScissor negative", [] { glScissor(0, 0, 10, -1); }, GL_INVALID_VALUE},
      {"glClear(bad bits)", [] { glClear(0x80000000u); }, GL_INVALID_VALUE},
      {"glDepthFunc(bad)", [] { glDepthFunc(GL_FRONT); }, GL_INVALID_ENUM},
      {"glCullFace(bad)", [] { glCullFace(GL_CCW); }, GL_INVALID_ENUM},
      {"glFrontFace(bad)", [] { glFrontFace(GL_FRONT); }, GL_INVALID_ENUM},
      {"glPolygonMode(bad face)", [] { glPolygonMode(GL_CCW, GL_LINE); }, GL_INVALID_ENUM},
      {"glPolygonMode(bad mode)", [] { glPolygonMode(GL_FRONT, GL_FRONT); }, GL_INVALID_ENUM},
      {"glPointSize(0)", [] { glPointSize(0); }, GL_INVALID_VALUE},
      {"glLineWidth(-1)", [] { glLineWidth(-1); }, GL_INVALID_VALUE},
      {"glBegin(bad)", [] { glBegin(GL_POLYGON + 1); }, GL_INVALID_ENUM},
      {"glEnd without glBegin", [] { glEnd(); }, GL_INVALID_OPERATION},
      {"glEnableClientState(bad)", [] { glEnableClientState(GL_LIGHTING); }, GL_INVALID_ENUM},
      {"glVertexPointer size 1", [&] { glVertexPointer(1, GL_FLOAT, 0, four); }, GL_INVALID_VALUE},
      {"glVertexPointer type byte", [&] { glVertexPointer(3, GL_BYTE, 0, four); }, GL_INVALID_ENUM},
      {"glVertexPointer stride < 0", [&] { glVertexPointer(3, GL_FLOAT, -4, four); }, GL_INVALID_VALUE},
      {"glIndexPointer type byte", [&] { glIndexPointer(GL_BYTE, 0, four); }, GL_INVALID_ENUM},
      {"glIndexPointer stride < 0", [&] { glIndexPointer(GL_FLOAT, -4, four); }, GL_INVALID_VALUE},
      {"glEdgeFlagPointer stride < 0", [&] { glEdgeFlagPointer(-1, four); }, GL_INVALID_VALUE},
      {"glInterleavedArrays(bad)", [&] { glInterleavedArrays(GL_RGBA, 0, four); }, GL_INVALID_ENUM},
      {"glInterleavedArrays stride < 0", [&] { glInterleavedArrays(GL_V3F, -1, four); }, GL_INVALID_VALUE},
      {"glPopAttrib underflow", [] { glPopAttrib(); }, GL_STACK_UNDERFLOW},
      {"glPopClientAttrib underflow", [] { glPopClientAttrib(); }, GL_STACK_UNDERFLOW},
      {"glNormalPointer type ubyte", [&] { glNormalPointer(GL_UNSIGNED_BYTE, 0, four); }, GL_INVALID_ENUM},
      {"glColorPointer size 2", [&] { glColorPointer(2, GL_FLOAT, 0, four); }, GL_INVALID_VALUE},
      {"glTexCoordPointer size 5", [&] { glTexCoordPointer(5, GL_FLOAT, 0, four); }, GL_INVALID_VALUE},
      {"glDrawArrays(bad mode)", [] { glDrawArrays(GL_POLYGON + 1, 0, 3); }, GL_INVALID_ENUM},
      {"glDrawArrays count < 0", [] { glDrawArrays(GL_TRIANGLES, 0, -3); }, GL_INVALID_VALUE},
      {"glDrawElements(bad type)", [&] { glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, four); }, GL_INVALID_ENUM},
      {"glDrawElements count < 0", [&] { glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_INT, four); },
       GL_INVALID_VALUE},
      {"glNewList(0)", [] { glNewList(0, GL_COMPILE); }, GL_INVALID_VALUE},
      {"glNewList(bad mode)", [] { glNewList(1, GL_FLAT); }, GL_INVALID_ENUM},
      {"glEndList without glNewList", [] { glEndList(); }, GL_INVALID_OPERATION},
      {"glGenLists(-1)", [] { glGenLists(-1); }, GL_INVALID_VALUE},
      {"glDeleteLists(-1)", [] { glDeleteLists(1, -1); }, GL_INVALID_VALUE},
      {"glCallLists(bad type)", [&] { glCallLists(1, GL_DOUBLE, four); }, GL_INVALID_ENUM},
      {"glCallLists(n < 0)", [&] { glCallLists(-1, GL_INT, four); }, GL_INVALID_VALUE},
      {"glReadPixels(bad format)", [] { unsigned char p[16]; glReadPixels(0, 0, 1, 1, GL_LIGHTING, GL_UNSIGNED_BYTE, p); },
       GL_INVALID_ENUM},
      {"glReadPixels(bad type)", [] { unsigned char p[16]; glReadPixels(0, 0, 1, 1, GL_RGBA, GL_DOUBLE, p); },
       GL_INVALID_ENUM},
      {"glReadPixels(negative)", [] { unsigned char p[16]; glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); },
       GL_INVALID_VALUE},
      {"glPixelStorei alignment 3", [] { glPixelStorei(GL_PACK_ALIGNMENT, 3); }, GL_INVALID_VALUE},
      {"glPixelStorei row length < 0", [] { glPixelStorei(GL_PACK_ROW_LENGTH, -1); }, GL_INVALID_VALUE},
      {"glPixelStorei(bad)", [] { glPixelStorei(GL_LIGHTING, 1); }, GL_INVALID_ENUM},
      {"glGetIntegerv(bad)", [] { GLint v[16]; glGetIntegerv(0x1234, v); }, GL_INVALID_ENUM},
      {"glGetFloatv(bad)", [] { GLfloat v[16]; glGetFloatv(GL_LIGHT0 + 8, v); }, GL_INVALID_ENUM},
      {"glIsEnabled(bad)", [] { glIsEnabled(0x1234); }, GL_INVALID_ENUM},
      {"glGetPointerv(bad)", [] { void* p; glGetPointerv(GL_VERTEX_ARRAY, &p); }, GL_INVALID_ENUM},
  };
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const std::vector<double> before = snapshot();
  for (const BadCall& c : calls) {
    c.call();
    EXPECT_EQ(glGetError(), c.error) << c.what;
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << c.what << ": a second error was recorded";
    EXPECT_EQ(snapshot(), before) << c.what << " changed the state";
  }
}

TEST(GlErrors, StackOverflowAtTheStackDepths) {
  GlContext gl;
  for (int i = 1; i < 32; ++i) glPushMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_int(GL_MODELVIEW_STACK_DEPTH), 32);
  glPushMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
  EXPECT_EQ(get_int(GL_MODELVIEW_STACK_DEPTH), 32);
  // Mesa's depths: 32 projection and 10 texture matrices; one more push overflows and
  // leaves the stack and its top as they were.
  for (auto [mode, depth_query, depth] : {std::tuple{GLenum(GL_PROJECTION), GLenum(GL_PROJECTION_STACK_DEPTH), 32},
                                          std::tuple{GLenum(GL_TEXTURE), GLenum(GL_TEXTURE_STACK_DEPTH), 10}}) {
    glMatrixMode(mode);
    for (int i = 1; i < depth; ++i) glPushMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(get_int(depth_query), depth);
    glTranslatef(1, 2, 3);
    const GLenum matrix = mode == GL_PROJECTION ? GL_PROJECTION_MATRIX : GL_TEXTURE_MATRIX;
    const V top = get_floats(matrix, 16);
    glPushMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
    EXPECT_EQ(get_int(depth_query), depth);
    EXPECT_EQ(get_floats(matrix, 16), top);
    for (int i = 1; i < depth; ++i) glPopMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPopMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
    EXPECT_EQ(get_int(depth_query), 1);
  }
}

TEST(GlErrors, FirstErrorWinsAndGetErrorClearsIt) {
  GlContext gl;
  glEnable(0x1234);            // INVALID_ENUM
  glPointSize(-1);             // INVALID_VALUE, not recorded
  glPopMatrix();               // STACK_UNDERFLOW, not recorded
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPopMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
}

TEST(GlErrors, OnlyAllowedCommandsBetweenBeginAndEnd) {
  GlContext gl;
  glBegin(GL_TRIANGLES);
  glEnable(GL_LIGHTING);        // not allowed (section 2.6.3)
  glShadeModel(GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  glBegin(GL_POINTS);           // nested glBegin
  glColor3f(1, 0, 0);           // allowed
  glNormal3f(0, 1, 0);
  const GLfloat d[4] = {1, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
  glVertex3f(0, 0, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));  // glGetError itself is not allowed: returns 0
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
  EXPECT_EQ(get_int(GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_EQ(get_int(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(get_floats(GL_CURRENT_COLOR, 4), (V{1, 0, 0, 1}));
  EXPECT_EQ(material(GL_FRONT, GL_DIFFUSE, 4), (V{1, 0, 0, 1}));
}

TEST(GlErrors, AcceptedEdgeValues) {
  GlContext gl;
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glShadeModel(GL_PHONG_WIN);
  glHint(GL_PHONG_HINT_WIN, GL_NICEST);
  glViewport(0, 0, 0, 0);
  glEnable(GL_RESCALE_NORMAL);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_int(GL_SHADE_MODEL), GL_PHONG_WIN);
  EXPECT_EQ(get_int(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_EQ(material(GL_BACK, GL_SHININESS, 1), (V{128}));
  // Viewport sizes are clamped to GL_MAX_VIEWPORT_DIMS.
  glViewport(0, 0, 100000, 5);
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 16384);
}

TEST(GlErrors, NoCurrentContextIsHarmless) {
  ASSERT_EQ(OSMesaGetCurrentContext(), nullptr);
  glEnable(GL_LIGHTING);
  glBegin(GL_TRIANGLES);
  glVertex3f(0, 0, 0);
  glEnd();
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  GLint v = 7;
  glGetIntegerv(GL_MAX_LIGHTS, &v);
  EXPECT_EQ(v, 7);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
  EXPECT_EQ(glGenLists(3), 0u);
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_FALSE);
}

// ---------------------------------------------------------------------------------------
// Matrices.

TEST(GlMatrices, ProductsFollowTheCallOrder) {
  GlContext gl;
  glTranslatef(1, 2, 3);
  glScalef(2, 3, 4);
  // M = T * S: columns (2,0,0,0) (0,3,0,0) (0,0,4,0) (1,2,3,1).
  EXPECT_EQ(get_floats(GL_MODELVIEW_MATRIX, 16), (V{2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1}));
  glPushMatrix();
  glLoadIdentity();
  glRotatef(90, 0, 0, 1);
  const V r = get_floats(GL_MODELVIEW_MATRIX, 16);
  // R_z(90) maps x to y: first column (0, 1, 0, 0).
  EXPECT_NEAR(r[0], 0, 1e-7);
  EXPECT_NEAR(r[1], 1, 1e-7);
  EXPECT_NEAR(r[4], -1, 1e-7);
  EXPECT_NEAR(r[5], 0, 1e-7);
  glPopMatrix();
  EXPECT_EQ(get_floats(GL_MODELVIEW_MATRIX, 16), (V{2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1}));
  const GLdouble m[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  glLoadMatrixd(m);
  EXPECT_EQ(get_floats(GL_MODELVIEW_MATRIX, 16), (V{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}));
  glLoadIdentity();
  glMultMatrixd(m);
  EXPECT_EQ(get_floats(GL_MODELVIEW_MATRIX, 16), (V{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}));
}

TEST(GlMatrices, FrustumAndOrthoMatchTheirReferencePages) {
  GlContext gl;
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 3, -2, 2, 1, 5);
  // 2n/(r-l) = 0.5, 2n/(t-b) = 0.5, A = (r+l)/(r-l) = 0.5, B = 0, C = -6/4, D = -10/4.
  EXPECT_EQ(get_floats(GL_PROJECTION_MATRIX, 16), (V{0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0.5f, 0, -1.5f, -1, 0, 0, -2.5f, 0}));
  glLoadIdentity();
  glOrtho(0, 4, 0, 2, -1, 1);
  EXPECT_EQ(get_floats(GL_PROJECTION_MATRIX, 16), (V{0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, -1, -1, 0, 1}));
  glLoadIdentity();
  gluPerspective(90, 2, 1, 3);
  // cot(45) = 1: (1/aspect, 1, -(f+n)/(f-n), -1; -2fn/(f-n)).
  const V p = get_floats(GL_PROJECTION_MATRIX, 16);
  EXPECT_NEAR(p[0], 0.5, 1e-6);
  EXPECT_NEAR(p[5], 1, 1e-6);
  EXPECT_NEAR(p[10], -2, 1e-6);
  EXPECT_EQ(p[11], -1);
  EXPECT_NEAR(p[14], -3, 1e-6);
}

TEST(Glu, LookAtProjectAndUnProject) {
  GlContext gl;
  gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
  EXPECT_EQ(get_floats(GL_MODELVIEW_MATRIX, 16), (V{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1}));
  GLdouble model[16], proj[16];
  GLint view[4] = {0, 0, 100, 50};
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(60, 2, 1, 10);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  GLdouble wx, wy, wz, ox, oy, oz;
  ASSERT_EQ(gluProject(0, 0, 0, model, proj, view, &wx, &wy, &wz), GL_TRUE);
  EXPECT_NEAR(wx, 50, 1e-9);
  EXPECT_NEAR(wy, 25, 1e-9);
  ASSERT_EQ(gluUnProject(wx + 10, wy - 5, wz, model, proj, view, &ox, &oy, &oz), GL_TRUE);
  ASSERT_EQ(gluProject(ox, oy, oz, model, proj, view, &wx, &wy, &wz), GL_TRUE);
  EXPECT_NEAR(wx, 60, 1e-6);
  EXPECT_NEAR(wy, 20, 1e-6);
  const GLdouble singular[16] = {};
  EXPECT_EQ(gluUnProject(1, 1, 0, singular, proj, view, &ox, &oy, &oz), GL_FALSE);
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GL_INVALID_ENUM)), "invalid enumerant");
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GLU_INVALID_VALUE)), "invalid value");
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GL_STACK_OVERFLOW)), "stack overflow");
  EXPECT_EQ(gluErrorString(0x1234), nullptr);
}

GLenum g_quadric_error = 0;
void GLAPIENTRY record_quadric_error(GLenum e) { g_quadric_error = e; }

TEST(Glu, QuadricErrorsGoToTheCallback) {
  GlContext gl;
  GLUquadric* q = gluNewQuadric();
  ASSERT_NE(q, nullptr);
  gluQuadricCallback(q, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&record_quadric_error));
  gluSphere(q, 1, 1, 5);
  EXPECT_EQ(g_quadric_error, GLenum(GLU_INVALID_VALUE));
  g_quadric_error = 0;
  gluQuadricNormals(q, GL_FLAT);
  EXPECT_EQ(g_quadric_error, GLenum(GLU_INVALID_ENUM));
  g_quadric_error = 0;
  gluDisk(q, 1, 0.5, 8, 1);
  EXPECT_EQ(g_quadric_error, GLenum(GLU_INVALID_VALUE));
  gluDeleteQuadric(q);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softlight::test

extern "C" int softlight_gl_c_usage(void);

namespace softlight::test {
namespace {
TEST(CUsage, OSMesaProgram) { EXPECT_EQ(softlight_gl_c_usage(), 0) << "failed at c_usage.c line"; }
}  // namespace
}  // namespace softlight::test
