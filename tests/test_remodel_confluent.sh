#!/usr/bin/env bash
# test_remodel_confluent.sh - config/confluent.yaml's protocol (docs/model.md, "Remodelled
# scenes": anneal of chi 0.07 -> params.chi over run.anneal_cycles, window from
# run.sample_from; "The confluent sampling chi": chi = K / 9) at 12x12 cells keeps
# remodelling in the sampled window (junction removals and T1s per cell per 1000 cycles > 0,
# in summary.yaml and on sim_node's progress line; at chi = 0.005, the old sampling chi, the
# same windows had none) and relaxes the square lattice's topology: in the hard regime
# (K = 0.45) quadrilaterals <= 4% and hexagons >= 40% (the quench of the old configuration,
# cycles 500-2000, held 3.5-8% quadrilaterals and 33-41% hexagons); in the soft regime
# (K = 0.2) the anneal removes the squares as well (quadrilaterals <= 4%, hexagons >= 35%),
# but the packing stays irregular: more 8+-sided cells (4-6% measured) and a shape index
# P / sqrt(A) above the hard regime's by more than 0.5 (measured 4.95 against 3.80:
# docs/model.md).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
cfg="$S/config/confluent.yaml"
run() { # K seed
  "$B/sim_node" "$cfg" --seed "$2" --no-control --set scene.nx=12 --set scene.ny=12 \
    --set params.K="$1" --set params.chi="$(awk -v k="$1" 'BEGIN { printf "%.4g", k / 9 }')" \
    --set run.publish_every=100 --set run.progress_every=1000000 \
    --lcm-url "file://$T/K$1-$2.lcmlog?mode=w" 2>"$T/K$1-$2.sim" &&
    "$B/analysis_node" --lcm-url "file://$T/K$1-$2.lcmlog?mode=r&speed=0" --out "$T/K$1-$2" \
      2>"$T/K$1-$2.err"
}
export -f run
export B S T cfg
parallel -j2 run ::: 0.45 0.2 ::: 11 1 || fail "a run or its analysis failed"
for s in 11 1; do
  for K in 0.45 0.2; do
    d="$T/K$K-$s"
    echo "K $K seed $s: window $(key "$d" first_cycle)..$(key "$d" last_cycle): <=4 sides $(classes "$d" polygon_fraction le 4), >=8 $(classes "$d" polygon_fraction ge 8), hexagons $(key "$d" hexagon_fraction), shape index $(key "$d" shape_index), removals $(key "$d" junction_removals_per_cell_per_1000), T1 $(key "$d" t1_per_cell_per_1000)"
    check "K $K seed $s: the window starts after the anneal (run.sample_from)" \
      '[ "$(key "$d" first_cycle)" = "$(key "$d" from_cycle)" ] && num "$(key "$d" from_cycle)" ">" 0'
    r=$(key "$d" junction_removals_per_cell_per_1000)
    t1=$(key "$d" t1_per_cell_per_1000)
    check "K $K seed $s: the window remodels: removals $r > 0 and T1 $t1 > 0 per cell per 1000 cycles" \
      'num "$r" ">" 0 && num "$t1" ">" 0'
    check "K $K seed $s: sim_node's progress line reports the rates" \
      'grep -q "per cell per 1000 cycles: removals [0-9.]* T1 [0-9.]*" "$T/K$K-$s.sim"'
  done
  d="$T/K0.45-$s"
  q=$(classes "$d" polygon_fraction le 4)
  h=$(key "$d" hexagon_fraction)
  check "K 0.45 seed $s: quadrilaterals $q <= 0.04" 'num "$q" "<=" 0.04'
  check "K 0.45 seed $s: hexagons $h >= 0.40" 'num "$h" ">=" 0.40'
  d="$T/K0.2-$s"
  q=$(classes "$d" polygon_fraction le 4)
  h=$(key "$d" hexagon_fraction)
  check "K 0.2 seed $s: quadrilaterals $q <= 0.04" 'num "$q" "<=" 0.04'
  check "K 0.2 seed $s: hexagons $h >= 0.35" 'num "$h" ">=" 0.35'
  qh=$(key "$T/K0.45-$s" shape_index)
  qs=$(key "$d" shape_index)
  check "seed $s: soft packing irregular (shape index $qs > $qh + 0.5)" \
    'num "$qs" ">" "$(awk -v a="$qh" "BEGIN { print a + 0.5 }")"'
done
echo "test_remodel_confluent: $fails failed"
[ "$fails" = 0 ]
