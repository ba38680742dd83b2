#!/usr/bin/env bash
# ThreadSanitizer over the concurrency test (docs/testing.md), the last stage of scripts/test.sh.
# Builds only what test_concurrency needs (the library and the test), with clang and
# -DSRP_TSAN=ON, in build-tsan (BUILD_DIR overrides), then runs it. Exits non-zero on a race.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-tsan}"
BUILD_DIR="$build" BUILD_TYPE=RelWithDebInfo BUILD_TARGET=test_concurrency CC=clang CXX=clang++ \
  "$root/scripts/build.sh" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSRP_TSAN=ON -DSRP_BUILD_BENCH=OFF

# Mesa's llvmpipe (OSMesa) runs its own, uninstrumented threads; races inside it are not ours.
# libgcc_s: llvmpipe JIT-compiles shaders during an OSMesa render and LLVM registers their unwind
# tables with libgcc's __register_frame_info_bases, which locks its frame mutex through TSan's
# interceptor but releases it where TSan does not see it: TSan then reports a "double lock" of that
# mutex and a lock-order inversion with the catalog's OSMesa mutex (both first seen on the second
# OSMesa render). Ignoring the lock calls made from libgcc_s removes exactly those two reports.
supp="$build/tsan.supp"
cat >"$supp" <<'SUPP'
called_from_lib:libgallium
called_from_lib:libOSMesa
called_from_lib:libLLVM
called_from_lib:libgcc_s.so.1
SUPP
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp"
cd "$build"
# clang 14's TSan cannot map its shadow memory under the high ASLR entropy of recent kernels
# ("unexpected memory mapping"); running without address randomisation avoids that.
run=("$build/bin/test_concurrency")
if command -v setarch >/dev/null 2>&1 && setarch "$(uname -m)" -R true 2>/dev/null; then
  run=(setarch "$(uname -m)" -R "${run[@]}")
fi
log="$build/test_concurrency.log"
if "${run[@]}" >"$log" 2>&1; then
  tail -3 "$log"
  echo "== tsan: test_concurrency passed under ThreadSanitizer"
elif grep -q "ThreadSanitizer: unexpected memory mapping" "$log"; then
  # The platform, not the code: TSan cannot place its shadow memory (and setarch -R is refused).
  cat "$log"
  echo "== tsan: SKIPPED: ThreadSanitizer cannot start on this kernel (address randomisation; see above)"
else
  cat "$log"
  echo "== tsan: test_concurrency FAILED under ThreadSanitizer"
  exit 1
fi
