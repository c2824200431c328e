// softlight_compare: renders the scenes of the performance issue through softlight's GL
// library and Mesa's llvmpipe (OSMesa) in one process, alternating frame by frame, and
// through softlight's C++ API; prints frame times, their ratio, image agreement and
// peak memory as markdown, and writes CSV for the plots.
//
//   softlight_compare [--softlight PATH] [--mesa PATH] [--frames N] [--warmup N]
//                     [--only ID,ID...] [--out DIR] [--markdown FILE] [--dump DIR]
//                     [--no-rss]
//
// Thread counts: softlight's GL library uses one thread per core (it has no setting),
// so Mesa gets LP_NUM_THREADS = the core count, set before Mesa is loaded, and the C++
// API runs at the core count and at 1 thread.
//
// Peak RSS cannot be told apart per library inside one process, so each scene is also
// run in child processes (this program, re-executed) that load one implementation only.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <functional>
#include <limits>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "api_scene.hpp"
#include "gl_api.hpp"
#include "gl_scene.hpp"
#include "scenes.hpp"
#include "softlight/png.hpp"

#ifndef COMPARE_DEFAULT_SOFTLIGHT_GL
#define COMPARE_DEFAULT_SOFTLIGHT_GL "libsoftlight-gl.so"
#endif

namespace compare {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------
// The scenes (issue "Performance", S1-S8).

struct Case {
  std::string id;     // row name
  std::string group;  // S1..S8
  std::string content_text;
  Content content;
  bool per_pixel;
  int lights;
  int width, height;
  bool gl;                       // rendered by both GL libraries
  std::vector<int> api_threads;  // C++ API runs; 0 = one thread per core
  std::string goal;              // as the issue states it
  double goal_ms = 0;            // softlight median at most this
  double goal_ratio = 0;         // llvmpipe / softlight at least this
  std::string same_as;           // a case with identical content whose figures it shows
  int shadow_lights = 0;         // effects (C++ API only): lights casting shadows
  int shadow_resolution = 2048;
  bool ssao = false;
};

std::vector<Case> all_cases() {
  const std::string fill = "4 overlapping spheres filling the screen";
  const std::string grid = "400 spheres (20 x 20)";
  std::vector<Case> c;
  c.push_back({"S1", "S1", fill + ", per-pixel", Content::kFill, true, 8, 1920, 1080, true, {0, 1}, "<= 10 ms", 10, 0, ""});
  c.push_back({"S2", "S2", fill + ", per-vertex", Content::kFill, false, 8, 1920, 1080, true, {}, ">= 5x", 0, 5, ""});
  c.push_back({"S3", "S3", grid + ", per-vertex", Content::kGrid, false, 8, 1920, 1080, true, {0, 1}, ">= 10x", 0, 10, ""});
  c.push_back({"S4", "S4", grid + ", per-pixel", Content::kGrid, true, 8, 1920, 1080, true, {}, ">= 10x", 0, 10, ""});
  c.push_back({"S5", "S5", "4 full-screen layers, back to front, per-pixel", Content::kLayers, true, 8, 1920, 1080, true, {}, ">= 5x", 0, 5, ""});
  c.push_back({"S6", "S6", "1 M triangles of ~2 px (wavy sheet), per-pixel", Content::kSmall, true, 8, 1920, 1080, true, {}, ">= 10x", 0, 10, ""});
  for (int n : {0, 1, 4, 8})
    c.push_back({"S7-" + std::to_string(n), "S7", "S1 with " + std::to_string(n) + (n == 1 ? " light" : " lights"), Content::kFill, true, n, 1920,
                 1080, true, {0}, "per-light cost", 0, 0, n == 8 ? "S1" : ""});
  c.push_back({"S7-32", "S7", "S1 with 32 lights (C++ API only: GL has 8)", Content::kFill, true, 32, 1920, 1080, false, {0},
               "per-light cost", 0, 0, ""});
  c.push_back({"S8-720p", "S8", "S1 at 1280 x 720", Content::kFill, true, 8, 1280, 720, true, {}, "grows with pixels", 0, 0, ""});
  c.push_back({"S8-1080p", "S8", "S1 at 1920 x 1080", Content::kFill, true, 8, 1920, 1080, true, {}, "grows with pixels", 0, 0, "S1"});
  c.push_back({"S8-2160p", "S8", "S1 at 3840 x 2160", Content::kFill, true, 8, 3840, 2160, true, {}, "grows with pixels", 0, 0, ""});
  // Effects beyond fixed-function GL: the C++ API only, their cost against S4 (C++ API).
  c.push_back({"S9-0", "S9", grid + ", per-pixel, no shadows (S4 through the C++ API)", Content::kGrid, true, 8, 1920,
               1080, false, {0}, "cost reported", 0, 0, ""});
  c.push_back({"S9-1", "S9", grid + ", per-pixel, the sun's shadow (one 2048^2 map)", Content::kGrid, true, 8, 1920,
               1080, false, {0}, "cost reported", 0, 0, "", 1, 2048});
  c.push_back({"S9-8", "S9", grid + ", per-pixel, shadows from all 8 lights (1024^2; cubes for point lights)",
               Content::kGrid, true, 8, 1920, 1080, false, {0}, "cost reported", 0, 0, "", 8, 1024});
  c.push_back({"S10", "S10", grid + ", per-pixel, SSAO (16 samples, blur)", Content::kGrid, true, 8, 1920, 1080, false,
               {0}, "cost reported", 0, 0, "", 0, 2048, true});
  return c;
}

// ---------------------------------------------------------------------------------
// Measurements.

struct Memory {
  double peak_mib = kNaN;    // VmHWM of a child that renders only this implementation
  double growth_mib = kNaN;  // peak minus the RSS before the context (or render) existed
};

struct PathResult {
  std::string impl;  // softlight, llvmpipe
  std::string path;  // gl, api
  int threads = 0;
  std::vector<double> ms;
  double agreement = kNaN;  // with llvmpipe's last image (or softlight GL's without it)
  int max_diff = -1;
  Memory memory;

