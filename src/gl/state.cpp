// Enables, lighting, materials and the rasterization state, and their translation
// into the engine's DrawState (lights in eye space as EyeLight, Material front/back).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "gl/api.hpp"
#include "gl/commands.hpp"

namespace softlight::gl {

Context::Context(ColorFormat f, int depth, int stencil, int accum, std::shared_ptr<ListStore> store)
    : format(f), depth_bits(depth), stencil_bits(stencil), accum_bits(accum), list_store(std::move(store)) {
  modelview.max_depth = kModelviewStackDepth;
  projection.max_depth = kProjectionStackDepth;
  texture.max_depth = kTextureStackDepth;
  // GL 2.1 table 6.11: light 0 is white, the others black.
  lights[0].diffuse = {1, 1, 1, 1};
  lights[0].specular = {1, 1, 1, 1};
}

Context::~Context() = default;

MatrixStack& Context::current_stack() {
  switch (matrix_mode) {
    case GL_PROJECTION: return projection;
    case GL_TEXTURE: return texture;
    default: return modelview;
  }
}

void Context::apply_color_material() {
  if (!color_material) return;
  const bool front = color_material_face != GL_BACK;
  const bool back = color_material_face != GL_FRONT;
  for (int side = 0; side < 2; ++side) {
    if ((side == 0 && !front) || (side == 1 && !back)) continue;
    MaterialState& m = material[side];
    switch (color_material_mode) {
      case GL_EMISSION: m.emission = color; break;
      case GL_AMBIENT: m.ambient = color; break;
      case GL_DIFFUSE: m.diffuse = color; break;
      case GL_SPECULAR: m.specular = color; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = color; break;
      default: break;
    }
  }
  state_changed();
}

namespace {

Material to_material(const MaterialState& m) {
  Material r;
  r.ambient = m.ambient.xyz();
  r.diffuse = m.diffuse;
  r.specular = m.specular.xyz();
  r.emission = m.emission.xyz();
  r.shininess = m.shininess;
  return r;
}

// A GL light as the engine's EyeLight. GL stores the position homogeneously and the
// spot direction unnormalized; the engine wants a unit direction for w = 0, a point
// otherwise, and a unit spot direction.
EyeLight to_eye_light(const LightState& l) {
  EyeLight e;
  if (l.position.w == 0.0f) {
    e.position = to_vec4(normalize(l.position.xyz()), 0.0f);
  } else {
    const float inv_w = 1.0f / l.position.w;
    e.position = to_vec4(l.position.xyz() * inv_w, 1.0f);
  }
  e.ambient = l.ambient.xyz();
  e.diffuse = l.diffuse.xyz();
  e.specular = l.specular.xyz();
  e.spot_direction = normalize(l.spot_direction);
  e.spot_exponent = l.spot_exponent;
  e.spot_cutoff_degrees = l.spot_cutoff;
  e.attenuation = {l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation};
  return e;
}

// GL 2.1 section 2.11.3: the rescale factor is the reciprocal length of the third row
// of the inverse of the modelview's upper 3x3 (the third column of the normal matrix).
float rescale_factor(const Mat4& modelview) {
  Mat3 inv;
  if (!invert(modelview.upper3x3(), inv)) return 1.0f;
  const float len2 = inv.m[0][2] * inv.m[0][2] + inv.m[1][2] * inv.m[1][2] + inv.m[2][2] * inv.m[2][2];
  if (!(len2 > 0.0f) || !std::isfinite(len2)) return 1.0f;
  return 1.0f / std::sqrt(len2);
}

ColorMaterial to_color_material(GLenum mode) {
  switch (mode) {
    case GL_EMISSION: return ColorMaterial::kEmission;
    case GL_AMBIENT: return ColorMaterial::kAmbient;
    case GL_DIFFUSE: return ColorMaterial::kDiffuse;
    case GL_SPECULAR: return ColorMaterial::kSpecular;
    default: return ColorMaterial::kAmbientAndDiffuse;
  }
}

DepthTest to_depth_test(GLenum func) {
  switch (func) {
    case GL_NEVER: return DepthTest::kNever;
    case GL_LESS: return DepthTest::kLess;
    case GL_EQUAL: return DepthTest::kEqual;
    case GL_LEQUAL: return DepthTest::kLessEqual;
    case GL_GREATER: return DepthTest::kGreater;
    case GL_NOTEQUAL: return DepthTest::kNotEqual;
    case GL_GEQUAL: return DepthTest::kGreaterEqual;
    default: return DepthTest::kAlways;
  }
}

}  // namespace

DrawState Context::make_draw_state() const {
  DrawState s;
  auto model = std::make_shared<LightingModel>();
  for (const LightState& l : lights)
    if (l.enabled) model->lights.push_back(to_eye_light(l));
  model->scene_ambient = light_model_ambient.xyz();
  model->reflection = Reflection::kBlinnPhong;
  model->viewer = local_viewer ? Viewer::kLocal : Viewer::kInfinite;
  s.lighting = std::move(model);
  s.front = to_material(material[0]);
  s.back = to_material(material[1]);
  s.lit = lighting;
  s.shading = shade_model == GL_FLAT ? ShadingMode::kFlat
              : shade_model == GL_PHONG_WIN ? ShadingMode::kPhong
                                            : ShadingMode::kGouraud;
  s.flat_point = FlatPoint::kProvokingVertex;
  s.two_sided = lighting && two_side;
  s.separate_specular = color_control == GL_SEPARATE_SPECULAR_COLOR;
  // One colour-material mode serves both sides in the engine: a mode that names
  // only the back has no effect without two-sided lighting (docs/gl-support.md).
  s.color_material = ColorMaterial::kNone;
  if (color_material && (color_material_face != GL_BACK || s.two_sided))
    s.color_material = to_color_material(color_material_mode);
  s.cull = CullMode::kNone;
  if (cull_face) s.cull = cull_face_mode == GL_FRONT ? CullMode::kFront : CullMode::kBack;
  s.front_ccw = front_face == GL_CCW;
  // Without a depth buffer the depth test always passes (GL 2.1 section 4.1.6).
  s.depth_test = depth_test && depth_bits > 0;
  s.depth_func = to_depth_test(depth_func);
  s.depth_write = depth_mask;
  s.normalize_normals = normalize;
  s.normal_scale = 1.0f;
  if (rescale_normal && !normalize) s.normal_scale = rescale_factor(modelview.top());
  s.color = color;
  s.normal = normal;
  s.point_size = std::clamp(point_size, 1.0f, kMaxPointSize);
  s.line_width = std::clamp(line_width, 1.0f, kMaxLineWidth);
  s.scissor_test = scissor_test;
  s.scissor = {scissor[0], scissor[1], scissor[2], scissor[3]};
  // The engine offsets triangles only, and the front end makes triangles of filled
  // polygons alone, so the fill enable decides for every triangle of the draw; the
  // edges and vertices of GL_LINE and GL_POINT polygons are not offset.
  if (polygon_offset_fill) {
    s.polygon_offset_factor = polygon_offset_factor;
    s.polygon_offset_units = polygon_offset_units;
  }
  return s;
}

std::uint32_t Context::draw_state_index() {
  if (texture_2d || texture_1d) {
    const std::uint64_t generation = list_store->textures.generation.load(std::memory_order_relaxed);
    if (generation != snapshot_texture_generation) {
      snapshot_texture_generation = generation;
      state_changed();
    }
  }
  if (!frame_states.empty() && snapshot_serial == state_serial) {
    const DrawState& last = frame_states.back();
    const float scale = rescale_normal && !normalize ? rescale_factor(modelview.top()) : 1.0f;
    if (last.normal_scale == scale) return static_cast<std::uint32_t>(frame_states.size() - 1);
  }
  DrawState s = make_draw_state();
  attach_textures(s);
  frame_states.push_back(std::move(s));
  snapshot_serial = state_serial;
  return static_cast<std::uint32_t>(frame_states.size() - 1);
}

// ---------------------------------------------------------------------------------------
// Executing commands.

void enable(Context& c, GLenum cap, bool on) {
  if (LightState* l = light_of(c, cap)) {
    l->enabled = on;
    c.state_changed();
    return;
  }
  // The evaluator enables change what glEvalCoord issues, not the draw state.
  if (bool* flag = eval_enable_flag(c, cap)) {
    *flag = on;
    return;
  }
  switch (cap) {
    case GL_LIGHTING: c.lighting = on; break;
    case GL_NORMALIZE: c.normalize = on; break;
    case GL_RESCALE_NORMAL: c.rescale_normal = on; break;
    case GL_DEPTH_TEST: c.depth_test = on; break;
    case GL_CULL_FACE: c.cull_face = on; break;
    case GL_SCISSOR_TEST: c.scissor_test = on; break;
    case GL_TEXTURE_2D: c.texture_2d = on; break;
    case GL_TEXTURE_1D: c.texture_1d = on; break;
    case GL_DITHER: c.dither = on; return;
    case GL_POLYGON_OFFSET_FILL: c.polygon_offset_fill = on; break;
    case GL_POLYGON_OFFSET_LINE: c.polygon_offset_line = on; return;
    case GL_POLYGON_OFFSET_POINT: c.polygon_offset_point = on; return;
    case GL_COLOR_MATERIAL:
      c.color_material = on;
      // GL 2.1 section 2.14.3: while enabled, the material tracks the current colour,
      // starting with the colour current at the enable.
      if (on) c.apply_color_material();
      break;
    default: c.set_error(GL_INVALID_ENUM); return;
  }
  c.state_changed();
}

void light(Context& c, GLenum name, GLenum pname, const float* v, bool vector) {
  LightState* l = light_of(c, name);
  if (!l) return c.set_error(GL_INVALID_ENUM);
  const bool scalar_pname = pname == GL_SPOT_EXPONENT || pname == GL_SPOT_CUTOFF || pname == GL_CONSTANT_ATTENUATION ||
                            pname == GL_LINEAR_ATTENUATION || pname == GL_QUADRATIC_ATTENUATION;
  const bool vector_pname = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
                            pname == GL_POSITION || pname == GL_SPOT_DIRECTION;
  if (!scalar_pname && !(vector && vector_pname)) return c.set_error(GL_INVALID_ENUM);
  const Mat4& mv = c.modelview.top();
  switch (pname) {
    case GL_AMBIENT: l->ambient = {v[0], v[1], v[2], v[3]}; break;
    case GL_DIFFUSE: l->diffuse = {v[0], v[1], v[2], v[3]}; break;
    case GL_SPECULAR: l->specular = {v[0], v[1], v[2], v[3]}; break;
    case GL_POSITION: l->position = mv * Vec4{v[0], v[1], v[2], v[3]}; break;
    // Directions transform by the upper 3x3 of the modelview (section 2.14.2).
    case GL_SPOT_DIRECTION: l->spot_direction = mv.upper3x3() * Vec3{v[0], v[1], v[2]}; break;
    case GL_SPOT_EXPONENT:
      if (!(v[0] >= 0.0f && v[0] <= 128.0f)) return c.set_error(GL_INVALID_VALUE);
      l->spot_exponent = v[0];
      break;
    case GL_SPOT_CUTOFF:
      if (!((v[0] >= 0.0f && v[0] <= 90.0f) || v[0] == 180.0f)) return c.set_error(GL_INVALID_VALUE);
      l->spot_cutoff = v[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (!(v[0] >= 0.0f)) return c.set_error(GL_INVALID_VALUE);
      (pname == GL_CONSTANT_ATTENUATION ? l->constant_attenuation
       : pname == GL_LINEAR_ATTENUATION ? l->linear_attenuation
                                        : l->quadratic_attenuation) = v[0];
      break;
  }
  c.state_changed();
}

void light_model(Context& c, GLenum pname, const float* v, bool vector) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      if (!vector) return c.set_error(GL_INVALID_ENUM);
      c.light_model_ambient = {v[0], v[1], v[2], v[3]};
      break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: c.local_viewer = v[0] != 0.0f; break;
    case GL_LIGHT_MODEL_TWO_SIDE: c.two_side = v[0] != 0.0f; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      // Compared as floats: converting an arbitrary float (negative, huge, NaN) to GLenum
      // first would be undefined.
      const bool single = v[0] == static_cast<float>(GL_SINGLE_COLOR);
      if (!single && v[0] != static_cast<float>(GL_SEPARATE_SPECULAR_COLOR)) return c.set_error(GL_INVALID_ENUM);
      c.color_control = single ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR;
      break;
    }
    default: return c.set_error(GL_INVALID_ENUM);
  }
  c.state_changed();
}

