#!/usr/bin/env bash
# Every test: installs what is missing, builds (with the ROS 1 nodes, -DSRP_BUILD_ROS=ON, which
# installs Debian's ROS), runs the whole ctest suite (unit tests, the C ABI test, the header and
# exported-symbol checks, the ROS graph tests), then builds it again with clang under AddressSanitizer
# + UndefinedBehaviorSanitizer, runs it there, runs each libFuzzer target for a fixed seed
# and input count (FUZZ_SEED, FUZZ_RUNS), and runs the concurrency tests under ThreadSanitizer.
# Exits non-zero on any failure. SANITIZE_BUILD_DIR overrides the sanitizer build folder.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
# Each phase header says how long the run has taken so far (where CI's time goes).
phase() { echo "== $* (at $((SECONDS / 60)) min $((SECONDS % 60)) s)"; }

phase "build (Release, with the ROS nodes)"
"$root/scripts/build.sh" -DSRP_BUILD_ROS=ON
phase "ctest (Release)"
(cd "$root/build" && ctest --output-on-failure -j"$jobs" --timeout 900)

# The sanitizer build is clang's (docs/testing.md): the same build gives ASan + UBSan (including
# float-cast-overflow, which GCC's UBSan lacks) for every test and the libFuzzer targets. It leaves
# out the ROS nodes (docs/ros.md, "Tests"): they only call the C ABI, which the C tests exercise
# under the sanitizers, and Debian's roscpp is not instrumented.
sanitize_build="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
phase "build (clang: ASan + UBSan + libFuzzer targets)"
CC=clang CXX=clang++ BUILD_DIR="$sanitize_build" BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSRP_FUZZ=ON -DSRP_BUILD_BENCH=OFF -DSRP_BUILD_ROS=OFF
phase "ctest (ASan + UBSan)"
# detect_leaks: LeakSanitizer is on; Mesa's llvmpipe keeps a few process-lifetime allocations, which
# tests/lsan.supp names.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
(cd "$sanitize_build" && ctest --output-on-failure -j"$jobs" --timeout 1800)
# Each fuzzer over its seeds and regressions for a fixed seed and input count (the same inputs on
# every machine, so CI cannot fail by luck); any crash, hang, leak or sanitizer report fails.
# Open-ended fuzzing with fresh seeds is scripts/fuzz.sh SECONDS.
phase "fuzz (seed ${FUZZ_SEED:-1}, ${FUZZ_RUNS:-4000} inputs per target, at most ${FUZZ_SECONDS:-120} s)"
FUZZ_SEED="${FUZZ_SEED:-1}" FUZZ_RUNS="${FUZZ_RUNS:-4000}" BUILD_DIR="$sanitize_build" \
  "$root/scripts/fuzz.sh" "${FUZZ_SECONDS:-120}"
# The concurrency tests once more under ThreadSanitizer (its own build of the library, build-tsan).
phase "ThreadSanitizer (test_concurrency)"
"$root/scripts/tsan.sh"
phase "all tests passed"
