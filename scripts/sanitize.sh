#!/usr/bin/env bash
# Builds softlight with clang's sanitizers and runs the tests under them:
#
#   build-asan  AddressSanitizer + UndefinedBehaviorSanitizer (and LeakSanitizer):
#               the whole ctest suite (labels unit, golden, gl, mesa, fuzz)
#   build-tsan  ThreadSanitizer: the tests that run several threads (label threads,
#               and the thread-pool, determinism and concurrent-context tests)
#
# Zero reports is the bar: the first report stops the process (halt_on_error, no
# recovery) with exit status 86, and every report is also written to
# <build>/sanitizer-reports/, which must be empty at the end, so a report inside a
# child process whose status a test does not look at still fails the run.
#
#   scripts/sanitize.sh            both
#   scripts/sanitize.sh asan|tsan  one of them
#
# docs/robustness.md lists what is excluded and why.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

which=${1:-all}
case "$which" in all|asan|tsan) ;; *) echo "usage: scripts/sanitize.sh [asan|tsan]" >&2; exit 2 ;; esac

# The build's own packages (scripts/setup.sh installs them and builds ./build, which is
# up to date when the test suite has just run), then the sanitizer toolchain, installed
# the same way.
./scripts/setup.sh >/dev/null
packages=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "sanitize: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=${SOFTLIGHT_JOBS:-$(nproc)}
suppressions="$root/tests/robustness/sanitizers"

configure() {  # build-dir sanitizers
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSOFTLIGHT_SANITIZE="$2" -DSOFTLIGHT_BUILD_BENCH=OFF >/dev/null
}

# Fails when the build's report folder holds anything, printing the reports.
check_reports() {  # build-dir
  local dir="$1/sanitizer-reports"
  if [ -n "$(ls -A "$dir" 2>/dev/null)" ]; then
    echo "sanitize: reports in $dir:" >&2
    for f in "$dir"/*; do echo "---- $f" >&2; head -60 "$f" >&2; done
    return 1
  fi
}

status=0

if [ "$which" = all ] || [ "$which" = asan ]; then
  build=build-asan
  configure "$build" address,undefined
  cmake --build "$build" --parallel "$jobs"
  rm -rf "$build/sanitizer-reports" && mkdir -p "$build/sanitizer-reports"
  common="halt_on_error=1:exitcode=86:log_path=$root/$build/sanitizer-reports/report"
  export ASAN_OPTIONS="$common:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="$common:print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$suppressions/lsan.supp:print_suppressions=0"
  # packaging.install builds consumers without the sanitizer runtime against the
  # instrumented library; mesa.pyopengl_osmesa loads the instrumented libOSMesa.so.8
  # into an uninstrumented python. Neither can run under ASan; both run in the
  # ordinary suite.
  ctest --test-dir "$build" --output-on-failure --parallel "$jobs" \
    -E '^(packaging\.install|mesa\.pyopengl_osmesa)$' || status=1
  check_reports "$build" || status=1
  unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
fi

if [ "$which" = all ] || [ "$which" = tsan ]; then
  build=build-tsan
  configure "$build" thread
  # Only the binaries holding threaded tests.
  cmake --build "$build" --parallel "$jobs" --target core_test raster_test golden_test gl_test \
    robustness_threads_test softlight_cli
  rm -rf "$build/sanitizer-reports" && mkdir -p "$build/sanitizer-reports"
  export TSAN_OPTIONS="halt_on_error=1:exitcode=86:second_deadlock_stack=1:log_path=$root/$build/sanitizer-reports/report:suppressions=$suppressions/tsan.supp"
  ctest --test-dir "$build" --output-on-failure --parallel "$jobs" -L threads || status=1
  ctest --test-dir "$build" --output-on-failure --parallel "$jobs" \
    -R 'ThreadPool|SameImageForAnyThreadCount|ContextsOnTwoThreads|Determinism\.' || status=1
  check_reports "$build" || status=1
  unset TSAN_OPTIONS
fi

if [ $status -ne 0 ]; then
  echo "sanitize: FAILED" >&2
  exit 1
fi
echo "sanitize: no sanitizer reports"
