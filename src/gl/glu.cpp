// GLU 1.3: matrix and projection helpers, error strings and the quadric object's
// state (glu_quadrics.cpp draws them). Like any GLU, it works through the public GL
// entry points.
#include <GL/glu.h>

#include <cmath>
#include <cstring>
#include <string_view>

#include "gl/api.hpp"
#include "gl/glu_quadric.hpp"

namespace softlight::gl::api {

namespace {

constexpr double kPi = 3.14159265358979323846;

void identity(double m[16]) {
  for (int i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0 : 0.0;
}

// out = a * b for column-major 4x4 matrices.
void multiply(const double a[16], const double b[16], double out[16]) {
  double r[16];
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      r[col * 4 + row] = s;
    }
  std::memcpy(out, r, sizeof r);
}

void transform(const double m[16], const double in[4], double out[4]) {
  for (int row = 0; row < 4; ++row)
    out[row] = m[row] * in[0] + m[4 + row] * in[1] + m[8 + row] * in[2] + m[12 + row] * in[3];
}

// Gauss-Jordan with partial pivoting; false when singular.
bool invert(const double m[16], double out[16]) {
  double a[4][8];
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      a[row][col] = m[col * 4 + row];
      a[row][col + 4] = row == col ? 1.0 : 0.0;
    }
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int row = col + 1; row < 4; ++row)
      if (std::fabs(a[row][col]) > std::fabs(a[pivot][col])) pivot = row;
    if (a[pivot][col] == 0.0) return false;
    if (pivot != col)
      for (int k = 0; k < 8; ++k) std::swap(a[pivot][k], a[col][k]);
    const double inv = 1.0 / a[col][col];
    for (int k = 0; k < 8; ++k) a[col][k] *= inv;
    for (int row = 0; row < 4; ++row) {
      if (row == col) continue;
      const double f = a[row][col];
      if (f == 0.0) continue;
      for (int k = 0; k < 8; ++k) a[row][k] -= f * a[col][k];
    }
  }
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) out[col * 4 + row] = a[row][col + 4];
  return true;
}

void normalize3(float v[3]) {
  const float r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (r == 0.0f) return;
  v[0] /= r;
  v[1] /= r;
  v[2] /= r;
}

void cross3(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

void gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
  const double half = fovy / 2 * kPi / 180;
  const double depth = zFar - zNear;
  const double sine = std::sin(half);
  // Degenerate requests leave the matrix unchanged (as Mesa's libGLU does).
  if (depth == 0 || sine == 0 || aspect == 0) return;
  const double cotangent = std::cos(half) / sine;
  double m[16];
  identity(m);
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(zFar + zNear) / depth;
  m[11] = -1;
  m[14] = -2 * zNear * zFar / depth;
  m[15] = 0;
  ::glMultMatrixd(m);
}

void gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY, GLdouble centerZ,
               GLdouble upX, GLdouble upY, GLdouble upZ) {
  // Single precision for the basis, then a double translation: Mesa's libGLU order.
  float forward[3] = {static_cast<float>(centerX - eyeX), static_cast<float>(centerY - eyeY),
                      static_cast<float>(centerZ - eyeZ)};
  float up[3] = {static_cast<float>(upX), static_cast<float>(upY), static_cast<float>(upZ)};
  float side[3];
  normalize3(forward);
  cross3(forward, up, side);
  normalize3(side);
  cross3(side, forward, up);
  float m[16];
  for (int i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
  for (int k = 0; k < 3; ++k) {
    m[k * 4 + 0] = side[k];
    m[k * 4 + 1] = up[k];
    m[k * 4 + 2] = -forward[k];
  }
  ::glMultMatrixf(m);
  ::glTranslated(-eyeX, -eyeY, -eyeZ);
}

void gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  ::glOrtho(left, right, bottom, top, -1, 1);
}

