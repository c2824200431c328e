// load_model: each format's reader on small hand-checkable meshes in tests/data/meshes
// (text files written by hand, binary ones by gen_meshes.py there), and the hostile
// inputs every reader must refuse with an InputError naming the file (and the line,
// for line-based formats) instead of crashing or allocating without bound.
//
// The meshes are the cube [-1, 1]^3 and the regular tetrahedron with corners
// A(1,1,1), B(1,-1,-1), C(-1,1,-1), D(-1,-1,1), wound counter-clockwise from outside.
// The tetrahedron's face ABC has outward normal (1,1,-1)/sqrt3 (from
// (B - A) x (C - A) = (4, 4, -4)); its smooth normal at each corner is the corner's
// own direction, corner/sqrt3, since the three faces there have equal areas and their
// normals sum to it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "allocation_tracker.hpp"
#include "softlight/error.hpp"
#include "softlight/mesh_io.hpp"

namespace softlight {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const float kInvSqrt3 = 1.0f / std::sqrt(3.0f);

std::string data_path(const std::string& name) {
  return std::string(SOFTLIGHT_SOURCE_DIR) + "/tests/data/meshes/" + name;
}

// Absolute, normalized form of a path under tests/data/meshes (how map paths come back).
std::string absolute_data_path(const std::string& name) {
  return fs::absolute(fs::path(data_path(name))).lexically_normal().string();
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

fs::path scratch_dir() {
  const fs::path dir = fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / "mesh_import_test";
  fs::create_directories(dir);
  return dir;
}

// Writes a generated input into the scratch folder and returns its path.
std::string write_file(const std::string& name, const std::string& bytes) {
  const fs::path path = scratch_dir() / name;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

// Loads `path` expecting an InputError that names the file, whose message contains
// `needle` and, when `line` > 0, that reports that line (and `column`, when > 0).
void expect_error(const std::string& path, const std::string& needle, int line = 0, int column = 0,
                  const MeshLimits& limits = {}) {
  SCOPED_TRACE(path);
  try {
    load_model(path, limits);
    ADD_FAILURE() << "loaded without error; expected one containing \"" << needle << "\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.describe();
    EXPECT_EQ(e.file().empty(), false) << e.describe();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.describe();
    }
    if (column > 0) {
      EXPECT_EQ(e.column(), column) << e.describe();
    }
  }
}

void expect_vec3(Vec3 actual, Vec3 expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

void expect_vec4(Vec4 actual, Vec4 expected, float tolerance = 1e-6f) {
  expect_vec3(actual.xyz(), expected.xyz(), tolerance);
  EXPECT_NEAR(actual.w, expected.w, tolerance);
}

// Every triangle's winding (counter-clockwise from the front) agrees with its vertex
// normals: flat meshes and convex solids with outward normals satisfy this.
void expect_winding_matches_normals(const Mesh& mesh) {
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3 p0 = mesh.positions[mesh.indices[3 * t]];
    const Vec3 p1 = mesh.positions[mesh.indices[3 * t + 1]];
    const Vec3 p2 = mesh.positions[mesh.indices[3 * t + 2]];
    const Vec3 face = cross(p1 - p0, p2 - p0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(dot(face, mesh.normals[mesh.indices[3 * t + k]]), 0.0f) << "triangle " << t;
    }
  }
}

void expect_unit_normals(const Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (const Vec3& n : mesh.normals) EXPECT_NEAR(length(n), 1.0f, 1e-5f);
}

// ---- OBJ / MTL ------------------------------------------------------------------------

TEST(MeshImportObj, CubeGroupsFacesByMaterialInFirstUseOrder) {
  const Model model = load_model(data_path("cube.obj"));
  ASSERT_EQ(model.parts.size(), 2u);
  EXPECT_EQ(model.parts[0].material_name, "blue");
  EXPECT_EQ(model.parts[1].material_name, "red");
  // Three quads per material, each split in two; four distinct v/vt/vn corners per quad.
  for (const MeshPart& part : model.parts) {
    EXPECT_EQ(part.mesh.triangle_count(), 6u);
    EXPECT_EQ(part.mesh.vertex_count(), 12u);
    EXPECT_EQ(part.mesh.texcoords.size(), 12u);
    EXPECT_TRUE(part.mesh.colors.empty());
    expect_winding_matches_normals(part.mesh);
  }
  EXPECT_EQ(model.triangle_count(), 12u);
  expect_vec3(model.bounds_min, {-1, -1, -1});
  expect_vec3(model.bounds_max, {1, 1, 1});
}

TEST(MeshImportObj, QuadsAreFanTriangulatedWithTheFileNormalsAndTexcoords) {
  const Model model = load_model(data_path("cube.obj"));
  const Mesh& blue = model.parts[0].mesh;
  // First face: "f 5/1/1 6/2/1 7/3/1 8/4/1", the +z quad, becomes (0,1,2), (0,2,3).
  ASSERT_GE(blue.indices.size(), 6u);
  EXPECT_EQ(std::vector<std::uint32_t>(blue.indices.begin(), blue.indices.begin() + 6),
            (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  expect_vec3(blue.positions[0], {-1, -1, 1});
  expect_vec3(blue.positions[1], {1, -1, 1});
  expect_vec3(blue.positions[2], {1, 1, 1});
  expect_vec3(blue.positions[3], {-1, 1, 1});
  for (int i = 0; i < 4; ++i) expect_vec3(blue.normals[static_cast<std::size_t>(i)], {0, 0, 1});
  EXPECT_FLOAT_EQ(blue.texcoords[2].x, 1.0f);
  EXPECT_FLOAT_EQ(blue.texcoords[2].y, 1.0f);
  EXPECT_FLOAT_EQ(blue.texcoords[3].x, 0.0f);
  EXPECT_FLOAT_EQ(blue.texcoords[3].y, 1.0f);
  // The red part starts with the +x face, normal (1, 0, 0).
  expect_vec3(model.parts[1].mesh.normals[0], {1, 0, 0});
}

TEST(MeshImportObj, MtlPropertiesAndMapPaths) {
  const Model model = load_model(data_path("cube.obj"));
  const MeshPart& blue = model.parts[0];
  expect_vec3(blue.material.ambient, {0.1f, 0.1f, 0.2f});
  expect_vec4(blue.material.diffuse, {0.2f, 0.3f, 0.9f, 0.75f});  // d 0.75 is the alpha
  expect_vec3(blue.material.specular, {0.5f, 0.5f, 0.5f});
  expect_vec3(blue.material.emission, {0, 0, 0.05f});
  EXPECT_FLOAT_EQ(blue.material.shininess, 64.0f);
  // Relative to cube.mtl's folder, absolute; options (-s, -clamp, -bm) are not part
  // of the name, and a name may contain spaces.
  EXPECT_EQ(blue.diffuse_map, absolute_data_path("textures/blue.png"));
  EXPECT_EQ(blue.specular_map, absolute_data_path("spec.png"));
  EXPECT_EQ(blue.bump_map, absolute_data_path("textures/blue bump.png"));
  EXPECT_FLOAT_EQ(blue.bump_multiplier, 0.5f);

  const MeshPart& red = model.parts[1];
  expect_vec3(red.material.ambient, {0.2f, 0.2f, 0.2f});       // "Ka 0.2": one value for r, g, b
  expect_vec4(red.material.diffuse, {0.8f, 0.1f, 0.1f, 0.6f});  // Tr 0.4 = d 0.6
  expect_vec3(red.material.specular, {0, 0, 0});               // illum 1: no highlight
  EXPECT_FLOAT_EQ(red.material.shininess, 128.0f);             // Ns 500 capped at GL's 128
  EXPECT_TRUE(red.diffuse_map.empty());
  EXPECT_EQ(red.bump_map, absolute_data_path("red_bump.png"));  // "bump" is map_Bump
  EXPECT_FLOAT_EQ(red.bump_multiplier, 2.0f);
}

TEST(MeshImportObj, TetraWithoutNormalsGetsSmoothNormalsAndRelativeIndices) {
  const Model model = load_model(data_path("tetra.obj"));
  ASSERT_EQ(model.parts.size(), 1u);
  const MeshPart& part = model.parts[0];
  EXPECT_EQ(part.material_name, "shiny");
  // "f -4 -3 -2" after four vertices is "f 1 2 3": all faces share the 4 corners.
  ASSERT_EQ(part.mesh.vertex_count(), 4u);
  ASSERT_EQ(part.mesh.triangle_count(), 4u);
  expect_vec3(part.mesh.positions[0], {1, 1, 1});
  expect_vec3(part.mesh.positions[1], {1, -1, -1});
  expect_vec3(part.mesh.positions[2], {-1, 1, -1});
  for (std::size_t i = 0; i < 4; ++i) {
    expect_vec3(part.mesh.normals[i], part.mesh.positions[i] * kInvSqrt3, 1e-5f);
  }
  EXPECT_TRUE(part.mesh.texcoords.empty());
  // The material's texture is relative to materials/tetra.mtl, not to the OBJ.
  EXPECT_EQ(part.diffuse_map, absolute_data_path("tex/tetra.png"));
  expect_vec3(part.material.ambient, {0.2f, 0.2f, 0.2f});  // no Ka: the OpenGL default
  expect_vec3(part.material.specular, {0.9f, 0.9f, 0.9f});
  EXPECT_FLOAT_EQ(part.material.shininess, 32.0f);
}

TEST(MeshImportObj, ByteOrderMarkAndCrLfLineEnds) {
  const std::string path = write_file("bom.obj", "\xEF\xBB\xBFv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n");
  EXPECT_EQ(load_model(path).triangle_count(), 1u);
  expect_error(write_file("crlf_error.obj", "v 0 0 0\r\nv 1 0 0\r\nf 1 2 3\r\n"), "out of range", 3, 7);
}

TEST(MeshImportObj, VertexColoursAndPartsWithoutMaterial) {
  const std::string path = write_file("colours.obj",
                                      "v 0 0 0 1 0 0\n"
                                      "v 1 0 0 0 1 0\n"
                                      "v 0 1 0 0 0 1\n"
                                      "f 1 2 3\n");
  const Model model = load_model(path);
  ASSERT_EQ(model.parts.size(), 1u);
  EXPECT_EQ(model.parts[0].material_name, "");
  expect_vec4(model.parts[0].material.diffuse, Material{}.diffuse);
  ASSERT_EQ(model.parts[0].mesh.colors.size(), 3u);
  expect_vec4(model.parts[0].mesh.colors[1], {0, 1, 0, 1});
  expect_vec3(model.parts[0].mesh.normals[0], {0, 0, 1});
}

// ---- PLY ------------------------------------------------------------------------------

TEST(MeshImportPly, AsciiCubeWithByteColours) {
  const Model model = load_model(data_path("cube_ascii.ply"));
  ASSERT_EQ(model.parts.size(), 1u);
  const Mesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.vertex_count(), 8u);
  ASSERT_EQ(mesh.triangle_count(), 12u);
  expect_vec3(mesh.positions[6], {1, 1, 1});
  ASSERT_EQ(mesh.colors.size(), 8u);
  expect_vec4(mesh.colors[1], {1, 0, 0, 1});  // 255 0 0 as uchar
  expect_vec4(mesh.colors[6], {1, 1, 1, 1});
  // Face "4 4 5 6 7" as a fan.
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6),
            (std::vector<std::uint32_t>{4, 5, 6, 4, 6, 7}));
  // No normals in the file: generated, unit length, pointing out of the cube.
  expect_unit_normals(mesh);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_GT(dot(mesh.normals[i], mesh.positions[i]), 0.5f);
  EXPECT_EQ(model.parts[0].material_name, "");
  expect_vec3(model.bounds_min, {-1, -1, -1});
  expect_vec3(model.bounds_max, {1, 1, 1});
}

TEST(MeshImportPly, BinaryLittleEndianWithNormalsAndTexcoords) {
  const Model model = load_model(data_path("cube_le.ply"));
  const Mesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.vertex_count(), 24u);
  ASSERT_EQ(mesh.triangle_count(), 12u);
  // Vertices 0-3 are the +z face's corners 4, 5, 6, 7 with the face normal.
  expect_vec3(mesh.positions[0], {-1, -1, 1});
  expect_vec3(mesh.positions[2], {1, 1, 1});
  for (std::size_t i = 0; i < 4; ++i) expect_vec3(mesh.normals[i], {0, 0, 1});
  expect_vec3(mesh.normals[4], {0, 0, -1});
  ASSERT_EQ(mesh.texcoords.size(), 24u);
  EXPECT_FLOAT_EQ(mesh.texcoords[1].x, 1.0f);
  EXPECT_FLOAT_EQ(mesh.texcoords[1].y, 0.0f);
  EXPECT_FLOAT_EQ(mesh.texcoords[3].y, 1.0f);
  expect_winding_matches_normals(mesh);
}

