#!/usr/bin/env bash
# Regenerate the seed's study (issue 8; docs/results.md): the samples, every run, and the
# figures, flow numbers and tables of the study, into one folder.
#   tools/reproduce_study.sh [--out DIR] [--mscale 1e4] [--jobs 2] [--loading static|cyclic|both]
#                            [--time 600] [--cyclic-passes 40] [--cyclic-mscale 100]
#                            [--cyclic-scenes "unconfined confined"] [--cyclic-every 100] [--only PATTERN]
#                            [--post-only] [--quick] [--lmp PATH (no set-up: that lmp)]
#                            [--load 556] [--restart 200000] [--seeds-203 "1 2 3 4 5"] [--seeds-254 "1 2 3"]
#                            [--until 1800] [--anchor [--anchor-loads "400 500 600 700 850 1000"]]
#                            [--sensitivity]
# Static runs (DIR): confined and unconfined x 203.3 mm (random structures --seeds-203) and
# 254 mm (--seeds-254), --time s of loading (the equivalent static loading time of seed
# Fig. 7) under --load N/m (default 556: the load anchored on the seed's three times by
# --anchor, docs/results.md "Issue 20"; the decks' own default is the estimate 700). The
# unconfined runs go on past --time until a rut depth of 20 mm, up to --until s (-var time
# UNTIL -var stop_rut 0.02 -var stop_after TIME: each has its rut depth at --time and its
# time to 20 mm; --until 0: they stop at 20 mm, or at --time). A folder keeps the runs of
# one load, density scaling, time and until (DIR/settings.txt): another is refused, except
# a folder made before --until, whose finished unconfined runs are then extended
# (tools/run_deck.py) to the rule.
# --anchor: instead, the load sweep of issue 20 (DIR/anchor): the 203.3 mm sample 1,
# unconfined to --time s (or 20 mm) and confined to 100 s at each of --anchor-loads, then
# tools/load_anchor.py (the load meeting the seed's three times; docs/results.md).
# --sensitivity: after the static runs, the one-at-a-time sensitivity on the 203.3 mm
# structures 1-3 (tools/sensitivity.py: 96 runs; --plan estimates their CPU time from the
# base runs'; DIR/sensitivity).
# Cyclic runs (DIR/cyclic; beyond the seed): haversine passes, 0.0837 s every 60/53 s, on
# the 203.3 mm sample 1, for --cyclic-passes passes, each with a static twin over the same
# equivalent loading time at the same density scaling and gravity. Cyclic loading needs a density
# scaling of 100 or less (docs/results.md: a pulse lasts 84 ms, and scaling slows the
# sample's bounce on the plate by its square root).
# --only runs the runs whose name (e.g. confined_254_s1_static) matches the glob PATTERN.
# A run whose log says it is done is kept, and an interrupted run goes on from its latest
# restart file (every --restart steps; tools/run_deck.py): after an interruption the same
# command goes on where it stopped. --post-only redraws the figures and tables from the runs there are.
# --quick: one 60 x 25 mm sample, 2 s of static loading and 2 cyclic passes (tests the
# plumbing in a minute).
# Cost here (one core each; docs/results.md has the measured table): at mscale 1e4 a
# 203.3 mm static run of 600 s about 10 min of CPU (frozen build of 90f7881); at mscale
# 100 a cyclic pass on the 203.3 mm sample about 25 s.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
PY=/usr/bin/python3
OUT=study MSCALE=1e4 JOBS=2 LOADING=static TIME=600 QUICK=0 EVERY=2000 FRAMES=12
CPASSES=40 CMSCALE=100 CEVERY=100 CSCENES="unconfined confined" ONLY="*" POST=0 LMP=""
LOAD=556 RESTART=200000 SEEDS203="1 2 3 4 5" SEEDS254="1 2 3" ANCHOR=0 ALOADS="400 500 600 700 850 1000" SENS=0
UNTIL=1800
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift 2 ;;
    --mscale) MSCALE=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --loading) LOADING=$2; shift 2 ;;
    --time) TIME=$2; shift 2 ;;
    --cyclic-passes) CPASSES=$2; shift 2 ;;
    --cyclic-mscale) CMSCALE=$2; shift 2 ;;
    --cyclic-scenes) CSCENES=$2; shift 2 ;;
    --cyclic-every) CEVERY=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    --post-only) POST=1; shift ;;
    --quick) QUICK=1; shift ;;
    --lmp) LMP=$2; shift 2 ;;
    --load) LOAD=$2; shift 2 ;;
    --restart) RESTART=$2; shift 2 ;;
    --seeds-203) SEEDS203=$2; shift 2 ;;
    --seeds-254) SEEDS254=$2; shift 2 ;;
    --anchor) ANCHOR=1; shift ;;
    --anchor-loads) ALOADS=$2; shift 2 ;;
    --sensitivity) SENS=1; shift ;;
    --until) UNTIL=$2; shift 2 ;;
    *) echo "reproduce_study.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
