#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz/, docs/testing.md) over their seed corpora.
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     e.g. scripts/fuzz.sh 600 pddl mesh
# SECONDS_PER_TARGET defaults to 60; TARGET is a name without the fuzz_ prefix (default: all).
# BUILD_DIR picks the clang sanitizer build (default build-sanitize); it is configured and built
# (CC=clang, -DSRP_FUZZ=ON) when it has no fuzzers yet. New corpus entries accumulate in
# BUILD_DIR/fuzz-work/<target>/ between runs; a crash, leak, timeout or sanitizer report stops that
# target, leaves the input in BUILD_DIR/fuzz-artifacts/<target>/ and makes this script exit 1.
# Reproduce one with: BUILD_DIR/bin/fuzz_<target> <artifact>, then keep it in
# tests/fuzz/regressions/<target>/ (ctest replays those; this script mutates them with the seeds).
# FUZZ_SEED fixes libFuzzer's random seed (default: a fresh one each run) and FUZZ_RUNS stops each
# target after that many inputs (SECONDS_PER_TARGET still caps it): with both, a run is the same
# on every machine, which is how scripts/test.sh (CI) runs it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-sanitize}"
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(catalog_json scene_json detections_json bop_json pddl mesh urdf image)
fi

if [ ! -x "$build/bin/fuzz_${targets[0]}" ]; then
  echo "== fuzz: building the clang sanitizer build in $build"
  CC=clang CXX=clang++ BUILD_DIR="$build" BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSRP_FUZZ=ON -DSRP_BUILD_BENCH=OFF
fi
cmake --build "$build" --target fuzz_corpus >/dev/null

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
total_runs=0
start=$SECONDS
for t in "${targets[@]}"; do
  bin="$build/bin/fuzz_$t"
  seeds="$build/fuzz-corpus/$t"
  work="$build/fuzz-work/$t"
  artifacts="$build/fuzz-artifacts/$t"
  log="$build/fuzz-work/$t.log"
  regressions="$root/tests/fuzz/regressions/$t"
  mkdir -p "$work" "$artifacts"
  extra=()
  [ -n "${FUZZ_SEED:-}" ] && extra+=("-seed=$FUZZ_SEED")
  [ -n "${FUZZ_RUNS:-}" ] && extra+=("-runs=$FUZZ_RUNS")
  corpora=("$work" "$seeds")
  [ -d "$regressions" ] && corpora+=("$regressions")
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: 2 GiB is an allocation bug.
  if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      ${extra[@]+"${extra[@]}"} -artifact_prefix="$artifacts/" "${corpora[@]}" >"$log" 2>&1; then
    runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)"
    cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)"
    total_runs=$((total_runs + runs))
    printf 'fuzz_%-16s ok: %8d runs (cap %ss), %s, corpus %d files\n' "$t" "$runs" "$seconds" "${cov:-cov: ?}" \
      "$(ls "$work" | wc -l)"
  else
    echo "fuzz_$t FAILED (log $log, artifacts in $artifacts):"
    tail -60 "$log"
    failed+=("$t")
  fi
done
echo "fuzz: ${#targets[@]} targets, $total_runs runs in $((SECONDS - start)) s"
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: failures in: ${failed[*]}"
  exit 1
fi
