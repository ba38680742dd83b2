#!/usr/bin/env bash
# The main job: build libsrp and run the demo. Until perception and planning land, the demo writes the
# built-in tableware catalog, renders the bundled tray scene and writes depth/label/overlay PNGs to
# ${1:-out/demo}.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
out="${1:-$root/out/demo}"
"$root/build/bin/srp" demo --out "$out"
echo "demo: wrote $out/depth.png $out/labels.png $out/overlay.png"
