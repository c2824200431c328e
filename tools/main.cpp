// The softlight command: argument parsing and printing only; rendering lives in the
// library.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "softlight/demo.hpp"
#include "softlight/error.hpp"
#include "softlight/png.hpp"
#include "softlight/scene.hpp"

namespace {

int run_demo(const std::string& name, const std::string& output, int width, int height, int threads,
             bool list) {
  using namespace softlight;
  if (list) {
    for (const std::string& n : demo_names()) std::cout << n << ' ' << make_demo(n).description << '\n';
    return 0;
  }
  DemoScene demo = make_demo(name);
  if (width > 0) demo.options.width = width;
  if (height > 0) demo.options.height = height;
  if (threads >= 0) demo.options.threads = threads;
  Image image = render(demo.scene, demo.options);
  write_png(image, output, demo.options.gamma);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"softlight: a CPU renderer for the Phong lighting model"};
  app.set_version_flag("--version", "softlight 0.1.0");
  app.require_subcommand(1);

  std::string demo_name = "default", output;
  int width = 0, height = 0, threads = -1;
  bool list = false;
  CLI::App* demo = app.add_subcommand("demo", "render a built-in scene to a PNG");
  demo->add_option("name", demo_name, "scene name (default: default)");
  demo->add_option("-o,--output", output, "output PNG file");
  demo->add_option("--width", width, "image width in pixels")->check(CLI::Range(1, 16384));
  demo->add_option("--height", height, "image height in pixels")->check(CLI::Range(1, 16384));
  demo->add_option("--threads", threads, "worker threads (0: one per core)")->check(CLI::Range(0, 1024));
  demo->add_flag("--list", list, "list the built-in scenes");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (demo->parsed()) {
      if (!list && output.empty()) {
        std::cerr << "softlight demo: error: -o FILE.png is required\n";
        return 2;
      }
      return run_demo(demo_name, output, width, height, threads, list);
    }
  } catch (const softlight::InputError& e) {
    std::cerr << e.describe() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "softlight: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
