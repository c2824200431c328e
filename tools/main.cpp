// The softlight command: argument parsing and printing only; rendering lives in the
// library.
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <new>
#include <optional>
#include <sstream>
#include <thread>

#include "tools/demo.hpp"
#include "softlight/error.hpp"
#include "softlight/mesh_io.hpp"
#include "softlight/names.hpp"
#include "tools/model_scene.hpp"
#include "softlight/png.hpp"
#include "softlight/scene.hpp"
#include "softlight/scene_file.hpp"
#include "tools/scene_vary.hpp"
#include "tools/sheet.hpp"

namespace {

using namespace softlight;
namespace fs = std::filesystem;

// Raised for command-line mistakes the parser cannot see (exit status 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The names a flag takes for a setting, from the scene file's table, for CLI::IsMember
// (which lists them in this order in help and errors).
template <typename Enum>
std::vector<std::string> flag_names() {
  std::vector<std::string> out;
  for (const NamedValue<Enum>& n : value_names<Enum>()) out.emplace_back(n.name);
  return out;
}

// The value of a flag that CLI::IsMember has checked against flag_names<Enum>().
template <typename Enum>
Enum flag_value(const std::string& name) {
  return value_from_name<Enum>(name).value();
}

// Flags shared by render, demo and compare; they override the scene's settings.
struct CommonFlags {
  std::string output;
  int width = 0, height = 0, threads = -1, tile_size = 0, batch_kib = 0;
  std::string shading, reflection, viewer, background, gamma;
  bool quiet = false;
  bool energy_conserving = false;
  int samples = 0, ssao_samples = 0;
  std::string sample_pattern, filter, ssao, ssao_blur;
  float ssao_radius = 0, ssao_strength = -1;

  void add_to(CLI::App* app, bool output_required) {
    auto* o = app->add_option("-o,--output", output, "output PNG file, or - for standard output");
    if (output_required) o->required();
    app->add_option("--width", width, "image width in pixels (1..16384)")->check(CLI::Range(1, kMaxImageSide));
    app->add_option("--height", height, "image height in pixels (1..16384)")->check(CLI::Range(1, kMaxImageSide));
    app->add_option("--shading", shading, "flat, gouraud or phong")
        ->check(CLI::IsMember(flag_names<ShadingMode>()));
    app->add_option("--reflection", reflection, "phong (R.V) or blinn-phong (N.H)")
        ->check(CLI::IsMember(flag_names<Reflection>()));
    app->add_option("--viewer", viewer, "local or infinite")->check(CLI::IsMember(flag_names<Viewer>()));
    app->add_option("--threads", threads, "worker threads, 0 for one per core (the image does not change)")
        ->check(CLI::Range(0, 1024));
    app->add_option("--tile-size", tile_size, "screen tile side in pixels: 8, 16, 32 or 64 (the image does not change)")
        ->check(CLI::IsMember({8, 16, 32, 64}));
    app->add_option("--batch-kib", batch_kib,
                    "memory for transformed vertices and set-up triangles, in KiB (default 98304); bigger scenes "
                    "are drawn in batches within it (the image does not change)")
        ->check(CLI::Range(64, 1 << 24));
    app->add_option("--background", background, "background colour R,G,B or R,G,B,A in 0..1");
    app->add_option("--gamma", gamma, "output encoding: linear or srgb")->check(CLI::IsMember(flag_names<Gamma>()));
    app->add_flag("--quiet", quiet, "no progress line");
    app->add_flag("--energy-conserving", energy_conserving,
                  "normalise specular highlights so they keep their energy as shininess changes");
    app->add_option("--samples", samples, "anti-aliasing samples per pixel: 1, 4, 8 or 16")
        ->check(CLI::IsMember({1, 4, 8, 16}));
    app->add_option("--sample-pattern", sample_pattern, "sample positions: ordered or rotated (grid)")
        ->check(CLI::IsMember(flag_names<SamplePattern>()));
    app->add_option("--filter", filter, "resolve filter: box (the pixel's samples) or tent (2 pixels wide)")
        ->check(CLI::IsMember(flag_names<ResolveFilter>()));
    app->add_option("--ssao", ssao, "screen-space ambient occlusion: on or off")
        ->check(CLI::IsMember({"on", "off"}));
    // CLI::PositiveNumber and CLI::Range let "nan" through (every comparison with NaN is
    // false), so these bounds are written so that NaN fails them.
    auto finite_in = [](double lo, double hi, const std::string& range) {
      return CLI::Validator(
          [lo, hi, range](std::string& text) {
            double v = 0;
            if (CLI::detail::lexical_cast(text, v) && v >= lo && v <= hi) return std::string();
            return "Value " + text + " is not a number " + range;
          },
          "FLOAT " + range);
    };
    app->add_option("--ssao-radius", ssao_radius, "SSAO radius in eye-space units (>= 1e-6, finite)")
        ->check(finite_in(kMinSsaoRadius, std::numeric_limits<float>::max(), ">= 1e-6 and finite"));
    app->add_option("--ssao-samples", ssao_samples, "SSAO hemisphere samples per pixel (1..256)")
        ->check(CLI::Range(1, kMaxSsaoSamples));
    app->add_option("--ssao-strength", ssao_strength,
                    "SSAO strength: factor = 1 - strength * occluded fraction (0..16)")
        ->check(finite_in(0.0, kMaxSsaoStrength, "in [0 - 16]"));
    app->add_option("--ssao-blur", ssao_blur, "SSAO edge-preserving blur: on or off")
        ->check(CLI::IsMember({"on", "off"}));
  }