void material(Context& c, GLenum face, GLenum pname, const float* v, bool vector) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return c.set_error(GL_INVALID_ENUM);
  if (pname != GL_SHININESS && !(vector && (pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
                                            pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE ||
                                            pname == GL_COLOR_INDEXES)))
    return c.set_error(GL_INVALID_ENUM);
  if (pname == GL_SHININESS && !(v[0] >= 0.0f && v[0] <= 128.0f)) return c.set_error(GL_INVALID_VALUE);
  const Vec4 value{v[0], v[1], v[2], v[3]};
  for (int side = 0; side < 2; ++side) {
    if ((side == 0 && face == GL_BACK) || (side == 1 && face == GL_FRONT)) continue;
    MaterialState& m = c.material[side];
    switch (pname) {
      case GL_AMBIENT: m.ambient = value; break;
      case GL_DIFFUSE: m.diffuse = value; break;
      case GL_SPECULAR: m.specular = value; break;
      case GL_EMISSION: m.emission = value; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = value; break;
      case GL_SHININESS: m.shininess = v[0]; break;
      default: break;  // colour indexes: colour-index mode is not supported
    }
  }
  c.state_changed();
}

void color_material(Context& c, GLenum face, GLenum mode) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return c.set_error(GL_INVALID_ENUM);
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE)
    return c.set_error(GL_INVALID_ENUM);
  c.color_material_face = face;
  c.color_material_mode = mode;
  c.apply_color_material();
  c.state_changed();
}

