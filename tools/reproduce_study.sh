#!/usr/bin/env bash
# Regenerate the seed's study (issue 8; docs/results.md): the samples, every run, and the
# figures and flow numbers of each run, into one folder.
#   tools/reproduce_study.sh [--out DIR] [--mscale 1e4] [--jobs 2] [--loading static|cyclic|both]
#                            [--time 600] [--quick]
# Runs: confined and unconfined x 203.3 mm and 254 mm x random samples 1 and 2. The
# unconfined runs stop at a rut depth of 20 mm (-var stop_rut 0.02). --quick: one 60 x 25 mm
# sample, 2 s of loading (tests the plumbing in a minute).
# Cost here (2 cores, mscale 1e4): an unconfined 203.3 mm run about 15 min, a confined
# 600 s run about 35 min; cyclic runs cover the same loading time with the load off for
# 12.5 of every 13.5 s, so they cost 13.5 times as much.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
OUT=study MSCALE=1e4 JOBS=2 LOADING=static TIME=600 QUICK=0 EVERY=2000
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift 2 ;;
    --mscale) MSCALE=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --loading) LOADING=$2; shift 2 ;;
    --time) TIME=$2; shift 2 ;;
    --quick) QUICK=1; shift ;;
    *) echo "reproduce_study.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
case "$LOADING" in static|cyclic) LOADINGS=$LOADING ;; both) LOADINGS="static cyclic" ;;
  *) echo "reproduce_study.sh: --loading must be static, cyclic or both" >&2; exit 2 ;; esac
tools/setup.sh > /dev/null
LMP=$ROOT/build/lmp
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

# samples
if [ $QUICK = 1 ]; then SAMPLES="60x25:0.06:0.025:1"; TIME=2; EVERY=200; else
  SAMPLES="203:0.2033:0.05:1 203:0.2033:0.05:2 254:0.254:0.05:1 254:0.254:0.05:2"; fi
for s in $SAMPLES; do
  IFS=: read -r name w h seed <<< "$s"
  f=$OUT/sample_${name}_s${seed}.data
  [ -f "$f" ] || /usr/bin/python3 tools/make_sample.py --width "$w" --height "$h" --seed "$seed" --out "$f" \
    --lmp "$LMP" --quiet
done

# the runs, JOBS at a time
jobs_file=$OUT/jobs.txt
: > "$jobs_file"
for s in $SAMPLES; do
  IFS=: read -r name w h seed <<< "$s"
  for scene in confined unconfined; do
    for loading in $LOADINGS; do
      p=$OUT/${scene}_${name}_s${seed}_${loading}
      stop=""; [ $scene = unconfined ] && stop="-var stop_rut 0.02"
      echo "cd $ROOT/examples/$scene && $LMP -in in.$scene -var sample $OUT/sample_${name}_s${seed}.data" \
           "-var time $TIME -var mscale $MSCALE -var loading $loading -var every $EVERY $stop" \
           "-var prefix $p -log $p.log -screen none -nocite > $p.out 2>&1" >> "$jobs_file"
    done
  done
done
start=$(date +%s)
tr '\n' '\0' < "$jobs_file" | xargs -0 -P "$JOBS" -I{} bash -c {}
echo "reproduce_study: $(wc -l < "$jobs_file") runs in $(( $(date +%s) - start )) s"

# figures and flow numbers
for f in "$OUT"/*.rut.dat; do
  p=${f%.rut.dat}
  /usr/bin/python3 tools/plot_rutting.py "$p" --title "$(basename "$p")" > "$p.summary.txt"
  case "$p" in *unconfined*)
    /usr/bin/python3 tools/flow_number.py "$f" --x 1 --y 5 >> "$p.summary.txt" || true ;;
  esac
done
cat "$OUT"/*.summary.txt
