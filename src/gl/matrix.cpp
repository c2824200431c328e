// Matrix stacks and transformations (GL 2.1 section 2.11). Matrices are stored in
// single precision like Mesa's; the d forms convert their arguments.
#include <cmath>

#include "core/clamp.hpp"
#include "gl/api.hpp"
#include "gl/commands.hpp"

namespace softlight::gl {

namespace {

// A change to the projection matrix changes Frame::clip_from_eye, which every draw of
// a Frame shares: render what was drawn with the old one first.
MatrixStack& stack_for_change(Context& c) {
  if (c.matrix_mode == GL_PROJECTION) c.frame_state_changing();
  return c.current_stack();
}

Mat4 from_doubles(const double* v) {
  Mat4 m;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m.m[col][row] = static_cast<float>(v[col * 4 + row]);
  return m;
}

}  // namespace

void matrix_mode(Context& c, GLenum mode) {
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return c.set_error(GL_INVALID_ENUM);
  c.matrix_mode = mode;
}

void load_identity(Context& c) {
  stack_for_change(c).top() = Mat4{};
}

void load_matrix(Context& c, const Mat4& m) {
  stack_for_change(c).top() = m;
}

void mult_matrix(Context& c, const Mat4& m) {
  MatrixStack& s = stack_for_change(c);
  s.top() = s.top() * m;
}

void push_matrix(Context& c) {
  MatrixStack& s = c.current_stack();
  if (static_cast<int>(s.matrices.size()) >= s.max_depth) return c.set_error(GL_STACK_OVERFLOW);
  s.matrices.push_back(s.top());
}

void pop_matrix(Context& c) {
  MatrixStack& s = c.current_stack();
  if (s.matrices.size() <= 1) return c.set_error(GL_STACK_UNDERFLOW);
  if (c.matrix_mode == GL_PROJECTION) c.frame_state_changing();
  s.matrices.pop_back();
}

void translate(Context& c, float x, float y, float z) {
  Mat4 t;
  t.m[3][0] = x;
  t.m[3][1] = y;
  t.m[3][2] = z;
  mult_matrix(c, t);
}

void scale(Context& c, float x, float y, float z) {
  Mat4 s;
  s.m[0][0] = x;
  s.m[1][1] = y;
  s.m[2][2] = z;
  mult_matrix(c, s);
}

void rotate(Context& c, float degrees, float x, float y, float z) {
  // The glRotate reference page's matrix, for the normalized axis. A zero axis leaves
  // the matrix unchanged, as Mesa does.
  const double len = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
  if (!(len > 0.0)) {
    if (std::isnan(len) || std::isnan(degrees)) {
      Mat4 nan_matrix;
      for (auto& col : nan_matrix.m)
        for (float& v : col) v = NAN;
      mult_matrix(c, nan_matrix);
    }
    return;
  }
  const double ax = x / len, ay = y / len, az = z / len;
  const double a = degrees * (3.14159265358979323846 / 180.0);
  const double s = std::sin(a), co = std::cos(a), t = 1.0 - co;
  Mat4 r;
  r.m[0][0] = static_cast<float>(ax * ax * t + co);
  r.m[0][1] = static_cast<float>(ay * ax * t + az * s);
  r.m[0][2] = static_cast<float>(ax * az * t - ay * s);
  r.m[1][0] = static_cast<float>(ax * ay * t - az * s);
  r.m[1][1] = static_cast<float>(ay * ay * t + co);
  r.m[1][2] = static_cast<float>(ay * az * t + ax * s);
  r.m[2][0] = static_cast<float>(ax * az * t + ay * s);
  r.m[2][1] = static_cast<float>(ay * az * t - ax * s);
  r.m[2][2] = static_cast<float>(az * az * t + co);
  mult_matrix(c, r);
}

void frustum(Context& c, double l, double r, double b, double t, double n, double f) {
  // glFrustum reference page: the errors, then the matrix.
  if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) return c.set_error(GL_INVALID_VALUE);
  double m[16] = {};
  m[0] = 2.0 * n / (r - l);
  m[5] = 2.0 * n / (t - b);
  m[8] = (r + l) / (r - l);
  m[9] = (t + b) / (t - b);
  m[10] = -(f + n) / (f - n);
  m[11] = -1.0;
  m[14] = -2.0 * f * n / (f - n);
  mult_matrix(c, from_doubles(m));
}

void ortho(Context& c, double l, double r, double b, double t, double n, double f) {
  if (l == r || b == t || n == f) return c.set_error(GL_INVALID_VALUE);
  double m[16] = {};
  m[0] = 2.0 / (r - l);
  m[5] = 2.0 / (t - b);
  m[10] = -2.0 / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n);
  m[15] = 1.0;
  mult_matrix(c, from_doubles(m));
}

void viewport(Context& c, GLint x, GLint y, GLsizei w, GLsizei h) {
  if (w < 0 || h < 0) return c.set_error(GL_INVALID_VALUE);
  c.frame_state_changing();
  // Sizes are clamped to GL_MAX_VIEWPORT_DIMS (GL 2.1 section 2.11.1).
  c.viewport[0] = x;
  c.viewport[1] = y;
  c.viewport[2] = std::min(w, kMaxViewportSide);
  c.viewport[3] = std::min(h, kMaxViewportSide);
}

