# test_fig2c_boundary.sh - Fig. 2c: the soft/hard boundary (mean junctional tension T = 0) is a
# line through the origin in the (J, K) plane, K = k J, and Eq. 24 predicts it from the
# tissue's own packing (docs/figures.md).  At two adhesions J = 0.15 and 0.375:
#  - K 20% below 0.71 J gives T < 0 and K 20% above gives T > 0, each by more than 5
#    standard errors (the proportionality);
#  - the boundary, interpolated linearly between K = 0.95 and 1.05 x 0.71 J (where T changes
#    sign), lies within 5% of K0_eff = 3 J / q from the measured shape index q there
#    (summary.yaml's k0_effective, interpolated the same way), and within 15% of the hexagon
#    line K0 = 0.806 J (k0_hexagon), which it misses by ~11% because the packing is not
#    hexagonal.
# Measured on the quenched lattice (cycles 500-2000), as docs/figures.md has it: the
# configuration's anneal and sampling window are switched off here (docs/model.md,
# "Remodelled scenes").
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
run() { # J K
  local d="$T/J$1-K$2"
  mkdir -p "$d"
  "$B/sim_node" "$S/config/confluent.yaml" --set params.J=$1 --set params.K=$2 --set scene.nx=12 \
    --set scene.ny=12 --cycles 2000 --set run.publish_every=20 --seed 3 --quiet --set run.anneal_cycles=0 --set run.sample_from=0 --set params.chi=0.005 \
    --lcm-url "file://$d.lcmlog?mode=w" &&
    "$B/analysis_node" --lcm-url "file://$d.lcmlog?speed=0" --out "$d" --from-cycle 500 2>"$d.err"
}
kof() { awk -v j=$1 -v f=$2 'BEGIN { printf "%.4f", f * 0.71 * j }'; }
for J in 0.15 0.375; do
  pids=()
  for f in 0.8 0.95 1.05 1.2; do
    run $J "$(kof $J $f)" & pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p" || fail "J=$J: a run or its analysis failed"; done
  lo=$(kof $J 0.8) hi=$(kof $J 1.2) a=$(kof $J 0.95) b=$(kof $J 1.05)
  tl=$(key "$T/J$J-K$lo" mean_tension); el=$(key "$T/J$J-K$lo" mean_tension_sem)
  th=$(key "$T/J$J-K$hi" mean_tension); eh=$(key "$T/J$J-K$hi" mean_tension_sem)
  awk -v t="$tl" -v e="$el" 'BEGIN { exit !(t + 5 * e < 0) }' &&
    ok "J=$J, K=$lo (0.8 x 0.71 J): soft, T = $tl +- $el" || fail "J=$J, K=$lo: T = $tl +- $el, expected < 0"
  awk -v t="$th" -v e="$eh" 'BEGIN { exit !(t - 5 * e > 0) }' &&
    ok "J=$J, K=$hi (1.2 x 0.71 J): hard, T = $th +- $eh" || fail "J=$J, K=$hi: T = $th +- $eh, expected > 0"
  ta=$(key "$T/J$J-K$a" mean_tension) tb=$(key "$T/J$J-K$b" mean_tension)
  qa=$(key "$T/J$J-K$a" shape_index) qb=$(key "$T/J$J-K$b" shape_index)
  ea=$(key "$T/J$J-K$a" k0_effective) eb=$(key "$T/J$J-K$b" k0_effective)
  hex=$(key "$T/J$J-K$a" k0_hexagon)
  # T = 0 between K = a and b: weight w of b; the same weight for q and K0_eff
  read -r kz qz ez < <(awk -v a=$a -v b=$b -v ta=$ta -v tb=$tb -v qa=$qa -v qb=$qb -v ea=$ea -v eb=$eb \
    'BEGIN { if (ta >= 0 || tb <= 0) { print "nan nan nan"; exit }
             w = -ta / (tb - ta); printf "%.5f %.4f %.5f\n", a + w * (b - a), qa + w * (qb - qa), ea + w * (eb - ea) }')
  [ "$kz" != nan ] && ok "J=$J: T changes sign between K=$a (T=$ta) and K=$b (T=$tb)" ||
    fail "J=$J: T does not change sign between K=$a (T=$ta) and K=$b (T=$tb)"
  awk -v k=$kz -v e=$ez 'BEGIN { d = (k - e) / e; exit !(d < 0.05 && d > -0.05) }' &&
    ok "J=$J: boundary K=$kz within 5% of K0_eff=$ez (q=$qz)" ||
    fail "J=$J: boundary K=$kz vs K0_eff=$ez (q=$qz): more than 5% apart"
  awk -v k=$kz -v h=$hex 'BEGIN { d = (k - h) / h; exit !(d < 0.15 && d > -0.15) }' &&
    ok "J=$J: boundary K=$kz within 15% of the hexagon line K0=$hex" ||
    fail "J=$J: boundary K=$kz vs hexagon K0=$hex: more than 15% apart"
done
echo "test_fig2c_boundary: $fails failed"
[ "$fails" = 0 ]
