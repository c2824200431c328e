// Runs a program as a child process with bounded time and memory, capturing its
// output, exit status, wall time and peak memory: how the robustness tests run the
// softlight command on hostile input.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

extern char** environ;

namespace softlight::test {

// ASan and TSan reserve terabytes of address space for their shadow memory, so an
// address-space limit cannot be set on their processes; memory is then bounded by the
// peak RSS check, ASan's hard_rss_limit_mb and SOFTLIGHT_MEMORY_LIMIT (set by run_child).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// Sanitized code runs several times slower; time bounds scale with it.
constexpr double kTimeScale = kSanitized ? 6.0 : 1.0;

struct ChildLimits {
  std::uint64_t address_space_bytes = std::uint64_t{4} << 30;  // prlimit --as=4G
  double timeout_seconds = 10.0 * kTimeScale;                  // then SIGKILL
};

struct ChildResult {
  bool exited = false;   // exited normally (else killed by a signal)
  int status = -1;       // exit status when exited
  int signal = 0;        // the signal when killed
  bool timed_out = false;
  double seconds = 0;
  std::uint64_t max_rss_bytes = 0;
  std::string output;  // standard output and standard error together
};

// Runs argv[0] with argv, the environment plus `extra_env` ("NAME=value"), and
// `limits`. `on_started`, if given, is called with the child's pid once it runs.
template <typename OnStarted = std::nullptr_t>
ChildResult run_child(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env = {},
                      const ChildLimits& limits = {}, OnStarted on_started = nullptr) {
  ChildResult r;
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return r;

  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
  // The caller's settings come last, so they win over these.
  std::vector<std::string> all_extra;
  if (kSanitized && limits.address_space_bytes > 0) {
    const std::string mb = std::to_string(limits.address_space_bytes >> 20);
    all_extra.push_back("ASAN_OPTIONS=hard_rss_limit_mb=" + mb);
    all_extra.push_back("TSAN_OPTIONS=hard_rss_limit_mb=" + mb);
    // What softlight itself would have learnt from the address-space limit.
    all_extra.push_back("SOFTLIGHT_MEMORY_LIMIT=" + mb + "M");
  }
  all_extra.insert(all_extra.end(), extra_env.begin(), extra_env.end());
  for (const std::string& e : all_extra) {
    const std::string name = e.substr(0, e.find('=') + 1);
    bool replaced = false;
    for (std::string& s : env_strings)
      if (s.rfind(name, 0) == 0) {
        // Sanitizer option lists are extended, not replaced, so the run's own settings
        // (report folder, exit code) still apply.
        if (name.find("_OPTIONS=") != std::string::npos) {
          s.push_back(':');
          s.append(e, name.size(), std::string::npos);
        } else
          s = e;
        replaced = true;
      }
    if (!replaced) env_strings.push_back(e);
  }
  std::vector<char*> envp, args;
  for (std::string& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (std::string& s : argv_copy) args.push_back(s.data());
  args.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    if (!kSanitized && limits.address_space_bytes > 0) {
      rlimit as{limits.address_space_bytes, limits.address_space_bytes};
      setrlimit(RLIMIT_AS, &as);
    }
    // Signals blocked or ignored by the test runner must not be inherited.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) signal(sig, SIG_DFL);
    execve(args[0], args.data(), envp.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  if constexpr (!std::is_same_v<OnStarted, std::nullptr_t>) on_started(pid);

  const auto deadline = start + std::chrono::duration<double>(limits.timeout_seconds);
  char buffer[4096];
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      r.timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    const int wait_ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count()) + 1;
    pollfd p{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    if (r.output.size() < (1u << 20)) r.output.append(buffer, static_cast<std::size_t>(n));
  }
  close(pipe_fds[0]);
  int raw = 0;
  rusage usage{};
  while (wait4(pid, &raw, 0, &usage) < 0 && errno == EINTR) {
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.max_rss_bytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
  r.exited = WIFEXITED(raw);
  if (r.exited) r.status = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) r.signal = WTERMSIG(raw);
  return r;
}

}  // namespace softlight::test
