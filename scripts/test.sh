#!/usr/bin/env bash
# Every test: installs what is missing, builds, runs the whole ctest suite (unit tests, the C ABI
# test, the header and exported-symbol checks), then builds and runs it again under AddressSanitizer
# + UndefinedBehaviorSanitizer. Exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"

echo "== build (Release)"
"$root/scripts/build.sh"
echo "== ctest (Release)"
(cd "$root/build" && ctest --output-on-failure -j"$jobs" --timeout 900)

echo "== build (ASan + UBSan)"
BUILD_DIR="$root/build-sanitize" BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" -DSRP_SANITIZE=ON -DSRP_BUILD_BENCH=OFF
echo "== ctest (ASan + UBSan)"
# detect_leaks: LeakSanitizer is on; Mesa's llvmpipe keeps a few process-lifetime allocations, which
# tests/lsan.supp names.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
(cd "$root/build-sanitize" && ctest --output-on-failure -j"$jobs" --timeout 1800)
echo "== all tests passed"
