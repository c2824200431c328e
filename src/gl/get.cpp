// State queries (GL 2.1 section 6.1): glGet*v with the type conversions of section
// 6.1.2, glIsEnabled, glGetLight*, glGetMaterial*, glGetString and glGetPointerv.
#include <cmath>
#include <limits>

#include "gl/api.hpp"
#include "gl/commands.hpp"

namespace softlight::gl {

namespace {

// How a value converts for glGetIntegerv and glGetBooleanv.
enum class Kind {
  kBool,
  kInt,    // integers and enums
  kFloat,  // rounded to the nearest integer
  kColor,  // colours, normals, depth range and depth clear value: [-1, 1] maps
           // linearly onto the integer range
};

struct Values {
  Kind kind = Kind::kInt;
  int count = 0;
  double v[16] = {};
  void set(Kind k, std::initializer_list<double> values) {
    kind = k;
    count = 0;
    for (double x : values) v[count++] = x;
  }
  void set_matrix(const Mat4& m) {
    kind = Kind::kFloat;
    count = 16;
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) v[col * 4 + row] = m.m[col][row];
  }
  void set_vec4(Kind k, const Vec4& x) { set(k, {x.x, x.y, x.z, x.w}); }
};

GLint to_int(Kind kind, double v) {
  if (kind == Kind::kColor) {
    // GL 2.1 section 6.1.2: c -> ((2^32 - 1) c - 1) / 2, clamped to the integer range.
    v = ((4294967295.0 * v) - 1.0) / 2.0;
  }
  if (std::isnan(v)) return 0;
  v = std::nearbyint(v);
  if (v >= 2147483647.0) return std::numeric_limits<GLint>::max();
  if (v <= -2147483648.0) return std::numeric_limits<GLint>::min();
  return static_cast<GLint>(v);
}

// The enable state of `cap`, or false with *known = false for an unknown cap.
bool enabled(const Context& c, GLenum cap, bool* known) {
  *known = true;
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return c.lights[cap - GL_LIGHT0].enabled;
  if (const ArrayState* a = c.client_array(cap)) return a->enabled;
  if (const bool* flag = eval_enable_flag(const_cast<Context&>(c), cap)) return *flag;
  switch (cap) {
    case GL_LIGHTING: return c.lighting;
    case GL_NORMALIZE: return c.normalize;
    case GL_RESCALE_NORMAL: return c.rescale_normal;
    case GL_DEPTH_TEST: return c.depth_test;
    case GL_CULL_FACE: return c.cull_face;
    case GL_SCISSOR_TEST: return c.scissor_test;
    case GL_COLOR_MATERIAL: return c.color_material;
    case GL_DITHER: return c.dither;
    case GL_TEXTURE_1D: return c.texture_1d;
    case GL_TEXTURE_2D: return c.texture_2d;
    case GL_POLYGON_OFFSET_FILL: return c.polygon_offset_fill;
    case GL_POLYGON_OFFSET_LINE: return c.polygon_offset_line;
    case GL_POLYGON_OFFSET_POINT: return c.polygon_offset_point;
    default: *known = false; return false;
  }
}

int color_bits(const Context& c, GLenum pname) {
  if (c.buffer_type == GL_FLOAT) return 32;
  if (pname == GL_ALPHA_BITS) return c.format == ColorFormat::kRgb || c.format == ColorFormat::kBgr ? 0 : 8;
  return 8;
}

bool query(Context& c, GLenum pname, Values& out) {
  bool known = false;
  const bool on = enabled(c, pname, &known);
  if (known) {
    out.set(Kind::kBool, {on ? 1.0 : 0.0});
    return true;
  }
  if (GLenum h = hint_value(c, pname)) {
    out.set(Kind::kInt, {double(h)});
    return true;
  }
  const double list_index = c.compiling_list;
  switch (pname) {
    // Current values
    case GL_CURRENT_COLOR: out.set_vec4(Kind::kColor, c.color); break;
    case GL_CURRENT_NORMAL: out.set(Kind::kColor, {c.normal.x, c.normal.y, c.normal.z}); break;
    case GL_CURRENT_TEXTURE_COORDS: out.set_vec4(Kind::kFloat, c.texcoord); break;
    case GL_CURRENT_INDEX: out.set(Kind::kFloat, {c.index}); break;
    case GL_EDGE_FLAG: out.set(Kind::kBool, {c.edge_flag ? 1.0 : 0.0}); break;
    // Transformation
    case GL_MODELVIEW_MATRIX: out.set_matrix(c.modelview.top()); break;
    case GL_PROJECTION_MATRIX: out.set_matrix(c.projection.top()); break;
    case GL_TEXTURE_MATRIX: out.set_matrix(c.texture.top()); break;
    case GL_MODELVIEW_STACK_DEPTH: out.set(Kind::kInt, {double(c.modelview.matrices.size())}); break;
    case GL_PROJECTION_STACK_DEPTH: out.set(Kind::kInt, {double(c.projection.matrices.size())}); break;
    case GL_TEXTURE_STACK_DEPTH: out.set(Kind::kInt, {double(c.texture.matrices.size())}); break;
    case GL_MATRIX_MODE: out.set(Kind::kInt, {double(c.matrix_mode)}); break;
    case GL_VIEWPORT:
      out.set(Kind::kInt, {double(c.viewport[0]), double(c.viewport[1]), double(c.viewport[2]), double(c.viewport[3])});
      break;
    case GL_DEPTH_RANGE: out.set(Kind::kColor, {c.depth_range[0], c.depth_range[1]}); break;
    // Lighting
    case GL_SHADE_MODEL: out.set(Kind::kInt, {double(c.shade_model)}); break;
    case GL_COLOR_MATERIAL_FACE: out.set(Kind::kInt, {double(c.color_material_face)}); break;
    case GL_COLOR_MATERIAL_PARAMETER: out.set(Kind::kInt, {double(c.color_material_mode)}); break;
    case GL_LIGHT_MODEL_AMBIENT: out.set_vec4(Kind::kColor, c.light_model_ambient); break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: out.set(Kind::kBool, {c.local_viewer ? 1.0 : 0.0}); break;
    case GL_LIGHT_MODEL_TWO_SIDE: out.set(Kind::kBool, {c.two_side ? 1.0 : 0.0}); break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: out.set(Kind::kInt, {double(c.color_control)}); break;
    // Rasterization
    case GL_POINT_SIZE: out.set(Kind::kFloat, {c.point_size}); break;
    case GL_LINE_WIDTH: out.set(Kind::kFloat, {c.line_width}); break;
    case GL_POINT_SIZE_RANGE:
    case GL_ALIASED_POINT_SIZE_RANGE: out.set(Kind::kFloat, {1.0, kMaxPointSize}); break;
    case GL_LINE_WIDTH_RANGE:
    case GL_ALIASED_LINE_WIDTH_RANGE: out.set(Kind::kFloat, {1.0, kMaxLineWidth}); break;
    case GL_POINT_SIZE_GRANULARITY:
    case GL_LINE_WIDTH_GRANULARITY: out.set(Kind::kFloat, {1.0 / 256.0}); break;
    case GL_CULL_FACE_MODE: out.set(Kind::kInt, {double(c.cull_face_mode)}); break;
    case GL_FRONT_FACE: out.set(Kind::kInt, {double(c.front_face)}); break;
    case GL_POLYGON_MODE: out.set(Kind::kInt, {double(c.polygon_mode[0]), double(c.polygon_mode[1])}); break;
    case GL_POLYGON_OFFSET_FACTOR: out.set(Kind::kFloat, {c.polygon_offset_factor}); break;
    case GL_POLYGON_OFFSET_UNITS: out.set(Kind::kFloat, {c.polygon_offset_units}); break;
    // Per-fragment operations and the framebuffer
    case GL_SCISSOR_BOX:
      out.set(Kind::kInt, {double(c.scissor[0]), double(c.scissor[1]), double(c.scissor[2]), double(c.scissor[3])});
      break;
    case GL_DEPTH_FUNC: out.set(Kind::kInt, {double(c.depth_func)}); break;
    case GL_DEPTH_WRITEMASK: out.set(Kind::kBool, {c.depth_mask ? 1.0 : 0.0}); break;
    case GL_COLOR_CLEAR_VALUE: out.set_vec4(Kind::kColor, c.clear_color); break;
    case GL_DEPTH_CLEAR_VALUE: out.set(Kind::kColor, {c.clear_depth}); break;
    case GL_COLOR_WRITEMASK: out.set(Kind::kBool, {1, 1, 1, 1}); break;
    // Mesa returns the unsigned clear index and index mask as signed integers (an
    // all-ones mask is -1 for every glGet).
    case GL_INDEX_CLEAR_VALUE: out.set(Kind::kInt, {double(static_cast<GLint>(c.clear_index))}); break;
    case GL_INDEX_WRITEMASK: out.set(Kind::kInt, {double(static_cast<GLint>(c.index_mask))}); break;
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS:
      out.set(Kind::kInt, {double(color_bits(c, pname))});
      break;
    case GL_DEPTH_BITS: out.set(Kind::kInt, {double(c.depth_bits)}); break;
    case GL_STENCIL_BITS: out.set(Kind::kInt, {0}); break;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
      out.set(Kind::kInt, {0});
      break;
    case GL_INDEX_BITS: out.set(Kind::kInt, {0}); break;
    case GL_RGBA_MODE: out.set(Kind::kBool, {1}); break;
    case GL_INDEX_MODE: case GL_DOUBLEBUFFER: case GL_STEREO: out.set(Kind::kBool, {0}); break;
    case GL_AUX_BUFFERS: out.set(Kind::kInt, {0}); break;
    case GL_DRAW_BUFFER: case GL_READ_BUFFER: out.set(Kind::kInt, {double(GL_FRONT)}); break;
    case GL_RENDER_MODE: out.set(Kind::kInt, {double(GL_RENDER)}); break;
    // Pixel store
    case GL_PACK_SWAP_BYTES: out.set(Kind::kBool, {double(c.pack[0])}); break;
    case GL_PACK_LSB_FIRST: out.set(Kind::kBool, {double(c.pack[1])}); break;
    case GL_PACK_ROW_LENGTH: out.set(Kind::kInt, {double(c.pack[2])}); break;
    case GL_PACK_SKIP_ROWS: out.set(Kind::kInt, {double(c.pack[3])}); break;
    case GL_PACK_SKIP_PIXELS: out.set(Kind::kInt, {double(c.pack[4])}); break;
    case GL_PACK_ALIGNMENT: out.set(Kind::kInt, {double(c.pack[5])}); break;
    case GL_UNPACK_SWAP_BYTES: out.set(Kind::kBool, {double(c.unpack[0])}); break;
    case GL_UNPACK_LSB_FIRST: out.set(Kind::kBool, {double(c.unpack[1])}); break;
    case GL_UNPACK_ROW_LENGTH: out.set(Kind::kInt, {double(c.unpack[2])}); break;
    case GL_UNPACK_SKIP_ROWS: out.set(Kind::kInt, {double(c.unpack[3])}); break;
    case GL_UNPACK_SKIP_PIXELS: out.set(Kind::kInt, {double(c.unpack[4])}); break;
    case GL_UNPACK_ALIGNMENT: out.set(Kind::kInt, {double(c.unpack[5])}); break;
    // Vertex arrays
    case GL_VERTEX_ARRAY_SIZE: out.set(Kind::kInt, {double(c.vertex_array.size)}); break;
    case GL_VERTEX_ARRAY_TYPE: out.set(Kind::kInt, {double(c.vertex_array.type)}); break;
    case GL_VERTEX_ARRAY_STRIDE: out.set(Kind::kInt, {double(c.vertex_array.stride)}); break;
    case GL_NORMAL_ARRAY_TYPE: out.set(Kind::kInt, {double(c.normal_array.type)}); break;
    case GL_NORMAL_ARRAY_STRIDE: out.set(Kind::kInt, {double(c.normal_array.stride)}); break;
    case GL_COLOR_ARRAY_SIZE: out.set(Kind::kInt, {double(c.color_array.size)}); break;
    case GL_COLOR_ARRAY_TYPE: out.set(Kind::kInt, {double(c.color_array.type)}); break;
    case GL_COLOR_ARRAY_STRIDE: out.set(Kind::kInt, {double(c.color_array.stride)}); break;
    case GL_TEXTURE_COORD_ARRAY_SIZE: out.set(Kind::kInt, {double(c.texcoord_array.size)}); break;
    case GL_TEXTURE_COORD_ARRAY_TYPE: out.set(Kind::kInt, {double(c.texcoord_array.type)}); break;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: out.set(Kind::kInt, {double(c.texcoord_array.stride)}); break;
    case GL_INDEX_ARRAY_TYPE: out.set(Kind::kInt, {double(c.index_array.type)}); break;
    case GL_INDEX_ARRAY_STRIDE: out.set(Kind::kInt, {double(c.index_array.stride)}); break;
    case GL_EDGE_FLAG_ARRAY_STRIDE: out.set(Kind::kInt, {double(c.edge_flag_array.stride)}); break;
    // Attribute stacks
    case GL_ATTRIB_STACK_DEPTH: out.set(Kind::kInt, {double(c.attrib_stack.size())}); break;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: out.set(Kind::kInt, {double(c.client_attrib_stack.size())}); break;
    case GL_MAX_ATTRIB_STACK_DEPTH: out.set(Kind::kInt, {kAttribStackDepth}); break;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out.set(Kind::kInt, {kClientAttribStackDepth}); break;
    // Display lists
    case GL_LIST_BASE: out.set(Kind::kInt, {double(c.list_base)}); break;
    case GL_LIST_INDEX: out.set(Kind::kInt, {list_index}); break;
    case GL_LIST_MODE: out.set(Kind::kInt, {double(c.compiling_mode)}); break;
    // Implementation limits
    case GL_MAX_LIGHTS: out.set(Kind::kInt, {kMaxLights}); break;
    case GL_MAX_LIST_NESTING: out.set(Kind::kInt, {kMaxListNesting}); break;
    case GL_MAX_EVAL_ORDER: out.set(Kind::kInt, {kMaxEvalOrder}); break;
    // Evaluators
    case GL_MAP1_GRID_DOMAIN: out.set(Kind::kFloat, {c.eval_grids.u1_1, c.eval_grids.u2_1}); break;
    case GL_MAP1_GRID_SEGMENTS: out.set(Kind::kInt, {double(c.eval_grids.un1)}); break;
    case GL_MAP2_GRID_DOMAIN:
      out.set(Kind::kFloat, {c.eval_grids.u1_2, c.eval_grids.u2_2, c.eval_grids.v1_2, c.eval_grids.v2_2});
      break;
    case GL_MAP2_GRID_SEGMENTS: out.set(Kind::kInt, {double(c.eval_grids.un2), double(c.eval_grids.vn2)}); break;
    case GL_MAX_MODELVIEW_STACK_DEPTH: out.set(Kind::kInt, {kModelviewStackDepth}); break;
    case GL_MAX_PROJECTION_STACK_DEPTH: out.set(Kind::kInt, {kProjectionStackDepth}); break;
    case GL_MAX_TEXTURE_STACK_DEPTH: out.set(Kind::kInt, {kTextureStackDepth}); break;
    case GL_MAX_VIEWPORT_DIMS: out.set(Kind::kInt, {kMaxViewportSide, kMaxViewportSide}); break;
    case GL_MAX_CLIP_PLANES: out.set(Kind::kInt, {0}); break;
    case GL_MAX_TEXTURE_SIZE: out.set(Kind::kInt, {kMaxTextureSize}); break;
    // Texturing
    case GL_TEXTURE_BINDING_1D:
      out.set(Kind::kInt, {double(c.bound_texture_1d ? c.bound_texture_1d->name : 0)});
      break;
    case GL_TEXTURE_BINDING_2D:
      out.set(Kind::kInt, {double(c.bound_texture ? c.bound_texture->name : 0)});
      break;
    case GL_SUBPIXEL_BITS: out.set(Kind::kInt, {kSubpixelBits}); break;
    default: return false;
  }
  return true;
}

// Shared body of glGet{Boolean,Integer,Float,Double}v.
template <class T, class Convert>
void get(Context& c, GLenum pname, T* params, Convert convert) {
  Values v;
  if (!query(c, pname, v)) return c.set_error(GL_INVALID_ENUM);
  if (!params) return;
  for (int i = 0; i < v.count; ++i) params[i] = convert(v.kind, v.v[i]);
}

}  // namespace

