#!/usr/bin/env bash
# Installs the Debian packages libsrp needs, only those that are missing. Safe to run repeatedly.
# --baselines adds PCL (libpcl-dev) for the opt-in baselines build (-DSRP_BUILD_BASELINES=ON);
# the default build does not need it. --ros adds Debian's ROS 1 (roscpp 1.15, actionlib, tf2,
# message_filters, the message definitions and generators, rosmaster, rospy and rosbag for the
# tests) for the ROS nodes (-DSRP_BUILD_ROS=ON, bindings/ros, docs/ros.md); CI builds them.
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
ROS_PACKAGES=(
  libroscpp-dev libactionlib-dev libtf2-ros-dev libmessage-filters-dev
  libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev
  libtrajectory-msgs-dev libactionlib-msgs-dev
  ros-std-msgs ros-actionlib-msgs ros-trajectory-msgs ros-geometry-msgs ros-sensor-msgs
  ros-message-generation python3-genmsg python3-gencpp python3-genpy
  python3-rosmaster python3-rospy python3-rosbag python3-sensor-msgs python3-geometry-msgs python3-roslaunch python3-rosservice python3-pil
)
for flag in "$@"; do
  case "$flag" in
    --baselines) PACKAGES+=(libpcl-dev) ;;
    --ros) PACKAGES+=("${ROS_PACKAGES[@]}") ;;
    *) echo "install-deps: unknown option $flag (--baselines, --ros)" >&2; exit 2 ;;
  esac
done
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
