#!/usr/bin/env bash
# test_remodel_island.sh - config/island.yaml's protocol (docs/model.md, "Remodelled
# scenes": anneal of chi with the basal layer waiting, then the sampling chi) leaves a
# radius-8 island with a tissue-like interior and still remodelling, over seeds 1-4 (issue
# 10): over the interior cells (no free edge), in every seed 8-and-more-sided cells <= 4%,
# hexagons >= 40%, and junction removals and T1s per cell per 1000 cycles > 0 in the window
# (from the STATE counters); averaged over the four seeds, quadrilaterals <= 4%.  That
# bound holds for the mean, not for each seed: one seed's interior quadrilaterals scatter by ~1
# percentage point around 3-3.5% (16 seeds of the program before the re-baseline of
# 2026-12-15: 1.6-5.6%, seeds 14 and 15 above 4%; 16 seeds after it: 1.8-5.0%,
# docs/numerics.md), so a bound on each seed fails for some seeds under any baseline.  The frozen lattice of the old configuration held ~10%
# quadrilaterals and no removals at all.  To fit the suite, the window is 2000 cycles from
# one basal relaxation time (1000 cycles) after the anneal, not the config's run.sample_from
# (which waits 20000 cycles for the island's spreading: docs/model.md); the topology and
# the rates are set by the anneal and the sampling chi, not by that wait.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
cfg="$S/config/island.yaml"
anneal=$("$B/sim_node" "$cfg" --print-config | awk '$1 == "anneal_cycles:" { print $2 }')
from=$((anneal + 1000))
run() { # seed
  "$B/sim_node" "$cfg" --seed "$1" --quiet --no-control --cycles $((from + 2000)) \
    --set run.sample_from=$from --set run.publish_every=100 \
    --lcm-url "file://$T/s$1.lcmlog?mode=w" &&
    "$B/analysis_node" --lcm-url "file://$T/s$1.lcmlog?mode=r&speed=0" --out "$T/s$1" \
      2>"$T/s$1.err"
}
export -f run
export B S T cfg from
check "the configuration anneals (run.anneal_cycles = $anneal)" '[ "${anneal:-0}" -gt 0 ]'
parallel -j2 run ::: 1 2 3 4 || fail "a run or its analysis failed"
qs=""
for s in 1 2 3 4; do
  d="$T/s$s"
  q=$(classes "$d" interior_polygon_fraction le 4)
  o=$(classes "$d" interior_polygon_fraction ge 8)
  h=$(key "$d" interior_hexagon_fraction)
  rm_=$(key "$d" junction_removals_per_cell_per_1000)
  t1=$(key "$d" t1_per_cell_per_1000)
  echo "seed $s: window $(key "$d" first_cycle)..$(key "$d" last_cycle), interior cells $(key "$d" interior_cells): <=4 sides $q, >=8 $o, hexagons $h (all cells $(key "$d" hexagon_fraction)); removals $rm_, T1 $t1 per cell per 1000 cycles"
  check "seed $s: the window starts at run.sample_from ($from)" '[ "$(key "$d" first_cycle)" = "$from" ]'
  qs+=" $q"
  check "seed $s: interior 8+-sided $o <= 0.04" 'num "$o" "<=" 0.04'
  check "seed $s: interior hexagons $h >= 0.40" 'num "$h" ">=" 0.40'
  check "seed $s: junction removals $rm_ > 0" 'num "$rm_" ">" 0'
  check "seed $s: T1s $t1 > 0" 'num "$t1" ">" 0'
done
mean() { awk '{ for (i = 1; i <= NF; i++) s += $i } END { printf "%.4f", s / NF }' <<<"$1"; }
q=$(mean "$qs")
check "seeds 1-4: interior quadrilaterals $q (mean of$qs) <= 0.04" 'num "$q" "<=" 0.04'
echo "test_remodel_island: $fails failed"
[ "$fails" = 0 ]
