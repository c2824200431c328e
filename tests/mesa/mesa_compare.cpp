// mesa_compare: runs one GL program built against Mesa and the same program built
// against softlight, each in its own process, and compares the two images.
//
//   mesa_compare --name NAME --mesa EXE [--softlight EXE] --out DIR
//                [--mesa-env VAR=VALUE]... [--softlight-env VAR=VALUE]...
//
// --softlight may name a program built against Mesa: with --softlight-env
// LD_LIBRARY_PATH=<build>/osmesa it then runs an unchanged OSMesa binary on softlight's
// libOSMesa.so.8. Each image names the GL_VENDOR that rendered it, and the comparison
// fails unless the Mesa side's vendor does not mention softlight and the softlight
// side's does, so neither side can silently run the other's library.
//
// The images agree when at least 99.5% of the pixels are within 2/255 in every channel
// (R, G, B and A) and every pixel beyond that lies on a primitive edge. A pixel lies on
// an edge when some pixel of its 3x3 neighbourhood in the Mesa image has a second
// difference (along x or y, in any channel) above the tolerance: inside one Gouraud
// triangle colour is affine in window coordinates (nearly so under perspective), so the
// second difference there is only rounding noise, at most 2/255; silhouettes, depth
// boundaries, flat-shaded faces, points and lines are steps, and creases between
// triangles are slope changes, both well above it. A coverage difference of up to one
// pixel along such an edge is what two correct rasterizers may disagree on; anything
// else is a difference in the GL state, lighting or interpolation and fails.
//
// The figures are always printed; on failure the Mesa and softlight images and a diff
// image are written to DIR as PNGs (also when SOFTLIGHT_MESA_WRITE_PNG=1 is set).
// Without --softlight (the build has no softlight_gl target) only the Mesa image is
// rendered and written, and the comparison fails.
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "softlight/image.hpp"
#include "softlight/png.hpp"

extern char** environ;

namespace {

constexpr int kTolerance = 2;               // per channel, in 1/255 units
constexpr double kMinFractionWithin = 0.995;  // of all pixels

struct Options {
  std::string name, mesa, softlight, out;
  std::vector<std::string> mesa_env, softlight_env;
};

[[noreturn]] void usage(const std::string& message) {
  std::cerr << "mesa_compare: " << message
            << "\nusage: mesa_compare --name NAME --mesa EXE [--softlight EXE] --out DIR"
               " [--mesa-env VAR=VALUE]... [--softlight-env VAR=VALUE]...\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (i + 1 >= argc) usage("missing value after " + arg);
    std::string value = argv[++i];
    if (arg == "--name") options.name = value;
    else if (arg == "--mesa") options.mesa = value;
    else if (arg == "--softlight") options.softlight = value;
    else if (arg == "--out") options.out = value;
    else if (arg == "--mesa-env") options.mesa_env.push_back(value);
    else if (arg == "--softlight-env") options.softlight_env.push_back(value);
    else usage("unknown argument " + arg);
  }
  if (options.name.empty() || options.mesa.empty() || options.out.empty()) {
    usage("--name, --mesa and --out are required");
  }
  return options;
}

// Runs `exe output` with the current environment plus `overrides` (VAR=VALUE, replacing
// any inherited VAR). Returns the exit status, or a message when it did not exit.
std::optional<std::string> run(const std::string& exe, const std::string& output,
                               const std::vector<std::string>& overrides, int& status) {
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    std::string entry = *e;
    std::string var = entry.substr(0, entry.find('='));
    bool replaced = std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) {
      return o.substr(0, o.find('=')) == var;
    });
    if (!replaced) env_strings.push_back(entry);
  }
  env_strings.insert(env_strings.end(), overrides.begin(), overrides.end());
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string exe_copy = exe, output_copy = output;
  char* args[] = {exe_copy.data(), output_copy.data(), nullptr};

  pid_t pid;
  int error = posix_spawn(&pid, exe.c_str(), nullptr, nullptr, args, envp.data());
  if (error != 0) return "cannot start " + exe + ": " + std::strerror(error);
  int wait_status = 0;
  while (waitpid(pid, &wait_status, 0) < 0) {
    if (errno != EINTR) return "waitpid failed: " + std::string(std::strerror(errno));
  }
  if (WIFSIGNALED(wait_status)) {
    return exe + " was killed by signal " + std::to_string(WTERMSIG(wait_status)) + " (" +
           strsignal(WTERMSIG(wait_status)) + ")";
  }
  status = WEXITSTATUS(wait_status);
  return std::nullopt;
}

struct Rendered {
  softlight::Image image;
  std::string vendor, renderer;  // from the header comments the programs write
};

