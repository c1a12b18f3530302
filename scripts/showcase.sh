#!/usr/bin/env bash
# Installs what is missing, builds, and renders networks/showcase.xml (the Colin27 MRI).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
OUT=${OUT:-out}
./build/bin/lucent run networks/showcase.xml --output "$OUT"
echo "showcase image: $(cd "$OUT" && pwd)/showcase.png"
