#!/usr/bin/env bash
# Configures and builds libsrp into build/ (library at build/lib/libsrp.so, tool at build/bin/srp).
# Extra arguments go to cmake's configure step. BUILD_DIR overrides the folder, BUILD_TYPE the
# configuration (Release), BUILD_TARGET builds one target instead of all.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
# -DSRP_BUILD_ROS=ON among the arguments installs Debian's ROS 1 too.
deps=()
for a in "$@"; do if [ "$a" = "-DSRP_BUILD_ROS=ON" ]; then deps+=(--ros); fi; done
"$root/scripts/install-deps.sh" "${deps[@]}"
launcher=()
# A local convenience: when ccache is installed, builds in different folders share compiled objects.
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$root"
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "${launcher[@]}" "$@" > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)" ${BUILD_TARGET:+--target "$BUILD_TARGET"}
