// The softlight command on hostile input, at its limits, interrupted, and repeated:
// - every file of tests/data/hostile/ (tests/data/hostile/make_hostile.py) is refused
//   with exit status 1, a message naming the file and what is wrong, no output file
//   (an existing one untouched), in bounded time and memory;
// - sizes beyond the documented limits, and renders needing more memory than there
//   is, are refused before the work starts;
// - SIGINT or SIGTERM during a render leaves no temporary file and the old output;
// - every demo scene gives the same bytes (SHA-256) for 1 to 8 threads and on repeats.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "robustness/child.hpp"
#include "robustness/sha256.hpp"
#include "tools/demo.hpp"
#include "softlight/mesh_io.hpp"
#include "softlight/scene_file.hpp"

namespace {

namespace fs = std::filesystem;
using softlight::test::ChildLimits;
using softlight::test::ChildResult;
using softlight::test::kTimeScale;
using softlight::test::run_child;

const fs::path kHostile = fs::path(SOFTLIGHT_SOURCE_DIR) / "tests" / "data" / "hostile";

fs::path scratch(const std::string& name) {
  fs::path d = fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / "robustness" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool renderable(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json") return true;
  for (const std::string& e : softlight::model_extensions())
    if (e == ext) return true;
  return false;
}

// expected.txt: file, TAB, a piece of the message.
std::map<std::string, std::string> expectations() {
  std::map<std::string, std::string> out;
  std::ifstream in(kHostile / "expected.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    out[line.substr(0, tab)] = tab == std::string::npos ? "" : line.substr(tab + 1);
  }
  return out;
}

std::vector<std::string> hostile_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kHostile))
    if (e.is_regular_file() && renderable(e.path())) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Memory a refused input may take at most (peak RSS of the whole process). Sanitizer
// runtimes add their own shadow memory and quarantine on top.
constexpr std::uint64_t kMaxRefusalRss = softlight::test::kSanitized ? std::uint64_t{1536} << 20
                                                                     : std::uint64_t{512} << 20;

TEST(HostileCorpus, EveryFileHasAnExpectationAndViceVersa) {
  const auto expected = expectations();
  const auto files = hostile_files();
  ASSERT_GE(files.size(), 80u);
  for (const std::string& f : files) EXPECT_TRUE(expected.count(f)) << f << " has no line in expected.txt";
  for (const auto& [name, message] : expected) EXPECT_TRUE(fs::exists(kHostile / name)) << name;
}

class HostileFile : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileFile, IsRefusedWithItsNameAndReasonInBoundedTimeAndMemory) {
  const std::string name = GetParam();
  const fs::path dir = scratch("hostile/" + fs::path(name).stem().string());
  const fs::path out = dir / "out.png";
  const std::string old_output = "an earlier render, which a failed one must leave alone";
  spit(out, old_output);