TEST(MeshImportPly, BinaryBigEndianWithDoublesFloatColoursAndUintLists) {
  const Model model = load_model(data_path("cube_be.ply"));
  const Mesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.vertex_count(), 8u);
  ASSERT_EQ(mesh.triangle_count(), 12u);
  expect_vec3(mesh.positions[0], {-1, -1, -1});
  expect_vec3(mesh.positions[6], {1, 1, 1});
  // gen_meshes.py: colour (corner + 1) / 2, uv (x + 1) / 2, (y + 1) / 2.
  expect_vec4(mesh.colors[0], {0, 0, 0, 1});
  expect_vec4(mesh.colors[5], {1, 0, 1, 1});
  EXPECT_FLOAT_EQ(mesh.texcoords[2].x, 1.0f);
  EXPECT_FLOAT_EQ(mesh.texcoords[2].y, 1.0f);
  EXPECT_FLOAT_EQ(mesh.texcoords[4].x, 0.0f);
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6),
            (std::vector<std::uint32_t>{4, 5, 6, 4, 6, 7}));
  // Same topology as the ASCII cube, so the same generated normals.
  const Model ascii = load_model(data_path("cube_ascii.ply"));
  for (std::size_t i = 0; i < 8; ++i) expect_vec3(mesh.normals[i], ascii.parts[0].mesh.normals[i]);
}

