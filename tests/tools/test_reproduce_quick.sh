#!/usr/bin/env bash
# tools/reproduce_study.sh --quick --loading both with the built lmp: the plumbing of the
# study (samples, static and cyclic runs, per-run figures, the tables), then a rerun that
# keeps the finished runs.
set -u
LMP=$1
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT=$(mktemp -d /tmp/asphalt-reproduce-XXXXXX)
fail=0 pass=0
check() { if eval "$2"; then pass=$((pass + 1)); else echo "FAIL: $1"; fail=$((fail + 1)); fi; }
"$ROOT/tools/reproduce_study.sh" --quick --loading both --lmp "$LMP" --out "$OUT" > "$OUT/first.txt" 2>&1
check "the first pass runs (see $OUT/first.txt)" "[ $? = 0 ]"
check "6 runs were made" "grep -q 'reproduce_study: 6 runs' '$OUT/first.txt'"
for r in confined_60x25_s1_static unconfined_60x25_s1_static; do
  check "$r finished" "grep -q 'wheel-tracking run done' '$OUT/$r.log'"
  check "$r: rut, displacement and force-network figures" \
    "[ -s '$OUT/$r.rut.png' ] && [ -s '$OUT/$r.atoms.displacement.png' ] && [ -s '$OUT/$r.chains.png' ]"
  check "$r: wall time recorded" "[ -s '$OUT/$r.wall' ]"
done
for r in unconfined_60x25_s1_cyclic unconfined_60x25_s1_static confined_60x25_s1_cyclic confined_60x25_s1_static; do
  check "cyclic/$r finished" "grep -q 'wheel-tracking run done' '$OUT/cyclic/$r.log'"
done
check "the cyclic run has haversine passes and gravity" \
  "grep -q 'cyclic (haversine pulses)' '$OUT/cyclic/unconfined_60x25_s1_cyclic.log' && grep -Eq '^fix damp all damping/cundall/asphalt .* integrate disc gravity 0' '$OUT/cyclic/unconfined_60x25_s1_cyclic.log'"
check "the study's tables" "[ -s '$OUT/study.json' ] && [ -s '$OUT/runs.md' ] && [ -s '$OUT/cyclic/study.json' ]"
check "the cyclic comparison table" "grep -q 'Cyclic against static loading' '$OUT/cyclic/runs.md'"
"$ROOT/tools/reproduce_study.sh" --quick --loading both --lmp "$LMP" --out "$OUT" > "$OUT/second.txt" 2>&1
check "a rerun keeps the finished runs" "grep -q 'reproduce_study: 0 runs' '$OUT/second.txt'"
"$ROOT/tools/reproduce_study.sh" --quick --sensitivity --lmp "$LMP" --out "$OUT" > "$OUT/sens.txt" 2>&1
check "the sensitivity runs on the study's structure (see $OUT/sens.txt)" \
  "[ $? = 0 ] && [ -s '$OUT/sensitivity/tornado.png' ] && grep -q 'confined_60x25_s1_strength_1.2 done' '$OUT/sens.txt'"
"$ROOT/tools/reproduce_study.sh" --quick --lmp "$LMP" --out "$OUT" --load 900 > "$OUT/other.txt" 2>&1
check "a folder of another load is refused" "[ $? = 2 ] && grep -q 'holds runs made with load=556' '$OUT/other.txt'"
# the load sweep of issue 20 (--anchor): two loads, unconfined and confined each, then tools/load_anchor.py
"$ROOT/tools/reproduce_study.sh" --quick --anchor --lmp "$LMP" --out "$OUT" > "$OUT/anchor.txt" 2>&1
check "the sweep runs (see $OUT/anchor.txt)" "[ $? = 0 ] && grep -q 'reproduce_study: 4 runs' '$OUT/anchor.txt'"
check "each load's runs carry it" "grep -q 'load 1400' '$OUT/anchor/unconfined_60x25_s1_L1400.log' && grep -q 'load 700' '$OUT/anchor/confined_60x25_s1_L700.log'"
check "the anchor's table and figure" "[ -s '$OUT/anchor/anchor.json' ] && [ -s '$OUT/anchor/anchor.png' ] && grep -q '| 1400 |' '$OUT/anchor/anchor.md'"
echo "tools.reproduce_quick: $pass passed, $fail failed"
[ $fail = 0 ] && rm -rf "$OUT"
[ $fail = 0 ]