void shade_model(Context& c, GLenum mode) {
  if (mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_WIN) return c.set_error(GL_INVALID_ENUM);
  c.shade_model = mode;
  c.state_changed();
}

namespace {
int hint_slot(GLenum target) {
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: return 0;
    case GL_POINT_SMOOTH_HINT: return 1;
    case GL_LINE_SMOOTH_HINT: return 2;
    case GL_POLYGON_SMOOTH_HINT: return 3;
    case GL_FOG_HINT: return 4;
    case GL_PHONG_HINT_WIN: return 5;
    default: return -1;
  }
}
}  // namespace

void hint(Context& c, GLenum target, GLenum mode) {
  const int slot = hint_slot(target);
  if (slot < 0 || (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE))
    return c.set_error(GL_INVALID_ENUM);
  c.hints[slot] = mode;
}

GLenum hint_value(const Context& c, GLenum target) {
  const int slot = hint_slot(target);
  return slot < 0 ? 0 : c.hints[slot];
}

void depth_func(Context& c, GLenum func) {
  if (func < GL_NEVER || func > GL_ALWAYS) return c.set_error(GL_INVALID_ENUM);
  c.depth_func = func;
  c.state_changed();
}

void depth_mask(Context& c, bool flag) {
  c.depth_mask = flag;
  c.state_changed();
}

