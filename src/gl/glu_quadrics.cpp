// GLU quadrics: spheres, cylinders and (partial) disks drawn through the GL entry
// points. GLU 1.3 section 6 defines their shape, orientation and normals but not the
// tessellation; this one issues the same calls, in the same order, with the same
// single-precision arithmetic as Mesa's libGLU (the SGI sample implementation), so
// that programs render the same vertices and normals, hence the same images. The
// order was checked call by call against Mesa's library.
//
// Conventions shared by all three: slice i is at angle 2 pi i / slices measured from
// +y towards +x (vertex (r sin a, r cos a, z)); caches hold slices + 1 entries with
// the last equal to the first, so strips close exactly.
#include <cmath>

#include "gl/api.hpp"
#include "gl/glu_quadric.hpp"

namespace softlight::gl::api {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Slices and stacks beyond this are clamped, as in Mesa's libGLU.
constexpr int kCacheSize = 240;

// sin and cos of an angle rounded to single precision first, as the sample
// implementation stores angles in GLfloat.
inline float fsin(double angle) { return static_cast<float>(std::sin(static_cast<double>(static_cast<float>(angle)))); }
inline float fcos(double angle) { return static_cast<float>(std::cos(static_cast<double>(static_cast<float>(angle)))); }

inline void normal(float x, float y, float z) { ::glNormal3f(x, y, z); }
inline void vertex(float x, float y, float z) { ::glVertex3f(x, y, z); }
inline void texcoord(float s, float t) { ::glTexCoord2f(s, t); }

}  // namespace

namespace {

// How a quadric is drawn, from its GLU state.
struct QuadricStyle {
  bool outside = true;  // GLU_OUTSIDE: normals point away from the centre
  bool tex = false;     // texture coordinates (gluQuadricTexture GL_TRUE)
  bool smooth = false;  // GLU_SMOOTH: a normal per vertex
  bool flat = false;    // GLU_FLAT: a normal per face; neither: GLU_NONE

  explicit QuadricStyle(const GLUquadric& q)
      : outside(q.orientation == GLU_OUTSIDE),
        tex(q.texture),
        smooth(q.normals == GLU_SMOOTH),
        flat(q.normals == GLU_FLAT) {}
};

// The sphere's sines and cosines. a: around the z axis (slices); b: from +z to -z
// (stacks). 1: vertex positions (b scaled by the radius), 2: vertex normals (b signed
// by the orientation; a is the same as for positions), 3: face normals, half a step
// back (for GLU_FLAT, b signed).
struct SphereTables {
  int slices = 0, stacks = 0;
  float sin1a[kCacheSize], cos1a[kCacheSize], sin1b[kCacheSize], cos1b[kCacheSize];
  float sin2b[kCacheSize], cos2b[kCacheSize];
  float sin3a[kCacheSize], cos3a[kCacheSize], sin3b[kCacheSize], cos3b[kCacheSize];
  const float* sin2a = sin1a;
  const float* cos2a = cos1a;

  SphereTables(double radius, int slices_in, int stacks_in, bool outside) : slices(slices_in), stacks(stacks_in) {
    const float sign = outside ? 1.0f : -1.0f;
    for (int i = 0; i < slices; ++i) {
      const double angle = 2 * kPi * i / slices;
      sin1a[i] = fsin(angle);
      cos1a[i] = fcos(angle);
      const double angle3 = 2 * kPi * (i - 0.5) / slices;
      sin3a[i] = fsin(angle3);
      cos3a[i] = fcos(angle3);
    }
    for (int j = 0; j <= stacks; ++j) {
      const float angle = static_cast<float>(kPi * j / stacks);
      sin2b[j] = sign * static_cast<float>(std::sin(static_cast<double>(angle)));
      cos2b[j] = sign * static_cast<float>(std::cos(static_cast<double>(angle)));
      sin1b[j] = static_cast<float>(radius * std::sin(static_cast<double>(angle)));
      cos1b[j] = static_cast<float>(radius * std::cos(static_cast<double>(angle)));
      const double angle3 = kPi * (j - 0.5) / stacks;
      sin3b[j] = sign * fsin(angle3);
      cos3b[j] = sign * fcos(angle3);
    }
    // The poles are points.
    sin1b[0] = 0;
    sin1b[stacks] = 0;
    sin1a[slices] = sin1a[0];
    cos1a[slices] = cos1a[0];
    sin3a[slices] = sin3a[0];
    cos3a[slices] = cos3a[0];
  }