// ---- STL ------------------------------------------------------------------------------

TEST(MeshImportStl, AsciiTetraUsesTheWindingNotTheStoredNormal) {
  const Model model = load_model(data_path("tetra_ascii.stl"));
  const Mesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.triangle_count(), 4u);
  ASSERT_EQ(mesh.vertex_count(), 12u);  // STL shares no vertices
  expect_vec3(mesh.positions[0], {1, 1, 1});
  expect_vec3(mesh.positions[4], {-1, -1, 1});
  for (int k = 0; k < 3; ++k) expect_vec3(mesh.normals[static_cast<std::size_t>(k)], Vec3{1, 1, -1} * kInvSqrt3);
  // The second facet's stored normal is 0 0 0; the winding A, D, B gives (1, -1, 1).
  for (int k = 3; k < 6; ++k) expect_vec3(mesh.normals[static_cast<std::size_t>(k)], Vec3{1, -1, 1} * kInvSqrt3);
  expect_vec3(mesh.normals[11], Vec3{-1, -1, -1} * kInvSqrt3);
  expect_vec3(model.bounds_min, {-1, -1, -1});
  expect_vec3(model.bounds_max, {1, 1, 1});
}

TEST(MeshImportStl, BinaryWhoseHeaderStartsWithSolid) {
  const std::string bytes = read_bytes(data_path("cube_binary.stl"));
  ASSERT_EQ(bytes.substr(0, 5), "solid");
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  const Model model = load_model(data_path("cube_binary.stl"));
  const Mesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.triangle_count(), 12u);
  ASSERT_EQ(mesh.vertex_count(), 36u);
  // First triangle: the +z quad's (4, 5, 6); stored facet normals are all zero.
  expect_vec3(mesh.positions[0], {-1, -1, 1});
  expect_vec3(mesh.positions[1], {1, -1, 1});
  expect_vec3(mesh.positions[2], {1, 1, 1});
  expect_vec3(mesh.normals[0], {0, 0, 1});
  expect_vec3(mesh.normals[35], {0, -1, 0});
  expect_winding_matches_normals(mesh);
}

// ---- OFF ------------------------------------------------------------------------------

TEST(MeshImportOff, Cube) {
  const Model model = load_model(data_path("cube.off"));
  const Mesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.vertex_count(), 8u);
  ASSERT_EQ(mesh.triangle_count(), 12u);
  expect_vec3(mesh.positions[7], {-1, 1, 1});
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.end() - 6, mesh.indices.end()),
            (std::vector<std::uint32_t>{0, 1, 5, 0, 5, 4}));
  expect_unit_normals(mesh);
  EXPECT_TRUE(mesh.colors.empty());
}

TEST(MeshImportOff, CoffColoursOnA0To255ScaleAndNoffNormals) {
  const Model coff = load_model(data_path("tetra_coff.off"));
  const Mesh& c = coff.parts[0].mesh;
  ASSERT_EQ(c.triangle_count(), 4u);
  ASSERT_EQ(c.colors.size(), 4u);
  expect_vec4(c.colors[0], {1, 0, 0, 1});
  expect_vec4(c.colors[3], {1, 1, 1, 0.2f});  // alpha 51 / 255
  for (std::size_t i = 0; i < 4; ++i) expect_vec3(c.normals[i], c.positions[i] * kInvSqrt3, 1e-5f);

  const Model noff = load_model(data_path("tetra_noff.off"));
  const Mesh& n = noff.parts[0].mesh;
  // Written as (2, 2, 2) etc.: normalized on reading.
  for (std::size_t i = 0; i < 4; ++i) expect_vec3(n.normals[i], n.positions[i] * kInvSqrt3, 1e-6f);
}

// ---- glTF -----------------------------------------------------------------------------

