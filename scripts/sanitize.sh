#!/usr/bin/env bash
# Builds core, processors and the unit and stability tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (clang; the build tree scripts/fuzz.sh shares, made by
# scripts/hostile-build.sh) and runs them. Any report (memory error, leak, undefined behaviour)
# aborts the test binary and fails the run.
#
#   scripts/sanitize.sh                         # unit tests, then the stability suite
#   SANITIZE_FILTER='PropertyTest.*:VolumeIO.*' scripts/sanitize.sh   # a gtest filter
#   SANITIZE_SUITES=unit scripts/sanitize.sh    # only the unit tests
# Environment: HOSTILE_BUILD_DIR (build-hostile), JOBS (build parallelism), SANITIZE_FILTER,
# SANITIZE_SUITES ("unit stability"). Leaks inside Mesa/llvmpipe are suppressed by
# tests/lsan.supp (see there); nothing of Lucent's own is.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${HOSTILE_BUILD_DIR:-build-hostile}
SUITES=${SANITIZE_SUITES:-unit stability}

targets=()
for s in $SUITES; do targets+=("lucent_${s}_tests"); done
bash scripts/hostile-build.sh "${targets[@]}"

root=$PWD
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_odr_violation=0${ASAN_EXTRA_OPTIONS:+:$ASAN_EXTRA_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
# The EGL tests run without leak detection (see tests/lsan.supp for why), everything else with.
egl='*/egl:GLBackendTest.*'
status=0
for s in $SUITES; do
  bin="$BUILD_DIR/bin/lucent_${s}_tests"
  start=$(date +%s)
  echo "sanitize: $bin (leak detection on, EGL tests excluded)"
  "$bin" --gtest_filter="${SANITIZE_FILTER:-*}-$egl" --gtest_brief=1 || status=1
  if [ -z "${SANITIZE_FILTER:-}" ] && "$bin" --gtest_list_tests --gtest_filter="$egl" | grep -q '^  '; then
    echo "sanitize: $bin (EGL tests, leak detection off)"
    ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" "$bin" --gtest_filter="$egl" --gtest_brief=1 || status=1
  fi
  echo "sanitize: lucent_${s}_tests took $(( $(date +%s) - start )) s"
done
[ $status = 0 ] && echo "sanitize: no sanitizer report" || echo "sanitize: FAILED"
exit $status
