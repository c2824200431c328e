// The attribute stacks (GL 1.1 section 6.1.14): every value of each group queried
// before glPushAttrib, changed, and queried again after glPopAttrib must be what it
// was, bit for bit; state outside the pushed groups keeps its change; the stack depths,
// GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW, display lists (server stack compiled, client
// stack not).
#include <functional>
#include <initializer_list>
#include <vector>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

using Values = std::vector<double>;

void add_get(Values& s, GLenum pname, int n) {
  double v[16];
  glGetDoublev(pname, v);
  s.insert(s.end(), v, v + n);
}

// The values of the queries `gets`, each (name, number of values), in order.
struct Get {
  GLenum pname;
  int count;
};
Values gets(std::initializer_list<Get> list) {
  Values s;
  for (const Get& g : list) add_get(s, g.pname, g.count);
  return s;
}

// Every value of a group, by the queries that return it (GL 1.1 tables 6.5 to 6.22).
Values current_values() {
  return gets({{GL_CURRENT_COLOR, 4},
               {GL_CURRENT_NORMAL, 3},
               {GL_CURRENT_TEXTURE_COORDS, 4},
               {GL_CURRENT_INDEX, 1},
               {GL_EDGE_FLAG, 1}});
}
Values point_values() { return gets({{GL_POINT_SIZE, 1}}); }
Values line_values() { return gets({{GL_LINE_WIDTH, 1}}); }
Values polygon_values() {
  Values s;
  for (GLenum p :
       {GL_CULL_FACE, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_POLYGON_OFFSET_FACTOR, GL_POLYGON_OFFSET_UNITS,
        GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT})
    add_get(s, p, 1);
  add_get(s, GL_POLYGON_MODE, 2);
  return s;
}
Values lighting_values() {
  Values s;
  for (GLenum p :
       {GL_COLOR_MATERIAL, GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER, GL_LIGHT_MODEL_LOCAL_VIEWER,
        GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHTING, GL_SHADE_MODEL})
    add_get(s, p, 1);
  add_get(s, GL_LIGHT_MODEL_AMBIENT, 4);
  for (GLenum face : {GL_FRONT, GL_BACK})
    for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
      float v[4] = {};
      glGetMaterialfv(face, p, v);
      s.insert(s.end(), v, v + 4);
    }
  for (int i = 0; i < 8; ++i) {
    add_get(s, GL_LIGHT0 + i, 1);
    for (GLenum p :
         {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
          GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION}) {
      float v[4] = {};
      glGetLightfv(GL_LIGHT0 + i, p, v);
      s.insert(s.end(), v, v + 4);
    }
  }
  return s;
}
Values depth_values() {
  Values s;
  for (GLenum p : {GL_DEPTH_TEST, GL_DEPTH_FUNC, GL_DEPTH_CLEAR_VALUE, GL_DEPTH_WRITEMASK}) add_get(s, p, 1);
  return s;
}
Values enable_values() {
  Values s;
  for (GLenum p : {GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_DEPTH_TEST, GL_COLOR_MATERIAL,
                   GL_CULL_FACE, GL_SCISSOR_TEST, GL_DITHER, GL_TEXTURE_1D, GL_TEXTURE_2D,
                   GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT})
    s.push_back(glIsEnabled(p));
  for (int i = 0; i < 8; ++i) s.push_back(glIsEnabled(GL_LIGHT0 + i));
  return s;
}
Values transform_values() {
  Values s;
  for (GLenum p : {GL_MATRIX_MODE, GL_NORMALIZE, GL_RESCALE_NORMAL}) add_get(s, p, 1);
  return s;
}
Values viewport_values() { return gets({{GL_VIEWPORT, 4}, {GL_DEPTH_RANGE, 2}}); }
Values texture_values() {
  Values s;
  for (GLenum p : {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D}) add_get(s, p, 1);
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
                   GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY}) {
    float v[4] = {};
    glGetTexParameterfv(GL_TEXTURE_2D, p, v);
    s.insert(s.end(), v, v + 4);
  }
  float env[4] = {};
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
  s.insert(s.end(), env, env + 4);
  GLint mode = 0;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  s.push_back(mode);
  return s;
}
Values scissor_values() { return gets({{GL_SCISSOR_TEST, 1}, {GL_SCISSOR_BOX, 4}}); }
Values color_buffer_values() {
  return gets(
      {{GL_DITHER, 1}, {GL_COLOR_CLEAR_VALUE, 4}, {GL_INDEX_CLEAR_VALUE, 1}, {GL_INDEX_WRITEMASK, 1}});
}
Values hint_values() {
  Values s;
  for (GLenum p : {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                   GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT})
    add_get(s, p, 1);
  return s;
}
Values list_values() { return gets({{GL_LIST_BASE, 1}}); }