  double median() const {
    if (ms.empty()) return kNaN;
    std::vector<double> s = ms;
    std::sort(s.begin(), s.end());
    const std::size_t n = s.size();
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
  }
  double min() const { return ms.empty() ? kNaN : *std::min_element(ms.begin(), ms.end()); }
};

struct CaseResult {
  const Case* c = nullptr;
  std::size_t triangles = 0;
  std::size_t pixels = 0;
  double coverage = kNaN;    // fraction of pixels not background, in softlight's image
  double budget_mib = kNaN;  // framebuffers + twice the drawn geometry
  std::optional<PathResult> softlight, mesa;
  std::vector<PathResult> api;
};

struct Agreement {
  double within = 0;
  int max_diff = 0;
};

// Fraction of pixels whose four channels all differ by at most 2 (of 255).
Agreement agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Agreement r;
  if (a.size() != b.size() || a.empty()) return {kNaN, -1};
  std::size_t good = 0;
  for (std::size_t i = 0; i < a.size(); i += 4) {
    int worst = 0;
    for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(int(a[i + k]) - int(b[i + k])));
    good += worst <= 2;
    r.max_diff = std::max(r.max_diff, worst);
  }
  r.within = static_cast<double>(good) / static_cast<double>(a.size() / 4);
  return r;
}

double coverage(const std::vector<std::uint8_t>& rgba, const softlight::Vec4& background) {
  const int bg[] = {int(std::lround(background.x * 255)), int(std::lround(background.y * 255)),
                    int(std::lround(background.z * 255))};
  std::size_t covered = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    covered += std::abs(rgba[i] - bg[0]) > 1 || std::abs(rgba[i + 1] - bg[1]) > 1 || std::abs(rgba[i + 2] - bg[2]) > 1;
  return rgba.empty() ? kNaN : static_cast<double>(covered) / static_cast<double>(rgba.size() / 4);
}

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

double timed(const std::function<void()>& fn) {
  const double t0 = now_ms();
  fn();
  return now_ms() - t0;
}

// kiB from a "Name:   123 kB" line of /proc/self/status.
long status_kib(const char* name) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(name);
  while (std::getline(in, line))
    if (line.compare(0, n, name) == 0 && line.size() > n && line[n] == ':') return std::atol(line.c_str() + n + 1);
  return -1;
}