// Node transforms in tetra.gltf: (x, y, z) -> (10 - 2y, 2x, 2z).
Vec3 tetra_gltf_transform(Vec3 p) { return {10 - 2 * p.y, 2 * p.x, 2 * p.z}; }

void expect_tetra_gltf(const Model& model) {
  ASSERT_EQ(model.parts.size(), 2u);
  const MeshPart& gold = model.parts[0];
  const MeshPart& plastic = model.parts[1];
  EXPECT_EQ(gold.material_name, "gold");
  EXPECT_EQ(plastic.material_name, "plastic");
  ASSERT_EQ(gold.mesh.vertex_count(), 6u);  // unindexed primitive: faces ABC, ADB
  ASSERT_EQ(gold.mesh.triangle_count(), 2u);
  ASSERT_EQ(plastic.mesh.vertex_count(), 4u);  // indexed primitive: faces ACD, BDC
  ASSERT_EQ(plastic.mesh.triangle_count(), 2u);
  expect_vec3(gold.mesh.positions[0], tetra_gltf_transform({1, 1, 1}), 1e-5f);  // (8, 2, 2)
  expect_vec3(gold.mesh.positions[1], tetra_gltf_transform({1, -1, -1}), 1e-5f);
  expect_vec3(plastic.mesh.positions[3], tetra_gltf_transform({-1, -1, 1}), 1e-5f);
  // The file's flat normal of ABC, (1, 1, -1)/sqrt3, rotated 90 degrees about z.
  expect_vec3(gold.mesh.normals[0], Vec3{-1, 1, -1} * kInvSqrt3, 1e-5f);
  expect_winding_matches_normals(gold.mesh);
  expect_unit_normals(plastic.mesh);  // generated

  // gold: baseColor (1, 0.8, 0.2, 0.5), metallic 1, roughness 0.5, BLEND.
  //   diffuse = base * max(1 - 1, 0.1); specular = base; shininess = 2 / 0.5^4 - 2 = 30.
  expect_vec4(gold.material.diffuse, {0.1f, 0.08f, 0.02f, 0.5f});
  expect_vec3(gold.material.ambient, {0.1f, 0.08f, 0.02f});
  expect_vec3(gold.material.specular, {1.0f, 0.8f, 0.2f});
  EXPECT_NEAR(gold.material.shininess, 30.0f, 1e-4f);
  expect_vec3(gold.material.emission, {0, 0, 0});
  // plastic: baseColor (0.2, 0.4, 0.6, 0.3), metallic 0, roughness 1 (default), OPAQUE
  //   (so alpha 1); specular 0.04; shininess 2 / 1 - 2 = 0, clamped to 1.
  expect_vec4(plastic.material.diffuse, {0.2f, 0.4f, 0.6f, 1.0f});
  expect_vec3(plastic.material.ambient, {0.2f, 0.4f, 0.6f});
  expect_vec3(plastic.material.specular, {0.04f, 0.04f, 0.04f});
  EXPECT_FLOAT_EQ(plastic.material.shininess, 1.0f);
  expect_vec3(plastic.material.emission, {0.1f, 0.2f, 0.3f});

  // x = 10 - 2y in [8, 12], y = 2x and z = 2z in [-2, 2].
  expect_vec3(model.bounds_min, {8, -2, -2}, 1e-5f);
  expect_vec3(model.bounds_max, {12, 2, 2}, 1e-5f);
}

TEST(MeshImportGltf, DataUriTransformsAndMaterials) {
  expect_tetra_gltf(load_model(data_path("tetra.gltf")));
}

TEST(MeshImportGltf, ExternalBufferWithPercentEncodedName) {
  expect_tetra_gltf(load_model(data_path("tetra_external.gltf")));
}

TEST(MeshImportGltf, BaseColorTextureBecomesTheDiffuseMap) {
  json j = json::parse(read_bytes(data_path("tetra.gltf")));
  j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  j["textures"] = json::array({{{"source", 0}}});
  j["images"] = json::array({{{"uri", "tex/gold%20leaf.png"}}});
  const std::string path = write_file("textured.gltf", j.dump());
  const Model model = load_model(path);
  EXPECT_EQ(model.parts[0].diffuse_map,
            fs::absolute(scratch_dir() / "tex" / "gold leaf.png").lexically_normal().string());
  EXPECT_TRUE(model.parts[1].diffuse_map.empty());
}

TEST(MeshImportGltf, GlbWithInstancesMatrixMirrorAndEmissiveStrength) {
  const Model model = load_model(data_path("cube.glb"));
  ASSERT_EQ(model.parts.size(), 1u);  // both instances share material 0
  const MeshPart& part = model.parts[0];
  EXPECT_EQ(part.material_name, "glow");
  ASSERT_EQ(part.mesh.vertex_count(), 48u);
  ASSERT_EQ(part.mesh.triangle_count(), 24u);
  // Instance 0 moved by (0, 0, -5); instance 1 mirrored in x, moved by (5, 0, 0).
  expect_vec3(part.mesh.positions[0], {-1, -1, -4});  // corner (-1, -1, 1) of the +z face
  expect_vec3(part.mesh.positions[24], {6, -1, 1});
  expect_vec3(part.mesh.normals[24 + 8], {-1, 0, 0});  // the +x face, mirrored
  // The mirror reverses the winding; the reader reverses it back.
  expect_winding_matches_normals(part.mesh);
  // glTF's v runs down the image; softlight's up: uv (0, 0) comes back as (0, 1).
  EXPECT_FLOAT_EQ(part.mesh.texcoords[0].x, 0.0f);
  EXPECT_FLOAT_EQ(part.mesh.texcoords[0].y, 1.0f);
  EXPECT_FLOAT_EQ(part.mesh.texcoords[2].y, 0.0f);
  // base 0.5, metallic 0.5, roughness 0: diffuse 0.5 * 0.5, specular
  // 0.04 + (0.5 - 0.04) * 0.5 = 0.27, shininess capped at 128; emission (1, 0.5, 0.25) * 2.
  expect_vec4(part.material.diffuse, {0.25f, 0.25f, 0.25f, 1.0f});
  expect_vec3(part.material.specular, {0.27f, 0.27f, 0.27f});
  EXPECT_FLOAT_EQ(part.material.shininess, 128.0f);
  expect_vec3(part.material.emission, {2.0f, 1.0f, 0.5f});
  expect_vec3(model.bounds_min, {-1, -1, -6});
  expect_vec3(model.bounds_max, {6, 1, 1});
}