GLint gluProject(GLdouble objX, GLdouble objY, GLdouble objZ, const GLdouble* model, const GLdouble* proj,
                 const GLint* view, GLdouble* winX, GLdouble* winY, GLdouble* winZ) {
  if (!model || !proj || !view || !winX || !winY || !winZ) return GL_FALSE;
  const double in[4] = {objX, objY, objZ, 1.0};
  double eye[4], clip[4];
  transform(model, in, eye);
  transform(proj, eye, clip);
  if (clip[3] == 0.0) return GL_FALSE;
  const double x = clip[0] / clip[3], y = clip[1] / clip[3], z = clip[2] / clip[3];
  *winX = view[0] + (x * 0.5 + 0.5) * view[2];
  *winY = view[1] + (y * 0.5 + 0.5) * view[3];
  *winZ = z * 0.5 + 0.5;
  return GL_TRUE;
}

GLint gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ, const GLdouble* model, const GLdouble* proj,
                   const GLint* view, GLdouble* objX, GLdouble* objY, GLdouble* objZ) {
  if (!model || !proj || !view || !objX || !objY || !objZ) return GL_FALSE;
  double clip_from_obj[16], inv[16];
  multiply(proj, model, clip_from_obj);
  if (!invert(clip_from_obj, inv)) return GL_FALSE;
  if (view[2] == 0 || view[3] == 0) return GL_FALSE;
  const double in[4] = {(winX - view[0]) / view[2] * 2 - 1, (winY - view[1]) / view[3] * 2 - 1, winZ * 2 - 1, 1.0};
  double out[4];
  transform(inv, in, out);
  if (out[3] == 0.0) return GL_FALSE;
  *objX = out[0] / out[3];
  *objY = out[1] / out[3];
  *objZ = out[2] / out[3];
  return GL_TRUE;
}

namespace {

// Errors GLU 1.3 names beyond <GL/gl.h>'s GL 1.1 ones: later GL errors, and the
// tessellator's (GLU_TESS_ERROR1..6) and NURBS renderer's (GLU_NURBS_ERROR1..37)
// numbered errors.
constexpr GLenum kGlInvalidFramebufferOperation = 0x0506;
constexpr GLenum kGlTableTooLarge = 0x8031;
constexpr GLenum kGluTessError1 = 100151;
constexpr GLenum kGluNurbsError1 = 100251;

// The text of each error, as Mesa's libGLU 9 gives it (tests/gl/glu_test.cpp checks
// this table against that library).
constexpr const char* kTessErrors[] = {
    "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    "gluTessBeginContour() must precede a gluTessEndContour()",
    "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    "gluTessEndContour() must follow a gluTessBeginContour()",
    "a coordinate is too large",
    "need combine callback",
};
constexpr const char* kNurbsErrors[] = {
    "spline order un-supported",
    "too few knots",
    "valid knot range is empty",
    "decreasing knot sequence knot",
    "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()",
    "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data",
    "can't draw piecewise linear trimming curves",
    "missing or extra domain data",
    "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()",
    "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve",
    "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()",
    "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve",
    "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice",
    "piecewise linear trimming curve and nurbs curve mixed",
    "improper usage of trim data type",
    "nurbs curve referenced twice",
    "nurbs curve and piecewise linear trimming curve mixed",
    "nurbs surface referenced twice",
    "invalid property",
    "gluEndSurface() must follow gluBeginSurface()",
    "intersecting or misoriented trim curves",
    "intersecting trim curves",
    "UNUSED",
    "unconnected trim curves",
    "unknown knot error",
    "negative vertex count encountered",
    "negative byte-stride encounteed",
    "unknown type descriptor",
    "null control point reference",
    "duplicate point on piecewise linear trimming curve",
};

const GLubyte* text(const char* s) { return reinterpret_cast<const GLubyte*>(s); }

}  // namespace

