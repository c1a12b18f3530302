#!/usr/bin/env bash
# Idempotent dependency installer for Lucent on Debian 12 (run as root).
# Installs only the packages that are missing; does nothing when all are present.
#   --fuzz  also clang and its libFuzzer/sanitizer runtimes (scripts/fuzz.sh, CI)
#   --vtk   also VTK's Python bindings for scripts/vtk_compare.py (not needed to build or test)
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libglm-dev libglew-dev libosmesa6-dev libegl-dev libgl-dev libopengl-dev libegl-mesa0
  libtinyxml2-dev libopenimageio-dev libnifti2-dev zlib1g-dev
  libgtest-dev libgmock-dev
  qt6-base-dev libqt6opengl6-dev
  xvfb xauth
  mricron-data
)
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES=(clang libclang-rt-dev)
fi
if [ "${1:-}" = "--vtk" ]; then
  PACKAGES=(python3-vtk9 xvfb xauth)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" != "0" ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