  const ChildResult r = run_child({SOFTLIGHT_CLI, "render", (kHostile / name).string(), "-o", out.string(), "--quiet"});
  ASSERT_FALSE(r.timed_out) << name << " took longer than " << ChildLimits{}.timeout_seconds << " s";
  ASSERT_TRUE(r.exited) << name << " killed by signal " << r.signal << "\n" << r.output;
  EXPECT_EQ(r.status, 1) << r.output;
  // The file's stem: an error inside a file it refers to (obj_mtl_nan.obj's MTL) names that one.
  const std::string stem = fs::path(name).stem().string();
  EXPECT_NE(r.output.find(stem), std::string::npos) << "the message does not name " << name << ":\n" << r.output;
  EXPECT_NE(r.output.find("error: "), std::string::npos) << r.output;
  const std::string what = expectations()[name];
  EXPECT_NE(r.output.find(what), std::string::npos) << "expected '" << what << "' in:\n" << r.output;
  // One line: a message, not a dump.
  EXPECT_LE(std::count(r.output.begin(), r.output.end(), '\n'), 2) << r.output;
  EXPECT_LT(r.max_rss_bytes, kMaxRefusalRss) << name << " peaked at " << (r.max_rss_bytes >> 20) << " MiB";
  EXPECT_EQ(listing(dir), std::vector<std::string>{"out.png"}) << "temporary files left behind";
  EXPECT_EQ(slurp(out), old_output);
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileFile, ::testing::ValuesIn(hostile_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// ---- limits ------------------------------------------------------------------------

TEST(CliLimits, ImageSidesBeyondTheMaximumAreUsageErrors) {
  const fs::path dir = scratch("limits_usage");
  for (const char* flag : {"--width", "--height"}) {
    for (const char* value : {"16385", "0", "-1", "4294967297"}) {
      const ChildResult r = run_child({SOFTLIGHT_CLI, "demo", "-o", (dir / "x.png").string(), flag, value});
      EXPECT_EQ(r.status, 2) << flag << " " << value << "\n" << r.output;
    }
  }
  EXPECT_TRUE(listing(dir).empty());
}

TEST(CliLimits, SceneFileImageSizeBeyondTheMaximumNamesTheFile) {
  const fs::path dir = scratch("limits_scene");
  const fs::path scene = dir / "big.json";
  spit(scene, R"({"image": {"width": 16385, "height": 16}})");
  const ChildResult r = run_child({SOFTLIGHT_CLI, "render", scene.string(), "-o", (dir / "x.png").string()});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("big.json:1:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("16384"), std::string::npos) << r.output;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"big.json"});
}

TEST(CliLimits, RenderNeedingMoreMemoryThanAvailableIsRefusedWithTheFigures) {
  const fs::path dir = scratch("limits_memory");
  const fs::path scene = dir / "wide.json";
  spit(scene, R"({"image": {"width": 4096, "height": 4096}, "objects": [{"sphere": {}}]})");
  // 4096 x 4096 x (4 + 4) bytes = 128 MiB, over a 64 MiB cap.
  const ChildResult r = run_child({SOFTLIGHT_CLI, "render", scene.string(), "-o", (dir / "x.png").string()},
                                  {"SOFTLIGHT_MEMORY_LIMIT=64M"});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("wide.json: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("needs about 0.1 GiB but only 64.0 MiB is available"), std::string::npos) << r.output;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"wide.json"});

  // A malformed cap is an error too, not silently ignored.
  const ChildResult bad = run_child({SOFTLIGHT_CLI, "demo", "-o", (dir / "y.png").string(), "--width", "8", "--height", "8"},
                                    {"SOFTLIGHT_MEMORY_LIMIT=lots"});
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("SOFTLIGHT_MEMORY_LIMIT='lots'"), std::string::npos) << bad.output;
}

TEST(CliLimits, AddressSpaceLimitIsCountedAsAvailableMemory) {
  const fs::path dir = scratch("limits_as");
  // The largest image, 16384 x 16384 (2 GiB with its depth buffer), under a 1 GiB
  // address-space limit (prlimit --as=1G) is refused before it is allocated. Sanitized
  // builds cannot run under an address-space limit; SOFTLIGHT_MEMORY_LIMIT stands in.
  ChildLimits limits;
  limits.address_space_bytes = std::uint64_t{1} << 30;
  std::vector<std::string> env;
  if (softlight::test::kSanitized) env.push_back("SOFTLIGHT_MEMORY_LIMIT=1G");
  const ChildResult r = run_child({SOFTLIGHT_CLI, "demo", "-o", (dir / "x.png").string(), "--width", "16384",
                                   "--height", "16384"},
                                  env, limits);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("needs about 2.0 GiB but only"), std::string::npos) << r.output;
  EXPECT_LT(r.max_rss_bytes, kMaxRefusalRss);
  EXPECT_TRUE(listing(dir).empty());
}

TEST(CliLimits, OversizedFilesAreRefusedBeforeTheyAreRead) {
  const fs::path dir = scratch("limits_files");
  // Sparse files: their size is what the readers check; no disk space is used.
  const fs::path scene = dir / "huge.json";
  spit(scene, "{}");
  fs::resize_file(scene, softlight::kMaxSceneFileBytes + 1);
  ChildResult r = run_child({SOFTLIGHT_CLI, "render", scene.string(), "-o", (dir / "x.png").string()});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("huge.json"), std::string::npos) << r.output;
  EXPECT_LT(r.max_rss_bytes, kMaxRefusalRss);

  const fs::path mesh = dir / "huge.stl";
  spit(mesh, "solid x\n");
  fs::resize_file(mesh, softlight::MeshLimits{}.max_file_bytes + 1);
  r = run_child({SOFTLIGHT_CLI, "render", mesh.string(), "-o", (dir / "x.png").string()});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("huge.stl"), std::string::npos) << r.output;
  EXPECT_LT(r.max_rss_bytes, kMaxRefusalRss);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(CliLimits, PlyTriangleCountBeyondTheMeshLimitIsRefusedBeforeAllocating) {
  const fs::path dir = scratch("limits_ply");
  // 70 million faces of 13 bytes each, consistent with the (sparse) file's size, over
  // MeshLimits::max_triangles (2^26).
  const std::uint64_t faces = 70000000;
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face " + std::to_string(faces) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  const fs::path mesh = dir / "many.ply";
  spit(mesh, header);
  fs::resize_file(mesh, header.size() + 36 + faces * 13);
  // Reading 910 MB takes about 5 s here when the machine is otherwise idle.
  ChildLimits limits;
  limits.timeout_seconds = 40 * kTimeScale;
  const ChildResult r =
      run_child({SOFTLIGHT_CLI, "render", mesh.string(), "-o", (dir / "x.png").string()}, {}, limits);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("many.ply"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("70000000"), std::string::npos) << r.output;
  // Mesh files are read whole (up to MeshLimits::max_file_bytes) before parsing, so the
  // file's 910 MB are in memory; the mesh arrays (more than 1 GB) never are.
  EXPECT_LT(r.max_rss_bytes, fs::file_size(mesh) + kMaxRefusalRss);
}

// ---- interrupted renders -------------------------------------------------------------

class Interrupt : public ::testing::TestWithParam<int> {};

TEST_P(Interrupt, LeavesTheOldOutputAndNoTemporaryFile) {
  const int sig = GetParam();
  const fs::path dir = scratch(std::string("interrupt_") + strsignal(sig));
  const fs::path out = dir / "out.png";
  const std::string old_output = "the previous picture";
  spit(out, old_output);
  ChildLimits limits;
  limits.timeout_seconds = 120 * kTimeScale;
  // A render long enough to be interrupted in the middle: the 8192 x 8192 default demo
  // on one thread takes seconds. The signal goes out once the child has run for a while.
  const ChildResult r = run_child(
      {SOFTLIGHT_CLI, "demo", "-o", out.string(), "--width", "8192", "--height", "8192", "--threads", "1", "--quiet"},
      {}, limits, [sig](pid_t pid) {
        std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(700 * kTimeScale)));
        kill(pid, sig);
      });
  ASSERT_FALSE(r.timed_out);
  EXPECT_FALSE(r.exited) << "the render finished before the signal; make it longer\n" << r.output;
  EXPECT_EQ(r.signal, sig) << r.output;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"out.png"});
  EXPECT_EQ(slurp(out), old_output);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::Values(SIGINT, SIGTERM, SIGHUP),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == SIGINT ? "SIGINT" : info.param == SIGTERM ? "SIGTERM" : "SIGHUP");
                         });