// Resets VmHWM to the current RSS (Linux >= 4.0), so the peak that follows is that of
// what runs next. Returns false where the kernel refuses.
bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

void write_image(const std::vector<std::uint8_t>& bottom_up, int w, int h, const std::string& path) {
  softlight::Image image(w, h, softlight::PixelFormat::kRgba8);
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) std::memcpy(image.row(y), bottom_up.data() + row * static_cast<std::size_t>(h - 1 - y), row);
  softlight::write_png(image, path);
}

// The largest channel difference times 8, in grey.
void write_diff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int w, int h,
                const std::string& path) {
  std::vector<std::uint8_t> d(a.size());
  for (std::size_t i = 0; i < a.size(); i += 4) {
    int worst = 0;
    for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(int(a[i + k]) - int(b[i + k])));
    const auto v = static_cast<std::uint8_t>(std::min(255, worst * 8));
    d[i] = d[i + 1] = d[i + 2] = v;
    d[i + 3] = 255;
  }
  write_image(d, w, h, path);
}

// ---------------------------------------------------------------------------------
// Options.

struct Options {
  std::string softlight_path = COMPARE_DEFAULT_SOFTLIGHT_GL;
  std::string mesa_path = "libOSMesa.so.8";  // by soname, from the system directories
  int frames = 11;
  int warmup = 3;
  std::vector<std::string> only;
  std::string out_dir;
  std::string markdown_path;
  std::string dump_dir;
  bool rss = true;
  std::string child_impl, child_case;  // --rss-child IMPL CASE
  int threads = 1;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "softlight_compare: " << why
            << "\nusage: softlight_compare [--softlight PATH] [--mesa PATH] [--frames N] [--warmup N]"
               " [--only ID,...] [--out DIR] [--markdown FILE] [--dump DIR] [--no-rss]\n";
  std::exit(2);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    auto number = [&](int lo) {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end || n < lo || n > 1000) usage(a + ": bad number " + v);
      return static_cast<int>(n);
    };
    if (a == "--softlight") o.softlight_path = value();
    else if (a == "--mesa") o.mesa_path = value();
    else if (a == "--frames") o.frames = number(1);
    else if (a == "--warmup") o.warmup = number(0);
    else if (a == "--only") o.only = split(value(), ',');
    else if (a == "--out") o.out_dir = value();
    else if (a == "--markdown") o.markdown_path = value();
    else if (a == "--dump") o.dump_dir = value();
    else if (a == "--no-rss") o.rss = false;
    else if (a == "--rss-child") {
      o.child_impl = value();
      o.child_case = value();
    } else usage("unknown argument " + a);
  }
  return o;
}

bool selected(const Options& o, const Case& c) {
  if (o.only.empty()) return true;
  return std::find(o.only.begin(), o.only.end(), c.id) != o.only.end() ||
         std::find(o.only.begin(), o.only.end(), c.group) != o.only.end();
}

BenchScene scene_of(const Case& c) {
  BenchScene s = make_scene(c.content, c.per_pixel, c.lights, c.width, c.height);
  s.shadow_lights = c.shadow_lights;
  s.shadow_resolution = c.shadow_resolution;
  s.ssao = c.ssao;
  return s;
}

// ---------------------------------------------------------------------------------
// Child runs for peak memory.

// Renders `c` through one implementation and prints "rss BASE_KIB PEAK_KIB".
int rss_child(const Options& o, const Case& c) {
  const BenchScene scene = scene_of(c);
  constexpr int kFrames = 3;
  if (o.child_impl == "api") {
    ApiScene api(scene, 0);
    const long base = status_kib("VmRSS");
    reset_peak_rss();
    for (int i = 0; i < kFrames; ++i) api.frame();
    std::printf("rss %ld %ld\n", base, status_kib("VmHWM"));
    return 0;
  }
  const bool mesa = o.child_impl == "llvmpipe";
  const GlApi gl = load_gl(mesa ? o.mesa_path : o.softlight_path, mesa);
  const long base = status_kib("VmRSS");
  reset_peak_rss();
  GlScene s(gl, scene, mesa ? PixelLighting::kGlsl : PixelLighting::kPhongWin);
  for (int i = 0; i < kFrames; ++i) s.frame();
  s.check("frames");
  std::printf("rss %ld %ld\n", base, status_kib("VmHWM"));
  return 0;
}