// Reads the PAM files the programs write (P7, DEPTH 4, MAXVAL 255, rows top down).
std::optional<Rendered> read_pam(const std::string& path, std::string& error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    error = "cannot open " + path;
    return std::nullopt;
  }
  std::string line;
  int width = 0, height = 0, depth = 0, maxval = 0;
  Rendered rendered;
  if (!std::getline(file, line) || line != "P7") {
    error = path + ": not a PAM file";
    return std::nullopt;
  }
  while (std::getline(file, line) && line != "ENDHDR") {
    if (line.rfind("# vendor: ", 0) == 0) rendered.vendor = line.substr(10);
    if (line.rfind("# renderer: ", 0) == 0) rendered.renderer = line.substr(12);
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "WIDTH") fields >> width;
    else if (key == "HEIGHT") fields >> height;
    else if (key == "DEPTH") fields >> depth;
    else if (key == "MAXVAL") fields >> maxval;
  }
  if (line != "ENDHDR" || depth != 4 || maxval != 255 || width < 1 || height < 1 ||
      width > softlight::kMaxImageSide || height > softlight::kMaxImageSide) {
    error = path + ": unsupported PAM header (want RGBA, 8 bits)";
    return std::nullopt;
  }
  softlight::Image& image = rendered.image;
  image = softlight::Image(width, height, softlight::PixelFormat::kRgba8);
  file.read(reinterpret_cast<char*>(image.data()),
            static_cast<std::streamsize>(image.row_bytes() * height));
  if (file.gcount() != static_cast<std::streamsize>(image.row_bytes() * height)) {
    error = path + ": truncated";
    return std::nullopt;
  }
  return rendered;
}

int channel(const softlight::Image& image, int x, int y, int c) {
  x = std::clamp(x, 0, image.width() - 1);
  y = std::clamp(y, 0, image.height() - 1);
  return image.row(y)[x * 4 + c];
}

// Pixels with a step or a crease of the reference image within one pixel (see the top).
std::vector<bool> edge_mask(const softlight::Image& reference) {
  int w = reference.width(), h = reference.height();
  std::vector<bool> crease(static_cast<std::size_t>(w) * h, false);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 4; ++c) {
        int centre = 2 * channel(reference, x, y, c);
        int dxx = channel(reference, x - 1, y, c) - centre + channel(reference, x + 1, y, c);
        int dyy = channel(reference, x, y - 1, c) - centre + channel(reference, x, y + 1, c);
        if (std::abs(dxx) > kTolerance || std::abs(dyy) > kTolerance) {
          crease[static_cast<std::size_t>(y) * w + x] = true;
          break;
        }
      }
    }
  }
  std::vector<bool> mask(crease.size(), false);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy) {
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          int nx = x + dx, ny = y + dy;
          near = nx >= 0 && ny >= 0 && nx < w && ny < h &&
                 crease[static_cast<std::size_t>(ny) * w + nx];
        }
      }
      mask[static_cast<std::size_t>(y) * w + x] = near;
    }
  }
  return mask;
}

struct Figures {
  long compared = 0, within = 0, edge_pixels = 0, edge_mismatches = 0, non_edge_mismatches = 0;
  int max_difference = 0;
  int worst_x = -1, worst_y = -1, worst_difference = 0;  // the largest non-edge mismatch
  softlight::Image diff;
};

// The diff image: the largest channel difference x8 in grey; mismatches on an edge are
// yellow, mismatches off any edge red.
Figures compare(const softlight::Image& mesa, const softlight::Image& softlight) {
  Figures figures;
  std::vector<bool> mask = edge_mask(mesa);
  figures.diff = softlight::Image(mesa.width(), mesa.height(), softlight::PixelFormat::kRgba8);
  for (int y = 0; y < mesa.height(); ++y) {
    for (int x = 0; x < mesa.width(); ++x) {
      int difference = 0;
      for (int c = 0; c < 4; ++c) {
        difference = std::max(difference, std::abs(mesa.row(y)[x * 4 + c] -
                                                    softlight.row(y)[x * 4 + c]));
      }
      ++figures.compared;
      const bool on_edge = mask[static_cast<std::size_t>(y) * mesa.width() + x];
      figures.edge_pixels += on_edge;
      figures.max_difference = std::max(figures.max_difference, difference);
      std::uint8_t* out = figures.diff.row(y) + x * 4;
      std::uint8_t grey = static_cast<std::uint8_t>(std::min(255, difference * 8));
      out[0] = out[1] = out[2] = grey;
      out[3] = 255;
      if (difference <= kTolerance) {
        ++figures.within;
      } else if (on_edge) {
        ++figures.edge_mismatches;
        out[0] = 255, out[1] = 255, out[2] = 0;
      } else {
        ++figures.non_edge_mismatches;
        out[0] = 255, out[1] = 0, out[2] = 0;
        if (difference > figures.worst_difference) {
          figures.worst_difference = difference;
          figures.worst_x = x;
          figures.worst_y = y;
        }
      }
    }
  }
  return figures;
}

