#!/usr/bin/env bash
# Configures and builds Lucent (Release with assertions, Ninja) into ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${LUCENT_CMAKE_ARGS:-}
cmake --build "$BUILD_DIR" --parallel "${JOBS:-$(nproc)}"
