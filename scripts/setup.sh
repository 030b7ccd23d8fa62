#!/usr/bin/env bash
# Shared set-up for run.sh and test.sh: installs missing Debian packages
# (non-interactively, with sudo when not root), configures and builds into build/.
set -euo pipefail

top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$top"

# Debian 12 packages the build and the tests need.
packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libsundials-dev libsuitesparse-dev libeigen3-dev nlohmann-json3-dev
  libsimdjson-dev robin-map-dev openmpi-bin libopenmpi-dev libhdf5-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev libmujoco-dev
  libtinyxml2-dev liborocos-kdl-dev
  clang libclang-rt-14-dev clang-format clang-tidy
  libvtk9-dev xvfb xauth
  qtbase5-dev libqt5svg5-dev libqcustomplot-dev
)

# Install only what is missing.
missing=()
for p in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ "$(id -u)" -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q < /dev/null
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" < /dev/null
fi

# Configure (Release: the numerics tests run optimised) and build into build/.
build_type="${ERGON_BUILD_TYPE:-Release}"
cmake_args=(-S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$build_type")
if command -v ccache >/dev/null 2>&1; then
  cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake "${cmake_args[@]}" ${ERGON_CMAKE_ARGS:-} > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
rm -f build-configure.log
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --build build -j "$jobs"
