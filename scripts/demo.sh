#!/usr/bin/env bash
# The main job: build libsrp and run the end-to-end tray-setting demonstration — five goal
# arrangements of the built-in tableware, each from two cluttered starts: the goal and the start
# are rendered from the simulated robot's head camera and estimated with DIGEST, the task and motion
# are planned, executed closed loop on the simulated Fetch-like robot, and the final scene is
# estimated and checked against the goal's relations. Writes a picture strip per task (goal | start
# | end) and report.json to ${1:-out/tray-demo}, and prints the success count.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
out="${1:-$root/out/tray-demo}"
"$root/build/bin/srp" tray-demo --out "$out"
