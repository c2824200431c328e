// The commands a display list can hold, in the canonical form both the entry points
// and list replay execute (GL 2.1 section 5.4: a list holds commands, not calls).
// Entry points convert their arguments (integer colours, doubles, vectors) to these,
// record them while a list is being compiled and execute them unless the list mode is
// GL_COMPILE.
#pragma once

#include <bit>
#include <cstdint>
#include <initializer_list>

#include "gl/context.hpp"

namespace softlight::gl {

enum class Op : std::uint16_t {
  kBegin, kEnd, kVertex, kNormal, kColor, kTexCoord, kIndex, kEdgeFlag, kMaterial, kCallList, kCallLists,
  kEvalCoord1, kEvalCoord2, kEvalPoint1, kEvalPoint2,
  // Everything from here on is an error between glBegin and glEnd (section 2.6.3),
  // replayed from a list or not. kRetained is a compiled glDrawArrays/glDrawElements.
  kRetained, kEnable, kDisable, kLight, kLightModel, kColorMaterial, kShadeModel, kHint,
  kMatrixMode, kLoadIdentity, kLoadMatrix, kMultMatrix, kPushMatrix, kPopMatrix,
  kTranslate, kRotate, kScale, kFrustum, kOrtho, kViewport, kDepthRange,
  kClearColor, kClearDepth, kClear, kDepthFunc, kDepthMask, kCullFace, kFrontFace,
  kPolygonMode, kPolygonOffset, kScissor, kPointSize, kLineWidth, kListBase,
  kBindTexture, kTexImage2D, kTexSubImage2D, kTexParameter, kTexEnv,
  kClearIndex, kIndexMask, kPushAttrib, kPopAttrib,
  kTexImage1D, kTexSubImage1D, kCopyTexImage, kCopyTexSubImage,
  kMap1, kMap2, kMapGrid1, kMapGrid2, kEvalMesh1, kEvalMesh2,
};
constexpr bool allowed_in_begin_end(Op op) { return op < Op::kRetained; }

// One word of a recorded command.
struct Word {
  std::uint32_t bits;
};
inline Word W(std::uint32_t u) { return {u}; }
inline Word W(float f) { return {std::bit_cast<std::uint32_t>(f)}; }
inline float as_float(std::uint32_t w) { return std::bit_cast<float>(w); }

// Appends a command to the list being compiled (lists.cpp).
void record(Context& c, Op op, std::initializer_list<Word> payload);

// Adds pixel data to the list being compiled; the index its command records, or
// kNoImage when there is none or the list ran out of memory.
constexpr std::uint32_t kNoImage = 0xFFFFFFFFu;
std::uint32_t record_image(Context& c, std::shared_ptr<const std::vector<Vec4>> image);

// Adds compiled geometry to the list being compiled as one Op::kRetained command;
// false, recording nothing, when list memory has no room for it.
bool record_block(Context& c, std::shared_ptr<const RetainedBlock> block);

// Records the command when a list is being compiled, and returns from the calling
// entry point unless the command must also be executed.
#define SL_RECORD(op, ...)                          \
  do {                                              \
    if (c.recording()) {                            \
      ::softlight::gl::record(c, op, {__VA_ARGS__}); \
      if (!c.executing()) return;                   \
    }                                               \
  } while (0)

// Executing the commands (state.cpp, matrix.cpp, vertex.cpp, flush.cpp, lists.cpp).
void begin(Context& c, GLenum mode);
void end(Context& c);
void vertex(Context& c, Vec4 position);
void set_normal(Context& c, Vec3 n);
void set_color(Context& c, Vec4 color);
void set_texcoord(Context& c, Vec4 t);
void set_index(Context& c, float index);
void set_edge_flag(Context& c, bool flag);
void clear_index(Context& c, float index);
void index_mask(Context& c, GLuint mask);
// The attribute stack (attrib.cpp).
void push_attrib(Context& c, GLbitfield mask);
void pop_attrib(Context& c);
void enable(Context& c, GLenum cap, bool on);
// `vector`: the call was one of the v forms, which accept every parameter.
void light(Context& c, GLenum light, GLenum pname, const float* v, bool vector);
void light_model(Context& c, GLenum pname, const float* v, bool vector);
void material(Context& c, GLenum face, GLenum pname, const float* v, bool vector);
void color_material(Context& c, GLenum face, GLenum mode);
void shade_model(Context& c, GLenum mode);
void hint(Context& c, GLenum target, GLenum mode);
void matrix_mode(Context& c, GLenum mode);
void load_identity(Context& c);
void load_matrix(Context& c, const Mat4& m);
void mult_matrix(Context& c, const Mat4& m);
void push_matrix(Context& c);
void pop_matrix(Context& c);
void translate(Context& c, float x, float y, float z);
void rotate(Context& c, float degrees, float x, float y, float z);
void scale(Context& c, float x, float y, float z);
void frustum(Context& c, double l, double r, double b, double t, double n, double f);
void ortho(Context& c, double l, double r, double b, double t, double n, double f);
void viewport(Context& c, GLint x, GLint y, GLsizei w, GLsizei h);
void depth_range(Context& c, double n, double f);
void clear_color(Context& c, Vec4 v);
void clear_depth(Context& c, double d);
void clear(Context& c, GLbitfield mask);
void depth_func(Context& c, GLenum func);
void depth_mask(Context& c, bool flag);
void cull_face(Context& c, GLenum mode);
void front_face(Context& c, GLenum mode);
void polygon_mode(Context& c, GLenum face, GLenum mode);
void polygon_offset(Context& c, float factor, float units);
void scissor(Context& c, GLint x, GLint y, GLsizei w, GLsizei h);
void point_size(Context& c, float size);
void line_width(Context& c, float width);
void call_list(Context& c, GLuint list);
// Fills a retained block's primitive and index lists from its mode and positions.
void assemble_retained(RetainedBlock& b);
// Issues a display list's retained block as executing its commands would; false,
// having changed nothing, when the current state needs the commands themselves.
bool draw_retained(Context& c, const std::shared_ptr<const RetainedBlock>& block);
// Issues a block compiled from vertex arrays through the commands its elements stand
// for (glBegin, the attributes and glVertex of each element, glEnd).
void replay_elements(Context& c, const RetainedBlock& block);
void list_base(Context& c, GLuint base);
// Texturing (texture.cpp). `dims` is 1 for the glTex*1D commands (GL_TEXTURE_1D, height
// 1, yoffset 0) and 2 for the 2D ones. `rgba` is the unpacked pixel data (width * height
// RGBA values, rows bottom to top) or null.
void bind_texture(Context& c, GLenum target, GLuint name);
void tex_image(Context& c, int dims, GLenum target, GLint level, GLint internal_format, GLsizei width,
               GLsizei height, GLint border, GLenum format, GLenum type, const Vec4* rgba);
void tex_sub_image(Context& c, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                   GLsizei width, GLsizei height, GLenum format, GLenum type, const Vec4* rgba);
// glCopyTexImage1D/2D and glCopyTexSubImage1D/2D: the image is the framebuffer's
// rectangle at window (x, y) (GL 1.1 section 3.8.2).
void copy_tex_image(Context& c, int dims, GLenum target, GLint level, GLint internal_format, GLint x, GLint y,
                    GLsizei width, GLsizei height, GLint border);
void copy_tex_sub_image(Context& c, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                        GLint y, GLsizei width, GLsizei height);
// The colour buffer's window rectangle at (x, y), y up, rows bottom to top, as RGBA in
// [0, 1], after rendering what is pending (flush.cpp); pixels outside the buffer, whose
// values GL leaves undefined, read as (0, 0, 0, 0).
std::vector<Vec4> read_framebuffer(Context& c, GLint x, GLint y, GLsizei width, GLsizei height);
// `v` holds 4 values for GL_TEXTURE_BORDER_COLOR, else 1; `vector`: a v form.
void tex_parameter(Context& c, GLenum target, GLenum pname, const float* v, bool vector);
void tex_env(Context& c, GLenum target, GLenum pname, const float* v, bool vector);

// Evaluators (evaluators.cpp). `points` holds the control points packed (k floats each,
// 2D ones u-major), or is null when the list recording them ran out of memory.
void map1(Context& c, GLenum target, float u1, float u2, GLint order, const float* points);
void map2(Context& c, GLenum target, float u1, float u2, GLint uorder, float v1, float v2, GLint vorder,
          const float* points);
void map_grid1(Context& c, GLint un, float u1, float u2);
void map_grid2(Context& c, GLint un, float u1, float u2, GLint vn, float v1, float v2);
void eval_coord1(Context& c, float u);
void eval_coord2(Context& c, float u, float v);
void eval_point1(Context& c, GLint i);
void eval_point2(Context& c, GLint i, GLint j);
void eval_mesh1(Context& c, GLenum mode, GLint i1, GLint i2);
void eval_mesh2(Context& c, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
// The enable flag of a map target (GL_MAP1_*, GL_MAP2_*) or GL_AUTO_NORMAL; null for
// any other cap.
bool* eval_enable_flag(Context& c, GLenum cap);

// Shared helpers.
GLenum hint_value(const Context& c, GLenum target);  // 0 for an unknown target
bool is_primitive_mode(GLenum mode);
// Looks up the light named by `light` (GL_LIGHT0 + i); null when it is not one.
inline LightState* light_of(Context& c, GLenum light) {
  return light >= GL_LIGHT0 && light < GL_LIGHT0 + kMaxLights ? &c.lights[light - GL_LIGHT0] : nullptr;
}

}  // namespace softlight::gl
