#!/usr/bin/env bash
# Installs the Debian packages libsrp needs, only those that are missing. Safe to run repeatedly.
# --baselines adds PCL (libpcl-dev) for the opt-in baselines build (-DSRP_BUILD_BASELINES=ON);
# the default build and CI do not need it.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libopencv-dev libopencv-contrib-dev libosmesa6-dev libassimp-dev
  libfcl-dev libccd-dev libompl-dev libsuitesparse-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libmeshoptimizer-dev nlohmann-json3-dev libbullet-dev liburdfdom-dev
  libgtest-dev googletest
  clang libclang-rt-14-dev valgrind libpng-dev
  python3-numpy python3-pytest python3-pip python3-setuptools python3-venv python3-wheel
  cargo
)
if [ "${1:-}" = "--baselines" ]; then PACKAGES+=(libpcl-dev); fi
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
