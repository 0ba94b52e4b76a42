#!/usr/bin/env bash
# Regenerate the seed's study (issue 8; docs/results.md): the samples, every run, and the
# figures, flow numbers and tables of the study, into one folder.
#   tools/reproduce_study.sh [--out DIR] [--mscale 1e4] [--jobs 2] [--loading static|cyclic|both]
#                            [--time 600] [--cyclic-time 150] [--only PATTERN] [--post-only] [--quick]
# Runs: confined and unconfined x 203.3 mm and 254 mm x random samples 1 and 2. The
# unconfined runs stop at a rut depth of 20 mm (-var stop_rut 0.02, checked at every output).
# --time is the equivalent static loading time (seed Fig. 7) of the static runs,
# --cyclic-time that of the cyclic runs: a cyclic run simulates 60/53/0.0837 = 13.5 s of
# test time per second of loading (the load is on for 0.0837 s of every 60/53 s).
# --only runs the runs whose name (e.g. confined_254_s1_static) matches the glob PATTERN.
# A run whose output says it is done is kept: after an interruption the script goes on
# where it stopped. --post-only redraws the figures and tables from the runs there are.
# --quick: one 60 x 25 mm sample, 2 s of loading (tests the plumbing in a minute).
# Cost here (one core each, mscale 1e4; docs/results.md has the measured table): an
# unconfined 203.3 mm static run 10-15 min, a confined 600 s run 25-35 min; the cyclic
# runs cost 13.5 times as much per second of loading.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
OUT=study MSCALE=1e4 JOBS=2 LOADING=static TIME=600 CTIME=150 QUICK=0 EVERY=2000 FRAMES=12
ONLY="*" POST=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift 2 ;;
    --mscale) MSCALE=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --loading) LOADING=$2; shift 2 ;;
    --time) TIME=$2; shift 2 ;;
    --cyclic-time) CTIME=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    --post-only) POST=1; shift ;;
    --quick) QUICK=1; shift ;;
    *) echo "reproduce_study.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
case "$LOADING" in static|cyclic) LOADINGS=$LOADING ;; both) LOADINGS="static cyclic" ;;
  *) echo "reproduce_study.sh: --loading must be static, cyclic or both" >&2; exit 2 ;; esac
tools/setup.sh > /dev/null
LMP=$ROOT/build/lmp
PY=/usr/bin/python3
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

if [ $QUICK = 1 ]; then SAMPLES="60x25:0.06:0.025:1"; TIME=2; CTIME=0.2; EVERY=200; FRAMES=2; else
  SAMPLES="254:0.254:0.05:1 254:0.254:0.05:2 203:0.2033:0.05:1 203:0.2033:0.05:2"; fi

if [ $POST = 0 ]; then
  # samples
  for s in $SAMPLES; do
    IFS=: read -r name w h seed <<< "$s"
    f=$OUT/sample_${name}_s${seed}.data
    [ -f "$f" ] || $PY tools/make_sample.py --width "$w" --height "$h" --seed "$seed" --out "$f" \
      --lmp "$LMP" --quiet
  done

  # the runs, JOBS at a time; each records its wall time in PREFIX.wall
  jobs_file=$OUT/jobs.txt
  : > "$jobs_file"
  for loading in $LOADINGS; do
    for scene in confined unconfined; do
      for s in $SAMPLES; do
        IFS=: read -r name w h seed <<< "$s"
        run=${scene}_${name}_s${seed}_${loading}
        # shellcheck disable=SC2053
        [[ $run == $ONLY ]] || continue
        p=$OUT/$run
        grep -qs "wheel-tracking run done" "$p.log" && continue
        t=$TIME
        [ "$loading" = cyclic ] && t=$($PY -c "print(repr($CTIME * 60 / 53 / 0.0837))")
        stop=""; [ $scene = unconfined ] && stop="-var stop_rut 0.02"
        echo "cd $ROOT/examples/$scene && s0=\$(date +%s) && $LMP -in in.$scene" \
             "-var sample $OUT/sample_${name}_s${seed}.data -var time $t -var mscale $MSCALE" \
             "-var loading $loading -var every $EVERY -var frames $FRAMES $stop -var prefix $p" \
             "-log $p.log -screen none -nocite > $p.out 2>&1; rc=\$?;" \
             "echo \$(( \$(date +%s) - s0 )) > $p.wall; exit \$rc" >> "$jobs_file"
      done
    done
  done
  start=$(date +%s)
  if [ -s "$jobs_file" ]; then
    tr '\n' '\0' < "$jobs_file" | xargs -0 -P "$JOBS" -I{} bash -c {} || \
      echo "reproduce_study: a run failed (see its .out and .log in $OUT)" >&2
  fi
  echo "reproduce_study: $(wc -l < "$jobs_file") runs in $(( $(date +%s) - start )) s"
fi

# figures and flow numbers of each run; the study's tables and comparison figures
for f in "$OUT"/*.rut.dat; do
  [ -e "$f" ] || continue
  p=${f%.rut.dat}
  $PY tools/plot_rutting.py "$p" --title "$(basename "$p")" > "$p.summary.txt"
  if [ -s "$p.atoms.dump" ]; then
    $PY tools/plot_displacement.py "$p.atoms.dump" --title "$(basename "$p"): displacement" >> "$p.summary.txt"
    $PY tools/plot_contacts.py "$p.bonds.dump" >> "$p.summary.txt"
  fi
done
$PY tools/study_tables.py "$OUT" --mscale "$MSCALE"
