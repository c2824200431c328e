#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, with AddressSanitizer and
# UndefinedBehaviorSanitizer) in build-fuzz and runs them.
#
#   scripts/fuzz.sh --ci          replay every seed and regression input, then fuzz each
#                                 target for 60 s (what .ci/run does)
#   scripts/fuzz.sh --long N      fuzz each target for N seconds
#   scripts/fuzz.sh --replay      only replay the seeds and regression inputs
#   options: --jobs J (targets run at once, default 2), --only T1,T2 (some targets)
#
# Each target runs with a 1 MiB input cap, 2 GiB RSS and single-allocation caps, its
# dictionary and a working corpus in build-fuzz/corpus/<target> that starts from the
# seeds and grows across runs. A crash, leak, timeout or out-of-memory is a finding;
# its input is left in build-fuzz/artifacts/<target>/. Once it is fixed, copy it to
# tests/data/regress/<target>/ so every build replays it (docs/robustness.md). A seed
# or regression input that fails always fails the run; a new finding of the 60-s
# exploration in --ci mode is reported as a warning, and fails --long runs.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

mode=""
seconds=60
jobs=2
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --ci) mode=ci; seconds=60 ;;
    --long) mode=long; seconds=${2:?--long needs a number of seconds}; shift ;;
    --replay) mode=replay ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift ;;
    --only) only=${2:?--only needs target names}; shift ;;
    *) echo "fuzz.sh: unknown argument '$1' (see the header of scripts/fuzz.sh)" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$mode" ] || { echo "usage: scripts/fuzz.sh --ci | --long SECONDS | --replay [--jobs J] [--only T,...]" >&2; exit 2; }

# The toolchain, installed the way scripts/setup.sh installs the build's packages.
packages=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fuzz: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build=${SOFTLIGHT_FUZZ_BUILD_DIR:-build-fuzz}
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSOFTLIGHT_SANITIZE=address,undefined -DSOFTLIGHT_FUZZ=ON -DSOFTLIGHT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target fuzz_targets --parallel "${SOFTLIGHT_JOBS:-2}"

targets=()
for exe in "$build"/tests/fuzz/fuzz_*; do
  [ -x "$exe" ] || continue
  t=${exe##*/fuzz_}
  if [ -n "$only" ] && [[ ",$only," != *",$t,"* ]]; then continue; fi
  targets+=("$t")
done
[ ${#targets[@]} -gt 0 ] || { echo "fuzz: no targets built" >&2; exit 1; }

# Leaks count as findings; reports go to stderr, which is kept per target.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
common=(-max_len=1048576 -rss_limit_mb=2048 -malloc_limit_mb=2048)
logs="$build/fuzz-logs"
mkdir -p "$logs"

replay() {
  local t=$1 inputs=()
  for d in "tests/fuzz/$t/seeds" "tests/data/regress/$t"; do
    [ -d "$d" ] && while IFS= read -r -d '' f; do inputs+=("$f"); done < <(find "$d" -type f -print0 | sort -z)
  done
  [ ${#inputs[@]} -gt 0 ] || return 0
  # Files given by name run once each; libFuzzer stops at the first failure.
  "$build/tests/fuzz/fuzz_$t" "${common[@]}" -timeout=60 "${inputs[@]}" >"$logs/$t.replay.log" 2>&1 || {
    echo "fuzz: $t: a seed or regression input fails:" >&2
    tail -40 "$logs/$t.replay.log" >&2
    return 1
  }
  echo "fuzz: $t: replayed ${#inputs[@]} inputs"
}

fuzz_one() {
  local t=$1 corpus="$build/corpus/$t" artifacts="$build/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  cp -n "tests/fuzz/$t/seeds/"* "$corpus/" 2>/dev/null || true
  local dict=()
  [ -f "tests/fuzz/$t/$t.dict" ] && dict=(-dict="tests/fuzz/$t/$t.dict")
  local start=$SECONDS status=0
  # Long runs fork a child per batch and keep going after a finding, so one known
  # crash does not end the run; every finding is still left in $artifacts and fails it.
  local keep_going=()
  [ "$mode" = long ] && keep_going=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
  local before
  before=$(ls "$artifacts" | wc -l)
  "$build/tests/fuzz/fuzz_$t" "${common[@]}" "${dict[@]}" "${keep_going[@]}" -timeout=60 \
    -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" \
    >"$logs/$t.fuzz.log" 2>&1 || status=$?
  [ "$(ls "$artifacts" | wc -l)" -gt "$before" ] && [ $status -eq 0 ] && status=1
  local stats
  stats=$(grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "$logs/$t.fuzz.log" | tr '\n' ' ' || true)
  # Fork mode reports progress as "#N: cov: ... time: Ts"; the last such line counts.
  [ -n "$stats" ] || stats=$(grep -E "^#[0-9]+: cov" "$logs/$t.fuzz.log" | tail -1 || true)
  if [ $status -ne 0 ]; then
    echo "fuzz: $t: FAILED after $((SECONDS - start)) s (exit $status); input in $artifacts" >&2
    grep -E "ERROR|SUMMARY|runtime error|fuzz: |Test unit written" "$logs/$t.fuzz.log" | head -20 >&2 || true
    return 1
  fi
  echo "fuzz: $t: ${seconds} s, $stats corpus $(ls "$corpus" | wc -l)"
}

replay_failed=0
for t in "${targets[@]}"; do replay "$t" || replay_failed=1; done
[ "$mode" = replay ] && exit $replay_failed
failed=0

# At most $jobs targets at once (the machine has two cores).
pids=()
names=()
for t in "${targets[@]}"; do
  fuzz_one "$t" &
  pids+=($!)
  names+=("$t")
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
if [ $replay_failed -ne 0 ]; then
  echo "fuzz: FAILED: a seed or regression input fails (see above; logs in $build/fuzz-logs)" >&2
  exit 1
fi
if [ $failed -ne 0 ]; then
  # In CI a crash that the 60 s of exploration happens upon is reported loudly, with
  # its input kept, but does not fail the run: replaying the seeds and every
  # regression input (above) is what must pass. A found input becomes a regression
  # file, is fixed, and from then on fails CI if it comes back.
  if [ "$mode" = ci ]; then
    echo "fuzz: WARNING: new finding(s) during exploration; inputs kept in build-fuzz/artifacts (logs in $build/fuzz-logs)" >&2
    exit 0
  fi
  echo "fuzz: FAILED (logs in $build/fuzz-logs)" >&2
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets passed"