case "$LOADING" in static|cyclic|both) ;;
  *) echo "reproduce_study.sh: --loading must be static, cyclic or both" >&2; exit 2 ;; esac
# --lmp: use that lmp as it is (tests); else set up and build first
if [ -z "$LMP" ]; then tools/setup.sh > /dev/null; LMP=$ROOT/build/lmp; fi
LMP=$(cd "$(dirname "$LMP")" && pwd)/$(basename "$LMP")
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

if [ $QUICK = 1 ]; then SAMPLES="60x25:0.06:0.025:1"; CSAMPLES=$SAMPLES; TIME=2; CPASSES=2; EVERY=200
  [ "$UNTIL" = 0 ] || UNTIL=3
  FRAMES=2; CMSCALE=1000; CEVERY=20; else
  SAMPLES=""
  for seed in $SEEDS254; do SAMPLES="$SAMPLES 254:0.254:0.05:$seed"; done
  for seed in $SEEDS203; do SAMPLES="$SAMPLES 203:0.2033:0.05:$seed"; done
  CSAMPLES="203:0.2033:0.05:1"; fi
if [ $ANCHOR = 1 ]; then    # the sweep's one sample: 203.3 mm, seed 1 (--quick: the small one)
  if [ $QUICK = 1 ]; then ALOADS="700 1400"; else SAMPLES="203:0.2033:0.05:1"; fi
  LOADING=static
fi
# one folder, one set of numerics and load: a finished run is kept, so a folder of other
# settings would mix runs
settings="load=$LOAD mscale=$MSCALE time=$TIME until=$UNTIL"
[ $ANCHOR = 1 ] && settings="anchor mscale=$MSCALE time=$TIME"
sfile=$OUT/settings.txt
[ $ANCHOR = 1 ] && { mkdir -p "$OUT/anchor"; sfile=$OUT/anchor/settings.txt; }
# (a folder from before --until: its unconfined runs are extended to the rule)
if [ -f "$sfile" ] && [ "$(cat "$sfile") until=$UNTIL" = "$settings" ] && [ $ANCHOR = 0 ]; then
  [ "$UNTIL" = 0 ] || echo "reproduce_study.sh: $OUT was made before --until: its unconfined runs go on to 20 mm (up to $UNTIL s)"
elif [ -f "$sfile" ] && [ "$(cat "$sfile")" != "$settings" ] && [ $POST = 0 ]; then
  echo "reproduce_study.sh: $OUT holds runs made with $(cat "$sfile"), not $settings: use another --out" >&2
  exit 2
fi
echo "$settings" > "$sfile"
CTIME=$($PY -c "print(repr($CPASSES * 60 / 53))")        # test time of the cyclic runs (s)
# their static twins: the same equivalent static loading time, plus a pass (the loading
# clock starts at the first contact), with the cyclic runs' gravity
CSTATIC=$($PY -c "print(repr(($CPASSES + 1) * 0.0837))")
mkdir -p "$OUT/cyclic"