Memory measure_memory(const Options& o, const std::string& impl, const Case& c) {
  std::vector<std::string> args = {"softlight_compare", "--softlight", o.softlight_path, "--mesa", o.mesa_path,
                                   "--rss-child", impl, c.id};
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  close(fds[1]);
  std::string output;
  char buffer[256];
  ssize_t n;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) output.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  long base = 0, peak = 0;
  const std::size_t at = output.find("rss ");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || at == std::string::npos ||
      std::sscanf(output.c_str() + at, "rss %ld %ld", &base, &peak) != 2) {
    std::cerr << "softlight_compare: memory run of " << c.id << " on " << impl << " failed\n";
    return {};
  }
  return {peak / 1024.0, (peak - base) / 1024.0};
}

// ---------------------------------------------------------------------------------
// The timed runs.

struct Libraries {
  GlApi softlight, mesa;
  std::string softlight_renderer, mesa_renderer;
  std::string load_before, load_after;  // 1-minute load average around the timed runs
};

CaseResult run_case(const Options& o, Libraries& libs, const Case& c) {
  CaseResult r;
  r.c = &c;
  const BenchScene scene = scene_of(c);
  r.triangles = scene.triangles();
  r.pixels = static_cast<std::size_t>(c.width) * c.height;
  r.budget_mib = (static_cast<double>(r.pixels) * 12 + 2.0 * static_cast<double>(scene.geometry_bytes())) / (1 << 20);
  std::cerr << "softlight_compare: " << c.id << " (" << r.triangles << " triangles, " << c.width << "x" << c.height
            << ", " << c.lights << " lights)\n";

  std::unique_ptr<GlScene> sl, me;
  if (c.gl) {
    sl = std::make_unique<GlScene>(libs.softlight, scene, PixelLighting::kPhongWin);
    me = std::make_unique<GlScene>(libs.mesa, scene, PixelLighting::kGlsl);
    if (libs.softlight_renderer.empty()) libs.softlight_renderer = sl->renderer();
    if (libs.mesa_renderer.empty()) libs.mesa_renderer = me->renderer();
    r.softlight = PathResult{"softlight", "gl", o.threads, {}, kNaN, -1, {}};
    r.mesa = PathResult{"llvmpipe", "gl", o.threads, {}, kNaN, -1, {}};
  }
  std::vector<std::unique_ptr<ApiScene>> apis;
  for (int t : c.api_threads) {
    apis.push_back(std::make_unique<ApiScene>(scene, t));
    r.api.push_back(PathResult{"softlight", "api", t == 0 ? o.threads : t, {}, kNaN, -1, {}});
  }

  // Alternating: one frame of each path per round, so drift in the machine's speed
  // (clock, other load) affects every path alike.
  for (int round = 0; round < o.warmup + o.frames; ++round) {
    const bool keep = round >= o.warmup;
    if (sl) {
      const double a = timed([&] { sl->frame(); });
      const double b = timed([&] { me->frame(); });
      if (keep) r.softlight->ms.push_back(a), r.mesa->ms.push_back(b);
    }
    for (std::size_t k = 0; k < apis.size(); ++k) {
      const double t = timed([&] { apis[k]->frame(); });
      if (keep) r.api[k].ms.push_back(t);
    }
  }

  const std::vector<std::uint8_t>* reference = nullptr;
  if (sl) {
    sl->check("frames");
    me->check("frames");
    const Agreement a = agreement(sl->pixels(), me->pixels());
    r.softlight->agreement = a.within;
    r.softlight->max_diff = a.max_diff;
    r.coverage = coverage(sl->pixels(), scene.background);
    reference = &me->pixels();
  }
  for (std::size_t k = 0; k < apis.size(); ++k) {
    const std::vector<std::uint8_t> img = apis[k]->pixels_bottom_up();
    if (reference) {
      const Agreement a = agreement(img, *reference);
      r.api[k].agreement = a.within;
      r.api[k].max_diff = a.max_diff;
    }
    if (!sl && k == 0) r.coverage = coverage(img, scene.background);
  }
  if (!o.dump_dir.empty()) {
    const std::string base = o.dump_dir + "/" + c.id;
    if (sl) {
      write_image(sl->pixels(), c.width, c.height, base + ".softlight.png");
      write_image(me->pixels(), c.width, c.height, base + ".llvmpipe.png");
      write_diff(sl->pixels(), me->pixels(), c.width, c.height, base + ".diff.png");
    }
    for (std::size_t k = 0; k < apis.size(); ++k)
      write_image(apis[k]->pixels_bottom_up(), c.width, c.height,
                  base + ".api-" + std::to_string(r.api[k].threads) + "t.png");
  }
  return r;
}

