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
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
tools/setup.sh
LMP=$(cd "$BUILD_DIR" && pwd)/lmp
OUT=examples/demo/out
mkdir -p "$OUT"
SAMPLE=$OUT/sample_60x25_s1.data
if [ ! -f "$SAMPLE" ]; then
  /usr/bin/python3 tools/make_sample.py --width 0.06 --height 0.025 --seed 1 --out "$SAMPLE" --lmp "$LMP"
fi
start=$(date +%s)
(cd examples/confined && "$LMP" -in in.confined -var sample "../../$SAMPLE" -var time 2 -var dump 3000 \
   -var prefix "../../$OUT/demo" -log "../../$OUT/log.lammps" -screen none)
echo "main: lmp -in examples/confined/in.confined ran in $(( $(date +%s) - start )) s"
/usr/bin/python3 tools/plot_rutting.py "$OUT/demo" --title "confined demo (60 x 25 mm AC10 sample)"
/usr/bin/python3 tools/plot_displacement.py "$OUT/demo.atoms.dump" --title "confined demo: displacement after 2 s"
/usr/bin/python3 tools/plot_contacts.py "$OUT/demo.bonds.dump"
/usr/bin/python3 tools/plot_force_chains.py "$OUT/demo" --title "confined demo"
