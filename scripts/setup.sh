#!/usr/bin/env bash
# Installs every Debian package rastray builds, tests and benchmarks with.
# Safe to run again: apt-get skips what is already there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache
  libglm-dev libstb-dev libtinyobjloader-dev nlohmann-json3-dev libcli11-dev libtinyexr-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgmp-dev libmpfr-dev libboost-dev
  libglfw3-dev libimgui-dev libepoxy-dev xvfb xauth
  fonts-dejavu-core fonts-dejavu-extra
  libosmesa6-dev
  libembree-dev libtbb-dev
  gnuplot-nox
  chromium
  python3-numpy
  python3-mpmath
  assimp-testmodels
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