if [ $POST = 0 ]; then
  # samples
  for s in $SAMPLES; do
    IFS=: read -r name w h seed <<< "$s"
    f=$OUT/sample_${name}_s${seed}.data
    [ -f "$f" ] || $PY tools/make_sample.py --width "$w" --height "$h" --seed "$seed" --out "$f" \
      --lmp "$LMP" --quiet
  done

  # the runs, JOBS at a time, through tools/run_deck.py: restart files every RESTART
  # steps, an interrupted run goes on from its latest, and PREFIX.wall gets its cost
  jobs_file=$OUT/jobs.txt
  : > "$jobs_file"
  add_run() {    # folder scene sample-name seed loading time mscale extra... (SUFFIX: the name's end)
    local dir=$1 scene=$2 name=$3 seed=$4 loading=$5 t=$6 ms=$7; shift 7
    local run=${scene}_${name}_s${seed}_${SUFFIX:-$loading}
    local p=$dir/$run
    # shellcheck disable=SC2053
    [[ $run == $ONLY ]] || return 0
    local cmd="$PY $ROOT/tools/run_deck.py --lmp $LMP --scene $scene --restart $RESTART"
    cmd+=" --sample $OUT/sample_${name}_s${seed}.data --prefix $p -var time $t -var mscale $ms -var load $LOAD"
    cmd+=" -var loading $loading $*"
    # (a finished run is kept, unless a later -var time extends it: run_deck.py --status)
    case "$($cmd --status)" in finished*) return 0 ;; esac
    echo "$cmd" >> "$jobs_file"
  }
  if [ $ANCHOR = 1 ]; then
    IFS=: read -r name w h seed <<< "${SAMPLES# }"
    ctime=100; [ $QUICK = 1 ] && ctime=1
    for L in $ALOADS; do
      LOAD=$L SUFFIX=L$L add_run "$OUT/anchor" unconfined "$name" "$seed" static "$TIME" "$MSCALE" \
        -var every $EVERY -var stop_rut 0.02
      LOAD=$L SUFFIX=L$L add_run "$OUT/anchor" confined "$name" "$seed" static "$ctime" "$MSCALE" -var every $EVERY
    done
  elif [ "$LOADING" != cyclic ]; then
    for scene in confined unconfined; do
      for s in $SAMPLES; do
        IFS=: read -r name w h seed <<< "$s"
        t=$TIME stop=""
        if [ $scene = unconfined ]; then
          stop="-var stop_rut 0.02"
          [ "$UNTIL" = 0 ] || { t=$UNTIL; stop="$stop -var stop_after $TIME -var frames_time $TIME"; }
        fi
        add_run "$OUT" $scene "$name" "$seed" static "$t" "$MSCALE" -var every $EVERY -var frames $FRAMES $stop
      done
    done
  fi
  if [ "$LOADING" != static ] && [ $ANCHOR = 0 ]; then
    # rows every --cyclic-every steps: about 50 a pass at mscale 100 (the pass's peak and
    # its start are read from the rows)
    for scene in $CSCENES; do
      for s in $CSAMPLES; do
        IFS=: read -r name w h seed <<< "$s"
        add_run "$OUT/cyclic" $scene "$name" "$seed" cyclic "$CTIME" "$CMSCALE" -var every "$CEVERY"
        add_run "$OUT/cyclic" $scene "$name" "$seed" static "$CSTATIC" "$CMSCALE" -var every "$CEVERY" -var gravity 9.81
      done
    done
  fi
  start=$(date +%s)
  if [ -s "$jobs_file" ]; then
    tr '\n' '\0' < "$jobs_file" | xargs -0 -P "$JOBS" -I{} bash -c {} || \
      echo "reproduce_study: a run failed (see its .out and .log in $OUT)" >&2
  fi
  echo "reproduce_study: $(wc -l < "$jobs_file") runs in $(( $(date +%s) - start )) s"
fi

if [ $ANCHOR = 1 ]; then
  IFS=: read -r name w h seed <<< "${SAMPLES# }"
  $PY tools/load_anchor.py "$OUT/anchor" --name "${name}_s${seed}" --json "$OUT/anchor/anchor.json" \
    --png "$OUT/anchor/anchor.png" | tee "$OUT/anchor/anchor.md"
  exit 0
fi
# figures and flow numbers of each run; the study's tables and comparison figures
for f in "$OUT"/*.rut.dat "$OUT"/cyclic/*.rut.dat; do
  [ -e "$f" ] || continue
  p=${f%.rut.dat}
  $PY tools/plot_rutting.py "$p" --title "$(basename "$p")" > "$p.summary.txt"
  if [ -s "$p.atoms.dump" ]; then
    # the displacement field and the force network at the end and at frame 3 (150 s of
    # loading with 12 frames over 600 s; seed Figs. 11-12, 17-18), the force statistics
    # at the end (Figs. 13-14, 19-20)
    $PY tools/plot_displacement.py "$p.atoms.dump" --title "$(basename "$p"): displacement" >> "$p.summary.txt"
    $PY tools/plot_force_chains.py "$p" --title "$(basename "$p")" >> "$p.summary.txt"
    if [ "$(grep -c 'ITEM: TIMESTEP' "$p.atoms.dump")" -gt 4 ]; then
      $PY tools/plot_displacement.py "$p.atoms.dump" --frame 3 --png "$p.displacement_f3.png" \
        --title "$(basename "$p"): displacement" >> "$p.summary.txt"
      $PY tools/plot_force_chains.py "$p" --frame 3 --png "$p.chains_f3.png" --title "$(basename "$p")" \
        >> "$p.summary.txt"
    fi
    $PY tools/plot_contacts.py "$p.bonds.dump" >> "$p.summary.txt"
  fi
done
ls "$OUT"/*.rut.dat > /dev/null 2>&1 && $PY tools/study_tables.py "$OUT" --mscale "$MSCALE"
if [ $SENS = 1 ]; then
  sargs=(--seeds "1 2 3" --extremes)    # --quick: one parameter, one level, the one small sample (plumbing)
  [ $QUICK = 1 ] && sargs=(--seeds 1 --width 60x25 --params strength --levels 1.2)
  $PY tools/sensitivity.py --study "$OUT" "${sargs[@]}" --jobs "$JOBS" --lmp "$LMP" \
    $([ $POST = 1 ] && echo --post-only)
fi
ls "$OUT"/cyclic/*.rut.dat > /dev/null 2>&1 && $PY tools/study_tables.py "$OUT/cyclic" --mscale "$CMSCALE"
exit 0