void cull_face(Context& c, GLenum mode) {
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return c.set_error(GL_INVALID_ENUM);
  c.cull_face_mode = mode;
  c.state_changed();
}

void front_face(Context& c, GLenum mode) {
  if (mode != GL_CW && mode != GL_CCW) return c.set_error(GL_INVALID_ENUM);
  c.front_face = mode;
  c.state_changed();
}

void polygon_mode(Context& c, GLenum face, GLenum mode) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return c.set_error(GL_INVALID_ENUM);
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return c.set_error(GL_INVALID_ENUM);
  if (face != GL_BACK) c.polygon_mode[0] = mode;
  if (face != GL_FRONT) c.polygon_mode[1] = mode;
}

// Mesa keeps the clear index as an unsigned integer, truncating the float; a value
// outside the integers (negative, huge, NaN) wraps or becomes 0 rather than being
// undefined as a direct conversion would be.
void clear_index(Context& c, float index) {
  const double t = std::trunc(static_cast<double>(index));
  c.clear_index = std::isfinite(t) && std::fabs(t) < 9.0e18 ? static_cast<GLuint>(static_cast<std::int64_t>(t)) : 0u;
}

void index_mask(Context& c, GLuint mask) { c.index_mask = mask; }

// GL 2.1 section 3.5.5: any factor and units are accepted (no error but between
// glBegin and glEnd); the engine ignores an offset that comes out non-finite.
void polygon_offset(Context& c, float factor, float units) {
  c.polygon_offset_factor = factor;
  c.polygon_offset_units = units;
  c.state_changed();
}

