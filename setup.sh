#!/usr/bin/env bash
# Installs every Debian package vgpu's build, tests and CI need, then builds
# build/vgpu (and build-asan/ with VGPU_SANITIZE=1, build-fuzz/ with VGPU_FUZZ=1: the libFuzzer
# targets, built with clang; VGPU_WERROR=1 makes warnings errors, as tests/run.sh does for CI
# and development). Run as root on Debian 12.
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  build-essential cmake pkg-config
  glslang-dev glslang-tools spirv-tools spirv-headers
  libglm-dev libgtest-dev libgmock-dev libbenchmark-dev libpng-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libedit-dev nlohmann-json3-dev
  piglit
  libsnappy-dev apitrace xvfb xauth mesa-utils xscreensaver-gl
  clang libclang-rt-14-dev
  libosmesa6 libosmesa6-dev libglu1-mesa-dev python3-opengl libmujoco-dev
)
# The VS Code extension's tests and packaging (editors/vscode) run on Node.js and npm; a machine
# that has them from elsewhere keeps its own.
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
werror=-DVGPU_WERROR=$([ "${VGPU_WERROR:-0}" = 1 ] && echo ON || echo OFF)
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo "$werror" >/dev/null
cmake --build build -j"$jobs"
if [ "${VGPU_SANITIZE:-0}" = 1 ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DVGPU_SANITIZE=ON -DVGPU_BENCH=OFF "$werror" >/dev/null
  cmake --build build-asan -j"$jobs"
fi
if [ "${VGPU_FUZZ:-0}" = 1 ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVGPU_FUZZ=ON >/dev/null
  cmake --build build-fuzz -j"$jobs"
fi