const GLubyte* gluErrorString(GLenum error) {
  constexpr GLenum kTessCount = sizeof kTessErrors / sizeof kTessErrors[0];
  constexpr GLenum kNurbsCount = sizeof kNurbsErrors / sizeof kNurbsErrors[0];
  if (error >= kGluTessError1 && error < kGluTessError1 + kTessCount) return text(kTessErrors[error - kGluTessError1]);
  if (error >= kGluNurbsError1 && error < kGluNurbsError1 + kNurbsCount)
    return text(kNurbsErrors[error - kGluNurbsError1]);
  switch (error) {
    case GL_NO_ERROR: return text("no error");
    case GL_INVALID_ENUM:
    case GLU_INVALID_ENUM: return text("invalid enumerant");
    case GL_INVALID_VALUE:
    case GLU_INVALID_VALUE: return text("invalid value");
    case GL_INVALID_OPERATION:
    case GLU_INVALID_OPERATION: return text("invalid operation");
    case GL_STACK_OVERFLOW: return text("stack overflow");
    case GL_STACK_UNDERFLOW: return text("stack underflow");
    case GL_OUT_OF_MEMORY:
    case GLU_OUT_OF_MEMORY: return text("out of memory");
    case kGlInvalidFramebufferOperation: return text("invalid framebuffer operation");
    case kGlTableTooLarge: return text("table too large");
    case GLU_INCOMPATIBLE_GL_VERSION: return text("incompatible gl version");
    default: return nullptr;
  }
}

const GLubyte* gluGetString(GLenum name) {
  switch (name) {
    case GLU_VERSION: return text("1.3");
    // GLU's own extensions (the NURBS tessellator's and object-space tessellation's
    // additions) are not implemented.
    case GLU_EXTENSIONS: return text("");
    default: return nullptr;
  }
}

// GLU 1.3 section 2: true when extName is one of the space-separated names of
// extString, whole (a name that is only a prefix or part of another does not match).
GLboolean gluCheckExtension(const GLubyte* extName, const GLubyte* extString) {
  if (!extName || !extString) return GL_FALSE;
  const std::string_view name(reinterpret_cast<const char*>(extName));
  std::string_view rest(reinterpret_cast<const char*>(extString));
  if (name.empty() || name.find(' ') != std::string_view::npos) return GL_FALSE;
  while (!rest.empty()) {
    const std::size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return GL_TRUE;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return GL_FALSE;
}

// GLU 1.3 section 4.1: the projection that maps the delX x delY window region centred on
// (x, y) onto the whole viewport, multiplied onto the current matrix. A region of no
// positive size leaves the matrix unchanged.
void gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint* viewport) {
  if (!viewport || !(delX > 0) || !(delY > 0)) return;
  ::glTranslated((viewport[2] - 2 * (x - viewport[0])) / delX, (viewport[3] - 2 * (y - viewport[1])) / delY, 0);
  ::glScaled(viewport[2] / delX, viewport[3] / delY, 1);
}

// ---------------------------------------------------------------------------------------
// Quadrics.

GLUquadric* gluNewQuadric() { return new (std::nothrow) GLUquadric; }

void gluDeleteQuadric(GLUquadric* q) { delete q; }

void gluQuadricNormals(GLUquadric* q, GLenum normals) {
  if (!q) return;
  if (normals != GLU_SMOOTH && normals != GLU_FLAT && normals != GLU_NONE) return q->error(GLU_INVALID_ENUM);
  q->normals = normals;
}

void gluQuadricOrientation(GLUquadric* q, GLenum orientation) {
  if (!q) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE) return q->error(GLU_INVALID_ENUM);
  q->orientation = orientation;
}

void gluQuadricDrawStyle(GLUquadric* q, GLenum style) {
  if (!q) return;
  if (style != GLU_POINT && style != GLU_LINE && style != GLU_FILL && style != GLU_SILHOUETTE)
    return q->error(GLU_INVALID_ENUM);
  q->draw_style = style;
}

void gluQuadricTexture(GLUquadric* q, GLboolean texture) {
  if (q) q->texture = texture != GL_FALSE;
}

void gluQuadricCallback(GLUquadric* q, GLenum which, _GLUfuncptr fn) {
  if (!q || which != GLU_ERROR) return;
  q->error_callback = reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(fn);
}

}  // namespace softlight::gl::api
