#include "core/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "softlight/error.hpp"

namespace softlight {

namespace {

constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();

std::uint64_t mem_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kib * 1024;
  }
  return kUnknown;
}

std::uint64_t address_space_left() {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return kUnknown;
  // The first field of /proc/self/statm is the mapped size in pages.
  std::ifstream in("/proc/self/statm");
  std::uint64_t pages = 0;
  in >> pages;
  const std::uint64_t mapped = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  const std::uint64_t cap = limit.rlim_cur;
  return cap > mapped ? cap - mapped : 0;
}

std::uint64_t environment_limit() {
  const char* text = std::getenv("SOFTLIGHT_MEMORY_LIMIT");
  if (text == nullptr || *text == '\0') return kUnknown;
  const std::string s(text);
  std::size_t digits = 0;
  while (digits < s.size() && std::isdigit(static_cast<unsigned char>(s[digits]))) ++digits;
  const std::string suffix = s.substr(digits);
  int shift = -1;
  if (suffix.empty()) shift = 0;
  else if (suffix == "K" || suffix == "k") shift = 10;
  else if (suffix == "M" || suffix == "m") shift = 20;
  else if (suffix == "G" || suffix == "g") shift = 30;
  if (digits == 0 || digits > 12 || shift < 0)
    throw LimitError("SOFTLIGHT_MEMORY_LIMIT='" + s + "' is not a size such as 536870912, 512M or 2G");
  return std::stoull(s.substr(0, digits)) << shift;
}

std::string gib(std::uint64_t bytes) {
  char buffer[32];
  const double g = static_cast<double>(bytes) / double(1u << 30);
  if (g >= 0.1)
    std::snprintf(buffer, sizeof buffer, "%.1f GiB", g);
  else
    std::snprintf(buffer, sizeof buffer, "%.1f MiB", static_cast<double>(bytes) / double(1u << 20));
  return buffer;
}

}  // namespace

std::uint64_t available_memory_bytes() {
  return std::min({mem_available(), address_space_left(), environment_limit()});
}

std::uint64_t render_memory_bytes(int width, int height, int bytes_per_pixel, std::uint64_t triangles,
                                  std::uint64_t vertices) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(std::max(width, 0)) * static_cast<std::uint64_t>(std::max(height, 0));
  return pixels * (static_cast<std::uint64_t>(std::max(bytes_per_pixel, 0)) + 4) + triangles * 200 + vertices * 120;
}

void check_memory_available(std::uint64_t needed, const std::string& what) {
  const std::uint64_t available = available_memory_bytes();
  if (needed > available)
    throw LimitError(what + " needs about " + gib(needed) + " but only " + gib(available) + " is available");
}

}  // namespace softlight