// Changes every value of a group away from the defaults.
void change_current() {
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glNormal3f(0.5f, -0.5f, 0.25f);
  glTexCoord4f(1, 2, 3, 4);
  glIndexf(6.5f);
  glEdgeFlag(GL_FALSE);
}
void change_point() { glPointSize(3.5f); }
void change_line() { glLineWidth(2.5f); }
void change_polygon() {
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT_AND_BACK);
  glFrontFace(GL_CW);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glPolygonOffset(1.5f, 2.5f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glEnable(GL_POLYGON_OFFSET_POINT);
}
void change_lighting() {
  glColorMaterial(GL_BACK, GL_SPECULAR);
  glEnable(GL_COLOR_MATERIAL);
  const float ambient[4] = {0.3f, 0.4f, 0.5f, 0.6f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glEnable(GL_LIGHTING);
  glShadeModel(GL_FLAT);
  const float m[4] = {0.7f, 0.1f, 0.2f, 0.9f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, m);
  glMaterialfv(GL_BACK, GL_EMISSION, m);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 17);
  for (int i = 0; i < 8; ++i) {
    const GLenum l = GL_LIGHT0 + i;
    glEnable(l);
    const float c[4] = {0.1f * i, 0.2f, 0.3f, 1};
    const float pos[4] = {1.0f + i, 2, 3, 1};
    const float dir[3] = {0, 1, -1};
    glLightfv(l, GL_AMBIENT, c);
    glLightfv(l, GL_DIFFUSE, c);
    glLightfv(l, GL_SPECULAR, c);
    glLightfv(l, GL_POSITION, pos);
    glLightfv(l, GL_SPOT_DIRECTION, dir);
    glLightf(l, GL_SPOT_EXPONENT, 12);
    glLightf(l, GL_SPOT_CUTOFF, 45);
    glLightf(l, GL_CONSTANT_ATTENUATION, 2);
    glLightf(l, GL_LINEAR_ATTENUATION, 0.5f);
    glLightf(l, GL_QUADRATIC_ATTENUATION, 0.25f);
  }
}
void change_depth() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GEQUAL);
  glClearDepth(0.25);
  glDepthMask(GL_FALSE);
}
void change_enables() {
  for (GLenum p : {GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_DEPTH_TEST, GL_COLOR_MATERIAL,
                   GL_CULL_FACE, GL_SCISSOR_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_POLYGON_OFFSET_FILL,
                   GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT})
    glEnable(p);
  glDisable(GL_DITHER);
  for (int i = 0; i < 8; ++i) glEnable(GL_LIGHT0 + i);
}
void change_transform() {
  glMatrixMode(GL_TEXTURE);
  glEnable(GL_NORMALIZE);
  glEnable(GL_RESCALE_NORMAL);
}
void change_viewport() {
  glViewport(3, 4, 10, 12);
  glDepthRange(0.25, 0.75);
}
void change_texture() {
  glBindTexture(GL_TEXTURE_2D, 7);
  glEnable(GL_TEXTURE_1D);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  const float c[4] = {0.25f, 0.5f, 0.75f, 1};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
}
void change_scissor() {
  glEnable(GL_SCISSOR_TEST);
  glScissor(1, 2, 3, 4);
}
void change_color_buffer() {
  glDisable(GL_DITHER);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClearIndex(9);
  glIndexMask(0x0F);
}
void change_hint() {
  for (GLenum p : {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                   GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT})
    glHint(p, GL_NICEST);
}
void change_list() { glListBase(42); }

struct GroupCase {
  const char* name;
  GLbitfield bit;
  std::function<Values()> values;
  std::function<void()> change;
};

