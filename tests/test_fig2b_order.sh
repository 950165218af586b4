# test_fig2b_order.sh - Fig. 2b's hard regime from its config file (config/hexagonal_order.yaml):
# deep in the hard regime (K = 0.5, J = 0.375) a confluent monolayer orders from the square
# lattice into mostly hexagons when chi is annealed (run.anneal_chi -> params.chi over
# run.anneal_cycles), while the same cycles at constant chi leave the quenched glass
# (docs/model.md, "Ordering from the square lattice").  Both runs go through sim_node and
# analysis_node.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
run() { # name, extra --set
  "$B/sim_node" "$S/config/hexagonal_order.yaml" --quiet --lcm-url "file://$T/$1.lcmlog?mode=w" "${@:2}" &&
    mkdir -p "$T/$1" &&
    "$B/analysis_node" --lcm-url "file://$T/$1.lcmlog?speed=0" --out "$T/$1" --from-cycle 100000 2>"$T/$1.err"
}
# two seeds of each, two runs at a time (one seed's hexagon fraction scatters by ~0.1)
run annealed1 --seed 1 & p1=$!
run quenched1 --seed 1 --set run.anneal_cycles=0 & p2=$!
wait $p1 || fail "annealed run 1 or its analysis"
wait $p2 || fail "quenched run 1 or its analysis"
run annealed2 --seed 2 & p1=$!
run quenched2 --seed 2 --set run.anneal_cycles=0 & p2=$!
wait $p1 || fail "annealed run 2 or its analysis"
wait $p2 || fail "quenched run 2 or its analysis"
for r in annealed1 annealed2 quenched1 quenched2; do
  echo "$r: $(grep -E '^(hexagon_fraction|mean_tension|tension_positive_fraction|cycles_analyzed):' "$T/$r/summary.yaml" | tr '\n' ' ')"
  [ "$(key "$T/$r" cycles_analyzed)" = 11 ] ||
    fail "$r: $(key "$T/$r" cycles_analyzed) states analysed, expected 11 (cycles 100000..110000)"
  pf=$(key "$T/$r" tension_positive_fraction)
  awk -v f="$pf" 'BEGIN { exit !(f > 0.9) }' && ok "$r: hard regime, $pf of junctions under tension" ||
    fail "$r: only $pf of junctions under tension"
done
for s in 1 2; do
  h=$(key "$T/annealed$s" hexagon_fraction)
  awk -v h="$h" 'BEGIN { exit !(h >= 0.5) }' && ok "annealed, seed $s: mostly hexagons ($h >= 0.5)" ||
    fail "annealed, seed $s: hexagon fraction $h < 0.5"
done
ha=$(awk -v a="$(key "$T/annealed1" hexagon_fraction)" -v b="$(key "$T/annealed2" hexagon_fraction)" 'BEGIN { print (a + b) / 2 }')
hq=$(awk -v a="$(key "$T/quenched1" hexagon_fraction)" -v b="$(key "$T/quenched2" hexagon_fraction)" 'BEGIN { print (a + b) / 2 }')
awk -v a="$ha" -v q="$hq" 'BEGIN { exit !(q <= a - 0.1) }' &&
  ok "quenched at chi = 0.03: a glass (mean hexagon fraction $hq <= $ha - 0.1)" ||
  fail "quenched mean hexagon fraction $hq not below the annealed $ha by 0.1"
echo "test_fig2b_order: $fails failed"
[ "$fails" = 0 ]