  SphereTables(const SphereTables&) = delete;  // sin2a and cos2a point into this one
  SphereTables& operator=(const SphereTables&) = delete;

  // The vertex on stack j (0..stacks) at slice i (0..slices).
  void vertex_at(int i, int j) const { vertex(sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]); }
};

// GLU_FILL without texture coordinates: the top (or bottom) cap as a fan around its
// pole. (With them, each apex vertex needs its own coordinate, so the caps are strips.)
void sphere_cap(const SphereTables& t, const QuadricStyle& style, double radius, bool top) {
  const int slices = t.slices, stacks = t.stacks;
  const int ring = top ? 1 : stacks - 1;
  const float ring_sin = t.sin1b[ring], ring_z = t.cos1b[ring];
  float nsin = 0, ncos = 0;
  if (style.flat) {
    nsin = t.sin3b[top ? 1 : stacks];
    ncos = t.cos3b[top ? 1 : stacks];
  } else if (style.smooth) {
    nsin = t.sin2b[ring];
    ncos = t.cos2b[ring];
    // The pole's normal; the bottom one reads the slice cache at index `stacks`, a
    // term that vanishes with sin2b[stacks] (zero when past the slices, as the cache
    // holds nothing there).
    const int k = top ? 0 : stacks;
    const float sa = k <= slices ? t.sin2a[k] : 0.0f, ca = k <= slices ? t.cos2a[k] : 0.0f;
    normal(sa * t.sin2b[k], ca * t.sin2b[k], t.cos2b[k]);
  }
  ::glBegin(GL_TRIANGLE_FAN);
  vertex(0.0f, 0.0f, static_cast<float>(top ? radius : -radius));
  // Walk the ring so that the fan faces outwards (or inwards).
  const bool descending = top == style.outside;
  for (int step = 0; step <= slices; ++step) {
    const int i = descending ? slices - step : step;
    if (style.smooth) {
      normal(t.sin2a[i] * nsin, t.cos2a[i] * nsin, ncos);
    } else if (style.flat) {
      if (descending && i != slices) normal(t.sin3a[i + 1] * nsin, t.cos3a[i + 1] * nsin, ncos);
      if (!descending) normal(t.sin3a[i] * nsin, t.cos3a[i] * nsin, ncos);
    }
    vertex(ring_sin * t.sin1a[i], ring_sin * t.cos1a[i], ring_z);
  }
  ::glEnd();
}

// GLU_FILL: the band between stacks j and j + 1 as one quad strip.
void sphere_band(const SphereTables& t, const QuadricStyle& style, int j) {
  const int slices = t.slices, stacks = t.stacks;
  float n3s = 0, n3c = 0, n4s = 0, n4c = 0;
  if (style.flat) {
    n4s = t.sin3b[j + 1];
    n4c = t.cos3b[j + 1];
  } else if (style.smooth) {
    const int first = style.outside ? j + 1 : j, second = style.outside ? j : j + 1;
    n3s = t.sin2b[first];
    n3c = t.cos2b[first];
    n4s = t.sin2b[second];
    n4c = t.cos2b[second];
  }
  // Stack j + 1 first for GLU_OUTSIDE, j first for GLU_INSIDE.
  const int lead = style.outside ? j + 1 : j, trail = style.outside ? j : j + 1;
  ::glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= slices; ++i) {
    if (style.smooth) normal(t.sin2a[i] * n3s, t.cos2a[i] * n3s, n3c);
    const float s = 1 - static_cast<float>(i) / slices;
    if (style.tex) texcoord(s, 1 - static_cast<float>(lead) / stacks);
    t.vertex_at(i, lead);
    if (style.smooth) normal(t.sin2a[i] * n4s, t.cos2a[i] * n4s, n4c);
    if (style.flat) normal(t.sin3a[i] * n4s, t.cos3a[i] * n4s, n4c);
    if (style.tex) texcoord(s, 1 - static_cast<float>(trail) / stacks);
    t.vertex_at(i, trail);
  }
  ::glEnd();
}

