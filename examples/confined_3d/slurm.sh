#!/bin/bash
# A batch script for the full-size confined 3D test on a cluster (Slurm; issue 19).
# The slab (305 x 50 x 305 mm, about 3.5e5 spheres) is generated once and kept outside
# git: packed whole (about 10 h on one core here, our estimate) or as eight 38 mm tiles
# packed periodic along z and laid end to end (--tile-z 8: its structure then repeats
# every 38 mm along the travel; docs/sample-generation.md), on 2 ranks with
# --lmp "mpirun -np 2 build/lmp":
#   tools/make_sample.py --dim 3 --width 0.305 --height 0.05 --depth 0.305 --seed 1 [--tile-z 8] \
#       --out examples/sample/slab_305x50x305_s1.data
# The build: the plugin against the cluster's LAMMPS (README, "LAMMPS versions, the
# plugin, clusters"), or this project's lmp.  Passes per hour at 16-256 ranks, projected
# from this machine's measurements: docs/performance.md, "Issue 19".
#SBATCH --job-name=confined_3d
#SBATCH --ntasks=64
#SBATCH --time=24:00:00
#SBATCH --output=confined_3d.%j.out
set -euo pipefail
cd "$SLURM_SUBMIT_DIR"    # examples/confined_3d
LMP=${LMP:-../../build/lmp}
# restart files every 10 000 steps; to go on after the time limit, resubmit with -var resume yes
srun "$LMP" -in in.confined_3d -var time 60 -var every 2000 -var dump 50000 -var restart 10000 \
     -var balance 5000 -var prefix confined_3d -log confined_3d.log
