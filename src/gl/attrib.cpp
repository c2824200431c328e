// The attribute stacks (GL 1.1 section 6.1.14, tables 6.1 to 6.22): glPushAttrib and
// glPopAttrib save and restore server state by group, glPushClientAttrib and
// glPopClientAttrib the client's pixel store and vertex arrays.
//
// Each group is a function that saves the fields of the context belonging to it; a
// saved field is a closure holding its value that writes it back. State added to the
// context later joins a group with one more `keep` line in that group's function.
// Groups whose state softlight does not have yet (fog, stencil, accumulation,
// polygon stipple, pixel transfer) save nothing but are accepted.
#include <array>
#include <cstring>
#include <type_traits>

#include "gl/api.hpp"
#include "gl/commands.hpp"

namespace softlight::gl {

namespace {

using Restores = std::vector<std::function<void(Context&)>>;

// Saves the member `m` of c: the pop writes the value back as it was, bit for bit.
template <class T>
void keep(Restores& out, const Context& c, T Context::*m) {
  if constexpr (std::is_array_v<T>) {
    // Arrays (viewport, polygon modes, hints, lights...) are copied element by element.
    using Element = std::remove_extent_t<T>;
    constexpr std::size_t n = std::extent_v<T>;
    std::array<Element, n> saved;
    for (std::size_t i = 0; i < n; ++i) saved[i] = (c.*m)[i];
    out.push_back([m, saved](Context& to) {
      for (std::size_t i = 0; i < n; ++i) (to.*m)[i] = saved[i];
    });
  } else {
    out.push_back([m, saved = c.*m](Context& to) { to.*m = saved; });
  }
}

// The enables of the lights, which belong to both the lighting and the enable group
// while the rest of each light belongs to the lighting group alone.
void keep_light_enables(Restores& out, const Context& c) {
  std::array<bool, kMaxLights> on;
  for (int i = 0; i < kMaxLights; ++i) on[std::size_t(i)] = c.lights[i].enabled;
  out.push_back([on](Context& to) {
    for (int i = 0; i < kMaxLights; ++i) to.lights[i].enabled = on[std::size_t(i)];
  });
}

// State that a Frame shares: restoring a different value flushes the draws issued
// with the current one first, as glViewport and glDepthRange do.
template <class T>
void keep_frame_state(Restores& out, const Context& c, T Context::*m) {
  std::array<std::remove_extent_t<T>, std::extent_v<T>> saved;
  std::memcpy(saved.data(), c.*m, sizeof saved);
  out.push_back([m, saved](Context& to) {
    if (std::memcmp(saved.data(), to.*m, sizeof saved) == 0) return;
    to.frame_state_changing();
    std::memcpy(to.*m, saved.data(), sizeof saved);
  });
}

void save_current(Restores& out, const Context& c) {
  keep(out, c, &Context::color);
  keep(out, c, &Context::normal);
  keep(out, c, &Context::texcoord);
  keep(out, c, &Context::index);
  keep(out, c, &Context::edge_flag);
}

void save_point(Restores& out, const Context& c) { keep(out, c, &Context::point_size); }

void save_line(Restores& out, const Context& c) { keep(out, c, &Context::line_width); }

void save_polygon(Restores& out, const Context& c) {
  keep(out, c, &Context::cull_face);
  keep(out, c, &Context::cull_face_mode);
  keep(out, c, &Context::front_face);
  keep(out, c, &Context::polygon_mode);
  keep(out, c, &Context::polygon_offset_factor);
  keep(out, c, &Context::polygon_offset_units);
  keep(out, c, &Context::polygon_offset_fill);
  keep(out, c, &Context::polygon_offset_line);
  keep(out, c, &Context::polygon_offset_point);
}

void save_lighting(Restores& out, const Context& c) {
  keep(out, c, &Context::color_material);
  keep(out, c, &Context::color_material_face);
  keep(out, c, &Context::color_material_mode);
  keep(out, c, &Context::material);
  keep(out, c, &Context::light_model_ambient);
  keep(out, c, &Context::local_viewer);
  keep(out, c, &Context::two_side);
  keep(out, c, &Context::color_control);
  keep(out, c, &Context::lighting);
  keep(out, c, &Context::lights);
  keep(out, c, &Context::shade_model);
}

void save_depth_buffer(Restores& out, const Context& c) {
  keep(out, c, &Context::depth_test);
  keep(out, c, &Context::depth_func);
  keep(out, c, &Context::clear_depth);
  keep(out, c, &Context::depth_mask);
}

void save_enable(Restores& out, const Context& c) {
  keep(out, c, &Context::lighting);
  keep_light_enables(out, c);
  keep(out, c, &Context::normalize);
  keep(out, c, &Context::rescale_normal);
  keep(out, c, &Context::depth_test);
  keep(out, c, &Context::color_material);
  keep(out, c, &Context::cull_face);
  keep(out, c, &Context::scissor_test);
  keep(out, c, &Context::dither);
  keep(out, c, &Context::texture_1d);
  keep(out, c, &Context::texture_2d);
  keep(out, c, &Context::polygon_offset_fill);
  keep(out, c, &Context::polygon_offset_line);
  keep(out, c, &Context::polygon_offset_point);
  keep(out, c, &Context::eval_enables);
}

// GL 1.1 table 6.23: the map enables, GL_AUTO_NORMAL and the grids; the maps' control
// points, orders and domains belong to no group.
void save_eval(Restores& out, const Context& c) {
  keep(out, c, &Context::eval_enables);
  keep(out, c, &Context::eval_grids);
}

void save_transform(Restores& out, const Context& c) {
  keep(out, c, &Context::matrix_mode);
  keep(out, c, &Context::normalize);
  keep(out, c, &Context::rescale_normal);
}

void save_viewport(Restores& out, const Context& c) {
  keep_frame_state(out, c, &Context::viewport);
  keep_frame_state(out, c, &Context::depth_range);
}

// GL 1.1 table 6.15: the enables, the binding of each target, the bound objects'
// parameters and the texture environment. The binding comes back only while the saved
// object still exists under its name (else the default texture), as after
// glDeleteTextures; its parameters go back through glTexParameter's own path, which
// tells contexts sharing the object that it changed.
// One target's binding and the bound object's parameters.
void save_texture_binding(Restores& out, const Context& c, GLenum target) {
  const bool one_d = target == GL_TEXTURE_1D;
  std::shared_ptr<TextureObject> bound = one_d ? c.bound_texture_1d : c.bound_texture;
  const TextureObject& t = bound ? *bound : (one_d ? c.default_texture_1d : c.default_texture);
  const float min_filter = static_cast<float>(t.min_filter), mag_filter = static_cast<float>(t.mag_filter);
  const float wrap_s = static_cast<float>(t.wrap_s), wrap_t = static_cast<float>(t.wrap_t);
  const Vec4 border = t.border_color;
  const float priority = t.priority;
  out.push_back([target, bound, min_filter, mag_filter, wrap_s, wrap_t, border, priority](Context& to) {
    bool alive = false;
    if (bound) {
      std::lock_guard<std::mutex> lock(to.list_store->mutex);
      auto it = to.list_store->textures.objects.find(bound->name);
      alive = it != to.list_store->textures.objects.end() && it->second == bound;
    }
    bind_texture(to, target, alive ? bound->name : 0);
    if (bound && !alive) return;
    const float border_v[4] = {border.x, border.y, border.z, border.w};
    tex_parameter(to, target, GL_TEXTURE_MIN_FILTER, &min_filter, false);
    tex_parameter(to, target, GL_TEXTURE_MAG_FILTER, &mag_filter, false);
    tex_parameter(to, target, GL_TEXTURE_WRAP_S, &wrap_s, false);
    tex_parameter(to, target, GL_TEXTURE_WRAP_T, &wrap_t, false);
    tex_parameter(to, target, GL_TEXTURE_BORDER_COLOR, border_v, true);
    tex_parameter(to, target, GL_TEXTURE_PRIORITY, &priority, false);
  });
}

void save_texture(Restores& out, const Context& c) {
  keep(out, c, &Context::texture_1d);
  keep(out, c, &Context::texture_2d);
  keep(out, c, &Context::tex_env_mode);
  keep(out, c, &Context::tex_env_color);
  save_texture_binding(out, c, GL_TEXTURE_1D);
  save_texture_binding(out, c, GL_TEXTURE_2D);
}

void save_scissor(Restores& out, const Context& c) {
  keep(out, c, &Context::scissor_test);
  keep(out, c, &Context::scissor);
}

void save_color_buffer(Restores& out, const Context& c) {
  keep(out, c, &Context::dither);
  keep(out, c, &Context::clear_color);
  keep(out, c, &Context::clear_index);
  keep(out, c, &Context::index_mask);
}

void save_hint(Restores& out, const Context& c) { keep(out, c, &Context::hints); }

void save_list(Restores& out, const Context& c) { keep(out, c, &Context::list_base); }

void save_pixel_store(Restores& out, const Context& c) {
  keep(out, c, &Context::pack);
  keep(out, c, &Context::unpack);
}

void save_vertex_arrays(Restores& out, const Context& c) {
  keep(out, c, &Context::vertex_array);
  keep(out, c, &Context::normal_array);
  keep(out, c, &Context::color_array);
  keep(out, c, &Context::texcoord_array);
  keep(out, c, &Context::index_array);
  keep(out, c, &Context::edge_flag_array);
}

struct Group {
  GLbitfield bit;
  void (*save)(Restores&, const Context&);
};

// In the order of GL 1.1 table 6.x; groups without state in softlight are absent
// (their bits are accepted and save nothing).
constexpr Group kServerGroups[] = {
    {GL_CURRENT_BIT, save_current},   {GL_POINT_BIT, save_point},
    {GL_LINE_BIT, save_line},         {GL_POLYGON_BIT, save_polygon},
    {GL_LIGHTING_BIT, save_lighting}, {GL_DEPTH_BUFFER_BIT, save_depth_buffer},
    {GL_ENABLE_BIT, save_enable},     {GL_TRANSFORM_BIT, save_transform},
    {GL_VIEWPORT_BIT, save_viewport}, {GL_TEXTURE_BIT, save_texture},
    {GL_SCISSOR_BIT, save_scissor},   {GL_COLOR_BUFFER_BIT, save_color_buffer},
    {GL_HINT_BIT, save_hint},         {GL_LIST_BIT, save_list},
    {GL_EVAL_BIT, save_eval},
};
constexpr Group kClientGroups[] = {
    {GL_CLIENT_PIXEL_STORE_BIT, save_pixel_store},
    {GL_CLIENT_VERTEX_ARRAY_BIT, save_vertex_arrays},
};

template <std::size_t N>
void push(Context& c, std::vector<AttribRecord>& stack, int max_depth, const Group (&groups)[N],
          GLbitfield mask) {
  if (static_cast<int>(stack.size()) >= max_depth) return c.set_error(GL_STACK_OVERFLOW);
  AttribRecord r;
  r.mask = mask;
  for (const Group& g : groups)
    if (mask & g.bit) g.save(r.restores, c);
  stack.push_back(std::move(r));
}

void pop(Context& c, std::vector<AttribRecord>& stack) {
  if (stack.empty()) return c.set_error(GL_STACK_UNDERFLOW);
  AttribRecord r = std::move(stack.back());
  stack.pop_back();
  // Last saved, first restored: the texture group rebinds before it sets parameters.
  for (auto it = r.restores.rbegin(); it != r.restores.rend(); ++it) (*it)(c);
  c.state_changed();
}

}  // namespace

void push_attrib(Context& c, GLbitfield mask) {
  push(c, c.attrib_stack, kAttribStackDepth, kServerGroups, mask);
}

void pop_attrib(Context& c) { pop(c, c.attrib_stack); }

namespace api {

void glPushAttrib(Context& c, GLbitfield mask) {
  SL_RECORD(Op::kPushAttrib, W(mask));
  push_attrib(c, mask);
}
void glPopAttrib(Context& c) {
  SL_RECORD(Op::kPopAttrib);
  pop_attrib(c);
}
// Client state: executed at once, never compiled into a display list (GL 1.1 section 5.4).
void glPushClientAttrib(Context& c, GLbitfield mask) {
  push(c, c.client_attrib_stack, kClientAttribStackDepth, kClientGroups, mask);
}
void glPopClientAttrib(Context& c) { pop(c, c.client_attrib_stack); }

}  // namespace api
}  // namespace softlight::gl