// ---------------------------------------------------------------------------------
// Output.

std::string fmt(const char* format, double v) {
  if (std::isnan(v)) return "—";
  char s[64];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

std::string count_text(std::size_t n) {
  if (n >= 1000000) return fmt("%.2f M", n / 1e6);
  if (n >= 10000) return fmt("%.1f k", n / 1e3);
  return std::to_string(n);
}

// Three decimals, so that a handful of differing pixels does not print as 100 %.
std::string percent(double fraction) { return fmt("%.3f %%", fraction * 100); }

// The 1-minute load average: other work on the machine slows both libraries alike
// (they alternate), but the figures are only as steady as the machine was.
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one.empty() ? "?" : one;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown CPU";
}

std::string flags_text() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("flags", 0) == 0) {
      const bool avx2 = line.find(" avx2") != std::string::npos;
      const bool avx512 = line.find(" avx512f") != std::string::npos;
      return avx512 ? "AVX-512" : avx2 ? "AVX2" : "no AVX2";
    }
  return "?";
}

const CaseResult* find(const std::vector<CaseResult>& results, const std::string& id) {
  for (const CaseResult& r : results)
    if (r.c->id == id) return &r;
  return nullptr;
}

// The figures a row shows: its own, or those of the case it is the same as.
const CaseResult* figures(const std::vector<CaseResult>& results, const CaseResult& r) {
  if (r.c->same_as.empty()) return &r;
  const CaseResult* other = find(results, r.c->same_as);
  return other ? other : &r;
}

// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2) return kNaN;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(y.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : kNaN;
}

