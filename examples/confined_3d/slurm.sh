#!/bin/bash
# A batch script for the full-size 3D tests on a cluster (Slurm; issue 19).  Submit it
# from examples/confined_3d; submit it again after the time limit: tools/run_deck.py goes
# on from the latest restart file (and does not rerun a finished test).
#   sbatch slurm.sh                          # the confined test
#   SCENE=unconfined_3d sbatch slurm.sh      # the unconfined one (sbatch passes the environment)
# The slab (305 x 50 x 305 mm, 349 081 spheres) is generated once and kept outside git:
# eight 38 mm tiles packed periodic along z and laid end to end (52 min on 2 ranks here;
# its structure repeats every 38 mm along the travel; docs/sample-generation.md):
#   tools/make_sample.py --dim 3 --width 0.305 --height 0.05 --depth 0.305 --tile-z 8 --seed 1 \
#       --out examples/sample/slab_305x50x305_t8_s1.data --lmp "mpirun -np 2 build/lmp"
# The build: this project's lmp, or the site's lmp with the plugin built against the
# cluster's LAMMPS (README, "LAMMPS versions, the plugin, clusters": export
# LAMMPS_PLUGIN_PATH=<its folder>, LMP=lmp).  Passes per hour at 16-256 ranks, projected
# from this machine's measurements: docs/performance.md, "Issue 19".
#SBATCH --job-name=wheel_3d
#SBATCH --ntasks=64
#SBATCH --time=24:00:00
#SBATCH --output=wheel_3d.%j.out
set -euo pipefail
cd "$SLURM_SUBMIT_DIR"    # examples/confined_3d
SCENE=${SCENE:-confined_3d}
LMP=${LMP:-../../build/lmp}
SLAB=${SLAB:-../sample/slab_305x50x305_t8_s1.data}
# 60 s of loading (53 passes), a row every 2000 steps, a frame every 50 000, restart files
# every 10 000 steps (about 8 min at 64 ranks, by the projection), re-balanced every 5000
python3 ../../tools/run_deck.py --lmp "srun $LMP" --scene "$SCENE" --sample "$SLAB" \
    --prefix "$SCENE" --restart 10000 -var time 60 -var every 2000 -var dump 50000 -var balance 5000
