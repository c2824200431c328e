// Wavefront OBJ and MTL. Our own reader rather than tinyobjloader: see
// docs/mesh-formats.md (every error needs its line, and the Debian tinyobjloader
// accepts malformed numbers and indices without saying where).
//
// Supported OBJ statements: v (x y z, x y z w, or x y z r g b), vt (u [v [w]]), vn,
// f / fo with v, v/vt, v//vn, v/vt/vn corners (1-based, or negative = relative to the
// last element defined so far), usemtl, mtllib. l and p (lines, points) and the
// free-form geometry statements are ignored; so are o, g, s and unknown keywords.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <unordered_map>

#include "io/mesh_readers.hpp"

namespace softlight::mesh_io {

namespace {

namespace fs = std::filesystem;

// ---- MTL ------------------------------------------------------------------------------

struct MtlEntry {
  Material material;
  std::string diffuse_map, specular_map, bump_map, emission_map, alpha_map, normal_map;
  float bump_multiplier = 1.0f;
};

using MaterialLibrary = std::map<std::string, MtlEntry>;

// Properties as the MTL file states them, turned into a Material once the entry ends
// (illum changes how the colours map onto the OpenGL material).
struct MtlRaw {
  MtlEntry entry;
  Vec3 kd{0.8f, 0.8f, 0.8f};
  float dissolve = 1.0f;
  int illum = 2;
};

Vec3 mtl_colour(const LineScanner& sc, const std::vector<Token>& tok) {
  if (tok.size() >= 2 && (tok[1].text == "spectral" || tok[1].text == "xyz")) {
    sc.fail_at(tok[1], std::string(tok[0].text) + " " + std::string(tok[1].text) +
                           " colours are not supported (use r g b)");
  }
  if (tok.size() != 2 && tok.size() != 4) {
    sc.fail_at(tok[0], std::string(tok[0].text) + " needs 1 or 3 numbers (r [g b])");
  }
  Vec3 c;
  c.x = token_float(sc, tok[1], "red component");
  c.y = tok.size() == 4 ? token_float(sc, tok[2], "green component") : c.x;
  c.z = tok.size() == 4 ? token_float(sc, tok[3], "blue component") : c.x;
  for (int k = 0; k < 3; ++k) {
    if (c[k] < 0.0f) sc.fail_at(tok[1 + (tok.size() == 4 ? k : 0)], "colour components must be >= 0");
  }
  return c;
}

float mtl_scalar(const LineScanner& sc, const std::vector<Token>& tok, std::size_t at,
                 const char* what) {
  if (tok.size() != at + 1) sc.fail_at(tok[0], std::string(tok[0].text) + " needs one number");
  return token_float(sc, tok[at], what);
}

// A map statement: options (-bm, -o, -s, ...) then the file name, which may contain
// spaces. Returns the texture path made absolute against the MTL's folder.
std::string mtl_map(const LineScanner& sc, const std::vector<Token>& tok,
                    const std::string& mtl_dir, float* bump_multiplier) {
  // Arguments each option takes; -o, -s and -t take 1 to 3 numbers.
  static const std::map<std::string_view, int> kOptionArgs = {
      {"-blendu", 1}, {"-blendv", 1}, {"-bm", 1},  {"-boost", 1}, {"-cc", 1},
      {"-clamp", 1},  {"-imfchan", 1}, {"-mm", 2}, {"-texres", 1}, {"-type", 1},
      {"-o", -3},     {"-s", -3},     {"-t", -3}};
  std::size_t i = 1;
  while (i < tok.size() && tok[i].text.size() > 1 && tok[i].text[0] == '-') {
    const auto it = kOptionArgs.find(tok[i].text);
    if (it == kOptionArgs.end()) {
      sc.fail_at(tok[i], "unknown texture option '" + std::string(tok[i].text) + "'");
    }
    const Token& option = tok[i++];
    if (it->second > 0) {
      if (i + static_cast<std::size_t>(it->second) > tok.size()) {
        sc.fail_at(option, "texture option " + std::string(option.text) + " needs " +
                               std::to_string(it->second) + " argument(s)");
      }
      if (option.text == "-bm") {
        const float value = token_float(sc, tok[i], "bump multiplier");
        // The scene file's bump_scale bound, so a model means the same in both.
        if (!(std::fabs(value) <= kMaxBumpScale))
          sc.fail_at(tok[i], "bump multiplier -bm must be between -" + std::to_string(int(kMaxBumpScale)) +
                                 " and " + std::to_string(int(kMaxBumpScale)) + " (got " +
                                 std::string(tok[i].text) + ")");
        if (bump_multiplier != nullptr) *bump_multiplier = value;
      }
      i += static_cast<std::size_t>(it->second);
    } else {
      // Up to three numbers; the file name follows.
      int taken = 0;
      float unused = 0;
      while (taken < -it->second && i + 1 < tok.size() &&
             parse_float(tok[i].text, unused) == NumberStatus::kOk) {
        ++i;
        ++taken;
      }
      if (taken == 0) sc.fail_at(option, "texture option " + std::string(option.text) + " needs a number");
    }
  }
  if (i >= tok.size()) sc.fail_at(tok[0], std::string(tok[0].text) + " needs a file name");
  const std::string_view name = sc.line().substr(static_cast<std::size_t>(tok[i].column - 1));
  std::string_view trimmed = name;
  while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\t')) trimmed.remove_suffix(1);
  return absolute_path_in(mtl_dir, trimmed);
}

void finish_material(MtlRaw& raw, MaterialLibrary& library, const std::string& name) {
  Material& m = raw.entry.material;
  m.diffuse = to_vec4(raw.kd, raw.dissolve);
  // illum 0: "colour on, ambient off": Kd shown unlit; illum 1: no highlight.
  if (raw.illum == 0) {
    m.emission = m.emission + raw.kd;
    m.ambient = {0, 0, 0};
    m.diffuse = to_vec4({0, 0, 0}, raw.dissolve);
    m.specular = {0, 0, 0};
  } else if (raw.illum == 1) {
    m.specular = {0, 0, 0};
  }
  library[name] = raw.entry;
}

// Reads an MTL file into `library`. Materials start from the OpenGL defaults, so a
// property the file leaves out behaves as in OpenGL.
void read_mtl(const std::string& mtl_path, std::string_view data, MaterialLibrary& library) {
  const std::string mtl_dir = fs::path(absolute_path_in(".", mtl_path)).parent_path().string();
  LineScanner sc(data, mtl_path);
  std::vector<Token> tok;
  bool open = false;
  std::string name;
  MtlRaw raw;
  while (sc.next()) {
    sc.tokens(tok, '#');
    if (tok.empty()) continue;
    const std::string_view kw = tok[0].text;
    if (kw == "newmtl") {
      if (open) finish_material(raw, library, name);
      name = std::string(sc.rest_after(tok[0]));
      if (name.empty()) sc.fail_at(tok[0], "newmtl needs a material name");
      raw = MtlRaw{};
      open = true;
      continue;
    }
    const bool known = kw == "Ka" || kw == "Kd" || kw == "Ks" || kw == "Ke" || kw == "Ns" ||
                       kw == "d" || kw == "Tr" || kw == "illum" || kw == "map_Kd" ||
                       kw == "map_Ks" || kw == "map_Bump" || kw == "map_bump" || kw == "bump" ||
                       kw == "map_Ke" || kw == "map_d" || kw == "norm" || kw == "map_Kn";
    if (!known) continue;  // Ni, Tf, map_Ka, refl, PBR extensions, ...
    if (!open) sc.fail_at(tok[0], std::string(kw) + " before any newmtl");
    Material& m = raw.entry.material;
    if (kw == "Ka") {
      m.ambient = mtl_colour(sc, tok);
    } else if (kw == "Kd") {
      raw.kd = mtl_colour(sc, tok);
    } else if (kw == "Ks") {
      m.specular = mtl_colour(sc, tok);
    } else if (kw == "Ke") {
      m.emission = mtl_colour(sc, tok);
    } else if (kw == "Ns") {
      const float ns = mtl_scalar(sc, tok, 1, "shininess");
      if (ns < 0.0f) sc.fail_at(tok[1], "Ns must be >= 0");
      // MTL allows up to 1000; the OpenGL exponent stops at 128.
      m.shininess = std::min(ns, 128.0f);
    } else if (kw == "d" || kw == "Tr") {
      // "d -halo x" makes the dissolve depend on the view angle; the value is used as is.
      const std::size_t at = (tok.size() == 3 && tok[1].text == "-halo") ? 2 : 1;
      const float value = mtl_scalar(sc, tok, at, kw == "d" ? "dissolve" : "transparency");
      if (value < 0.0f || value > 1.0f) sc.fail_at(tok[at], std::string(kw) + " must be in [0, 1]");
      raw.dissolve = kw == "d" ? value : 1.0f - value;
    } else if (kw == "illum") {
      if (tok.size() != 2) sc.fail_at(tok[0], "illum needs one number");
      const std::int64_t illum = token_int(sc, tok[1], "illumination model");
      if (illum < 0 || illum > 10) sc.fail_at(tok[1], "illum must be 0 to 10");
      raw.illum = static_cast<int>(illum);
    } else if (kw == "map_Kd") {
      raw.entry.diffuse_map = mtl_map(sc, tok, mtl_dir, nullptr);
    } else if (kw == "map_Ks") {
      raw.entry.specular_map = mtl_map(sc, tok, mtl_dir, nullptr);
    } else if (kw == "map_Ke") {
      raw.entry.emission_map = mtl_map(sc, tok, mtl_dir, nullptr);
    } else if (kw == "map_d") {
      raw.entry.alpha_map = mtl_map(sc, tok, mtl_dir, nullptr);
    } else if (kw == "norm" || kw == "map_Kn") {
      raw.entry.normal_map = mtl_map(sc, tok, mtl_dir, nullptr);
    } else {
      raw.entry.bump_map = mtl_map(sc, tok, mtl_dir, &raw.entry.bump_multiplier);
    }
  }
  if (open) finish_material(raw, library, name);
}

// ---- OBJ ------------------------------------------------------------------------------

constexpr std::int32_t kNone = -1;

struct Corner {
  std::int32_t v = kNone, vt = kNone, vn = kNone;  // 0-based
  bool operator==(const Corner& o) const { return v == o.v && vt == o.vt && vn == o.vn; }
};

struct CornerHash {
  std::size_t operator()(const Corner& c) const {
    std::uint64_t h = static_cast<std::uint32_t>(c.v);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(c.vt);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(c.vn);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

struct Face {
  std::uint32_t first = 0, count = 0;  // into the corner list
  std::uint32_t group = 0;
};

struct Group {
  std::string material_name;  // empty: faces before any usemtl
  int usemtl_line = 0, usemtl_column = 0;
};

// Resolves one OBJ index against the `defined` elements read so far.
std::int32_t resolve_index(const LineScanner& sc, const Token& token, std::size_t defined,
                           const char* what) {
  const std::int64_t idx = token_int(sc, token, what);
  if (idx == 0) {
    sc.fail_at(token, std::string(what) + " 0 is invalid: OBJ indices start at 1 (or count back from -1)");
  }
  if (idx > 0) {
    if (static_cast<std::uint64_t>(idx) > defined) {
      sc.fail_at(token, std::string(what) + " " + std::to_string(idx) + " is out of range: " +
                            std::to_string(defined) + " defined so far");
    }
    return static_cast<std::int32_t>(idx - 1);
  }
  if (static_cast<std::uint64_t>(-(idx + 1)) >= defined) {
    sc.fail_at(token, "relative " + std::string(what) + " " + std::to_string(idx) +
                          " points before the first one (" + std::to_string(defined) +
                          " defined so far)");
  }
  return static_cast<std::int32_t>(static_cast<std::int64_t>(defined) + idx);
}

Corner parse_corner(const LineScanner& sc, const Token& token, std::size_t nv, std::size_t nvt,
                    std::size_t nvn) {
  Corner c;
  std::string_view fields[3];
  int columns[3] = {token.column, 0, 0};
  std::size_t n = 0, start = 0;
  for (std::size_t i = 0; i <= token.text.size(); ++i) {
    if (i == token.text.size() || token.text[i] == '/') {
      if (n == 3) sc.fail_at(token, "face corner '" + std::string(token.text) + "' has more than 3 fields");
      fields[n] = token.text.substr(start, i - start);
      columns[n] = token.column + static_cast<int>(start);
      ++n;
      start = i + 1;
    }
  }
  if (fields[0].empty()) sc.fail_at(token, "face corner '" + std::string(token.text) + "' has no vertex index");
  c.v = resolve_index(sc, {fields[0], columns[0]}, nv, "vertex index");
  if (n >= 2 && !fields[1].empty()) c.vt = resolve_index(sc, {fields[1], columns[1]}, nvt, "texcoord index");
  if (n == 3) {
    if (fields[2].empty()) sc.fail_at(token, "face corner '" + std::string(token.text) + "' has an empty normal index");
    c.vn = resolve_index(sc, {fields[2], columns[2]}, nvn, "normal index");
  }
  return c;
}

// One output part while it is being built.
struct PartBuilder {
  std::unordered_map<Corner, std::uint32_t, CornerHash> vertex_of;
  std::vector<Corner> corners;  // the corner behind each output vertex
  std::vector<std::uint32_t> indices;
};

// Reads the statements of one OBJ file into the elements they define, then turns the
// faces into one mesh per material.
class ObjReader {
 public:
  ObjReader(const std::string& path, std::string_view data, const MeshLimits& limits)
      : path_(path), limits_(limits), sc_(data, path) {}

  std::vector<MeshPart> read() {
    std::vector<Token> tok;
    while (sc_.next()) {
      sc_.tokens(tok, '#');
      if (!tok.empty()) read_statement(tok);
    }
    const std::vector<const MtlEntry*> entry_of = materials_of_groups();
    std::vector<PartBuilder> builders = share_vertices();
    std::vector<MeshPart> parts;
    for (std::uint32_t g : groups_by_first_use()) parts.push_back(make_part(g, entry_of[g], builders[g]));
    return parts;
  }

 private:
  void read_statement(const std::vector<Token>& tok) {
    const std::string_view kw = tok[0].text;
    if (kw == "v") read_position(tok);
    else if (kw == "vt") read_texcoord(tok);
    else if (kw == "vn") read_normal(tok);
    else if (kw == "f" || kw == "fo") read_face(tok);
    else if (kw == "usemtl") use_material(tok);
    else if (kw == "mtllib") read_material_libraries(tok);
    // l, p, o, g, s, vp, curves and surfaces, unknown statements: not triangles.
  }

  void read_position(const std::vector<Token>& tok) {
    const std::size_t n = tok.size() - 1;
    if (n != 3 && n != 4 && n != 6) {
      sc_.fail_at(tok[0], "v needs x y z, x y z w, or x y z r g b (got " + std::to_string(n) + " numbers)");
    }
    check_vertex_limit(path_, positions_.size(), 1, limits_);
    positions_.push_back({token_float(sc_, tok[1], "x coordinate"), token_float(sc_, tok[2], "y coordinate"),
                          token_float(sc_, tok[3], "z coordinate")});
    // w only weights rational free-form curves; it does not apply to polygons.
    if (n == 4) token_float(sc_, tok[4], "w coordinate");
    if (n == 6) {
      colors_.resize(positions_.size(), Vec4{1, 1, 1, 1});
      colors_.back() = {token_float(sc_, tok[4], "red component"), token_float(sc_, tok[5], "green component"),
                        token_float(sc_, tok[6], "blue component"), 1.0f};
      ++colored_vertices_;
    }
  }

  void read_texcoord(const std::vector<Token>& tok) {
    if (tok.size() < 2 || tok.size() > 4) sc_.fail_at(tok[0], "vt needs 1 to 3 numbers (u [v [w]])");
    check_vertex_limit(path_, texcoords_.size(), 1, limits_);
    Vec2 t{token_float(sc_, tok[1], "u coordinate"), 0.0f};
    if (tok.size() >= 3) t.y = token_float(sc_, tok[2], "v coordinate");
    if (tok.size() == 4) token_float(sc_, tok[3], "w coordinate");
    texcoords_.push_back(t);
  }

  void read_normal(const std::vector<Token>& tok) {
    if (tok.size() != 4) sc_.fail_at(tok[0], "vn needs 3 numbers (x y z)");
    check_vertex_limit(path_, normals_.size(), 1, limits_);
    const Vec3 n{token_float(sc_, tok[1], "normal x"), token_float(sc_, tok[2], "normal y"),
                 token_float(sc_, tok[3], "normal z")};
    const Vec3 unit = normalize(n);
    normals_.push_back(unit);
    zero_normal_.push_back(unit == Vec3{0, 0, 0});
  }

  // A polygon of the current material; its corners are resolved against the elements
  // defined so far, as relative indices require.
  void read_face(const std::vector<Token>& tok) {
    const std::size_t n = tok.size() - 1;
    if (n < 3) {
      sc_.fail_at(tok[0], "face has " + std::to_string(n) + " vertices; a face needs at least 3");
    }
    check_triangle_limit(path_, triangles_, n - 2, limits_);
    if (corners_.size() + n > std::numeric_limits<std::uint32_t>::max()) {
      sc_.fail_at(tok[0], "too many face corners");
    }
    triangles_ += n - 2;
    Face face;
    face.first = static_cast<std::uint32_t>(corners_.size());
    face.count = static_cast<std::uint32_t>(n);
    face.group = current_group_;
    for (std::size_t i = 1; i <= n; ++i) {
      corners_.push_back(parse_corner(sc_, tok[i], positions_.size(), texcoords_.size(), normals_.size()));
    }
    faces_.push_back(face);
  }

  // usemtl: the faces that follow belong to the named material's group, which is
  // checked against the libraries only at the end (mtllib may come later).
  void use_material(const std::vector<Token>& tok) {
    const std::string_view name = sc_.rest_after(tok[0]);
    if (name.empty()) sc_.fail_at(tok[0], "usemtl needs a material name");
    auto it = group_of_.find(name);
    if (it == group_of_.end()) {
      it = group_of_.emplace(std::string(name), static_cast<std::uint32_t>(groups_.size())).first;
      groups_.push_back(Group{std::string(name), sc_.line_number(), tok[0].column});
    }
    current_group_ = it->second;
  }

  void read_material_libraries(const std::vector<Token>& tok) {
    const std::string_view rest = sc_.rest_after(tok[0]);
    if (rest.empty()) sc_.fail_at(tok[0], "mtllib needs a file name");
    // "mtllib a.mtl b.mtl" names two libraries, but exporters also write names with
    // spaces: the whole rest of the line wins when it names a file.
    std::vector<std::string> names;
    std::error_code ec;
    if (fs::exists(fs::path(path_).parent_path() / std::string(rest), ec)) {
      names.emplace_back(rest);
    } else {
      for (std::size_t i = 1; i < tok.size(); ++i) names.emplace_back(tok[i].text);
    }
    for (const std::string& name : names) {
      const std::string mtl_path = resolve_inside(path_, name, "mtllib", sc_.line_number(), tok[0].column);
      std::string mtl_data;
      try {
        mtl_data = read_file_checked(mtl_path, limits_.max_file_bytes, "material library");
      } catch (const InputError& e) {
        sc_.fail_at(tok[0], "mtllib '" + name + "': " + e.what());
      }
      read_mtl(mtl_path, mtl_data, library_);
    }
    have_mtllib_ = true;
  }

  // The library entry of each group that has faces (nullptr for the rest and for the
  // faces before any usemtl). Materials named by usemtl must exist once every mtllib
  // has been read.
  std::vector<const MtlEntry*> materials_of_groups() const {
    std::vector<const MtlEntry*> entry_of(groups_.size(), nullptr);
    std::vector<bool> used(groups_.size(), false);
    for (const Face& f : faces_) used[f.group] = true;
    for (std::size_t g = 1; g < groups_.size(); ++g) {
      if (!used[g]) continue;
      const auto it = library_.find(groups_[g].material_name);
      if (it == library_.end()) {
        fail(path_, groups_[g].usemtl_line, groups_[g].usemtl_column,
             "usemtl '" + groups_[g].material_name + "': no such material" +
                 (have_mtllib_ ? " in the mtllib files" : " (the file has no mtllib)"));
      }
      entry_of[g] = &it->second;
    }
    return entry_of;
  }

  // Each face triangulated as a fan into its group's part; vertices are shared within
  // a part where a corner repeats the same v/vt/vn triple.
  std::vector<PartBuilder> share_vertices() const {
    std::vector<PartBuilder> builders(groups_.size());
    std::size_t vertices = 0;
    std::vector<std::uint32_t> polygon;
    for (const Face& f : faces_) {
      PartBuilder& b = builders[f.group];
      polygon.clear();
      for (std::uint32_t i = 0; i < f.count; ++i) {
        const Corner& c = corners_[f.first + i];
        auto [it, inserted] = b.vertex_of.try_emplace(c, static_cast<std::uint32_t>(b.corners.size()));
        if (inserted) {
          check_vertex_limit(path_, vertices, 1, limits_);
          ++vertices;
          b.corners.push_back(c);
        }
        polygon.push_back(it->second);
      }
      append_fan(b.indices, polygon.data(), polygon.size());
    }
    return builders;
  }

  // One part per material, in the order the materials are first used.
  std::vector<std::uint32_t> groups_by_first_use() const {
    std::vector<std::uint32_t> order;
    for (const Face& f : faces_) {
      if (std::find(order.begin(), order.end(), f.group) == order.end()) order.push_back(f.group);
    }
    return order;
  }

  MeshPart make_part(std::uint32_t g, const MtlEntry* entry, PartBuilder& b) const {
    MeshPart part;
    part.material_name = groups_[g].material_name;
    if (entry) {
      part.material = entry->material;
      part.diffuse_map = entry->diffuse_map;
      part.specular_map = entry->specular_map;
      part.bump_map = entry->bump_map;
      part.emission_map = entry->emission_map;
      part.alpha_map = entry->alpha_map;
      part.normal_map = entry->normal_map;
      part.bump_multiplier = entry->bump_multiplier;
    }
    // Normals only when every corner has a usable one (otherwise all are generated);
    // texcoords when any corner has one, (0, 0) for the rest; colours when every
    // vertex of the file has one.
    bool has_normals = true, has_texcoords = false;
    for (const Corner& c : b.corners) {
      if (c.vn == kNone || zero_normal_[static_cast<std::size_t>(c.vn)]) has_normals = false;
      if (c.vt != kNone) has_texcoords = true;
    }
    const bool all_colored = !positions_.empty() && colored_vertices_ == positions_.size();
    Mesh& mesh = part.mesh;
    mesh.positions.reserve(b.corners.size());
    for (const Corner& c : b.corners) {
      mesh.positions.push_back(positions_[static_cast<std::size_t>(c.v)]);
      if (has_normals) mesh.normals.push_back(normals_[static_cast<std::size_t>(c.vn)]);
      if (has_texcoords) {
        mesh.texcoords.push_back(c.vt == kNone ? Vec2{0, 0} : texcoords_[static_cast<std::size_t>(c.vt)]);
      }
      if (all_colored) mesh.colors.push_back(colors_[static_cast<std::size_t>(c.v)]);
    }
    mesh.indices = std::move(b.indices);
    return part;
  }

  const std::string& path_;
  const MeshLimits& limits_;
  LineScanner sc_;
  std::vector<Vec3> positions_, normals_;
  std::vector<Vec4> colors_;  // as many as positions_ up to the last coloured vertex
  std::vector<Vec2> texcoords_;
  std::vector<bool> zero_normal_;
  std::size_t colored_vertices_ = 0;
  std::vector<Corner> corners_;
  std::vector<Face> faces_;
  std::vector<Group> groups_{Group{}};
  std::map<std::string, std::uint32_t, std::less<>> group_of_{{"", 0}};
  std::uint32_t current_group_ = 0;
  MaterialLibrary library_;
  bool have_mtllib_ = false;
  std::size_t triangles_ = 0;
};

}  // namespace

std::vector<MeshPart> read_obj(const std::string& path, std::string_view data, const MeshLimits& limits) {
  return ObjReader(path, data, limits).read();
}

}  // namespace softlight::mesh_io