TEST(MeshImport, ExtensionsAreCaseInsensitive) {
  const std::string path = write_file("upper.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(load_model(path).triangle_count(), 1u);
  EXPECT_EQ(model_extensions(), (std::vector<std::string>{".obj", ".ply", ".stl", ".gltf", ".glb", ".off"}));
}

// ---- hostile input: any format ---------------------------------------------------------

TEST(MeshImportHostile, UnsupportedExtensionListsTheSupportedOnes) {
  expect_error(write_file("model.fbx", "Kaydara FBX Binary"),
               "unsupported mesh format '.fbx' (supported: .obj, .ply, .stl, .gltf, .glb, .off)");
  expect_error(write_file("noextension", "v 0 0 0"), "no extension");
}

TEST(MeshImportHostile, MissingFileAndDirectory) {
  expect_error((scratch_dir() / "does_not_exist.obj").string(), "no such file");
  fs::create_directories(scratch_dir() / "a_directory.ply");
  expect_error((scratch_dir() / "a_directory.ply").string(), "is a directory");
}

TEST(MeshImportHostile, FileSizeLimitIsCheckedBeforeReading) {
  const std::string path = write_file("large.obj", std::string(200000, '#'));
  MeshLimits limits;
  limits.max_file_bytes = 1000;
  test::reset_largest_allocation();
  expect_error(path, "more than the limit of 1000 bytes", 0, 0, limits);
  EXPECT_LT(test::largest_allocation(), std::size_t{100000});
}

TEST(MeshImportHostile, TriangleAndVertexLimits) {
  MeshLimits few_triangles;
  few_triangles.max_triangles = 11;
  expect_error(data_path("cube.obj"), "max_triangles", 0, 0, few_triangles);
  expect_error(data_path("cube_binary.stl"), "max_triangles", 0, 0, few_triangles);
  expect_error(data_path("cube.glb"), "max_triangles", 0, 0, few_triangles);
  MeshLimits few_vertices;
  few_vertices.max_vertices = 7;
  expect_error(data_path("cube.obj"), "max_vertices", 0, 0, few_vertices);
  expect_error(data_path("cube_ascii.ply"), "max_vertices", 4, 0, few_vertices);  // the element line
  expect_error(data_path("cube.off"), "max_vertices", 3, 0, few_vertices);
  expect_error(data_path("tetra.gltf"), "MeshLimits", 0, 0, MeshLimits{1 << 20, 1 << 20, 3});

  // A binary STL declaring 10^6 triangles (and really having them, all zero) is
  // refused by count before its vertices are allocated.
  std::string stl(84 + 50 * 1000000, '\0');
  const std::uint32_t n = 1000000;
  std::memcpy(&stl[80], &n, 4);
  const std::string path = write_file("million.stl", stl);
  MeshLimits small;
  small.max_triangles = 1000;
  test::reset_largest_allocation();
  expect_error(path, "max_triangles", 0, 0, small);
  EXPECT_LE(test::largest_allocation(), stl.size() + 64);  // the file itself, nothing more
}

// Loads `data` cut at every 1/7 of its length; text formats may still load (a cut
// at a line end can leave a valid file), binary ones must fail. Nothing may crash
// or throw anything but InputError.
void expect_truncations_handled(const std::string& name, const std::string& data, bool must_fail) {
  for (int k = 0; k < 7; ++k) {
    const std::string cut = data.substr(0, data.size() * static_cast<std::size_t>(k) / 7);
    const std::string path = write_file("truncated/" + std::to_string(k) + "_" + name, cut);
    SCOPED_TRACE(path);
    try {
      const Model model = load_model(path);
      EXPECT_FALSE(must_fail) << "a truncated binary file loaded";
      EXPECT_GT(model.triangle_count(), 0u);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file().empty(), false);
    }
  }
}

TEST(MeshImportHostile, TruncatedFilesOfEveryFormat) {
  for (const char* name : {"cube_binary.stl", "cube_le.ply", "cube_be.ply", "cube.glb"}) {
    expect_truncations_handled(name, read_bytes(data_path(name)), true);
  }
  // tetra.gltf must fail too: cutting JSON always breaks it.
  expect_truncations_handled("tetra.gltf", read_bytes(data_path("tetra.gltf")), true);
  for (const char* name : {"cube.obj", "cube_ascii.ply", "tetra_ascii.stl", "cube.off", "tetra_coff.off"}) {
    expect_truncations_handled(name, read_bytes(data_path(name)), false);
  }
  // cube.obj's mtllib must resolve next to the truncated copies.
  fs::copy_file(data_path("cube.mtl"), scratch_dir() / "truncated" / "cube.mtl",
                fs::copy_options::overwrite_existing);
  expect_truncations_handled("cube.obj", read_bytes(data_path("cube.obj")), false);
  // A truncated binary STL whose header says "solid" is reported with its size.
  expect_error(write_file("cut_solid.stl", read_bytes(data_path("cube_binary.stl")).substr(0, 400)),
               "declares 12 triangles, which need 684 bytes, but it has 400");
}

// ---- hostile input: OBJ ----------------------------------------------------------------

