// The softlight command, run as a user runs it: exit status, messages, output files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

TEST(Cli, VersionAndHelp) {
  Result v = run("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.output.find("softlight"), std::string::npos);
  Result h = run("--help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.output.find("demo"), std::string::npos);
}

}  // namespace