std::vector<GroupCase> groups() {
  return {
      {"current", GL_CURRENT_BIT, current_values, change_current},
      {"point", GL_POINT_BIT, point_values, change_point},
      {"line", GL_LINE_BIT, line_values, change_line},
      {"polygon", GL_POLYGON_BIT, polygon_values, change_polygon},
      {"lighting", GL_LIGHTING_BIT, lighting_values, change_lighting},
      {"depth buffer", GL_DEPTH_BUFFER_BIT, depth_values, change_depth},
      {"enable", GL_ENABLE_BIT, enable_values, change_enables},
      {"transform", GL_TRANSFORM_BIT, transform_values, change_transform},
      {"viewport", GL_VIEWPORT_BIT, viewport_values, change_viewport},
      {"texture", GL_TEXTURE_BIT, texture_values, change_texture},
      {"scissor", GL_SCISSOR_BIT, scissor_values, change_scissor},
      {"color buffer", GL_COLOR_BUFFER_BIT, color_buffer_values, change_color_buffer},
      {"hint", GL_HINT_BIT, hint_values, change_hint},
      {"list", GL_LIST_BIT, list_values, change_list},
  };
}

// Non-default state to start from, so that a pop restoring defaults would be caught.
void start_state() {
  glColor4f(0.9f, 0.8f, 0.7f, 0.6f);
  glIndexi(3);
  glPointSize(2);
  glLineWidth(4);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glShadeModel(GL_SMOOTH);
  glViewport(1, 1, 20, 20);
  glScissor(5, 6, 7, 8);
  glClearIndex(2);
  glListBase(5);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
}

TEST(GlAttribStack, EachGroupIsRestoredBitForBit) {
  for (const GroupCase& g : groups()) {
    SCOPED_TRACE(g.name);
    GlContext gl;
    start_state();
    const Values before = g.values();
    glPushAttrib(g.bit);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    g.change();
    EXPECT_NE(g.values(), before) << "the change must reach every group";
    glPopAttrib();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(g.values(), before);
  }
}

TEST(GlAttribStack, AllAttribBitsRestoresEveryGroup) {
  GlContext gl;
  start_state();
  std::vector<Values> before;
  for (const GroupCase& g : groups()) before.push_back(g.values());
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  for (const GroupCase& g : groups()) g.change();
  glPopAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const std::vector<GroupCase> all = groups();
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].values(), before[i]) << all[i].name;
}

TEST(GlAttribStack, StateOutsideThePushedGroupsKeepsItsChange) {
  GlContext gl;
  glPushAttrib(GL_POINT_BIT | GL_SCISSOR_BIT);
  glPointSize(5);
  glLineWidth(3);
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glPopAttrib();
  float v = 0;
  glGetFloatv(GL_POINT_SIZE, &v);
  EXPECT_EQ(v, 1.0f);
  glGetFloatv(GL_LINE_WIDTH, &v);
  EXPECT_EQ(v, 3.0f);
  EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  // The matrices belong to no group.
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glTranslatef(1, 2, 3);
  glPopAttrib();
  float m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 1.0f);
}

TEST(GlAttribStack, NestedPushesRestoreInOrder) {
  GlContext gl;
  glPointSize(2);
  glPushAttrib(GL_POINT_BIT);
  glPointSize(3);
  glPushAttrib(GL_POINT_BIT);
  glPointSize(4);
  GLint depth = 0;
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 2);
  float v = 0;
  glPopAttrib();
  glGetFloatv(GL_POINT_SIZE, &v);
  EXPECT_EQ(v, 3.0f);
  glPopAttrib();
  glGetFloatv(GL_POINT_SIZE, &v);
  EXPECT_EQ(v, 2.0f);
}

TEST(GlAttribStack, DepthLimitsAndErrors) {
  GlContext gl;
  GLint depth = -1;
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 0);
  glPopAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  for (int i = 0; i < 16; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPointSize(7);
  glPushAttrib(GL_POINT_BIT);
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 16);
  // The overflowing push saved nothing: the next pop restores the 16th push.
  glPopAttrib();
  float v = 0;
  glGetFloatv(GL_POINT_SIZE, &v);
  EXPECT_EQ(v, 1.0f);
  for (int i = 0; i < 15; ++i) glPopAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPopAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  // Between glBegin and glEnd: GL_INVALID_OPERATION, nothing pushed.
  glBegin(GL_POINTS);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 0);
}