std::string markdown(const Options& o, const Libraries& libs, const std::vector<CaseResult>& results) {
  std::ostringstream md;
  char date[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&t));
  md << "Measured " << date << " on " << cpu_model() << " (" << o.threads << " cores, " << flags_text()
     << "); softlight: " << libs.softlight_renderer << "; Mesa: " << libs.mesa_renderer << ", LP_NUM_THREADS="
     << o.threads << ". Load average " << libs.load_before << " before the timed runs, " << libs.load_after
     << " after. Median of " << o.frames << " frames after " << o.warmup
     << " warm-up frames, the two libraries alternating frame by frame. A frame is glClear, glCallList, glFinish "
        "and glReadPixels of the 8-bit RGBA image. Agreement: pixels of the last frames within 2/255 in every "
        "channel.\n\n";

  md << "| scene | content | triangles | pixels | lights | softlight ms | llvmpipe ms | llvmpipe / softlight "
        "| goal | met | agreement | max diff | peak RSS MiB softlight / llvmpipe |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---:|\n";
  for (const CaseResult& row : results) {
    if (!row.c->gl) continue;
    const CaseResult& r = *figures(results, row);
    if (!r.softlight) continue;
    const double sl = r.softlight->median(), me = r.mesa->median(), ratio = me / sl;
    std::string met = "—";
    if (row.c->goal_ms > 0) met = sl <= row.c->goal_ms ? "yes" : "no";
    if (row.c->goal_ratio > 0) met = ratio >= row.c->goal_ratio ? "yes" : "no";
    std::string id = row.c->id;
    if (!row.c->same_as.empty()) id += " (= " + row.c->same_as + ")";
    md << "| " << id << " | " << row.c->content_text << " | " << count_text(r.triangles) << " | "
       << count_text(r.pixels) << " | " << row.c->lights << " | " << fmt("%.1f", sl) << " | " << fmt("%.1f", me)
       << " | " << fmt("%.2fx", ratio) << " | " << row.c->goal << " | " << met << " | "
       << percent(r.softlight->agreement) << " | " << r.softlight->max_diff << " | "
       << fmt("%.0f", r.softlight->memory.peak_mib) << " / " << fmt("%.0f", r.mesa->memory.peak_mib) << " |\n";
  }

  const bool any_api = std::any_of(results.begin(), results.end(), [](const CaseResult& r) { return !r.c->api_threads.empty(); });
  if (any_api) {
    md << "\nThrough the C++ API (`softlight::render` with a `Scene`, no GL layer; each call also allocates its "
          "image, depth buffer and thread pool):\n\n";
    md << "| scene | threads | C++ API ms | softlight GL ms | GL layer (GL - API) | llvmpipe / C++ API | agreement "
          "with llvmpipe |\n";
    md << "|---|---:|---:|---:|---:|---:|---:|\n";
  }
  for (const CaseResult& row : results) {
    const CaseResult& r = *figures(results, row);
    for (const PathResult& a : r.api) {
      // A row that shows another case's figures lists only the runs its own case asks for.
      const bool wanted = std::any_of(row.c->api_threads.begin(), row.c->api_threads.end(),
                                      [&](int t) { return (t == 0 ? o.threads : t) == a.threads; });
      if (!wanted) continue;
      std::string id = row.c->id;
      if (!row.c->same_as.empty()) id += " (= " + row.c->same_as + ")";
      const bool same_threads = a.threads == o.threads;
      const double gl = r.softlight && same_threads ? r.softlight->median() : kNaN;
      const double me = r.mesa && same_threads ? r.mesa->median() : kNaN;
      md << "| " << id << " | " << a.threads << " | " << fmt("%.1f", a.median()) << " | " << fmt("%.1f", gl) << " | "
         << fmt("%+.1f ms", gl - a.median()) << " | " << fmt("%.2fx", me / a.median()) << " | "
         << (std::isnan(a.agreement) ? std::string("—") : percent(a.agreement)) << " |\n";
    }
  }

  std::vector<double> lx, ls, lm, ax, aa;
  for (const CaseResult& row : results) {
    if (row.c->group != "S7") continue;
    const CaseResult& r = *figures(results, row);
    if (r.softlight) lx.push_back(row.c->lights), ls.push_back(r.softlight->median()), lm.push_back(r.mesa->median());
    for (const PathResult& a : r.api)
      if (a.threads == o.threads) ax.push_back(row.c->lights), aa.push_back(a.median());
  }
  if (!lx.empty() || !ax.empty())
    md << "\nPer-light cost (S7, least-squares slope of the median frame time over the light count): softlight GL "
       << fmt("%.2f", slope(lx, ls)) << " ms per light, llvmpipe " << fmt("%.2f", slope(lx, lm))
       << " ms per light (0, 1, 4, 8 lights); softlight C++ API " << fmt("%.2f", slope(ax, aa))
       << " ms per light (0, 1, 4, 8, 32 lights). softlight's GL library has 8 lights (GL_MAX_LIGHTS), so 32 "
          "lights are measured through the C++ API only, against nothing.\n";

  std::vector<double> px, ps, pm;
  for (const char* id : {"S8-720p", "S8-1080p", "S8-2160p"}) {
    const CaseResult* row = find(results, id);
    if (!row) continue;
    const CaseResult& r = *figures(results, *row);
    if (r.softlight) px.push_back(r.pixels / 1e6), ps.push_back(r.softlight->median()), pm.push_back(r.mesa->median());
  }
  if (px.size() >= 2)
    md << "\nPer-pixel cost (S8, slope of the median frame time over the pixel count): softlight "
       << fmt("%.1f", slope(px, ps)) << " ms per million pixels, llvmpipe " << fmt("%.1f", slope(px, pm))
       << " ms per million pixels.\n";

  if (o.rss) {
    md << "\nPeak memory: VmHWM of a child process that renders the scene (3 frames) through one implementation "
          "only; growth is the peak minus the RSS just before the context was created (the library loaded, the "
          "scene's meshes built); budget is the framebuffers (colour, depth and read-back copy, 12 B per pixel) "
          "plus twice the drawn geometry (24 B per vertex, 12 B per triangle).\n\n";
    md << "| scene | softlight peak MiB | softlight growth MiB | budget MiB | within budget | llvmpipe peak MiB | "
          "llvmpipe growth MiB |\n";
    md << "|---|---:|---:|---:|---|---:|---:|\n";
    for (const CaseResult& r : results) {
      if (!r.c->same_as.empty()) continue;
      const Memory sl = r.softlight ? r.softlight->memory : (r.api.empty() ? Memory{} : r.api[0].memory);
      const Memory me = r.mesa ? r.mesa->memory : Memory{};
      std::string id = r.c->id;
      if (!r.softlight) id += " (C++ API)";
      md << "| " << id << " | " << fmt("%.0f", sl.peak_mib) << " | " << fmt("%.0f", sl.growth_mib) << " | "
         << fmt("%.0f", r.budget_mib) << " | "
         << (std::isnan(sl.growth_mib) ? "—" : sl.growth_mib <= r.budget_mib ? "yes" : "no") << " | "
         << fmt("%.0f", me.peak_mib) << " | " << fmt("%.0f", me.growth_mib) << " |\n";
    }
  }
  return md.str();
}