const std::string kTriangleVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(MeshImportHostile, ObjFaceIndices) {
  expect_error(write_file("range.obj", kTriangleVertices + "f 1 2 4\n"), "vertex index 4 is out of range", 4, 7);
  expect_error(write_file("zero.obj", kTriangleVertices + "f 0 1 2\n"), "vertex index 0 is invalid", 4, 3);
  // -4 with three vertices defined points before the first one (CVE-2020-28589's input).
  expect_error(write_file("negative.obj", kTriangleVertices + "f -1 -2 -4\n"), "points before the first", 4, 9);
  expect_error(write_file("vt_range.obj", kTriangleVertices + "vt 0 0\nf 1/1 2/2 3/1\n"),
               "texcoord index 2 is out of range", 5, 9);  // the column of the vt field
  expect_error(write_file("vn_negative.obj", kTriangleVertices + "vn 0 0 1\nf 1//1 2//-2 3//1\n"),
               "relative normal index -2", 5, 0);
  expect_error(write_file("fields.obj", kTriangleVertices + "f 1/1/1/1 2 3\n"), "more than 3 fields", 4, 3);
  expect_error(write_file("huge.obj", kTriangleVertices + "f 1 2 99999999999999999999\n"), "out of range", 4, 7);
  // Forward references are refused too: indices refer to vertices already read.
  expect_error(write_file("forward.obj", "f 1 2 3\n" + kTriangleVertices), "out of range", 1, 3);
}

TEST(MeshImportHostile, ObjShortFacesLinesAndPoints) {
  expect_error(write_file("two.obj", kTriangleVertices + "f 1 2\n"), "a face needs at least 3", 4, 1);
  // Lines and points are skipped, not errors; with nothing else there are no triangles.
  expect_error(write_file("lines.obj", kTriangleVertices + "l 1 2\nl 1\np 1 2 3\n"), "no triangles");
  const Model model = load_model(write_file("mixed.obj", kTriangleVertices + "l 1\np 1\nf 1 2 3\n"));
  EXPECT_EQ(model.triangle_count(), 1u);
  expect_error(write_file("only_vertices.obj", kTriangleVertices), "no triangles");
  expect_error(write_file("empty.obj", ""), "no triangles");
}

