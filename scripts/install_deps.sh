#!/usr/bin/env bash
# Installs the Debian 12 packages spatula builds and runs with, skipping those
# already present. Run as root (or with sudo available). Idempotent.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev
  libmujoco-dev libqhull-dev          # mujoco's CMake target lists libqhull_r
  coinor-libipopt-dev liblapack-dev libblas-dev libopenblas0-serial
  libnlopt-cxx-dev
  libopencv-dev
  libegl-dev libgl-dev libopengl-dev libglx-dev        # OpenGL::EGL, OpenGL::OpenGL
  libegl-mesa0 libgl1-mesa-dri                         # EGL off-screen on llvmpipe
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  python3-matplotlib
  chromium                            # the test that opens report.html in a headless browser
  libxml2-utils                      # xmllint: the tests check --junit output against the JUnit schema
  slurm-wlm munge                    # the test that runs spatula slurm on a one-node cluster
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "spatula: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "spatula: not root and no sudo; install these packages first: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
