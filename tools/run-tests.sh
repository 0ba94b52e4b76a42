#!/usr/bin/env bash
# Set everything up (tools/setup.sh), build, and run the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
tools/setup.sh
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
