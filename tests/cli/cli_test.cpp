// The softlight command, run as a user runs it: exit status, messages, output files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "softlight/png.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;  // standard output and standard error together
};

Result run(const std::string& args) {
  std::string cmd = std::string(SOFTLIGHT_CLI) + " " + args + " 2>&1";
  Result r{-1, ""};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

fs::path scratch_dir(const std::string& name) {
  fs::path d = fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / "cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Cli, DemoWritesAPngOfTheRequestedSize) {
  fs::path dir = scratch_dir("demo");
  fs::path out = dir / "demo.png";
  Result r = run("demo -o " + out.string() + " --width 320 --height 200");
  ASSERT_EQ(r.status, 0) << r.output;
  softlight::Image img = softlight::read_png(out.string());
  EXPECT_EQ(img.width(), 320);
  EXPECT_EQ(img.height(), 200);
  // The sphere is in the middle of the picture: not background.
  softlight::Vec4 centre = img.pixel(160, 90);
  EXPECT_GT(centre.x, 0.1f);
  // Only the output file: no temporary left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}

TEST(Cli, DemoListNamesEachSceneWithADescription) {
  Result r = run("demo --list");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("default ", 0), 0u) << r.output;
  // One scene a line: a name without spaces, a space, a description.
  int lines = 0;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) {
    ++lines;
    std::size_t space = line.find(' ');
    ASSERT_NE(space, std::string::npos) << line;
    EXPECT_GT(line.size(), space + 10) << line;
  }
  EXPECT_GE(lines, 7);
}

std::string data(const std::string& name) { return std::string(SOFTLIGHT_SOURCE_DIR) + "/tests/data/cli/" + name; }

TEST(Cli, EveryDemoRendersWithFlags) {
  fs::path dir = scratch_dir("demos");
  Result list = run("demo --list");
  std::istringstream in(list.output);
  for (std::string line; std::getline(in, line);) {
    std::string name = line.substr(0, line.find(' '));
    fs::path out = dir / (name + ".png");
    Result r = run("demo " + name + " -o " + out.string() + " --width 64 --height 48 --threads 2 --quiet");
    ASSERT_EQ(r.status, 0) << name << ": " << r.output;
    softlight::Image img = softlight::read_png(out.string());
    EXPECT_GE(img.width(), 64) << name;  // a sheet of 64-wide panels is wider
  }
}

TEST(Cli, RenderSceneFileWithOverrides) {
  fs::path dir = scratch_dir("render");
  fs::path out = dir / "scene.png";
  Result r = run("render " + data("spheres.json") + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  softlight::Image img = softlight::read_png(out.string());
  EXPECT_EQ(img.width(), 160);  // from the file
  EXPECT_EQ(img.height(), 90);
  fs::path big = dir / "big.png";
  r = run("render " + data("spheres.json") + " -o " + big.string() +
          " --width 200 --height 100 --shading gouraud --reflection phong --viewer infinite --threads 1"
          " --background 1,0,0 --gamma srgb");
  ASSERT_EQ(r.status, 0) << r.output;
  softlight::Image b = softlight::read_png(big.string());
  EXPECT_EQ(b.width(), 200);
  // The top-left corner is background: pure red from the flag.
  softlight::Vec4 corner = b.pixel(0, 0);
  EXPECT_EQ(corner.x, 1.0f);
  EXPECT_EQ(corner.y, 0.0f);
}

TEST(Cli, RenderMeshFileDirectly) {
  fs::path dir = scratch_dir("mesh");
  fs::path out = dir / "tetra.png";
  Result r = run("render " + data("tetra.obj") + " -o " + out.string() + " --width 120 --height 90");
  ASSERT_EQ(r.status, 0) << r.output;
  softlight::Image img = softlight::read_png(out.string());
  // Framed: the model covers the centre, and its green material shows.
  softlight::Vec4 c = img.pixel(60, 45);
  EXPECT_GT(c.y, c.x);
  EXPECT_GT(c.y, 0.1f);
}

TEST(Cli, StandardOutputGetsThePng) {
  fs::path dir = scratch_dir("stdout");
  std::string cmd = std::string(SOFTLIGHT_CLI) + " render " + data("spheres.json") + " -o - > " +
                    (dir / "piped.png").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  softlight::Image img = softlight::read_png((dir / "piped.png").string());
  EXPECT_EQ(img.width(), 160);
}

TEST(Cli, AovsAreWrittenBesideTheOutput) {
  fs::path dir = scratch_dir("aov");
  fs::path out = dir / "shot.png";
  Result r = run("render " + data("spheres.json") + " -o " + out.string() + " --aov ambient,diffuse,specular,normal,depth");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* term : {"ambient", "diffuse", "specular", "normal", "depth"}) {
    fs::path p = dir / (std::string("shot.") + term + ".png");
    ASSERT_TRUE(fs::exists(p)) << p;
    softlight::Image img = softlight::read_png(p.string());
    EXPECT_EQ(img.width(), 160);
  }
  // Normals are colours around 0.5; depth is grey.
  softlight::Image normal = softlight::read_png((dir / "shot.normal.png").string());
  softlight::Vec4 n = normal.pixel(80, 80);
  EXPECT_GT(n.y, 0.6f);  // the floor near the bottom faces up (eye-space +y)
  softlight::Image depth = softlight::read_png((dir / "shot.depth.png").string());
  softlight::Vec4 d = depth.pixel(80, 80);
  EXPECT_EQ(d.x, d.y);
  Result bad = run("render " + data("spheres.json") + " -o - --aov bogus");
  EXPECT_EQ(bad.status, 2);
}