std::string csv_number(double v, const char* format = "%.3f") {
  if (std::isnan(v)) return "NaN";
  char s[64];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

void write_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

void write_csv(const Options& o, const std::vector<CaseResult>& results) {
  std::ostringstream all;
  all << "id,group,path,impl,threads,width,height,pixels,triangles,lights,per_pixel,median_ms,min_ms,frames,"
         "agreement,max_diff,coverage,peak_rss_mib,rss_growth_mib,budget_mib\n";
  auto row = [&](const CaseResult& r, const PathResult& p) {
    all << r.c->id << ',' << r.c->group << ',' << p.path << ',' << p.impl << ',' << p.threads << ',' << r.c->width
        << ',' << r.c->height << ',' << r.pixels << ',' << r.triangles << ',' << r.c->lights << ','
        << (r.c->per_pixel ? 1 : 0) << ',' << csv_number(p.median()) << ',' << csv_number(p.min()) << ','
        << p.ms.size() << ',' << csv_number(p.agreement, "%.6f") << ',' << p.max_diff << ','
        << csv_number(r.coverage, "%.4f") << ',' << csv_number(p.memory.peak_mib, "%.1f") << ','
        << csv_number(p.memory.growth_mib, "%.1f") << ',' << csv_number(r.budget_mib, "%.1f") << '\n';
  };
  for (const CaseResult& r : results) {
    if (!r.c->same_as.empty()) continue;
    if (r.softlight) row(r, *r.softlight), row(r, *r.mesa);
    for (const PathResult& a : r.api) row(r, a);
  }
  write_file(o.out_dir + "/results.csv", all.str());

  // The plots' tables: whitespace-separated, NaN where a path has no figure.
  auto gl_median = [&](const std::string& id, bool mesa) {
    const CaseResult* r = find(results, id);
    if (!r) return kNaN;
    r = figures(results, *r);
    const std::optional<PathResult>& p = mesa ? r->mesa : r->softlight;
    return p ? p->median() : kNaN;
  };
  auto api_median = [&](const std::string& id) {
    const CaseResult* r = find(results, id);
    if (!r) return kNaN;
    r = figures(results, *r);
    for (const PathResult& a : r->api)
      if (a.threads == o.threads) return a.median();
    return kNaN;
  };
  std::ostringstream tri;
  tri << "# scene triangles per_pixel softlight_ms llvmpipe_ms\n";
  for (const char* id : {"S5", "S1", "S6", "S4", "S2", "S3"}) {
    const CaseResult* r = find(results, id);
    if (!r || !r->softlight) continue;
    tri << id << ' ' << r->triangles << ' ' << (r->c->per_pixel ? 1 : 0) << ' ' << csv_number(gl_median(id, false))
        << ' ' << csv_number(gl_median(id, true)) << '\n';
  }
  write_file(o.out_dir + "/triangles.dat", tri.str());

  std::ostringstream pix;
  pix << "# scene pixels softlight_ms llvmpipe_ms\n";
  for (const char* id : {"S8-720p", "S8-1080p", "S8-2160p"}) {
    const CaseResult* r = find(results, id);
    if (!r) continue;
    pix << id << ' ' << r->pixels << ' ' << csv_number(gl_median(id, false)) << ' '
        << csv_number(gl_median(id, true)) << '\n';
  }
  write_file(o.out_dir + "/pixels.dat", pix.str());

  std::ostringstream lights;
  lights << "# lights softlight_gl_ms llvmpipe_ms softlight_api_ms\n";
  for (const char* id : {"S7-0", "S7-1", "S7-4", "S7-8", "S7-32"}) {
    const CaseResult* r = find(results, id);
    if (!r) continue;
    lights << r->c->lights << ' ' << csv_number(gl_median(id, false)) << ' ' << csv_number(gl_median(id, true))
           << ' ' << csv_number(api_median(id)) << '\n';
  }
  write_file(o.out_dir + "/lights.dat", lights.str());
}

int run(int argc, char** argv) {
  Options o = parse(argc, argv);
  o.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // llvmpipe reads these when its screen is created; Mesa is loaded after this point.
  // The software rasterizer is forced so a machine's GPU driver is never what is measured.
  setenv("LP_NUM_THREADS", std::to_string(o.threads).c_str(), 1);
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);

  const std::vector<Case> cases = all_cases();
  if (!o.child_impl.empty()) {
    for (const Case& c : cases)
      if (c.id == o.child_case) return rss_child(o, c);
    usage("unknown case " + o.child_case);
  }
  for (const std::string& id : o.only) {
    const bool known = std::any_of(cases.begin(), cases.end(), [&](const Case& c) { return c.id == id || c.group == id; });
    if (!known) usage("unknown scene " + id);
  }

  Libraries libs;
  libs.softlight = load_gl(o.softlight_path, false);
  libs.mesa = load_gl(o.mesa_path, true);

  libs.load_before = load_average();
  std::vector<CaseResult> results;
  std::deque<Case> standalone;  // stable addresses: results point at their cases
  for (const Case& c : cases) {
    if (!selected(o, c)) continue;
    if (c.same_as.empty()) {
      const double t0 = now_ms();
      results.push_back(run_case(o, libs, c));
      std::cerr << "softlight_compare: " << c.id << " took " << fmt("%.1f", (now_ms() - t0) / 1000) << " s\n";
    } else {
      // A row shown with the figures of an identical case, which is measured once.
      CaseResult r;
      r.c = &c;
      results.push_back(r);
    }
  }
  for (CaseResult& r : results) {
    if (r.c->same_as.empty()) continue;
    if (const CaseResult* f = find(results, r.c->same_as)) {
      r.triangles = f->triangles;
      r.pixels = f->pixels;
      continue;
    }
    // The identical case was not selected: measure this one itself.
    standalone.push_back(*r.c);
    standalone.back().same_as.clear();
    r = run_case(o, libs, standalone.back());
  }

  libs.load_after = load_average();

  if (o.rss) {
    for (CaseResult& r : results) {
      if (!r.c->same_as.empty()) continue;
      std::cerr << "softlight_compare: memory of " << r.c->id << "\n";
      if (r.softlight) {
        r.softlight->memory = measure_memory(o, "softlight", *r.c);
        r.mesa->memory = measure_memory(o, "llvmpipe", *r.c);
      } else if (!r.api.empty()) {
        r.api[0].memory = measure_memory(o, "api", *r.c);
      }
    }
  }

  const std::string md = markdown(o, libs, results);
  std::cout << md;
  if (!o.markdown_path.empty()) write_file(o.markdown_path, md);
  if (!o.out_dir.empty()) write_csv(o, results);
  return 0;
}

}  // namespace
}  // namespace compare

int main(int argc, char** argv) {
  try {
    return compare::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "softlight_compare: " << e.what() << "\n";
    return 1;
  }
}
