#!/usr/bin/env bash
# Set up everything the project needs on Debian 12, then configure and build it.
# Installs only what is missing, so it is quick when everything is already there.
#   tools/setup.sh                packages + build against Debian's LAMMPS 2021 (into
#                                 ./build, or $BUILD_DIR)
#   tools/setup.sh --lammps-2025  also LAMMPS 20250204, built once into a cache outside
#                                 the clone (tools/build-lammps.sh), and this project
#                                 against it (into ./build-2025, or $BUILD_DIR_2025)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BUILD_DIR_2025=${BUILD_DIR_2025:-build-2025}
WITH_2025=0
for a in "$@"; do
  case "$a" in
    --lammps-2025) WITH_2025=1 ;;
    *) echo "setup: unknown argument '$a' (--lammps-2025 or none)" >&2; exit 2 ;;
  esac
done
stage_start=$(date +%s)
stage() { local now; now=$(date +%s); echo "setup: $1 ($(( now - stage_start )) s)"; stage_start=$now; }

PACKAGES=(
  g++ make cmake pkg-config xz-utils
  lammps liblammps-dev openmpi-bin libopenmpi-dev
  libeigen3-dev libgtest-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-scipy    # scipy: tools/calibrate.py
  paraview python3-paraview xvfb xauth    # tests of tools/dump2vtk.py, render_paraview.py
)

SUDO=""
if [ "$(id -u)" != 0 ]; then
  if command -v sudo >/dev/null; then SUDO=sudo; else
    echo "setup: not root and no sudo: install as root: apt-get install ${PACKAGES[*]}" >&2; exit 1
  fi
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# Debian's source archive: the build takes the full LAMMPS headers from the source
# package of the installed LAMMPS (liblammps-dev ships only part of them).
SRC_LIST=/etc/apt/sources.list.d/asphalt-dem-src.sources
need_update=0
if ! grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    # the machine's own archive entries (same URIs, suites, keyring), as deb-src
    sed -E 's/^Types:.*/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | $SUDO tee "$SRC_LIST" >/dev/null
  elif [ -f /etc/apt/sources.list ] && grep -qE '^deb ' /etc/apt/sources.list; then
    grep -E '^deb ' /etc/apt/sources.list | sed -E 's/^deb /deb-src /' \
      | $SUDO tee /etc/apt/sources.list.d/asphalt-dem-src.list >/dev/null
  else
    echo "setup: no Debian apt source found to derive a deb-src entry from" >&2; exit 1
  fi
  echo "setup: enabled Debian's source archive ($SRC_LIST)"
  need_update=1
fi

if [ ${#missing[@]} -gt 0 ] || [ $need_update = 1 ]; then
  echo "setup: apt-get update"
  $SUDO apt-get update -qq
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

stage "packages ready"

# configure once (CMake fetches and unpacks the LAMMPS source headers), then build
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" -j "$(nproc)"
stage "built against LAMMPS 2021 (Debian) in $BUILD_DIR"

if [ $WITH_2025 = 1 ]; then
  prefix=$(tools/build-lammps.sh)
  stage "LAMMPS 20250204 ready: $prefix"
  if [ ! -f "$BUILD_DIR_2025/CMakeCache.txt" ]; then
    cmake -S . -B "$BUILD_DIR_2025" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
          -DASPHALT_DEM_CORE_TESTS=OFF
  fi
  cmake --build "$BUILD_DIR_2025" -j "$(nproc)"
  stage "built against LAMMPS 20250204 in $BUILD_DIR_2025"
fi