namespace api {

GLboolean glIsEnabled(Context& c, GLenum cap) {
  bool known = false;
  const bool on = enabled(c, cap, &known);
  if (!known) c.set_error(GL_INVALID_ENUM);
  return on ? GL_TRUE : GL_FALSE;
}

void glGetBooleanv(Context& c, GLenum pname, GLboolean* params) {
  get(c, pname, params, [](Kind, double v) -> GLboolean { return v != 0.0 ? GL_TRUE : GL_FALSE; });
}
void glGetIntegerv(Context& c, GLenum pname, GLint* params) {
  get(c, pname, params, [](Kind k, double v) { return to_int(k, v); });
}
void glGetFloatv(Context& c, GLenum pname, GLfloat* params) {
  get(c, pname, params, [](Kind, double v) { return static_cast<GLfloat>(v); });
}
void glGetDoublev(Context& c, GLenum pname, GLdouble* params) {
  get(c, pname, params, [](Kind, double v) { return v; });
}

namespace {
// A light parameter as values; false for an unknown light or parameter.
bool light_values(Context& c, GLenum name, GLenum pname, Values& out) {
  const LightState* l = light_of(c, name);
  if (!l) return false;
  switch (pname) {
    case GL_AMBIENT: out.set_vec4(Kind::kColor, l->ambient); break;
    case GL_DIFFUSE: out.set_vec4(Kind::kColor, l->diffuse); break;
    case GL_SPECULAR: out.set_vec4(Kind::kColor, l->specular); break;
    case GL_POSITION: out.set_vec4(Kind::kFloat, l->position); break;
    case GL_SPOT_DIRECTION:
      out.set(Kind::kFloat, {l->spot_direction.x, l->spot_direction.y, l->spot_direction.z});
      break;
    case GL_SPOT_EXPONENT: out.set(Kind::kFloat, {l->spot_exponent}); break;
    case GL_SPOT_CUTOFF: out.set(Kind::kFloat, {l->spot_cutoff}); break;
    case GL_CONSTANT_ATTENUATION: out.set(Kind::kFloat, {l->constant_attenuation}); break;
    case GL_LINEAR_ATTENUATION: out.set(Kind::kFloat, {l->linear_attenuation}); break;
    case GL_QUADRATIC_ATTENUATION: out.set(Kind::kFloat, {l->quadratic_attenuation}); break;
    default: return false;
  }
  return true;
}

bool material_values(Context& c, GLenum face, GLenum pname, Values& out) {
  if (face != GL_FRONT && face != GL_BACK) return false;
  const MaterialState& m = c.material[face == GL_FRONT ? 0 : 1];
  switch (pname) {
    case GL_AMBIENT: out.set_vec4(Kind::kColor, m.ambient); break;
    case GL_DIFFUSE: out.set_vec4(Kind::kColor, m.diffuse); break;
    case GL_SPECULAR: out.set_vec4(Kind::kColor, m.specular); break;
    case GL_EMISSION: out.set_vec4(Kind::kColor, m.emission); break;
    case GL_SHININESS: out.set(Kind::kFloat, {m.shininess}); break;
    case GL_COLOR_INDEXES: out.set(Kind::kFloat, {0, 1, 1}); break;
    default: return false;
  }
  return true;
}
}  // namespace

void glGetLightfv(Context& c, GLenum light, GLenum pname, GLfloat* params) {
  Values v;
  if (!light_values(c, light, pname, v)) return c.set_error(GL_INVALID_ENUM);
  if (params)
    for (int i = 0; i < v.count; ++i) params[i] = static_cast<GLfloat>(v.v[i]);
}
void glGetLightiv(Context& c, GLenum light, GLenum pname, GLint* params) {
  Values v;
  if (!light_values(c, light, pname, v)) return c.set_error(GL_INVALID_ENUM);
  if (params)
    for (int i = 0; i < v.count; ++i) params[i] = to_int(v.kind, v.v[i]);
}
void glGetMaterialfv(Context& c, GLenum face, GLenum pname, GLfloat* params) {
  Values v;
  if (!material_values(c, face, pname, v)) return c.set_error(GL_INVALID_ENUM);
  if (params)
    for (int i = 0; i < v.count; ++i) params[i] = static_cast<GLfloat>(v.v[i]);
}
void glGetMaterialiv(Context& c, GLenum face, GLenum pname, GLint* params) {
  Values v;
  if (!material_values(c, face, pname, v)) return c.set_error(GL_INVALID_ENUM);
  if (params)
    for (int i = 0; i < v.count; ++i) params[i] = to_int(v.kind, v.v[i]);
}

void glGetPointerv(Context& c, GLenum pname, GLvoid** params) {
  const ArrayState* a = nullptr;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: a = &c.vertex_array; break;
    case GL_NORMAL_ARRAY_POINTER: a = &c.normal_array; break;
    case GL_COLOR_ARRAY_POINTER: a = &c.color_array; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: a = &c.texcoord_array; break;
    case GL_INDEX_ARRAY_POINTER: a = &c.index_array; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: a = &c.edge_flag_array; break;
    default: return c.set_error(GL_INVALID_ENUM);
  }
  if (params) *params = const_cast<void*>(a->pointer);
}

const GLubyte* glGetString(Context& c, GLenum name) {
  // GL 1.1 plus the extensions below is what is implemented; rescale-normal and
  // separate specular colour are the GL 1.2 features as their EXT extensions.
  static const char kVendor[] = "softlight";
  static const char kRenderer[] = "softlight CPU";
  static const char kVersion[] = "1.1 softlight 0.1";
  static const char kExtensions[] =
      "GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_WIN_phong_shading GL_EXT_bgra "
      "GL_SGIS_texture_edge_clamp GL_ARB_texture_mirrored_repeat";
  const char* s = nullptr;
  switch (name) {
    case GL_VENDOR: s = kVendor; break;
    case GL_RENDERER: s = kRenderer; break;
    case GL_VERSION: s = kVersion; break;
    case GL_EXTENSIONS: s = kExtensions; break;
    default: c.set_error(GL_INVALID_ENUM); return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace api
}  // namespace softlight::gl
