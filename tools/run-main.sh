#!/usr/bin/env bash
# Set everything up (tools/setup.sh), build, and run the project's main job.
# For now: the damping example (examples/damping) at alpha = 0 (none), 0.05 (the seed)
# and 0.7 (the usual quasi-static value), with a summary table and a plot.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
tools/setup.sh
LMP=$(cd "$BUILD_DIR" && pwd)/lmp
OUT=examples/damping/out
mkdir -p "$OUT"
for a in 0.0 0.05 0.7; do
  echo "main: lmp -in in.damping -var alpha $a"
  (cd "$OUT" && "$LMP" -in ../in.damping -var alpha "$a" -var out "settle_$a" -log "log_$a.lammps" -screen none)
done
/usr/bin/python3 tools/plot_damping.py "$OUT" 0.0 0.05 0.7