TEST(Cli, CompareMakesALabelledContactSheet) {
  fs::path dir = scratch_dir("compare");
  fs::path out = dir / "sheet.png";
  Result r = run("compare " + data("spheres.json") + " --vary shading=flat,gouraud,phong -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  softlight::Image sheet = softlight::read_png(out.string());
  EXPECT_GT(sheet.width(), 3 * 160);  // three panels side by side, with gaps
  EXPECT_GT(sheet.height(), 90);
  fs::path out2 = dir / "shininess.png";
  r = run("compare " + data("spheres.json") + " --vary materials.red.shininess=4,16,64,128 -o " + out2.string());
  ASSERT_EQ(r.status, 0) << r.output;
  r = run("compare " + data("spheres.json") + " --vary lights.7.cutoff=10,20 -o " + (dir / "x.png").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("past the end"), std::string::npos) << r.output;
}

TEST(Cli, BadSceneValueNamesFileLineAndColumn) {
  fs::path dir = scratch_dir("bad_scene");
  fs::path out = dir / "out.png";
  Result r = run("render " + data("bad_cutoff.json") + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad_cutoff.json:4:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cutoff"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run("render " + data("broken.json") + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("broken.json:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, BadMeshesAndMissingFilesAreInputErrors) {
  fs::path dir = scratch_dir("bad_mesh");
  fs::path out = dir / "out.png";
  for (const std::string& input : {data("bad_face.obj"), data("empty.stl"), data("missing.obj"), data("nothing.fbx")}) {
    Result r = run("render " + input + " -o " + out.string());
    EXPECT_EQ(r.status, 1) << input << ": " << r.output;
    EXPECT_NE(r.output.find(fs::path(input).filename().string()), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(Cli, HugeImageIsRefusedBeforeRendering) {
  fs::path dir = scratch_dir("huge");
  Result r = run("render " + data("huge.json") + " -o " + (dir / "out.png").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("16384"), std::string::npos) << r.output;
  r = run("render " + data("spheres.json") + " -o " + (dir / "out.png").string() + " --width 20000");
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST(Cli, ExistingOutputIsKeptWhenARenderFails) {
  fs::path dir = scratch_dir("keep");
  fs::path out = dir / "out.png";
  { std::ofstream(out) << "precious"; }
  Result r = run("render " + data("bad_cutoff.json") + " -o " + out.string());
  EXPECT_EQ(r.status, 1);
  std::ifstream in(out);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "precious");
}

TEST(Cli, MissingOutputIsAUsageError) {
  Result r = run("demo");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("-o"), std::string::npos) << r.output;
}

TEST(Cli, UnknownDemoIsAnInputError) {
  fs::path dir = scratch_dir("unknown");
  Result r = run("demo nosuchscene -o " + (dir / "x.png").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("nosuchscene"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, BadFlagValueIsAUsageError) {
  Result r = run("demo -o x.png --width 0");
  EXPECT_EQ(r.status, 2) << r.output;
  r = run("demo -o x.png --bogus");
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST(Cli, UnwritableOutputFailsAndKeepsNothing) {
  fs::path dir = scratch_dir("unwritable");
  Result r = run("demo -o " + (dir / "no" / "such" / "dir" / "out.png").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("out.png"), std::string::npos) << r.output;
}

TEST(Cli, RenderHelpListsTheFlags) {
  Result h = run("render --help");
  EXPECT_EQ(h.status, 0);
  for (const char* flag : {"--width", "--height", "--shading", "--reflection", "--viewer", "--threads",
                           "--background", "--gamma", "--aov", "--quiet"})
    EXPECT_NE(h.output.find(flag), std::string::npos) << flag;
}

TEST(Cli, LintCleanSceneExitsZero) {
  Result r = run("lint " + data("lint_clean.json"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
}

TEST(Cli, LintPrintsOneWarningPerFindingAndExitsOne) {
  const std::string file = data("lint_warnings.json");
  Result r = run("lint " + file);
  EXPECT_EQ(r.status, 1);
  // In the order of the file: the material sum, the specular with shininess 0, the bounce.
  EXPECT_EQ(
      r.output,
      file +
          ":3:5: warning: material \"bright\" reflects more light than it receives: ambient + diffuse + "
          "specular exceeds 1 in red 1.3\n" +
          file +
          ":4:5: warning: material \"everywhere\" has a specular colour with shininess 0: max(X, 0)^0 = "
          "1 adds the whole specular colour wherever the light reaches\n" +
          file +
          ":6:27: warning: \"bounce\" computes the indirect light that the scene \"ambient\" (0.2, 0.2, "
          "0.2, the default) already stands for: with both, indirect light is counted twice\n");
}

TEST(Cli, LintReportsErrorsLikeRender) {
  Result r = run("lint " + data("bad_cutoff.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad_cutoff.json:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": error: "), std::string::npos) << r.output;
  EXPECT_EQ(r.output, run("render " + data("bad_cutoff.json") + " -o /dev/null").output);
  Result usage = run("lint " + data("tetra.obj"));
  EXPECT_EQ(usage.status, 2) << usage.output;
}

TEST(Cli, AreaLightGlobalIlluminationAndEnergyConservingRender) {
  // lint_clean.json has an area light, global illumination with bounce and
  // "energy_conserving": true; --energy-conserving on a file without it changes the highlights.
  fs::path dir = scratch_dir("lights");
  fs::path lit = dir / "lit.png", plain = dir / "plain.png", energy = dir / "energy.png";
  Result r = run("render " + data("lint_clean.json") + " -o " + lit.string() + " --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  softlight::Image img = softlight::read_png(lit.string());
  EXPECT_EQ(img.width(), 96);
  EXPECT_GT(img.pixel(48, 36).x, 0.1f);  // the red sphere in the middle is lit
  r = run("render " + data("spheres.json") + " -o " + plain.string() + " --threads 2");
  ASSERT_EQ(r.status, 0) << r.output;
  r = run("render " + data("spheres.json") + " -o " + energy.string() + " --threads 2 --energy-conserving");
  ASSERT_EQ(r.status, 0) << r.output;
  const softlight::Image a = softlight::read_png(plain.string()), b = softlight::read_png(energy.string());
  int changed = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) changed += a.pixel(x, y) == b.pixel(x, y) ? 0 : 1;
  EXPECT_GT(changed, 100);
  Result h = run("render --help");
  EXPECT_NE(h.output.find("--energy-conserving"), std::string::npos);
}

TEST(Cli, VersionAndHelp) {
  Result v = run("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.output.find("softlight"), std::string::npos);
  Result h = run("--help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.output.find("demo"), std::string::npos);
}

TEST(Cli, AmbientOcclusionAovAndSsaoFlags) {
  fs::path dir = scratch_dir("ao");
  fs::path out = dir / "shot.png";
  Result r = run("render " + data("spheres.json") + " -o " + out.string() +
                 " --ssao on --ssao-radius 0.4 --ssao-samples 8 --ssao-strength 1.5 --aov ao --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  softlight::Image ao = softlight::read_png((dir / "shot.ao.png").string());
  EXPECT_EQ(ao.width(), 160);
  softlight::Vec4 corner = ao.pixel(0, 0);  // background or open floor: unoccluded
  EXPECT_EQ(corner.x, 1.0f);
  EXPECT_EQ(corner.x, corner.y);
  Result bad = run("render " + data("spheres.json") + " -o " + out.string() + " --ssao-samples 300");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--ssao-samples"), std::string::npos) << bad.output;
  // NaN passes CLI11's PositiveNumber and Range checks (all its comparisons are false)
  // and was then ignored; a radius below kMinSsaoRadius reached the renderer.
  for (const char* flag :
       {"--ssao-radius nan", "--ssao-radius inf", "--ssao-radius -inf", "--ssao-radius 1e-45",
        "--ssao-radius 0", "--ssao-strength nan", "--ssao-strength inf"}) {
    Result r2 = run("render " + data("spheres.json") + " -o " + out.string() + " --ssao on " + flag);
    EXPECT_EQ(r2.status, 2) << flag << ": " << r2.output;
    EXPECT_NE(r2.output.find(std::string(flag).substr(0, 13)), std::string::npos) << r2.output;
  }
}

TEST(Cli, SamplesFlagTakes1_4_8Or16) {
  fs::path dir = scratch_dir("samples");
  fs::path out = dir / "aa.png";
  Result r = run("render " + data("spheres.json") + " -o " + out.string() +
                 " --samples 4 --sample-pattern ordered --filter tent --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(softlight::read_png(out.string()).width(), 160);
  Result bad = run("render " + data("spheres.json") + " -o " + (dir / "bad.png").string() + " --samples 3");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--samples"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  Result pattern = run("render " + data("spheres.json") + " -o " + out.string() + " --sample-pattern hex");
  EXPECT_EQ(pattern.status, 2);
}

}  // namespace