TEST(Interrupt, FailedWriteLeavesTheOldOutputAndNoTemporaryFile) {
  const fs::path dir = scratch("failed_write");
  // The output's folder is a file: the temporary cannot be created.
  spit(dir / "not_a_folder", "x");
  const ChildResult r = run_child({SOFTLIGHT_CLI, "demo", "-o", (dir / "not_a_folder" / "x.png").string(),
                                   "--width", "16", "--height", "16"});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("x.png"), std::string::npos) << r.output;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"not_a_folder"});
}

// ---- determinism -------------------------------------------------------------------

TEST(Sha256, MatchesTheStandardsExamples) {
  using softlight::test::sha256_hex;
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

class DemoDeterminism : public ::testing::TestWithParam<std::string> {};

// Every demo gives the same PNG bytes for 1 to 8 threads, for every tile size, drawn in
// batches of the smallest size, and on repeated runs.
TEST_P(DemoDeterminism, SameBytesForOneToEightThreadsEveryTileSizeAndOnRepeats) {
  const std::string demo = GetParam();
  const fs::path dir = scratch("determinism/" + demo);
  ChildLimits limits;
  limits.timeout_seconds = 120 * kTimeScale;
  auto render = [&](const std::string& threads, const std::string& tile, const std::string& file,
                    const std::string& batch_kib = "") {
    const fs::path out = dir / file;
    std::vector<std::string> args{SOFTLIGHT_CLI, "demo", demo, "-o", out.string(), "--threads", threads, "--quiet"};
    if (!tile.empty()) args.insert(args.end(), {"--tile-size", tile});
    if (!batch_kib.empty()) args.insert(args.end(), {"--batch-kib", batch_kib});
    const ChildResult r = run_child(args, {}, limits);
    EXPECT_EQ(r.status, 0) << r.output;
    const std::string hash = softlight::test::sha256_hex(slurp(out));
    fs::remove(out);
    return hash;
  };
  const std::string reference = render("1", "", "t1.png");
  for (int t = 2; t <= 8; ++t)
    EXPECT_EQ(render(std::to_string(t), "", "t.png"), reference) << demo << " with " << t << " threads";
  EXPECT_EQ(render("0", "", "t0.png"), reference) << demo << " with one thread per core";
  for (int size : {8, 16, 32, 64})
    EXPECT_EQ(render(size == 16 ? "2" : "3", std::to_string(size), "tile.png"), reference)
        << demo << " with tiles of " << size << " pixels";
  EXPECT_EQ(render("3", "", "batch.png", "64"), reference) << demo << " in batches of 64 KiB";
  EXPECT_EQ(render("3", "", "again.png"), reference) << demo << " repeated";
}

TEST(TileSize, OutsideTheAllowedSizesIsAUsageError) {
  for (const char* size : {"0", "4", "12", "24", "48", "65", "128", "-8", "x"}) {
    const ChildResult r = run_child({SOFTLIGHT_CLI, "demo", "-o", "-", "--tile-size", size, "--quiet"});
    EXPECT_EQ(r.status, 2) << size << ": " << r.output;
    EXPECT_NE(r.output.find("--tile-size"), std::string::npos) << r.output;
  }
}

INSTANTIATE_TEST_SUITE_P(Demos, DemoDeterminism, ::testing::ValuesIn(softlight::demo_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
