#!/usr/bin/env bash
# tabula setup: installs every Debian package the project needs, then configures and builds.
#
#   scripts/setup.sh            install packages (if root and missing) and build into build/
#   scripts/setup.sh --no-build install packages only
#
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), TABULA_SANITIZE=ON for an
# AddressSanitizer + UBSan build.
set -euo pipefail
cd "$(dirname "$0")/.."

# One list, grouped by what needs it. Later stages (PCL, MuJoCo) add their packages here.
PACKAGES=(
  # toolchain
  g++ cmake ninja-build make pkg-config
  # tests, benchmarks, fuzzing (libFuzzer comes with clang's runtime)
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  # tests: xmllint checks the SVGs (a test skips that check without it)
  libxml2-utils
  # benchmarks: process start-up and whole runs of tabula solve (README, "Benchmarks")
  hyperfine
  # file formats and command line
  nlohmann-json3-dev libcli11-dev
  # geometry: linear algebra, collision and distance queries
  libeigen3-dev libfcl-dev
  # kinematics: URDF parsing and KDL chains, FK, Jacobians, IK
  liburdfdom-dev liborocos-kdl-dev
  # perception: PCD/PLY, RANSAC, clustering, supervoxels + LCCP (its hard dependencies include
  # Boost's headers, FLANN and VTK; src/tabula/perception/CMakeLists.txt says why we do not use
  # PCL's CMake config)
  libpcl-dev
  # physics (clear --sim mujoco, --settle): MuJoCo 2.2; its CMake target names
  # /usr/include/libqhull_r as an include directory, which only libqhull-dev provides (not a
  # dependency of libmujoco-dev)
  libmujoco-dev libqhull-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: missing packages (run as root to install): ${missing[*]}" >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--no-build" ] && exit 0

BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
  -DTABULA_SANITIZE="${TABULA_SANITIZE:-OFF}" >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
