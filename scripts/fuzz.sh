#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, LUCENT_FUZZ=ON; the build
# tree scripts/sanitize.sh shares, made by scripts/hostile-build.sh) and runs each for
# SECONDS_PER_TARGET seconds (default 60), one after the other.
# The seeds in tests/fuzz/corpus/<target> stay untouched: each target grows a working corpus in
# build-hostile/corpus/<target>; crashes land in build-hostile/artifacts/. Exit status 1 when any
# target finds a crash, a leak, a sanitizer report, a timeout or an out-of-memory, or when an
# input of tests/fuzz/regressions/<target> (each once a finding, since fixed) fails again.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET]
#   FUZZ_TARGETS="fuzz_nrrd fuzz_mhd" scripts/fuzz.sh 600     # a subset
#   FUZZ_RUNS=1000000 scripts/fuzz.sh 3600                    # stop each at 1e6 executions
# Environment: HOSTILE_BUILD_DIR (build-hostile), JOBS (build parallelism), FUZZ_TARGETS,
# FUZZ_RUNS.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
BUILD_DIR=${HOSTILE_BUILD_DIR:-build-hostile}

bash scripts/hostile-build.sh lucent_fuzz_targets

targets=${FUZZ_TARGETS:-$(cd tests/fuzz && ls fuzz_*.cpp | sed 's/\.cpp$//')}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
mkdir -p "$BUILD_DIR/artifacts" "$BUILD_DIR/logs"
failed=0
summary=()
for t in $targets; do
  dict=tests/fuzz/dict/${t#fuzz_}.dict
  maxlen=4096
  [ "$t" = fuzz_networkxml ] && maxlen=16384
  work="$BUILD_DIR/corpus/$t"
  mkdir -p "$work"
  log="$BUILD_DIR/logs/$t.log"
  args=(-max_total_time="$SECONDS_PER_TARGET" -max_len=$maxlen -timeout=10 -rss_limit_mb=2048
        -print_final_stats=1 -artifact_prefix="$BUILD_DIR/artifacts/$t-")
  [ -f "$dict" ] && args+=(-dict="$dict")
  [ -n "${FUZZ_RUNS:-}" ] && args+=(-runs="$FUZZ_RUNS")
  # Inputs that once failed (tests/fuzz/regressions/<target>) run first, once each.
  regressions=(tests/fuzz/regressions/$t/*)
  if [ -e "${regressions[0]}" ] && ! "$BUILD_DIR/fuzz/$t" "${regressions[@]}" >"$log.regressions" 2>&1; then
    tail -n 40 "$log.regressions"
    summary+=("$(printf '%-24s %-7s a regression input fails again (%s)' "$t" FAILED "$log.regressions")")
    failed=1
    continue
  fi
  echo "fuzz: $t for ${SECONDS_PER_TARGET}s (log: $log)"
  start=$(date +%s)
  if "$BUILD_DIR/fuzz/$t" "${args[@]}" "$work" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    status=ok
  else
    status=FAILED
    failed=1
    tail -n 40 "$log"
  fi
  secs=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  summary+=("$(printf '%-24s %-7s %12s executions %6ss  corpus %s' "$t" "$status" "${execs:-?}" "$secs" \
    "$(ls "$work" | wc -l)")")
done
echo "fuzz summary:"
printf '  %s\n' "${summary[@]}"
exit $failed
