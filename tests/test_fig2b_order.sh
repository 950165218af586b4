# test_fig2b_order.sh - Fig. 2b's hard regime from its config file (config/hexagonal_order.yaml):
# deep in the hard regime (K = 0.5, J = 0.375) a confluent monolayer orders from the square
# lattice into mostly hexagons when chi is annealed (run.anneal_chi -> params.chi over
# run.anneal_cycles), while the same cycles at constant chi leave the quenched glass
# (docs/model.md, "Ordering from the square lattice").  Both runs go through sim_node and
# analysis_node, in parallel.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
run() { # name, extra --set
  "$B/sim_node" "$S/config/hexagonal_order.yaml" --quiet --lcm-url "file://$T/$1.lcmlog?mode=w" "${@:2}" &&
    mkdir -p "$T/$1" &&
    "$B/analysis_node" --lcm-url "file://$T/$1.lcmlog?speed=0" --out "$T/$1" --from-cycle 100000 2>"$T/$1.err"
}
run annealed & pa=$!
run quenched --set run.anneal_cycles=0 & pq=$!
wait $pa || fail "annealed run or its analysis"
wait $pq || fail "quenched run or its analysis"
for r in annealed quenched; do
  echo "$r: $(grep -E '^(hexagon_fraction|mean_tension|tension_positive_fraction|cycles_analyzed):' "$T/$r/summary.yaml" | tr '\n' ' ')"
done
ha=$(key "$T/annealed" hexagon_fraction)
hq=$(key "$T/quenched" hexagon_fraction)
[ "$(key "$T/annealed" cycles_analyzed)" = 11 ] || fail "annealed: $(key "$T/annealed" cycles_analyzed) states analysed, expected 11 (cycles 100000..110000)"
awk -v h="$ha" 'BEGIN { exit !(h >= 0.5) }' && ok "annealed: mostly hexagons ($ha >= 0.5)" ||
  fail "annealed: hexagon fraction $ha < 0.5"
awk -v a="$ha" -v q="$hq" 'BEGIN { exit !(q <= a - 0.1) }' && ok "quenched at chi = 0.03: glass ($hq <= $ha - 0.1)" ||
  fail "quenched hexagon fraction $hq not below the annealed $ha by 0.1"
for r in annealed quenched; do
  pf=$(key "$T/$r" tension_positive_fraction)
  awk -v f="$pf" 'BEGIN { exit !(f > 0.9) }' && ok "$r: hard regime, $pf of junctions under tension" ||
    fail "$r: only $pf of junctions under tension"
done
echo "test_fig2b_order: $fails failed"
[ "$fails" = 0 ]