void depth_range(Context& c, double n, double f) {
  c.frame_state_changing();
  c.depth_range[0] = static_cast<float>(clamp01(n));
  c.depth_range[1] = static_cast<float>(clamp01(f));
}

namespace api {

void glMatrixMode(Context& c, GLenum mode) {
  SL_RECORD(Op::kMatrixMode, W(mode));
  matrix_mode(c, mode);
}
void glLoadIdentity(Context& c) {
  SL_RECORD(Op::kLoadIdentity);
  load_identity(c);
}

#define SL_MATRIX_WORDS(m)                                                                                  \
  W(m.m[0][0]), W(m.m[0][1]), W(m.m[0][2]), W(m.m[0][3]), W(m.m[1][0]), W(m.m[1][1]), W(m.m[1][2]),          \
      W(m.m[1][3]), W(m.m[2][0]), W(m.m[2][1]), W(m.m[2][2]), W(m.m[2][3]), W(m.m[3][0]), W(m.m[3][1]),     \
      W(m.m[3][2]), W(m.m[3][3])

void glLoadMatrixf(Context& c, const GLfloat* v) {
  if (!v) return;
  const Mat4 m = Mat4::from_column_major(v);
  SL_RECORD(Op::kLoadMatrix, SL_MATRIX_WORDS(m));
  load_matrix(c, m);
}
void glLoadMatrixd(Context& c, const GLdouble* v) {
  if (!v) return;
  const Mat4 m = from_doubles(v);
  SL_RECORD(Op::kLoadMatrix, SL_MATRIX_WORDS(m));
  load_matrix(c, m);
}
void glMultMatrixf(Context& c, const GLfloat* v) {
  if (!v) return;
  const Mat4 m = Mat4::from_column_major(v);
  SL_RECORD(Op::kMultMatrix, SL_MATRIX_WORDS(m));
  mult_matrix(c, m);
}
void glMultMatrixd(Context& c, const GLdouble* v) {
  if (!v) return;
  const Mat4 m = from_doubles(v);
  SL_RECORD(Op::kMultMatrix, SL_MATRIX_WORDS(m));
  mult_matrix(c, m);
}
void glPushMatrix(Context& c) {
  SL_RECORD(Op::kPushMatrix);
  push_matrix(c);
}
void glPopMatrix(Context& c) {
  SL_RECORD(Op::kPopMatrix);
  pop_matrix(c);
}
void glTranslatef(Context& c, GLfloat x, GLfloat y, GLfloat z) {
  SL_RECORD(Op::kTranslate, W(x), W(y), W(z));
  translate(c, x, y, z);
}
void glTranslated(Context& c, GLdouble x, GLdouble y, GLdouble z) {
  glTranslatef(c, static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void glScalef(Context& c, GLfloat x, GLfloat y, GLfloat z) {
  SL_RECORD(Op::kScale, W(x), W(y), W(z));
  scale(c, x, y, z);
}
void glScaled(Context& c, GLdouble x, GLdouble y, GLdouble z) {
  glScalef(c, static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void glRotatef(Context& c, GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  SL_RECORD(Op::kRotate, W(a), W(x), W(y), W(z));
  rotate(c, a, x, y, z);
}
void glRotated(Context& c, GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  glRotatef(c, static_cast<float>(a), static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

// Doubles are recorded as two words each, low half first.
#define SL_DOUBLE_WORDS(d) W(static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(d))), \
                           W(static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(d) >> 32))

void glFrustum(Context& c, GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  SL_RECORD(Op::kFrustum, SL_DOUBLE_WORDS(l), SL_DOUBLE_WORDS(r), SL_DOUBLE_WORDS(b), SL_DOUBLE_WORDS(t),
            SL_DOUBLE_WORDS(n), SL_DOUBLE_WORDS(f));
  frustum(c, l, r, b, t, n, f);
}
void glOrtho(Context& c, GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  SL_RECORD(Op::kOrtho, SL_DOUBLE_WORDS(l), SL_DOUBLE_WORDS(r), SL_DOUBLE_WORDS(b), SL_DOUBLE_WORDS(t),
            SL_DOUBLE_WORDS(n), SL_DOUBLE_WORDS(f));
  ortho(c, l, r, b, t, n, f);
}
void glViewport(Context& c, GLint x, GLint y, GLsizei w, GLsizei h) {
  SL_RECORD(Op::kViewport, W(static_cast<std::uint32_t>(x)), W(static_cast<std::uint32_t>(y)),
            W(static_cast<std::uint32_t>(w)), W(static_cast<std::uint32_t>(h)));
  viewport(c, x, y, w, h);
}
void glDepthRange(Context& c, GLclampd n, GLclampd f) {
  SL_RECORD(Op::kDepthRange, SL_DOUBLE_WORDS(n), SL_DOUBLE_WORDS(f));
  depth_range(c, n, f);
}

}  // namespace api
}  // namespace softlight::gl