  RenderOverrides overrides() const {
    RenderOverrides r;
    if (width > 0) r.width = width;
    if (height > 0) r.height = height;
    if (threads >= 0) r.threads = threads;
    if (tile_size > 0) r.tile_size = tile_size;
    if (batch_kib > 0) r.batch_bytes = static_cast<std::size_t>(batch_kib) << 10;
    if (!shading.empty()) r.shading = flag_value<ShadingMode>(shading);
    if (!reflection.empty()) r.reflection = flag_value<Reflection>(reflection);
    if (!viewer.empty()) r.viewer = flag_value<Viewer>(viewer);
    if (!gamma.empty()) r.gamma = flag_value<Gamma>(gamma);
    if (!background.empty()) r.background = parse_colour(background);
    if (energy_conserving) r.energy_conserving = true;
    if (samples > 0) r.samples = samples;
    if (!sample_pattern.empty()) r.sample_pattern = flag_value<SamplePattern>(sample_pattern);
    if (!filter.empty()) r.filter = flag_value<ResolveFilter>(filter);
    if (!ssao.empty()) r.ssao = ssao == "on";
    if (ssao_radius > 0) r.ssao_radius = ssao_radius;
    if (ssao_samples > 0) r.ssao_samples = ssao_samples;
    if (ssao_strength >= 0) r.ssao_strength = ssao_strength;
    if (!ssao_blur.empty()) r.ssao_blur = ssao_blur == "on";
    return r;
  }

  static Vec4 parse_colour(const std::string& text) {
    std::vector<float> v;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) {
      try {
        std::size_t used = 0;
        float f = std::stof(part, &used);
        if (used != part.size() || !(f >= 0.0f && f <= 1.0f)) throw std::invalid_argument(part);
        v.push_back(f);
      } catch (const std::exception&) {
        throw UsageError("--background: '" + part + "' is not a number in 0..1");
      }
    }
    if (v.size() != 3 && v.size() != 4) throw UsageError("--background needs R,G,B or R,G,B,A");
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
  }
};

// A progress line on standard error for renders that take longer than a second, only
// when standard error is a terminal.
class Progress {
 public:
  explicit Progress(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO)) {}
  ~Progress() {
    if (printed_) std::fprintf(stderr, "\r%*s\r", 40, "");
  }
  void attach(RenderOptions& options, const std::string& what) {
    if (!enabled_) return;
    what_ = what;
    start_ = std::chrono::steady_clock::now();
    options.progress = [this](double fraction) { report(fraction); };
  }

 private:
  void report(double fraction) {
    auto elapsed = std::chrono::steady_clock::now() - start_;
    if (elapsed < std::chrono::seconds(1)) return;
    std::lock_guard lock(mutex_);
    int percent = static_cast<int>(fraction * 100.0);
    if (percent == last_) return;
    last_ = percent;
    printed_ = true;
    std::fprintf(stderr, "\r%s: %3d%%", what_.c_str(), percent);
    std::fflush(stderr);
  }
  bool enabled_;
  bool printed_ = false;
  int last_ = -1;
  std::string what_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

