#!/usr/bin/env bash
# Configures and builds the one hostile-input build tree that scripts/sanitize.sh and
# scripts/fuzz.sh share: clang, ASan + UBSan, libFuzzer coverage instrumentation
# (-DLUCENT_SANITIZE=ON -DLUCENT_FUZZ=ON), optimized, line tables only, no editor. The
# libraries compile once for both the sanitizer suite and the fuzz targets.
#   scripts/hostile-build.sh TARGET...     # e.g. lucent_unit_tests lucent_fuzz_targets
# Environment: HOSTILE_BUILD_DIR (build-hostile), JOBS (build parallelism).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${HOSTILE_BUILD_DIR:-build-hostile}
JOBS=${JOBS:-$(nproc)}

bash scripts/install-deps.sh
bash scripts/install-deps.sh --fuzz
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DLUCENT_SANITIZE=ON -DLUCENT_FUZZ=ON -DLUCENT_BUILD_EDITOR=OFF >/dev/null
cmake --build "$BUILD_DIR" --parallel "$JOBS" --target "$@"
