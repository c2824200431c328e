#!/usr/bin/env bash
# Sets everything up, then renders the built-in demo scene to demo.png (or to $1).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
out=${1:-demo.png}
./build/tools/softlight demo -o "$out"
echo "wrote $out"
