// Display lists (GL 2.1 section 5.4). A list is a tagged vector of 32-bit words: a
// header word (opcode in the low 16 bits, payload length in the high 16) followed by
// the payload. Lists live in a ListStore that contexts created with a share list
// share, under a mutex; replay holds a reference to the list, so deleting it while it
// runs is safe.
#include <algorithm>
#include <cstring>

#include "gl/api.hpp"
#include "gl/commands.hpp"

namespace softlight::gl {

namespace {

// Bytes of the list being compiled so far.
std::size_t compiling_bytes(const Context& c) {
  return c.compiling_words.size() * sizeof(std::uint32_t) + c.compiling_image_bytes + c.compiling_block_bytes;
}

}  // namespace

void record(Context& c, Op op, std::initializer_list<Word> payload) {
  if (c.compiling_overflowed) return;
  const std::size_t bytes = (1 + payload.size()) * sizeof(std::uint32_t);
  {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    if (c.list_store->bytes + compiling_bytes(c) + bytes > kListMemoryCap) {
      c.compiling_overflowed = true;
      c.set_error(GL_OUT_OF_MEMORY);
      return;
    }
  }
  c.compiling_words.push_back(static_cast<std::uint32_t>(op) | (static_cast<std::uint32_t>(payload.size()) << 16));
  for (Word w : payload) c.compiling_words.push_back(w.bits);
}

std::uint32_t record_image(Context& c, std::shared_ptr<const std::vector<Vec4>> image) {
  if (!image || c.compiling_overflowed) return kNoImage;
  const std::size_t bytes = image->size() * sizeof(Vec4);
  {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    if (c.list_store->bytes + compiling_bytes(c) + bytes > kListMemoryCap) {
      c.compiling_overflowed = true;
      c.set_error(GL_OUT_OF_MEMORY);
      return kNoImage;
    }
  }
  c.compiling_images.push_back(std::move(image));
  c.compiling_image_bytes += bytes;
  return static_cast<std::uint32_t>(c.compiling_images.size() - 1);
}

bool record_block(Context& c, std::shared_ptr<const RetainedBlock> block) {
  if (c.compiling_overflowed) return false;
  const std::size_t bytes = block->bytes();
  {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    // Room for the block and its command word.
    if (c.list_store->bytes + compiling_bytes(c) + bytes + 2 * sizeof(std::uint32_t) > kListMemoryCap) return false;
  }
  const auto index = static_cast<std::uint32_t>(c.compiling_blocks.size());
  c.compiling_blocks.push_back(std::move(block));
  c.compiling_block_bytes += bytes;
  record(c, Op::kRetained, {W(index)});
  return true;
}

namespace {

double as_double(const std::uint32_t* w) {
  return std::bit_cast<double>(std::uint64_t(w[0]) | (std::uint64_t(w[1]) << 32));
}

Mat4 as_matrix(const std::uint32_t* w) {
  Mat4 m;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m.m[col][row] = as_float(w[col * 4 + row]);
  return m;
}

std::shared_ptr<const DisplayList> find_list(Context& c, GLuint name) {
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  auto it = c.list_store->lists.find(name);
  return it == c.list_store->lists.end() ? nullptr : it->second;
}

// The retained block of the glBegin ... glEnd whose kBegin header is at words[at],
// or null when the block cannot be one: its body holds other commands than vertex
// attributes, it never ends, or a vertex precedes the first value of an attribute the
// block sets (that vertex takes the value current at replay, the later ones not, so
// neither "all inherited" nor "all recorded" describes it). `end_at` receives the
// offset past kEnd.
std::shared_ptr<RetainedBlock> retain_block(const std::vector<std::uint32_t>& words, std::size_t at,
                                            std::size_t& end_at) {
  const std::uint32_t mode = words[at + 1];
  if (!is_primitive_mode(mode)) return nullptr;
  auto b = std::make_shared<RetainedBlock>();
  b->mode = mode;
  bool normal_late = false, color_late = false, texcoord_late = false;
  std::size_t w = at + 1 + (words[at] >> 16);
  while (w < words.size()) {
    const Op op = static_cast<Op>(words[w] & 0xFFFF);
    const std::uint32_t* a = words.data() + w + 1;
    w += 1 + (words[w] >> 16);
    auto f = [&](int i) { return as_float(a[i]); };
    const bool any_vertex = !b->positions.empty();
    switch (op) {
      case Op::kEnd: {
        if (b->positions.empty()) return nullptr;  // nothing to draw: the commands are as cheap
        if ((b->sets_normal && normal_late) || (b->sets_color && color_late) ||
            (b->sets_texcoord && texcoord_late))
          return nullptr;
        end_at = w;
        assemble_retained(*b);
        b->positions.shrink_to_fit();
        b->normals.shrink_to_fit();
        b->colors.shrink_to_fit();
        b->texcoords.shrink_to_fit();
        b->indices.shrink_to_fit();
        return b;
      }
      case Op::kVertex:
        b->positions.push_back({f(0), f(1), f(2), f(3)});
        if (b->sets_normal) b->normals.push_back(b->last_normal);
        if (b->sets_color) b->colors.push_back(b->last_color);
        if (b->sets_texcoord) b->texcoords.push_back({b->last_texcoord.x, b->last_texcoord.y});
        break;
      case Op::kNormal:
        if (!b->sets_normal) normal_late = any_vertex;
        b->sets_normal = true;
        b->last_normal = {f(0), f(1), f(2)};
        break;
      case Op::kColor:
        if (!b->sets_color) color_late = any_vertex;
        b->sets_color = true;
        b->last_color = {f(0), f(1), f(2), f(3)};
        break;
      case Op::kTexCoord:
        if (!b->sets_texcoord) texcoord_late = any_vertex;
        b->sets_texcoord = true;
        b->last_texcoord = {f(0), f(1), f(2), f(3)};
        break;
      default: return nullptr;
    }
  }
  return nullptr;
}

// Finds the blocks of a list being stored that replay as retained geometry, as long
// as they fit in kRetainedMemoryCap beside `other_bytes` of other lists.
void retain_blocks(DisplayList& list, std::size_t other_bytes) {
  const std::vector<std::uint32_t>& words = list.words;
  std::size_t w = 0;
  while (w < words.size()) {
    const std::size_t next = w + 1 + (words[w] >> 16);
    if (static_cast<Op>(words[w] & 0xFFFF) != Op::kBegin) {
      w = next;
      continue;
    }
    std::size_t end_at = 0;
    std::shared_ptr<RetainedBlock> b = retain_block(words, w, end_at);
    if (!b) {
      w = next;
      continue;
    }
    // Past the cap the list still works, only through its commands.
    if (other_bytes + list.retained_bytes + b->bytes() > kRetainedMemoryCap) return;
    list.retained_bytes += b->bytes();
    list.retained.push_back({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(end_at), std::move(b)});
    w = end_at;
  }
}

void execute(Context& c, const DisplayList& list) {
  const std::uint32_t* const words = list.words.data();
  const std::uint32_t* w = words;
  const std::uint32_t* const end_words = w + list.words.size();
  auto retained = list.retained.begin();
  while (w < end_words) {
    const Op op = static_cast<Op>(*w & 0xFFFF);
    const std::uint32_t length = *w >> 16;
    const std::uint32_t* a = w + 1;
    const auto at = static_cast<std::uint32_t>(w - words);
    w = a + length;
    if (c.in_begin_end && !allowed_in_begin_end(op)) {
      c.set_error(GL_INVALID_OPERATION);
      continue;
    }
    auto f = [&](int i) { return as_float(a[i]); };
    auto i32 = [&](int i) { return static_cast<GLint>(a[i]); };
    switch (op) {
      case Op::kBegin:
        while (retained != list.retained.end() && retained->begin_word < at) ++retained;
        if (retained != list.retained.end() && retained->begin_word == at && draw_retained(c, retained->block)) {
          w = words + retained->end_word;
          break;
        }
        begin(c, a[0]);
        break;
      case Op::kEnd: end(c); break;
      case Op::kRetained: {
        const std::shared_ptr<const RetainedBlock>& block = list.blocks[a[0]];
        if (!draw_retained(c, block)) replay_elements(c, *block);
        break;
      }
      case Op::kVertex: vertex(c, {f(0), f(1), f(2), f(3)}); break;
      case Op::kNormal: set_normal(c, {f(0), f(1), f(2)}); break;
      case Op::kColor: set_color(c, {f(0), f(1), f(2), f(3)}); break;
      case Op::kTexCoord: set_texcoord(c, {f(0), f(1), f(2), f(3)}); break;
      case Op::kIndex: set_index(c, f(0)); break;
      case Op::kEdgeFlag: set_edge_flag(c, a[0] != 0); break;
      case Op::kEvalCoord1: eval_coord1(c, f(0)); break;
      case Op::kEvalCoord2: eval_coord2(c, f(0), f(1)); break;
      case Op::kEvalPoint1: eval_point1(c, i32(0)); break;
      case Op::kEvalPoint2: eval_point2(c, i32(0), i32(1)); break;
      case Op::kMap1:
      case Op::kMap2: {
        const std::uint32_t data = a[op == Op::kMap1 ? 4 : 7];
        const float* points = data < list.images.size() ? &list.images[data]->front().x : nullptr;
        if (op == Op::kMap1)
          map1(c, a[0], f(1), f(2), i32(3), points);
        else
          map2(c, a[0], f(1), f(2), i32(3), f(4), f(5), i32(6), points);
        break;
      }
      case Op::kMapGrid1: map_grid1(c, i32(0), f(1), f(2)); break;
      case Op::kMapGrid2: map_grid2(c, i32(0), f(1), f(2), i32(3), f(4), f(5)); break;
      case Op::kEvalMesh1: eval_mesh1(c, a[0], i32(1), i32(2)); break;
      case Op::kEvalMesh2: eval_mesh2(c, a[0], i32(1), i32(2), i32(3), i32(4)); break;
      case Op::kClearIndex: clear_index(c, f(0)); break;
      case Op::kIndexMask: index_mask(c, a[0]); break;
      case Op::kPushAttrib: push_attrib(c, a[0]); break;
      case Op::kPopAttrib: pop_attrib(c); break;
      case Op::kMaterial: {
        const float v[4] = {f(3), f(4), f(5), f(6)};
        material(c, a[0], a[1], v, a[2] != 0);
        break;
      }
      case Op::kCallList: call_list(c, a[0]); break;
      case Op::kCallLists:
        for (std::uint32_t k = 0; k < length; ++k) call_list(c, c.list_base + a[k]);
        break;
      case Op::kEnable: enable(c, a[0], true); break;
      case Op::kDisable: enable(c, a[0], false); break;
      case Op::kLight: {
        const float v[4] = {f(3), f(4), f(5), f(6)};
        light(c, a[0], a[1], v, a[2] != 0);
        break;
      }
      case Op::kLightModel: {
        const float v[4] = {f(2), f(3), f(4), f(5)};
        light_model(c, a[0], v, a[1] != 0);
        break;
      }
      case Op::kColorMaterial: color_material(c, a[0], a[1]); break;
      case Op::kShadeModel: shade_model(c, a[0]); break;
      case Op::kHint: hint(c, a[0], a[1]); break;
      case Op::kMatrixMode: matrix_mode(c, a[0]); break;
      case Op::kLoadIdentity: load_identity(c); break;
      case Op::kLoadMatrix: load_matrix(c, as_matrix(a)); break;
      case Op::kMultMatrix: mult_matrix(c, as_matrix(a)); break;
      case Op::kPushMatrix: push_matrix(c); break;
      case Op::kPopMatrix: pop_matrix(c); break;
      case Op::kTranslate: translate(c, f(0), f(1), f(2)); break;
      case Op::kRotate: rotate(c, f(0), f(1), f(2), f(3)); break;
      case Op::kScale: scale(c, f(0), f(1), f(2)); break;
      case Op::kFrustum:
        frustum(c, as_double(a), as_double(a + 2), as_double(a + 4), as_double(a + 6), as_double(a + 8),
                as_double(a + 10));
        break;
      case Op::kOrtho:
        ortho(c, as_double(a), as_double(a + 2), as_double(a + 4), as_double(a + 6), as_double(a + 8),
              as_double(a + 10));
        break;
      case Op::kViewport: viewport(c, i32(0), i32(1), i32(2), i32(3)); break;
      case Op::kDepthRange: depth_range(c, as_double(a), as_double(a + 2)); break;
      case Op::kClearColor: clear_color(c, {f(0), f(1), f(2), f(3)}); break;
      case Op::kClearDepth: clear_depth(c, f(0)); break;
      case Op::kClear: clear(c, a[0]); break;
      case Op::kDepthFunc: depth_func(c, a[0]); break;
      case Op::kDepthMask: depth_mask(c, a[0] != 0); break;
      case Op::kCullFace: cull_face(c, a[0]); break;
      case Op::kFrontFace: front_face(c, a[0]); break;
      case Op::kPolygonMode: polygon_mode(c, a[0], a[1]); break;
      case Op::kPolygonOffset: polygon_offset(c, f(0), f(1)); break;
      case Op::kScissor: scissor(c, i32(0), i32(1), i32(2), i32(3)); break;
      case Op::kPointSize: point_size(c, f(0)); break;
      case Op::kLineWidth: line_width(c, f(0)); break;
      case Op::kListBase: list_base(c, a[0]); break;
      case Op::kBindTexture: bind_texture(c, a[0], a[1]); break;
      case Op::kTexImage1D:
      case Op::kTexImage2D: {
        const Vec4* rgba = a[8] < list.images.size() ? list.images[a[8]]->data() : nullptr;
        tex_image(c, op == Op::kTexImage1D ? 1 : 2, a[0], i32(1), i32(2), i32(3), i32(4), i32(5), a[6], a[7],
                  rgba);
        break;
      }
      case Op::kTexSubImage1D:
      case Op::kTexSubImage2D: {
        const Vec4* rgba = a[8] < list.images.size() ? list.images[a[8]]->data() : nullptr;
        tex_sub_image(c, op == Op::kTexSubImage1D ? 1 : 2, a[0], i32(1), i32(2), i32(3), i32(4), i32(5), a[6],
                      a[7], rgba);
        break;
      }
      case Op::kCopyTexImage:
        copy_tex_image(c, i32(0), a[1], i32(2), i32(3), i32(4), i32(5), i32(6), i32(7), i32(8));
        break;
      case Op::kCopyTexSubImage:
        copy_tex_sub_image(c, i32(0), a[1], i32(2), i32(3), i32(4), i32(5), i32(6), i32(7), i32(8));
        break;
      case Op::kTexParameter: {
        const float v[4] = {f(3), f(4), f(5), f(6)};
        tex_parameter(c, a[0], a[1], v, a[2] != 0);
        break;
      }
      case Op::kTexEnv: {
        const float v[4] = {f(3), f(4), f(5), f(6)};
        tex_env(c, a[0], a[1], v, a[2] != 0);
        break;
      }
    }
  }
}

// The list names glCallLists(n, type, lists) reads, before the list base is added
// (GL 2.1 section 5.4); false for an unknown type.
bool read_list_names(GLsizei n, GLenum type, const GLvoid* lists, std::vector<std::uint32_t>& out) {
  const unsigned char* p = static_cast<const unsigned char*>(lists);
  out.resize(static_cast<std::size_t>(n));
  for (GLsizei k = 0; k < n; ++k) {
    std::uint32_t v = 0;
    switch (type) {
      case GL_BYTE: v = static_cast<std::uint32_t>(static_cast<std::int32_t>(reinterpret_cast<const GLbyte*>(p)[k])); break;
      case GL_UNSIGNED_BYTE: v = p[k]; break;
      case GL_SHORT: {
        GLshort s;
        std::memcpy(&s, p + 2 * std::size_t(k), 2);
        v = static_cast<std::uint32_t>(static_cast<std::int32_t>(s));
        break;
      }
      case GL_UNSIGNED_SHORT: {
        GLushort s;
        std::memcpy(&s, p + 2 * std::size_t(k), 2);
        v = s;
        break;
      }
      case GL_INT:
      case GL_UNSIGNED_INT:
      case GL_FLOAT: {
        std::uint32_t u;
        std::memcpy(&u, p + 4 * std::size_t(k), 4);
        if (type == GL_FLOAT) {
          float fl;
          std::memcpy(&fl, &u, 4);
          u = static_cast<std::uint32_t>(static_cast<std::int64_t>(fl));
        }
        v = u;
        break;
      }
      // Names made of bytes, most significant first.
      case GL_2_BYTES: v = (std::uint32_t(p[2 * k]) << 8) | p[2 * k + 1]; break;
      case GL_3_BYTES: v = (std::uint32_t(p[3 * k]) << 16) | (std::uint32_t(p[3 * k + 1]) << 8) | p[3 * k + 2]; break;
      case GL_4_BYTES:
        v = (std::uint32_t(p[4 * k]) << 24) | (std::uint32_t(p[4 * k + 1]) << 16) | (std::uint32_t(p[4 * k + 2]) << 8) |
            p[4 * k + 3];
        break;
      default: return false;
    }
    out[static_cast<std::size_t>(k)] = v;
  }
  return true;
}

}  // namespace

void call_list(Context& c, GLuint name) {
  // Calls nested deeper than GL_MAX_LIST_NESTING are ignored (section 5.4).
  if (c.list_depth >= kMaxListNesting) return;
  if (c.list_depth == 0) {
    c.list_replay_bytes = 0;
    c.list_replay_stopped = false;
  }
  if (c.list_replay_stopped) return;
  std::shared_ptr<const DisplayList> list = find_list(c, name);
  if (!list) return;
  // Every list run counts against kListReplayCap, as its size or kListRunMinimumBytes,
  // whichever is more. (Calls of unknown lists cost nothing here: the words of the
  // command calling them already counted.)
  const std::size_t cost = std::max(list->bytes(), kListRunMinimumBytes);
  if (cost > kListReplayCap - c.list_replay_bytes) {
    c.list_replay_stopped = true;
    c.set_error(GL_OUT_OF_MEMORY);
    return;
  }
  c.list_replay_bytes += cost;
  ++c.list_depth;
  try {
    execute(c, *list);
  } catch (...) {
    --c.list_depth;
    throw;
  }
  --c.list_depth;
}

void list_base(Context& c, GLuint base) { c.list_base = base; }

namespace api {

GLuint glGenLists(Context& c, GLsizei range) {
  if (range < 0) {
    c.set_error(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  auto& lists = c.list_store->lists;
  // The first run of `range` unused names, each made an empty list.
  GLuint first = 1;
  for (;;) {
    if (std::uint64_t(first) + std::uint64_t(range) - 1 > 0xFFFFFFFFull) return 0;
    GLuint k = 0;
    while (k < static_cast<GLuint>(range) && !lists.count(first + k)) ++k;
    if (k == static_cast<GLuint>(range)) break;
    first += k + 1;
  }
  auto empty = std::make_shared<const DisplayList>();
  for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) lists[first + k] = empty;
  return first;
}

void glNewList(Context& c, GLuint list, GLenum mode) {
  if (list == 0) return c.set_error(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return c.set_error(GL_INVALID_ENUM);
  if (c.compiling_list != 0) return c.set_error(GL_INVALID_OPERATION);
  c.compiling_list = list;
  c.compiling_mode = mode;
  c.compiling_words.clear();
  c.compiling_images.clear();
  c.compiling_image_bytes = 0;
  c.compiling_blocks.clear();
  c.compiling_block_bytes = 0;
  c.compiling_overflowed = false;
}

void glEndList(Context& c) {
  if (c.compiling_list == 0) return c.set_error(GL_INVALID_OPERATION);
  auto list = std::make_shared<DisplayList>();
  list->words = std::move(c.compiling_words);
  list->words.shrink_to_fit();
  list->images = std::move(c.compiling_images);
  list->image_bytes = c.compiling_image_bytes;
  list->blocks = std::move(c.compiling_blocks);
  list->block_bytes = c.compiling_block_bytes;
  std::size_t other_bytes = 0;
  {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    other_bytes = c.list_store->retained_bytes;
    auto it = c.list_store->lists.find(c.compiling_list);
    if (it != c.list_store->lists.end() && it->second) other_bytes -= it->second->retained_bytes;
  }
  // Outside the lock: assembling a big list takes a while. Another context sharing
  // the store may store lists meanwhile, so the cap is checked again below.
  retain_blocks(*list, other_bytes);
  {
    std::lock_guard<std::mutex> lock(c.list_store->mutex);
    auto& slot = c.list_store->lists[c.compiling_list];
    if (slot) {
      c.list_store->bytes -= slot->bytes();
      c.list_store->retained_bytes -= slot->retained_bytes;
    }
    if (c.list_store->retained_bytes + list->retained_bytes > kRetainedMemoryCap) {
      list->retained.clear();
      list->retained_bytes = 0;
    }
    c.list_store->bytes += list->bytes();
    c.list_store->retained_bytes += list->retained_bytes;
    slot = std::move(list);
  }
  c.compiling_words = {};
  c.compiling_images = {};
  c.compiling_image_bytes = 0;
  c.compiling_blocks = {};
  c.compiling_block_bytes = 0;
  c.compiling_list = 0;
  c.compiling_mode = 0;
  c.compiling_overflowed = false;
}

void glCallList(Context& c, GLuint list) {
  SL_RECORD(Op::kCallList, W(list));
  call_list(c, list);
}

void glCallLists(Context& c, GLsizei n, GLenum type, const GLvoid* lists) {
  if (n < 0) return c.set_error(GL_INVALID_VALUE);
  std::vector<std::uint32_t> names;
  if (!read_list_names(n, type, n > 0 ? lists : nullptr, names)) return c.set_error(GL_INVALID_ENUM);
  if (n == 0 || !lists) return;
  if (c.recording()) {
    // The names are stored; the list base is added when the list runs.
    if (!c.compiling_overflowed) {
      std::lock_guard<std::mutex> lock(c.list_store->mutex);
      const std::size_t bytes = (1 + names.size()) * sizeof(std::uint32_t) + compiling_bytes(c);
      if (names.size() > 0xFFFF || c.list_store->bytes + bytes > kListMemoryCap) {
        c.compiling_overflowed = true;
        c.set_error(GL_OUT_OF_MEMORY);
      } else {
        c.compiling_words.push_back(static_cast<std::uint32_t>(Op::kCallLists) |
                                    (static_cast<std::uint32_t>(names.size()) << 16));
        c.compiling_words.insert(c.compiling_words.end(), names.begin(), names.end());
      }
    }
    if (!c.executing()) return;
  }
  for (std::uint32_t name : names) call_list(c, c.list_base + name);
}

void glDeleteLists(Context& c, GLuint list, GLsizei range) {
  if (range < 0) return c.set_error(GL_INVALID_VALUE);
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  auto& lists = c.list_store->lists;
  auto in_range = [&](GLuint name) { return name >= list && std::uint64_t(name - list) < std::uint64_t(range); };
  if (static_cast<std::size_t>(range) > lists.size()) {
    // A range wider than the table: walk the table instead of the range.
    for (auto it = lists.begin(); it != lists.end();) {
      if (in_range(it->first)) {
        c.list_store->bytes -= it->second->bytes();
        c.list_store->retained_bytes -= it->second->retained_bytes;
        it = lists.erase(it);
      } else {
        ++it;
      }
    }
    return;
  }
  for (GLsizei k = 0; k < range; ++k) {
    const std::uint64_t name = std::uint64_t(list) + static_cast<std::uint64_t>(k);
    if (name > 0xFFFFFFFFull) break;
    auto it = lists.find(static_cast<GLuint>(name));
    if (it == lists.end()) continue;
    c.list_store->bytes -= it->second->bytes();
    c.list_store->retained_bytes -= it->second->retained_bytes;
    lists.erase(it);
  }
}

GLboolean glIsList(Context& c, GLuint list) {
  std::lock_guard<std::mutex> lock(c.list_store->mutex);
  return c.list_store->lists.count(list) ? GL_TRUE : GL_FALSE;
}

void glListBase(Context& c, GLuint base) {
  SL_RECORD(Op::kListBase, W(base));
  list_base(c, base);
}

}  // namespace api
}  // namespace softlight::gl
