#!/usr/bin/env bash
# The performance comparison in one command: installs what it needs (once), builds
# softlight in Release, runs bench/compare's softlight_compare (softlight against Mesa's
# llvmpipe, and the C++ API), then rewrites the figures in docs/performance.md and the
# plots in docs/perf/. About 5 minutes on a 2-core machine, build included.
#
#   scripts/bench.sh                    # everything; the docs are regenerated
#   scripts/bench.sh --only S1,S3      # any softlight_compare options are passed on;
#                                       # with --only the docs are left as they are
#
# SOFTLIGHT_BENCH_BUILD_DIR (default build-release) is the build directory; it is kept
# apart from ./build so a Debug or instrumented build there is left alone.
set -euo pipefail
cd "$(dirname "$0")/.."

# The build needs what scripts/setup.sh installs; read its list from there so the two
# cannot drift apart. The plots need gnuplot.
mapfile -t packages < <(sed -n '/^packages=(/,/^)/{/^packages=(/d;/^)/d;s/#.*//;p}' scripts/setup.sh |
                        tr -s ' \t' '\n\n' | sed '/^$/d')
packages+=(gnuplot-nox)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bench: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build=${SOFTLIGHT_BENCH_BUILD_DIR:-build-release}
# Tests are not built: the comparison needs only the libraries and itself.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSOFTLIGHT_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target softlight_compare softlight_gl --parallel "$(nproc)"

results="$build/bench/compare/results"
mkdir -p "$results" docs/perf
"$build/bench/compare/softlight_compare" --out "$results" --markdown "$results/table.md" "$@"

# The page shows every scene: a run of some of them only does not replace it.
for arg in "$@"; do
  if [ "$arg" = --only ]; then
    echo "bench: --only given: docs/performance.md and docs/perf/ left as they are (CSV in $results)"
    exit 0
  fi
done

plots=$(mktemp -d)
trap 'rm -rf "$plots"' EXIT
# Should a plot's data be missing, the old plots are kept.
if gnuplot -e "data='$results'; out='$plots'" bench/compare/plots.gp 2>"$plots/gnuplot.log"; then
  mv "$plots"/*.png docs/perf/
else
  echo "bench: plots not updated (gnuplot: $(grep -m1 -v '^$' "$plots/gnuplot.log"))" >&2
fi

# The machine, as lscpu and the system report it.
{
  echo '```'
  lscpu | grep -E '^(Model name|CPU family|Model|CPU\(s\)|Thread\(s\) per core|Core\(s\) per socket|Socket\(s\)|L2 cache|L3 cache|CPU max MHz):' |
    sed 's/  */ /g'
  echo "SIMD: $(grep -m1 -o -w -E 'avx2|avx512f|avx512bw|avx512vl' /proc/cpuinfo | sort -u | tr '\n' ' ' | sed 's/ $//')"
  echo "Memory: $(free -g | awk '/^Mem:/ {print $2}') GiB"
  echo "Kernel: $(uname -r)"
  [ -r /etc/debian_version ] && echo "Debian: $(cat /etc/debian_version)"
  echo "Compiler: $(c++ --version | head -n 1)"
  echo "Mesa: $(dpkg-query -W -f='${Version}' libosmesa6 2>/dev/null || echo '?') (libosmesa6)"
  echo '```'
} >"$results/machine.md"

# Replaces the text between "<!-- bench:NAME:begin -->" and "<!-- bench:NAME:end -->"
# in docs/performance.md with a file's contents.
splice() {
  local name=$1 file=$2 doc=docs/performance.md
  grep -q "<!-- bench:$name:begin -->" "$doc" || { echo "bench: $doc has no bench:$name markers" >&2; exit 1; }
  awk -v name="$name" -v file="$file" '
    $0 == "<!-- bench:" name ":begin -->" { print; while ((getline line < file) > 0) print line; skip = 1; next }
    $0 == "<!-- bench:" name ":end -->" { skip = 0 }
    !skip { print }
  ' "$doc" >"$doc.tmp"
  mv "$doc.tmp" "$doc"
}
splice machine "$results/machine.md"
splice results "$results/table.md"
echo "bench: updated docs/performance.md and docs/perf/*.png (CSV in $results)"