// An interrupt (SIGINT, SIGTERM, SIGHUP) must never leave a temporary file behind or
// land between writing an output and renaming it into place. Every thread blocks these
// signals (main blocks them before any worker thread exists, and threads inherit the
// mask); one thread waits for them and then ends the process as the signal would have,
// but not while an output is being written: writes hold output_mutex(), so a signal
// during one takes effect right after its rename. An interrupted render therefore
// leaves any existing output untouched, or replaced by the complete new file.
std::mutex& output_mutex() {
  static std::mutex* m = new std::mutex;  // never destroyed: the signal thread may outlive main
  return *m;
}

void start_signal_thread() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, sig);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;
  std::thread([set] {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) return;
    std::lock_guard lock(output_mutex());
    ::signal(sig, SIG_DFL);
    sigset_t one;
    sigemptyset(&one);
    sigaddset(&one, sig);
    pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
    raise(sig);
    _exit(128 + sig);
  }).detach();
}

void write_output(const Image& image, const std::string& path, Gamma gamma) {
  std::lock_guard lock(output_mutex());
  if (path == "-") {
    std::vector<std::uint8_t> png = encode_png(image, gamma);
    if (std::fwrite(png.data(), 1, png.size(), stdout) != png.size() || std::fflush(stdout) != 0)
      throw IoError("cannot write to standard output");
    return;
  }
  write_png(image, path, gamma);
}

// OUT.png -> OUT.<term>.png
std::string aov_path(const std::string& output, const std::string& term) {
  fs::path p(output);
  std::string stem = p.stem().string(), ext = p.extension().string();
  if (ext.empty()) ext = ".png";
  return (p.parent_path() / (stem + "." + term + ext)).string();
}

bool is_scene_file(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".json";
}

struct Loaded {
  Scene scene;
  RenderOptions options;
};

Loaded load_input(const std::string& input, const RenderOverrides& overrides) {
  Loaded l;
  if (is_scene_file(input)) {
    SceneFile f = load_scene_file(input, overrides.gamma);
    l.scene = std::move(f.scene);
    l.options = f.options;
  } else {
    Model model = load_model(input);
    l.options.width = 960;
    l.options.height = 540;
    overrides.apply_to(l.options);
    l.scene = scene_for_model(model, static_cast<float>(l.options.width) / static_cast<float>(l.options.height),
                              l.options.gamma == Gamma::kSrgb ? ColorSpace::kSrgb : ColorSpace::kLinear);
  }
  overrides.apply_to(l.options);
  return l;
}

RenderOutput parse_aov(const std::string& name) {
  if (const std::optional<RenderOutput> output = value_from_name<RenderOutput>(name)) return *output;
  std::string names;
  for (const NamedValue<RenderOutput>& n : value_names<RenderOutput>())
    names += (names.empty() ? "" : ", ") + std::string(n.name);
  throw UsageError("--aov: unknown output '" + name + "' (" + names + ")");
}

int run_render(const std::string& input, const CommonFlags& flags, const std::vector<std::string>& aovs) {
  if (flags.output == "-" && !aovs.empty()) throw UsageError("--aov needs a file for -o, not standard output");
  std::vector<RenderOutput> outputs;
  for (const std::string& a : aovs) outputs.push_back(parse_aov(a));
  Loaded l = load_input(input, flags.overrides());
  Progress progress(flags.quiet);
  RenderOptions options = l.options;
  progress.attach(options, "rendering " + fs::path(input).filename().string());
  const Image image = render(l.scene, options);
  write_output(image, flags.output, options.gamma);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    RenderOptions o = l.options;
    o.output = outputs[i];
    o.gamma = Gamma::kLinear;  // buffers are data, not pictures
    const Image aov = render(l.scene, o);
    write_output(aov, aov_path(flags.output, aovs[i]), Gamma::kLinear);
  }
  return 0;
}

int run_demo(const std::string& name, const CommonFlags& flags, bool list) {
  if (list) {
    for (const std::string& n : demo_names()) std::cout << n << ' ' << make_demo(n).description << '\n';
    return 0;
  }
  if (flags.output.empty()) throw UsageError("demo: -o FILE.png is required");
  DemoScene demo = make_demo(name);
  RenderOverrides overrides = flags.overrides();
  Gamma gamma = overrides.gamma.value_or(demo.panels.front().options.gamma);
  const Image image = render_demo(demo, overrides);
  write_output(image, flags.output, gamma);
  return 0;
}

