# test_fig2c_boundary.sh - Fig. 2c: the soft/hard boundary (mean junctional tension T = 0) is a
# line through the origin in the (J, K) plane, K = k J (Eq. 24: k = 0.806 for hexagons; this
# model measures k = 0.71, docs/figures.md).  At two adhesions four times apart, K 20% below
# 0.71 J gives T < 0 and K 20% above gives T > 0, each by more than 5 standard errors.
# Measured as docs/figures.md has it, on the quenched lattice (cycles 500-2000): the
# configuration's anneal and sampling window are switched off here (docs/model.md,
# "Remodelled scenes"; the boundary on the remodelled state is issue 10, item 3).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
run() { # J K
  local d="$T/J$1-K$2"
  mkdir -p "$d"
  "$B/sim_node" "$S/config/confluent.yaml" --set params.J=$1 --set params.K=$2 --set scene.nx=12 \
    --set scene.ny=12 --cycles 2000 --set run.publish_every=20 --seed 3 --quiet --set run.anneal_cycles=0 --set run.sample_from=0 \
    --lcm-url "file://$d.lcmlog?mode=w" &&
    "$B/analysis_node" --lcm-url "file://$d.lcmlog?speed=0" --out "$d" --from-cycle 500 2>"$d.err"
}
for J in 0.15 0.375; do
  lo=$(awk -v j=$J 'BEGIN { printf "%.4f", 0.8 * 0.71 * j }')
  hi=$(awk -v j=$J 'BEGIN { printf "%.4f", 1.2 * 0.71 * j }')
  run $J $lo & p1=$!
  run $J $hi & p2=$!
  wait $p1 || fail "J=$J K=$lo: run or analysis"
  wait $p2 || fail "J=$J K=$hi: run or analysis"
  tl=$(key "$T/J$J-K$lo" mean_tension); el=$(key "$T/J$J-K$lo" mean_tension_sem)
  th=$(key "$T/J$J-K$hi" mean_tension); eh=$(key "$T/J$J-K$hi" mean_tension_sem)
  awk -v t="$tl" -v e="$el" 'BEGIN { exit !(t + 5 * e < 0) }' &&
    ok "J=$J, K=$lo (0.8 x 0.71 J): soft, T = $tl +- $el" || fail "J=$J, K=$lo: T = $tl +- $el, expected < 0"
  awk -v t="$th" -v e="$eh" 'BEGIN { exit !(t - 5 * e > 0) }' &&
    ok "J=$J, K=$hi (1.2 x 0.71 J): hard, T = $th +- $eh" || fail "J=$J, K=$hi: T = $th +- $eh, expected > 0"
done
echo "test_fig2c_boundary: $fails failed"
[ "$fails" = 0 ]