TEST(GlAttribStack, CompiledIntoDisplayLists) {
  GlContext gl;
  glNewList(1, GL_COMPILE);
  glPushAttrib(GL_POINT_BIT);
  glPointSize(6);
  glEndList();
  GLint depth = -1;
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 0);
  glCallList(1);
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 1);
  glNewList(2, GL_COMPILE);
  glPopAttrib();
  glEndList();
  glCallList(2);
  float v = 0;
  glGetFloatv(GL_POINT_SIZE, &v);
  EXPECT_EQ(v, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlAttribStack, TextureBindingOfADeletedObjectBecomesTheDefault) {
  GlContext gl;
  glBindTexture(GL_TEXTURE_2D, 3);
  glPushAttrib(GL_TEXTURE_BIT);
  glDeleteTextures(1, std::vector<GLuint>{3}.data());
  glPopAttrib();
  GLint bound = -1;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

Values client_values() {
  Values s;
  for (GLenum p : {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
                   GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST,
                   GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT})
    add_get(s, p, 1);
  return s;
}
Values array_values() {
  Values s;
  for (GLenum p : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_INDEX_ARRAY,
                   GL_EDGE_FLAG_ARRAY})
    s.push_back(glIsEnabled(p));
  for (GLenum p : {GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_NORMAL_ARRAY_TYPE,
                   GL_NORMAL_ARRAY_STRIDE, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE,
                   GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE,
                   GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_STRIDE})
    add_get(s, p, 1);
  for (GLenum p : {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
                   GL_TEXTURE_COORD_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER, GL_EDGE_FLAG_ARRAY_POINTER}) {
    GLvoid* ptr = nullptr;
    glGetPointerv(p, &ptr);
    s.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(ptr)));
  }
  return s;
}

// The texture group holds both targets (GL 1.1 table 6.15): the 1D enable, binding
// and the bound 1D object's parameters come back as the 2D ones do.
TEST(GlAttribStack, TextureGroupRestoresTheOneDimensionalTarget) {
  GlContext g;
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_1D, names[0]);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_1D);
  glPushAttrib(GL_TEXTURE_BIT);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_1D, names[1]);
  glDisable(GL_TEXTURE_1D);
  glPopAttrib();
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_1D), GL_TRUE);
  EXPECT_EQ(get_int(GL_TEXTURE_BINDING_1D), static_cast<GLint>(names[0]));
  EXPECT_EQ(tex_parameter_of(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER), GL_NEAREST);
  glDeleteTextures(2, names);
}

TEST(GlClientAttribStack, PixelStoreAndVertexArraysAreRestored) {
  GlContext gl;
  static const float data[64] = {};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glVertexPointer(3, GL_FLOAT, 16, data);
  const Values pixels = client_values();
  const Values arrays = array_values();
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  for (GLenum p : {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST})
    glPixelStorei(p, 1);
  for (GLenum p : {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_UNPACK_ROW_LENGTH,
                   GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS})
    glPixelStorei(p, 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glInterleavedArrays(GL_T4F_C4F_N3F_V4F, 0, data + 1);
  glIndexPointer(GL_SHORT, 6, data + 2);
  glEdgeFlagPointer(5, data + 3);
  glEnableClientState(GL_INDEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  EXPECT_NE(client_values(), pixels);
  EXPECT_NE(array_values(), arrays);
  glPopClientAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(client_values(), pixels);
  EXPECT_EQ(array_values(), arrays);
}

TEST(GlClientAttribStack, EachBitAloneAndTheLimits) {
  GlContext gl;
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glPopClientAttrib();
  GLint v = 0;
  glGetIntegerv(GL_PACK_ALIGNMENT, &v);
  EXPECT_EQ(v, 4);
  EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopClientAttrib();
  glGetIntegerv(GL_PACK_ALIGNMENT, &v);
  EXPECT_EQ(v, 1);
  EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));

  glPopClientAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  for (int i = 0; i < 16; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
  EXPECT_EQ(v, 16);
  // Not compiled: executed at once even in GL_COMPILE mode (GL 1.1 section 5.4), as Mesa.
  for (int i = 0; i < 16; ++i) glPopClientAttrib();
  glNewList(1, GL_COMPILE);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glEndList();
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
  EXPECT_EQ(v, 1);
  glCallList(1);
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
  EXPECT_EQ(v, 1);
}

}  // namespace
}  // namespace softlight::test
