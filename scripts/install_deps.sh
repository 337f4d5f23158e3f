#!/usr/bin/env bash
# Installs the Debian 12 (bookworm) packages tracepick needs to build, test and run.
# Idempotent: apt is only touched when at least one listed package is missing.
# Runs as root, through sudo when not root, and fails clearly otherwise.
set -euo pipefail

# ---------------------------------------------------------------------------
# Required Debian packages. Add new dependencies HERE (one per line, with a
# short reason), checking the name first with `apt-cache policy NAME`.
# Known bookworm names for planned work:
#   libbullet-dev  libfcl-dev  libccd-dev  liburdfdom-dev  liburdfdom-headers-dev
#   libopencv-dev  libtorch-dev  libnlopt-dev  libnlopt-cxx-dev
# ---------------------------------------------------------------------------
PACKAGES=(
  build-essential      # C++17 compiler, make
  cmake                # build system (>= 3.20)
  ccache               # compiler cache, used automatically by CMakeLists.txt
  pkg-config
  git
  libeigen3-dev        # linear algebra (Eigen3::Eigen)
  liburdfdom-dev       # URDF parser for robot models (systems/motion/kinematics)
  liburdfdom-headers-dev  # urdfdom's model headers
  libnlopt-cxx-dev     # NLopt (nlopt.hpp) for the numeric IK (systems/motion/ik)
  libfcl-dev libccd-dev  # FCL collision checking (systems/motion/collision)
  libompl-dev          # OMPL sampling planners, fallback when a straight joint path collides
  libbullet-dev        # Bullet physics, double precision (bullet-float64.pc) for plants/bullet
  libopencv-dev        # image files (PNG depth/color), image processing, calibration (+ contrib: aruco)
  libtorch-dev         # libtorch (CPU) for the FCN in perception/fcn
  libmodbus-dev        # Modbus TCP gripper driver (plants/hardware)
  libaravis-dev        # GenICam (GigE Vision / USB3 Vision) cameras (plants/hardware)
  libusb-1.0-0-dev libxml2-dev zlib1g-dev  # aravis-0.8.pc's Requires.private (pkg-config fails without)
  aravis-tools         # arv-fake-gv-camera-0.8: the fake GigE camera the camera tests stream from
  libgtest-dev         # GoogleTest
  libgmock-dev         # GoogleMock
  googletest           # GoogleTest sources / CMake package
  libbenchmark-dev     # Google Benchmark
  libyaml-cpp-dev      # YAML configuration files
  nlohmann-json3-dev   # JSON
  libcli11-dev         # command-line parsing for apps/
  graphviz             # dot, to render diagram graphs
  chromium             # headless browser: screenshot test of the simulate report (tests/apps)
)

log() { printf '[install_deps] %s\n' "$*"; }

missing=()
for pkg in "${PACKAGES[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
  if [[ "$status" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  log "all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

if [[ "$(id -u)" -eq 0 ]]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  log "ERROR: missing packages: ${missing[*]}" >&2
  log "ERROR: not root and sudo is not available; install them as root:" >&2
  log "  apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi

log "installing missing packages: ${missing[*]}"
"${SUDO[@]}" apt-get update
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${missing[@]}"
log "done"