int run_compare(const std::string& input, const CommonFlags& flags, const std::string& vary) {
  if (!is_scene_file(input)) throw UsageError("compare takes a scene file (.json)");
  Variation variation = parse_variation(vary);
  // Validate the file as written first, so its own mistakes get their true positions.
  load_scene_file(input);
  std::ifstream in(input, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string base = fs::path(input).parent_path().string();
  std::vector<Image> panels;
  std::vector<std::string> labels;
  for (const std::string& value : variation.values) {
    std::string varied = vary_scene_text(text, input, variation.key, value);
    SceneFile f = parse_scene(varied, input + " (" + variation.key + "=" + value + ")", base, flags.overrides().gamma);
    flags.overrides().apply_to(f.options);
    panels.push_back(render(f.scene, f.options));
    labels.push_back(variation.key + "=" + value);
  }
  SheetOptions sheet;
  sheet.title = fs::path(input).filename().string();
  const Image image = compose_sheet(panels, labels, sheet);
  write_output(image, flags.output, Gamma::kLinear);
  return 0;
}

// Prints each finding as FILE:LINE:COL: warning: MESSAGE; 1 when there are any.
int run_lint(const std::string& input) {
  if (!is_scene_file(input)) throw UsageError("lint takes a scene file (.json)");
  const SceneFile f = load_scene_file(input);
  for (const SceneWarning& w : f.warnings)
    std::cout << input << ':' << w.line << ':' << w.column << ": warning: " << w.message << '\n';
  return f.warnings.empty() ? 0 : 1;
}

// The prefix of an error without a file of its own (a limit, memory, an I/O failure):
// the input being rendered, so the message still names the file it concerns.
std::string where(const std::string& input) { return (input.empty() ? std::string("softlight") : input) + ": "; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"softlight: renders scenes and meshes with the Phong lighting model, on the CPU"};
  app.set_version_flag("--version", "softlight " SOFTLIGHT_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 success, 1 bad input or failed render (lint: or warnings), 2 bad usage.\n"
      "The scene file format is described in docs/scene-format.md.");

  CommonFlags render_flags, demo_flags, compare_flags;
  std::string input, demo_name = "default", vary;
  std::vector<std::string> aovs;
  bool list = false;

  CLI::App* render_cmd = app.add_subcommand("render", "render a scene file (.json) or a mesh file to a PNG");
  render_cmd->add_option("input", input, "scene file (.json) or mesh (.obj .ply .stl .gltf .glb .off)")->required();
  render_flags.add_to(render_cmd, true);
  render_cmd
      ->add_option("--aov", aovs,
                   "also write these beside the output: ambient, diffuse, specular, normal, depth, ao")
      ->delimiter(',');

  CLI::App* demo_cmd = app.add_subcommand("demo", "render a built-in scene to a PNG (softlight demo --list)");
  demo_cmd->add_option("name", demo_name, "scene name (default: default)");
  demo_flags.add_to(demo_cmd, false);
  demo_cmd->add_flag("--list", list, "list the built-in scenes, one a line: name and description");

  CLI::App* compare_cmd =
      app.add_subcommand("compare", "render variants of one parameter of a scene file into a labelled contact sheet");
  compare_cmd->add_option("input", input, "scene file (.json)")->required();
  compare_cmd->add_option("--vary", vary,
                          "KEY=V1,V2,...: shading, reflection, viewer, or a path such as materials.red.shininess "
                          "or lights.0.cutoff")
      ->required();
  compare_flags.add_to(compare_cmd, true);

  CLI::App* lint_cmd = app.add_subcommand(
      "lint", "check a scene file and warn about settings that break energy conservation (exit 1 if any)");
  lint_cmd->add_option("input", input, "scene file (.json)")->required();

  start_signal_thread();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (render_cmd->parsed()) return run_render(input, render_flags, aovs);
    if (demo_cmd->parsed()) return run_demo(demo_name, demo_flags, list);
    if (compare_cmd->parsed()) return run_compare(input, compare_flags, vary);
    if (lint_cmd->parsed()) return run_lint(input);
  } catch (const UsageError& e) {
    std::cerr << "softlight: error: " << e.what() << '\n';
    return 2;
  } catch (const InputError& e) {
    std::cerr << e.describe() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << where(input) << "error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << where(input) << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