std::string rgba(const softlight::Image& image, int x, int y) {
  const std::uint8_t* p = image.row(y) + x * 4;
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
         std::to_string(p[2]) + ", " + std::to_string(p[3]) + ")";
}

// Renders `exe` into DIR/NAME.SIDE.pam and loads it; on failure prints why.
std::optional<Rendered> render(const Options& options, const std::string& side,
                                       const std::string& exe,
                                       const std::vector<std::string>& env) {
  std::string path = options.out + "/" + options.name + "." + side + ".pam";
  std::filesystem::remove(path);
  int status = -1;
  if (auto error = run(exe, path, env, status)) {
    std::cout << options.name << ": " << side << " program did not finish: " << *error << "\n";
    return std::nullopt;
  }
  if (status != 0) {
    std::cout << options.name << ": " << side << " program exited with status " << status
              << (status == 1 ? " (a GL error: the implementation lacks a feature it uses)"
                              : "")
              << "\n";
    return std::nullopt;
  }
  std::string error;
  auto rendered = read_pam(path, error);
  if (!rendered) {
    std::cout << options.name << ": " << error << "\n";
  } else {
    std::cout << options.name << ": " << side << " rendered with " << rendered->vendor << ", "
              << rendered->renderer << "\n";
  }
  return rendered;
}

}  // namespace

int main(int argc, char** argv) {
  Options options = parse(argc, argv);
  std::filesystem::create_directories(options.out);
  const bool always_png = std::getenv("SOFTLIGHT_MESA_WRITE_PNG") != nullptr;
  const std::string base = options.out + "/" + options.name;

  auto mesa_rendered = render(options, "mesa", options.mesa, options.mesa_env);
  if (!mesa_rendered) {
    std::cout << options.name << ": FAILED: no reference image from Mesa\n";
    return 1;
  }
  const softlight::Image* mesa = &mesa_rendered->image;
  if (mesa_rendered->vendor.find("softlight") != std::string::npos) {
    std::cout << options.name << ": FAILED: the Mesa program ran softlight\n";
    return 1;
  }
  if (options.softlight.empty()) {
    softlight::write_png(*mesa, base + ".mesa.png");
    std::cout << options.name << ": FAILED: this build has no softlight_gl target, so only "
              << "the Mesa image was rendered (" << base << ".mesa.png)\n";
    return 1;
  }
  auto softlight_rendered =
      render(options, "softlight", options.softlight, options.softlight_env);
  if (!softlight_rendered) {
    softlight::write_png(*mesa, base + ".mesa.png");
    std::cout << options.name << ": FAILED: no image from softlight (Mesa's is "
              << base << ".mesa.png)\n";
    return 1;
  }
  const softlight::Image* softlight = &softlight_rendered->image;
  if (softlight_rendered->vendor.find("softlight") == std::string::npos) {
    std::cout << options.name << ": FAILED: the softlight program did not run softlight\n";
    return 1;
  }
  if (softlight->width() != mesa->width() || softlight->height() != mesa->height()) {
    std::cout << options.name << ": FAILED: image sizes differ\n";
    return 1;
  }

  Figures figures = compare(*mesa, *softlight);
  const double fraction = static_cast<double>(figures.within) / figures.compared;
  const bool pass = fraction >= kMinFractionWithin && figures.non_edge_mismatches == 0;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: pixels compared %ld, within %d/255 %.4f%%, max channel difference %d, "
                "edge pixels %ld, mismatches on edges %ld, non-edge mismatches %ld",
                options.name.c_str(), figures.compared, kTolerance, 100.0 * fraction,
                figures.max_difference, figures.edge_pixels, figures.edge_mismatches,
                figures.non_edge_mismatches);
  std::cout << line << "\n";
  if (figures.non_edge_mismatches > 0) {
    std::cout << options.name << ": largest non-edge mismatch " << figures.worst_difference
              << " at (" << figures.worst_x << ", " << figures.worst_y
              << ") from the top left: Mesa " << rgba(*mesa, figures.worst_x, figures.worst_y)
              << ", softlight " << rgba(*softlight, figures.worst_x, figures.worst_y) << "\n";
  }
  if (!pass || always_png) {
    softlight::write_png(*mesa, base + ".mesa.png");
    softlight::write_png(*softlight, base + ".softlight.png");
    softlight::write_png(figures.diff, base + ".diff.png");
    std::cout << options.name << ": wrote " << base << ".{mesa,softlight,diff}.png"
              << " (diff: difference x8; yellow: mismatch on an edge; red: off any edge)\n";
  }
  if (!pass) {
    std::cout << options.name << ": FAILED: "
              << (fraction < kMinFractionWithin ? "fewer than 99.5% of pixels within 2/255"
                                                : "mismatches off primitive edges")
              << "\n";
    return 1;
  }
  std::cout << options.name << ": passed\n";
  return 0;
}