void sphere_fill(const SphereTables& t, const QuadricStyle& style, double radius) {
  int start = 0, finish = t.stacks;
  if (!style.tex) {
    start = 1;
    finish = t.stacks - 1;
    sphere_cap(t, style, radius, true);
    sphere_cap(t, style, radius, false);
  }
  for (int j = start; j < finish; ++j) sphere_band(t, style, j);
}

// GLU_POINT: every vertex once, poles included slices times.
void sphere_points(const SphereTables& t, const QuadricStyle& style) {
  ::glBegin(GL_POINTS);
  for (int j = 0; j <= t.stacks; ++j) {
    for (int i = 0; i < t.slices; ++i) {
      if (style.smooth || style.flat) normal(t.sin2a[i] * t.sin2b[j], t.cos2a[i] * t.sin2b[j], t.cos2b[j]);
      if (style.tex) texcoord(1 - static_cast<float>(i) / t.slices, 1 - static_cast<float>(j) / t.stacks);
      t.vertex_at(i, j);
    }
  }
  ::glEnd();
}

// GLU_LINE and GLU_SILHOUETTE: rings of latitude, then meridians.
void sphere_lines(const SphereTables& t, const QuadricStyle& style) {
  for (int j = 1; j < t.stacks; ++j) {
    ::glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= t.slices; ++i) {
      if (style.flat) normal(t.sin3a[i] * t.sin2b[j], t.cos3a[i] * t.sin2b[j], t.cos2b[j]);
      if (style.smooth) normal(t.sin2a[i] * t.sin2b[j], t.cos2a[i] * t.sin2b[j], t.cos2b[j]);
      if (style.tex) texcoord(1 - static_cast<float>(i) / t.slices, 1 - static_cast<float>(j) / t.stacks);
      t.vertex_at(i, j);
    }
    ::glEnd();
  }
  for (int i = 0; i < t.slices; ++i) {
    const float sa = t.sin1a[i], ca = t.cos1a[i];
    ::glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= t.stacks; ++j) {
      if (style.flat) normal(sa * t.sin3b[j], ca * t.sin3b[j], t.cos3b[j]);
      if (style.smooth) normal(sa * t.sin2b[j], ca * t.sin2b[j], t.cos2b[j]);
      if (style.tex) texcoord(1 - static_cast<float>(i) / t.slices, 1 - static_cast<float>(j) / t.stacks);
      vertex(sa * t.sin1b[j], ca * t.sin1b[j], t.cos1b[j]);
    }
    ::glEnd();
  }
}

}  // namespace

void gluSphere(GLUquadric* q, GLdouble radius, GLint slices, GLint stacks) {
  if (!q) return;
  if (slices >= kCacheSize) slices = kCacheSize - 1;
  if (stacks >= kCacheSize) stacks = kCacheSize - 1;
  if (slices < 2 || stacks < 1 || radius < 0.0) return q->error(GLU_INVALID_VALUE);
  const QuadricStyle style(*q);
  const SphereTables tables(radius, slices, stacks, style.outside);
  switch (q->draw_style) {
    case GLU_FILL: sphere_fill(tables, style, radius); break;
    case GLU_POINT: sphere_points(tables, style); break;
    default: sphere_lines(tables, style); break;
  }
}

