#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need (once), then configures and
# builds softlight in ./build. Safe to run again: it only installs what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  g++ cmake ninja-build pkg-config
  libpng-dev        # PNG output and texture input
  libjpeg-dev       # JPEG textures (libjpeg-turbo, behind our own structure checks)
  libstb-dev        # BMP textures only (stb_image, behind our own header checks)
  libcli11-dev      # the softlight command's arguments
  nlohmann-json3-dev          # scene files, glTF
  libgtest-dev libgmock-dev libbenchmark-dev  # tests, benchmarks
  libosmesa6-dev libglu1-mesa-dev python3-opengl  # tests only: Mesa is the reference
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_type=${SOFTLIGHT_BUILD_TYPE:-Release}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$build_type" ${SOFTLIGHT_CMAKE_ARGS:-}
cmake --build build --parallel "$(nproc)"