void scissor(Context& c, GLint x, GLint y, GLsizei w, GLsizei h) {
  if (w < 0 || h < 0) return c.set_error(GL_INVALID_VALUE);
  c.scissor[0] = x;
  c.scissor[1] = y;
  c.scissor[2] = w;
  c.scissor[3] = h;
  c.state_changed();
}

void point_size(Context& c, float size) {
  if (!(size > 0.0f)) return c.set_error(GL_INVALID_VALUE);
  c.point_size = size;
  c.state_changed();
}

void line_width(Context& c, float width) {
  if (!(width > 0.0f)) return c.set_error(GL_INVALID_VALUE);
  c.line_width = width;
  c.state_changed();
}

// ---------------------------------------------------------------------------------------
// Entry points.

namespace {
// Integer colours map [-2^31, 2^31 - 1] onto [-1, 1] (GL 2.1 table 2.9); positions,
// directions and scalars convert directly.
bool is_color_pname(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
         pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}
int value_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_POSITION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: return 3;
    default: return 1;
  }
}
void to_floats(GLenum pname, const GLint* iv, float* out) {
  const int n = value_count(pname);
  for (int i = 0; i < n; ++i) out[i] = is_color_pname(pname) ? normalized(iv[i]) : static_cast<float>(iv[i]);
}
void copy_floats(GLenum pname, const GLfloat* fv, float* out) {
  const int n = value_count(pname);
  for (int i = 0; i < n; ++i) out[i] = fv[i];
}

// The entry points of glLight, glLightModel and glMaterial in every form record and
// run one command, which takes four floats (a scalar in the first) and whether they
// came as a vector.
struct Param {
  float v[4] = {0, 0, 0, 0};
  bool vector = false;
};
Param scalar(float x) {
  Param p;
  p.v[0] = x;
  return p;
}
Param vector_of(GLenum pname, const GLfloat* fv) {
  Param p;
  p.vector = true;
  copy_floats(pname, fv, p.v);
  return p;
}
Param vector_of(GLenum pname, const GLint* iv) {
  Param p;
  p.vector = true;
  to_floats(pname, iv, p.v);
  return p;
}

void light_command(Context& c, GLenum l, GLenum pname, const Param& p) {
  SL_RECORD(Op::kLight, W(l), W(pname), W(p.vector ? 1u : 0u), W(p.v[0]), W(p.v[1]), W(p.v[2]), W(p.v[3]));
  light(c, l, pname, p.v, p.vector);
}
void light_model_command(Context& c, GLenum pname, const Param& p) {
  SL_RECORD(Op::kLightModel, W(pname), W(p.vector ? 1u : 0u), W(p.v[0]), W(p.v[1]), W(p.v[2]), W(p.v[3]));
  light_model(c, pname, p.v, p.vector);
}
void material_command(Context& c, GLenum face, GLenum pname, const Param& p) {
  SL_RECORD(Op::kMaterial, W(face), W(pname), W(p.vector ? 1u : 0u), W(p.v[0]), W(p.v[1]), W(p.v[2]), W(p.v[3]));
  material(c, face, pname, p.v, p.vector);
}

}  // namespace