void gluCylinder(GLUquadric* q, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks) {
  if (!q) return;
  if (slices >= kCacheSize) slices = kCacheSize - 1;
  if (slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0) return q->error(GLU_INVALID_VALUE);
  // The side's normal leans by the cone's slope: (h, dr) / length in the (radial, z)
  // plane.
  const float delta_radius = static_cast<float>(base - top);
  const float length = static_cast<float>(std::sqrt(delta_radius * delta_radius + height * height));
  if (length == 0.0f) return q->error(GLU_INVALID_VALUE);
  const bool outside = q->orientation == GLU_OUTSIDE;
  const bool tex = q->texture;
  const float z_normal = delta_radius / length;
  const float xy_ratio = static_cast<float>(height / length);

  float sin1[kCacheSize], cos1[kCacheSize], sin2[kCacheSize], cos2[kCacheSize], sin3[kCacheSize], cos3[kCacheSize];
  // Products with the sines are taken in double precision, then rounded once.
  for (int i = 0; i < slices; ++i) {
    const double angle = static_cast<float>(2 * kPi * i / slices);
    const double s = std::sin(angle), c = std::cos(angle);
    sin1[i] = static_cast<float>(s);
    cos1[i] = static_cast<float>(c);
    const double ratio = outside ? xy_ratio : -xy_ratio;
    sin2[i] = static_cast<float>(ratio * s);
    cos2[i] = static_cast<float>(ratio * c);
    const double angle3 = static_cast<float>(2 * kPi * (i - 0.5) / slices);
    sin3[i] = static_cast<float>(ratio * std::sin(angle3));
    cos3[i] = static_cast<float>(ratio * std::cos(angle3));
  }
  sin1[slices] = sin1[0];
  cos1[slices] = cos1[0];
  sin2[slices] = sin2[0];
  cos2[slices] = cos2[0];
  sin3[slices] = sin3[0];
  cos3[slices] = cos3[0];
  const GLenum normals = q->normals;
  const bool smooth = normals == GLU_SMOOTH, flat = normals == GLU_FLAT;
  auto z_at = [&](int j) { return static_cast<float>(j * height / stacks); };
  auto radius_at = [&](int j) { return static_cast<float>(base - delta_radius * (static_cast<float>(j) / stacks)); };
  auto ring = [&](int j) {
    const float z = z_at(j), r = radius_at(j);
    ::glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      if (flat) normal(sin3[i], cos3[i], z_normal);
      if (smooth) normal(sin2[i], cos2[i], z_normal);
      if (tex) texcoord(1 - static_cast<float>(i) / slices, static_cast<float>(j) / stacks);
      vertex(r * sin1[i], r * cos1[i], z);
    }
    ::glEnd();
  };

  // The vertices of slice i along the length, bottom to top (points and lines).
  auto lengthwise = [&](int i) {
    for (int j = 0; j <= stacks; ++j) {
      const float r = radius_at(j);
      if (tex) texcoord(1 - static_cast<float>(i) / slices, static_cast<float>(j) / stacks);
      vertex(r * sin1[i], r * cos1[i], z_at(j));
    }
  };

  switch (q->draw_style) {
    case GLU_FILL:
      for (int j = 0; j < stacks; ++j) {
        const float z_low = z_at(j), z_high = z_at(j + 1);
        const float r_low = radius_at(j), r_high = radius_at(j + 1);
        ::glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (flat) normal(sin3[i], cos3[i], z_normal);
          if (smooth) normal(sin2[i], cos2[i], z_normal);
          const float s = 1 - static_cast<float>(i) / slices;
          const float t_low = static_cast<float>(j) / stacks, t_high = static_cast<float>(j + 1) / stacks;
          if (outside) {
            if (tex) texcoord(s, t_low);
            vertex(r_low * sin1[i], r_low * cos1[i], z_low);
            if (tex) texcoord(s, t_high);
            vertex(r_high * sin1[i], r_high * cos1[i], z_high);
          } else {
            if (tex) texcoord(s, t_high);
            vertex(r_high * sin1[i], r_high * cos1[i], z_high);
            if (tex) texcoord(s, t_low);
            vertex(r_low * sin1[i], r_low * cos1[i], z_low);
          }
        }
        ::glEnd();
      }
      break;
    case GLU_POINT:
      ::glBegin(GL_POINTS);
      for (int i = 0; i < slices; ++i) {
        if (smooth || flat) normal(sin2[i], cos2[i], z_normal);
        lengthwise(i);
      }
      ::glEnd();
      break;
    default:  // GLU_LINE: inner rings, then (with GLU_SILHOUETTE too) the end rings and lengthwise lines
      if (q->draw_style == GLU_LINE)
        for (int j = 1; j < stacks; ++j) ring(j);
      ring(0);
      ring(stacks);
      for (int i = 0; i < slices; ++i) {
        if (smooth || flat) normal(sin2[i], cos2[i], 0.0f);
        ::glBegin(GL_LINE_STRIP);
        lengthwise(i);
        ::glEnd();
      }
      break;
  }
}

void gluPartialDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start,
                    GLdouble sweep) {
  if (!q) return;
  if (slices >= kCacheSize) slices = kCacheSize - 1;
  if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) return q->error(GLU_INVALID_VALUE);
  if (sweep < -360.0) sweep = 360.0;
  if (sweep > 360.0) sweep = 360.0;
  if (sweep < 0) {
    start += sweep;
    sweep = -sweep;
  }
  const bool full = sweep == 360.0;
  const int radial_lines = full ? slices : slices + 1;
  const float delta_radius = static_cast<float>(outer - inner);
  const bool outside = q->orientation == GLU_OUTSIDE;
  const bool tex = q->texture;

  float sin1[kCacheSize], cos1[kCacheSize];
  const float angle_offset = static_cast<float>(start / 180.0 * kPi);
  for (int i = 0; i <= slices; ++i) {
    const float angle = static_cast<float>(angle_offset + ((kPi * sweep) / 180.0) * i / slices);
    sin1[i] = static_cast<float>(std::sin(static_cast<double>(angle)));
    cos1[i] = static_cast<float>(std::cos(static_cast<double>(angle)));
  }
  if (full) {
    sin1[slices] = sin1[0];
    cos1[slices] = cos1[0];
  }
  if (q->normals == GLU_FLAT || q->normals == GLU_SMOOTH) normal(0.0f, 0.0f, outside ? 1.0f : -1.0f);
  auto radius_at = [&](int j) { return static_cast<float>(outer - delta_radius * (static_cast<float>(j) / loops)); };
  auto tex_radius = [&](float r) { return static_cast<float>(r / outer / 2); };
  auto disk_vertex = [&](float r, float t, int i) {
    if (tex) texcoord(t * sin1[i] + 0.5f, t * cos1[i] + 0.5f);
    vertex(r * sin1[i], r * cos1[i], 0.0f);
  };
  auto ring = [&](int j) {
    const float r = radius_at(j);
    const float t = tex ? tex_radius(r) : 0.0f;
    ::glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) disk_vertex(r, t, i);
    ::glEnd();
  };
  auto spoke = [&](int i) {
    ::glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j) {
      const float r = radius_at(j);
      disk_vertex(r, tex ? tex_radius(r) : 0.0f, i);
    }
    ::glEnd();
  };

  switch (q->draw_style) {
    case GLU_FILL: {
      int finish = loops;
      if (inner == 0.0) {
        // The innermost loop is a fan around the centre.
        finish = loops - 1;
        ::glBegin(GL_TRIANGLE_FAN);
        if (tex) texcoord(0.5f, 0.5f);
        vertex(0.0f, 0.0f, 0.0f);
        const float r = radius_at(loops - 1);
        const float t = tex ? tex_radius(r) : 0.0f;
        for (int step = 0; step <= slices; ++step) disk_vertex(r, t, outside ? slices - step : step);
        ::glEnd();
      }
      for (int j = 0; j < finish; ++j) {
        const float r_low = radius_at(j), r_high = radius_at(j + 1);
        const float t_low = tex ? tex_radius(r_low) : 0.0f, t_high = tex ? tex_radius(r_high) : 0.0f;
        ::glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (outside) {
            disk_vertex(r_low, t_low, i);
            disk_vertex(r_high, t_high, i);
          } else {
            disk_vertex(r_high, t_high, i);
            disk_vertex(r_low, t_low, i);
          }
        }
        ::glEnd();
      }
      break;
    }
    case GLU_POINT:
      ::glBegin(GL_POINTS);
      for (int i = 0; i < radial_lines; ++i)
        for (int j = 0; j <= loops; ++j) {
          const float r = radius_at(j);
          disk_vertex(r, tex ? tex_radius(r) : 0.0f, i);
        }
      ::glEnd();
      break;
    case GLU_LINE:
      if (inner == outer) {
        ::glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (tex) texcoord(sin1[i] / 2 + 0.5f, cos1[i] / 2 + 0.5f);
          vertex(static_cast<float>(inner * sin1[i]), static_cast<float>(inner * cos1[i]), 0.0f);
        }
        ::glEnd();
        break;
      }
      for (int j = 0; j <= loops; ++j) ring(j);
      for (int i = 0; i < radial_lines; ++i) spoke(i);
      break;
    default:  // GLU_SILHOUETTE: the boundary only
      if (sweep < 360.0) {
        spoke(0);
        spoke(slices);
      }
      ring(0);
      if (inner != outer) ring(loops);
      break;
  }
}

void gluDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
  api::gluPartialDisk(q, inner, outer, slices, loops, 0.0, 360.0);
}

}  // namespace softlight::gl::api