TEST(MeshImportHostile, ObjBadBytesAndNumbers) {
  expect_error(write_file("nul.obj", std::string("v 0 0 0\nv 1 0\0 0\n", 17) + "v 0 1 0\nf 1 2 3\n"),
               "NUL byte", 2, 6);
  expect_error(write_file("vtab.obj", "v 0 0 0\n\vv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "control character 0x0B", 2, 1);
  expect_error(write_file("overflow.obj", "v 0 0 0\nv 1 0 1e999\nv 0 1 0\nf 1 2 3\n"), "out of range", 2, 7);
  expect_error(write_file("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "not a finite number", 1, 3);
  expect_error(write_file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n"), "not a finite number", 3, 5);
  expect_error(write_file("garbage.obj", "v 0 0 0x1\n"), "expected a number", 1, 7);
  expect_error(write_file("count.obj", "v 0 0\n"), "v needs x y z", 1, 1);
}

TEST(MeshImportHostile, ObjMaterialReferences) {
  expect_error(write_file("nomtl.obj", kTriangleVertices + "usemtl steel\nf 1 2 3\n"),
               "usemtl 'steel': no such material", 4, 1);
  expect_error(write_file("missing_mtl.obj", "mtllib missing.mtl\n" + kTriangleVertices + "f 1 2 3\n"),
               "mtllib 'missing.mtl'", 1, 1);
  expect_error(write_file("outside_mtl.obj", "mtllib ../outside.mtl\n" + kTriangleVertices + "f 1 2 3\n"),
               "outside the model's folder", 1, 1);
  expect_error(write_file("absolute_mtl.obj", "mtllib /etc/passwd\n" + kTriangleVertices + "f 1 2 3\n"),
               "absolute path", 1, 1);
  expect_error(write_file("self_mtl.obj", "mtllib self_mtl.obj\n" + kTriangleVertices + "f 1 2 3\n"),
               "refers to the model file itself", 1, 1);
  // Errors inside the MTL name the MTL file and its line.
  const std::string mtl = write_file("bad.mtl", "newmtl a\nKd 0.5 nan 0.5\n");
  try {
    load_model(write_file("bad_mtl.obj", "mtllib bad.mtl\n" + kTriangleVertices + "usemtl a\nf 1 2 3\n"));
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), mtl);
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.describe();
  }
  write_file("before.mtl", "Kd 1 1 1\n");
  expect_error(write_file("before_mtl.obj", "mtllib before.mtl\n" + kTriangleVertices + "f 1 2 3\n"),
               "before any newmtl", 1);
}

// ---- hostile input: PLY ----------------------------------------------------------------

std::string ply_header(const std::string& format, const std::string& vertex_count, const std::string& face_count) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + vertex_count +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + face_count +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

TEST(MeshImportHostile, PlyHugeElementCountIsRefusedBeforeAllocating) {
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    const std::string path =
        write_file(std::string("huge_") + format + ".ply", ply_header(format, "4294967295", "1") + "0 0 0\n");
    test::reset_largest_allocation();
    expect_error(path, "declares 4294967295", 3);
    EXPECT_LT(test::largest_allocation(), std::size_t{1} << 16) << format;
  }
  // With a raised vertex limit the file size still refuses the count.
  const std::string path = write_file("huge_limit.ply", ply_header("binary_little_endian", "4294967295", "1"));
  test::reset_largest_allocation();
  expect_error(path, "bytes follow the header", 3, 0, MeshLimits{std::size_t{1} << 30, 1u << 26, std::size_t{1} << 40});
  EXPECT_LT(test::largest_allocation(), std::size_t{1} << 16);
  expect_error(write_file("huge_faces.ply", ply_header("ascii", "3", "100000") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
               "declares 100000", 7);
}

TEST(MeshImportHostile, PlyFaces) {
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  expect_error(write_file("ply_range.ply", ply_header("ascii", "3", "1") + vertices + "3 0 1 3\n"),
               "vertex index 3 is out of range", 13, 7);
  expect_error(write_file("ply_negative.ply", ply_header("ascii", "3", "1") + vertices + "3 0 -1 2\n"),
               "vertex index -1 is negative", 13, 5);
  // Padding keeps the short face from tripping the size pre-check (a face takes 8 bytes).
  expect_error(write_file("ply_short.ply", ply_header("ascii", "3", "1") + vertices + "2 0 1\n\n\n\n"),
               "a face needs at least 3", 13, 1);
  expect_error(write_file("ply_noface.ply", ply_header("ascii", "3", "0") + vertices), "no triangles");
  expect_error(write_file("ply_nan.ply", ply_header("ascii", "3", "1") + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
               "not a finite number", 11, 3);
  expect_error(write_file("ply_big.ply", ply_header("ascii", "3", "1") + "0 0 0\n1 0 0\n0 1e999 0\n3 0 1 2\n"),
               "out of range", 12, 3);
  expect_error(write_file("ply_vtab.ply", "ply\nformat ascii 1.0\n\v\n"), "control character 0x0B", 3, 1);
  expect_error(write_file("ply_nul.ply",
                          ply_header("ascii", "3", "1") + std::string("0 0 0\n1 0\0 0\n", 13) + "0 1 0\n3 0 1 2\n"),
               "NUL byte", 11, 4);

  // Binary: a NaN coordinate, and a list count running past the end of the file.
  std::string bin = ply_header("binary_little_endian", "3", "1");
  const float coords[9] = {0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0};
  bin.append(reinterpret_cast<const char*>(coords), sizeof coords);
  bin += std::string("\3\0\0\0\0\1\0\0\0\2\0\0\0", 13);
  expect_error(write_file("ply_bin_nan.ply", bin), "property 'y' of vertex 2 is not a finite number");
  std::string longlist = ply_header("binary_little_endian", "3", "1");
  const float ok[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  longlist.append(reinterpret_cast<const char*>(ok), sizeof ok);
  longlist += std::string("\xff\0\0\0\0\1\0\0\0\2\0\0\0", 13);
  expect_error(write_file("ply_bin_list.ply", longlist), "the list has 255 items");
  expect_error(write_file("ply_no_header_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "no end_header");
  expect_error(write_file("not.ply", "PLY\n"), "not a PLY file", 1);
}

// ---- hostile input: STL ----------------------------------------------------------------

TEST(MeshImportHostile, StlCountBeyondTheFileSize) {
  std::string stl(84 + 50, '\0');
  std::memcpy(stl.data(), "binary header", 13);
  const std::uint32_t n = 1000000;
  std::memcpy(&stl[80], &n, 4);
  test::reset_largest_allocation();
  expect_error(write_file("count.stl", stl), "declares 1000000 triangles");
  EXPECT_LT(test::largest_allocation(), std::size_t{1} << 16);
  expect_error(write_file("tiny.stl", "abc"), "too short for a binary STL");
}

TEST(MeshImportHostile, StlAscii) {
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  EXPECT_EQ(load_model(write_file("one.stl", "solid one\n" + facet + "endsolid one\n")).triangle_count(), 1u);
  expect_error(write_file("no_end.stl", "solid one\n" + facet), "unexpected end of file");
  expect_error(write_file("nan.stl", "solid one\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\n"),
               "not a finite number", 5, 8);
  expect_error(write_file("four.stl",
                          "solid one\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                          "vertex 1 1 0\nendloop\nendfacet\nendsolid\n"),
               "expected 'endloop', got 'vertex'", 7, 1);
  expect_error(write_file("empty_solid.stl", "solid nothing\nendsolid nothing\n"), "no triangles");
}

// ---- hostile input: OFF ----------------------------------------------------------------

TEST(MeshImportHostile, Off) {
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  expect_error(write_file("off_count.off", "OFF\n10000000 1 0\n" + vertices), "more than the remaining", 2);
  expect_error(write_file("off_limit.off", "OFF\n1000000000 1 0\n" + vertices), "max_vertices", 2, 1);
  expect_error(write_file("off_range.off", "OFF\n3 1 0\n" + vertices + "3 0 1 3\n"), "out of range", 6, 7);
  expect_error(write_file("off_negative.off", "OFF\n3 1 0\n" + vertices + "3 0 -1 2\n"), "is negative", 6, 5);
  expect_error(write_file("off_short.off", "OFF\n3 1 0\n" + vertices + "2 0 1\n\n\n"), "a face needs at least 3", 6, 1);
  expect_error(write_file("off_nan.off", "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n"), "not a finite number", 4, 5);
  expect_error(write_file("off_4d.off", "4OFF\n3 1 0\n"), "unsupported OFF variant", 1, 1);
  expect_error(write_file("off_binary.off", "OFF BINARY\n"), "binary OFF", 1, 5);
  expect_error(write_file("off_truncated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n"), "truncated or corrupt", 2);
  expect_error(write_file("off_no_faces.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n# a comment, no face\n"),
               "read 0 of 1 faces");
  expect_error(write_file("off_noface.off", "OFF\n3 0 0\n" + vertices), "no triangles");
}

// ---- hostile input: glTF ---------------------------------------------------------------

json tetra_json() { return json::parse(read_bytes(data_path("tetra.gltf"))); }

std::string write_gltf(const std::string& name, const json& j) { return write_file(name, j.dump(1)); }

TEST(MeshImportHostile, GltfBufferUris) {
  json self = tetra_json();
  self["buffers"][0]["uri"] = "self.gltf";
  expect_error(write_gltf("self.gltf", self), "refers to the model file itself");
  json outside = tetra_json();
  outside["buffers"][0]["uri"] = "../outside.bin";
  expect_error(write_gltf("outside.gltf", outside), "outside the model's folder");
  json sneaky = tetra_json();
  sneaky["buffers"][0]["uri"] = "sub/../../outside.bin";
  expect_error(write_gltf("sneaky.gltf", sneaky), "outside the model's folder");
  json absolute = tetra_json();
  absolute["buffers"][0]["uri"] = "/etc/passwd";
  expect_error(write_gltf("absolute.gltf", absolute), "absolute path");
  json url = tetra_json();
  url["buffers"][0]["uri"] = "file:///etc/passwd";
  expect_error(write_gltf("url.gltf", url), "URL");
  json missing = tetra_json();
  missing["buffers"][0]["uri"] = "missing.bin";
  expect_error(write_gltf("missing.gltf", missing), "no such file");
  json base64 = tetra_json();
  base64["buffers"][0]["uri"] = "data:application/octet-stream;base64,@@@@";
  expect_error(write_gltf("base64.gltf", base64), "invalid base64");
  json short_data = tetra_json();
  short_data["buffers"][0]["byteLength"] = 100000;
  expect_error(write_gltf("short_data.gltf", short_data), "byteLength is 100000 but the data has only 200");
}

TEST(MeshImportHostile, GltfAccessorsBeyondTheirBuffers) {
  json offset = tetra_json();
  offset["accessors"][0]["byteOffset"] = 1000;
  expect_error(write_gltf("offset.gltf", offset), "need 1072 bytes, but the bufferView has 192");
  json count = tetra_json();
  count["accessors"][2]["count"] = 100;
  expect_error(write_gltf("count.gltf", count), "100 elements from byteOffset 144");
  json view = tetra_json();
  view["bufferViews"][1]["byteOffset"] = 198;
  expect_error(write_gltf("view.gltf", view), "beyond the end of its 200-byte buffer");
  json wrap = tetra_json();
  wrap["bufferViews"][0]["byteOffset"] = 18446744073709551615ull;  // 2^64 - 1
  expect_error(write_gltf("wrap.gltf", wrap), "non-negative integer up to 2^53");
  json stride = tetra_json();
  stride["bufferViews"][0]["byteStride"] = 4;
  expect_error(write_gltf("stride.gltf", stride), "smaller than one 12-byte element");
  json index = tetra_json();
  index["accessors"][2]["count"] = 2;  // primitive 1's indices reach vertex 3
  expect_error(write_gltf("index.gltf", index), "out of range for 2 vertices");
  json bad_index = tetra_json();
  bad_index["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
  expect_error(write_gltf("bad_index.gltf", bad_index), "index 7 is out of range (4 accessors)");
  json sparse = tetra_json();
  sparse["accessors"][0]["sparse"] = json::object();
  expect_error(write_gltf("sparse.gltf", sparse), "sparse accessors are not supported");
  json zeros = tetra_json();
  zeros["accessors"][2].erase("bufferView");
  zeros["accessors"][2]["count"] = 50000000;
  test::reset_largest_allocation();
  expect_error(write_gltf("zeros.gltf", zeros), "has no bufferView");
  EXPECT_LT(test::largest_allocation(), std::size_t{1} << 20);
  json nul = tetra_json();
  nul["buffers"][0]["uri"] = std::string("tetra data.bin\0.png", 19);
  expect_error(write_gltf("nul_uri.gltf", nul), "control character");
  json mismatch = tetra_json();
  mismatch["accessors"][1]["count"] = 5;
  expect_error(write_gltf("mismatch.gltf", mismatch), "has 5 elements for 6 positions");
}

TEST(MeshImportHostile, GltfNestingCyclesAndStructure) {
  // 10,000 nested arrays: refused by depth before the JSON parser recurses.
  std::string deep = "{\"asset\":{\"version\":\"2.0\"},\"extras\":";
  deep += std::string(10000, '[') + std::string(10000, ']') + "}";
  expect_error(write_file("deep.gltf", deep), "nested deeper than 64 levels", 1);
  json cycle = tetra_json();
  cycle["nodes"][1]["children"] = json::array({0});
  expect_error(write_gltf("cycle.gltf", cycle), "reached twice");
  json self_child = tetra_json();
  self_child["nodes"][1]["children"] = json::array({1});
  expect_error(write_gltf("self_child.gltf", self_child), "reached twice");
  json ext = tetra_json();
  ext["extensionsRequired"] = json::array({"KHR_draco_mesh_compression"});
  expect_error(write_gltf("draco.gltf", ext), "unsupported extension \"KHR_draco_mesh_compression\"");
  json version = tetra_json();
  version["asset"]["version"] = "1.0";
  expect_error(write_gltf("v1.gltf", version), "not a glTF 2.0 file");
  json points = tetra_json();
  points["meshes"][0]["primitives"][0]["mode"] = 0;
  points["meshes"][0]["primitives"][1]["mode"] = 1;
  expect_error(write_gltf("points.gltf", points), "no triangles");
  json nan_matrix = tetra_json();
  nan_matrix["nodes"][0].erase("translation");
  nan_matrix["nodes"][0]["matrix"] = json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0});
  expect_error(write_gltf("short_matrix.gltf", nan_matrix), "expected an array of 16 numbers");
  expect_error(write_file("syntax.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  oops\n}\n"), "invalid JSON", 3, 3);
  expect_error(write_file("overflow.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 1e999}"),
               "number overflow parsing '1e999'");
  expect_error(write_file("array.gltf", "[1, 2]"), "expected a JSON object");
}

TEST(MeshImportHostile, GltfNonFinitePositions) {
  // Replace the first position's x with a NaN in a copy of the buffer.
  json j = tetra_json();
  std::string bin = read_bytes(data_path("tetra data.bin"));
  const float nan = std::nanf("");
  std::memcpy(bin.data(), &nan, 4);
  write_file("nan data.bin", bin);
  j["buffers"][0]["uri"] = "nan%20data.bin";
  expect_error(write_gltf("nan.gltf", j), "element 0 is not finite");
}

TEST(MeshImportHostile, GlbContainer) {
  const std::string glb = read_bytes(data_path("cube.glb"));
  std::string bad_length = glb;
  bad_length[8] = static_cast<char>(bad_length[8] + 4);
  expect_error(write_file("length.glb", bad_length), "GLB header says");
  std::string bad_chunk = glb;
  const std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(&bad_chunk[12], &huge, 4);
  expect_error(write_file("chunk.glb", bad_chunk), "beyond the end of the file");
  std::string version = glb;
  version[4] = 1;
  expect_error(write_file("version.glb", version), "GLB version 1");
  expect_error(write_file("magic.glb", "glTx" + glb.substr(4)), "no 'glTF' magic");
}

}  // namespace
}  // namespace softlight
