#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (ctest).
# With --hostile, or when CI=true, it then also runs the hostile-input checks: the unit and
# stability tests under ASan + UBSan (scripts/sanitize.sh) and a short run of every fuzz target
# (scripts/fuzz.sh; FUZZ_SECONDS per target, default 8), both in the one clang tree
# build-hostile that scripts/hostile-build.sh makes.
#   bash scripts/test.sh [--hostile | --no-hostile]
set -euo pipefail
cd "$(dirname "$0")/.."
hostile=0
[ "${CI:-}" = "true" ] && hostile=1
for arg in "$@"; do
  case "$arg" in
    --hostile) hostile=1 ;;
    --no-hostile) hostile=0 ;;
    *) echo "usage: scripts/test.sh [--hostile | --no-hostile]" >&2; exit 2 ;;
  esac
done

start=$(date +%s)
bash scripts/install-deps.sh
bash scripts/build.sh
(cd "${BUILD_DIR:-build}" && ctest --output-on-failure --parallel "${JOBS:-$(nproc)}" --timeout 900)
echo "test: build and ctest took $(( $(date +%s) - start )) s"

if [ "$hostile" = 1 ]; then
  t=$(date +%s)
  bash scripts/sanitize.sh
  echo "test: sanitizer build and tests took $(( $(date +%s) - t )) s"
  t=$(date +%s)
  bash scripts/fuzz.sh "${FUZZ_SECONDS:-8}"
  echo "test: fuzz build and runs took $(( $(date +%s) - t )) s"
fi
echo "test: all passed in $(( $(date +%s) - start )) s"