namespace api {

void glEnable(Context& c, GLenum cap) {
  SL_RECORD(Op::kEnable, W(cap));
  enable(c, cap, true);
}
void glDisable(Context& c, GLenum cap) {
  SL_RECORD(Op::kDisable, W(cap));
  enable(c, cap, false);
}

GLenum glGetError(Context& c) {
  const GLenum e = c.error;
  c.error = GL_NO_ERROR;
  return e;
}

void glHint(Context& c, GLenum target, GLenum mode) {
  SL_RECORD(Op::kHint, W(target), W(mode));
  hint(c, target, mode);
}

void glLightf(Context& c, GLenum l, GLenum pname, GLfloat param) { light_command(c, l, pname, scalar(param)); }
void glLighti(Context& c, GLenum l, GLenum pname, GLint param) {
  light_command(c, l, pname, scalar(static_cast<float>(param)));
}
void glLightfv(Context& c, GLenum l, GLenum pname, const GLfloat* params) {
  if (params) light_command(c, l, pname, vector_of(pname, params));
}
void glLightiv(Context& c, GLenum l, GLenum pname, const GLint* params) {
  if (params) light_command(c, l, pname, vector_of(pname, params));
}

void glLightModelf(Context& c, GLenum pname, GLfloat param) { light_model_command(c, pname, scalar(param)); }
void glLightModeli(Context& c, GLenum pname, GLint param) {
  light_model_command(c, pname, scalar(static_cast<float>(param)));
}
void glLightModelfv(Context& c, GLenum pname, const GLfloat* params) {
  if (params) light_model_command(c, pname, vector_of(pname, params));
}
void glLightModeliv(Context& c, GLenum pname, const GLint* params) {
  if (params) light_model_command(c, pname, vector_of(pname, params));
}

void glMaterialf(Context& c, GLenum face, GLenum pname, GLfloat param) {
  material_command(c, face, pname, scalar(param));
}
void glMateriali(Context& c, GLenum face, GLenum pname, GLint param) {
  material_command(c, face, pname, scalar(static_cast<float>(param)));
}
void glMaterialfv(Context& c, GLenum face, GLenum pname, const GLfloat* params) {
  if (params) material_command(c, face, pname, vector_of(pname, params));
}
void glMaterialiv(Context& c, GLenum face, GLenum pname, const GLint* params) {
  if (params) material_command(c, face, pname, vector_of(pname, params));
}

void glColorMaterial(Context& c, GLenum face, GLenum mode) {
  SL_RECORD(Op::kColorMaterial, W(face), W(mode));
  color_material(c, face, mode);
}
void glShadeModel(Context& c, GLenum mode) {
  SL_RECORD(Op::kShadeModel, W(mode));
  shade_model(c, mode);
}
void glDepthFunc(Context& c, GLenum func) {
  SL_RECORD(Op::kDepthFunc, W(func));
  depth_func(c, func);
}
void glDepthMask(Context& c, GLboolean flag) {
  SL_RECORD(Op::kDepthMask, W(static_cast<std::uint32_t>(flag)));
  depth_mask(c, flag != GL_FALSE);
}
void glCullFace(Context& c, GLenum mode) {
  SL_RECORD(Op::kCullFace, W(mode));
  cull_face(c, mode);
}
void glFrontFace(Context& c, GLenum mode) {
  SL_RECORD(Op::kFrontFace, W(mode));
  front_face(c, mode);
}
void glPolygonMode(Context& c, GLenum face, GLenum mode) {
  SL_RECORD(Op::kPolygonMode, W(face), W(mode));
  polygon_mode(c, face, mode);
}
void glPolygonOffset(Context& c, GLfloat factor, GLfloat units) {
  SL_RECORD(Op::kPolygonOffset, W(factor), W(units));
  polygon_offset(c, factor, units);
}
void glScissor(Context& c, GLint x, GLint y, GLsizei w, GLsizei h) {
  SL_RECORD(Op::kScissor, W(static_cast<std::uint32_t>(x)), W(static_cast<std::uint32_t>(y)),
            W(static_cast<std::uint32_t>(w)), W(static_cast<std::uint32_t>(h)));
  scissor(c, x, y, w, h);
}
void glClearIndex(Context& c, GLfloat index) {
  SL_RECORD(Op::kClearIndex, W(index));
  clear_index(c, index);
}
void glIndexMask(Context& c, GLuint mask) {
  SL_RECORD(Op::kIndexMask, W(mask));
  index_mask(c, mask);
}
void glPointSize(Context& c, GLfloat size) {
  SL_RECORD(Op::kPointSize, W(size));
  point_size(c, size);
}
void glLineWidth(Context& c, GLfloat width) {
  SL_RECORD(Op::kLineWidth, W(width));
  line_width(c, width);
}

}  // namespace api
}  // namespace softlight::gl
