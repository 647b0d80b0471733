#!/usr/bin/env bash
# Installs the Debian packages the project needs, when they are missing. Idempotent: it runs
# `apt-get update` only when something must be installed.
set -euo pipefail

packages=(
  # toolchain; clang and its runtime for the libFuzzer targets
  g++ cmake ninja-build pkg-config clang libclang-rt-14-dev git
  # the lint (scripts/lint.sh)
  clang-format clang-tidy
  # libraries of the kinematic core and the command line
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the robot model (URDF) and the physics plants (Bullet, float64 build; MuJoCo 2.2)
  liburdfdom-dev libtinyxml-dev libbullet-dev libmujoco-dev
  # off-screen frames (OSMesa; zlib for their PNGs; FreeType and fontconfig with DejaVu Sans
  # for their text; stb for the tests' PNG decoding), their videos (ffmpeg, which also gives
  # the tests ffprobe) and plots (gnuplot with pngcairo)
  libosmesa6-dev libgl-dev zlib1g-dev libfreetype-dev libfontconfig-dev fonts-dejavu-core
  libstb-dev ffmpeg gnuplot-nox
  # the Python module (pybind11), its tests and the notebook (docs/python.md)
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  jupyter-nbconvert python3-nbconvert python3-ipykernel
  # a sweep on a Dask cluster (the Python tests start a local one)
  python3-distributed
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ $status == installed ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

sudo=()
if ((EUID != 0)); then
  command -v sudo >/dev/null || { echo "setup.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
echo "setup.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
