#!/usr/bin/env bash
# Set everything up (tools/setup.sh), build, and run the project's main job: a short
# confined wheel-tracking run on a small generated AC10 sample, with a summary and plots.
#   1. tools/make_sample.py: a 60 x 25 mm sample from the AC10 gradation (seed 1)
#   2. examples/confined/in.confined: 2 s of static loading (700 N/m, 50 mm wheel), the
#      decks' default numerics (density scaling 1000, dt = 0.5 x the critical estimate)
#   3. tools/plot_rutting.py: summary (rut depth, bonds, wall forces, wall time) + PNGs;
#      tools/plot_displacement.py: the displacement field (seed Figs. 11, 17);
#      tools/plot_contacts.py: contact forces per category (Figs. 13-14);
#      tools/plot_force_chains.py: the contact-force network (Figs. 12, 18)
# The full-size scenes: examples/README.md.
# tools/run-main.sh --3d: the 3D demo instead (issue 19): a 40 x 25 x 60 mm slab of spheres
# (tools/make_sample.py --dim 3, about 2 min here, cached in examples/demo/out), then 3 s of
# the confined 3D test (examples/confined_3d/in.confined_3d: the rolling wheel, 40 mm
# travel at 26.5 cycles/min, 20 mm wide) on 2 ranks, and tools/plot_rutting_3d.py.
# The tests (demo.main, demo.main_3d) run it as it is, shorter and elsewhere:
#   MAIN_OUT=DIR (default examples/demo/out)  MAIN_TIME=S (s of loading; 2, --3d: 3)
#   MAIN_SETUP=no (the test command has just set up and built: skip tools/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
[ "${MAIN_SETUP:-yes}" = no ] || tools/setup.sh
LMP=$(cd "$BUILD_DIR" && pwd)/lmp
OUT=$(mkdir -p "${MAIN_OUT:-examples/demo/out}" && cd "${MAIN_OUT:-examples/demo/out}" && pwd)
if [ "${1:-}" = "--3d" ]; then
  SLAB=$OUT/slab_40x25x60_s1.data
  if [ ! -f "$SLAB" ]; then
    /usr/bin/python3 tools/make_sample.py --dim 3 --width 0.04 --height 0.025 --depth 0.06 --seed 1 --out "$SLAB" --lmp "$LMP"
  fi
  NP=$(( $(nproc) >= 2 ? 2 : 1 ))
  MPI=()
  if [ "$NP" -gt 1 ]; then
    MPI=(mpirun -np "$NP" --oversubscribe)
    [ "$(id -u)" = 0 ] && MPI+=(--allow-run-as-root)
  fi
  start=$(date +%s)
  (cd examples/confined_3d && "${MPI[@]}" "$LMP" -in in.confined_3d -var sample "$SLAB" -var time "${MAIN_TIME:-3}" \
     -var travel 0.04 -var width 0.02 -var dump 5000 -var prefix "$OUT/demo3d" -log "$OUT/log3d.lammps" \
     -screen none)
  echo "main: ${MPI[*]} lmp -in examples/confined_3d/in.confined_3d ran in $(( $(date +%s) - start )) s on $NP rank(s)"
  /usr/bin/python3 tools/plot_rutting_3d.py "$OUT/demo3d" --height 0.025 --title "confined 3D demo (40 x 25 x 60 mm AC10 slab)"
  exit 0
fi
SAMPLE=$OUT/sample_60x25_s1.data
if [ ! -f "$SAMPLE" ]; then
  /usr/bin/python3 tools/make_sample.py --width 0.06 --height 0.025 --seed 1 --out "$SAMPLE" --lmp "$LMP"
fi
start=$(date +%s)
(cd examples/confined && "$LMP" -in in.confined -var sample "$SAMPLE" -var time "${MAIN_TIME:-2}" -var dump 3000 \
   -var prefix "$OUT/demo" -log "$OUT/log.lammps" -screen none)
echo "main: lmp -in examples/confined/in.confined ran in $(( $(date +%s) - start )) s"
/usr/bin/python3 tools/plot_rutting.py "$OUT/demo" --title "confined demo (60 x 25 mm AC10 sample)"
/usr/bin/python3 tools/plot_displacement.py "$OUT/demo.atoms.dump" --title "confined demo: displacement after ${MAIN_TIME:-2} s"
/usr/bin/python3 tools/plot_contacts.py "$OUT/demo.bonds.dump"
/usr/bin/python3 tools/plot_force_chains.py "$OUT/demo" --title "confined demo"
