# test_analysis_confluent.sh - the confluent summary against the theory of Eq. 17-24
# (MODEL.md): with J = 0.375 the soft/hard boundary is K0 = 0.806 J = 0.302, so after
# relaxation the mean junctional tension is negative at K = 0.2 (soft) and positive at
# K = 0.45 (hard, nearly every junction under tension, close to the hexagonal value
# 2(-J + 2 K l) = 0.37 for l = 0.62).  Polygon statistics must be a distribution with a
# positive Lewis slope (larger cells have more sides), and the packing regular in the hard
# regime and irregular in the soft one (shape index, Fig. 2b).  On the quenched lattice
# (the configuration's anneal off, 1000 cycles): test_remodel_confluent has the protocol.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
for K in 0.2 0.45; do
  "$B/sim_node" "$S/config/confluent.yaml" --set params.K=$K --set scene.nx=12 --set scene.ny=12 \
    --cycles 1000 --set run.publish_every=20 --seed 2 --quiet --set run.anneal_cycles=0 --set run.sample_from=0 --set params.chi=0.005 --lcm-url "file://$T/k$K.lcmlog?mode=w" ||
    { fail "sim_node K=$K"; continue; }
  mkdir -p "$T/k$K"
  "$B/analysis_node" --lcm-url "file://$T/k$K.lcmlog?speed=0" --out "$T/k$K" --from-cycle 400 2>"$T/k$K.err" ||
    { fail "analysis K=$K"; cat "$T/k$K.err"; continue; }
  echo "K=$K: $(grep -E '^(mean_tension|mean_tension_sem|tension_positive_fraction|hexagon_fraction|shape_index|shape_index_sd|lewis_slope):' "$T/k$K/summary.yaml" | tr '\n' ' ')"
  [ "$(key "$T/k$K" scene)" = confluent ] || fail "K=$K: scene $(key "$T/k$K" scene)"
  [ "$(grep -vc "^#" "$T/k$K/profile.csv")" = 1 ] || fail "K=$K: a periodic tissue has no rows"
  awk -v s="$(key "$T/k$K" lewis_slope)" 'BEGIN { exit !(s > 0) }' || fail "K=$K: Lewis slope $(key "$T/k$K" lewis_slope)"
  sum=$(awk '/^polygon_fraction:/ { on = 1; next } on && /^  / { s += $2; next } { on = 0 } END { printf "%.12f", s }' "$T/k$K/summary.yaml")
  awk -v s="$sum" 'BEGIN { exit !(s > 1 - 1e-9 && s < 1 + 1e-9) }' && ok "K=$K: polygon fractions sum to 1" ||
    fail "K=$K: polygon fractions sum to $sum"
done
mt=$(key "$T/k0.2" mean_tension)
awk -v t="$mt" -v e="$(key "$T/k0.2" mean_tension_sem)" 'BEGIN { exit !(t < 0 && t + 5 * e < 0) }' &&
  ok "K = 0.2 < K0: soft regime, mean tension $mt < 0" || fail "K = 0.2: mean tension $mt not negative"
mt=$(key "$T/k0.45" mean_tension)
awk -v t="$mt" 'BEGIN { exit !(t > 0.3 && t < 0.45) }' && ok "K = 0.45 > K0: hard regime, mean tension $mt" ||
  fail "K = 0.45: mean tension $mt outside (0.3, 0.45)"
pf=$(key "$T/k0.45" tension_positive_fraction)
awk -v f="$pf" 'BEGIN { exit !(f > 0.9) }' && ok "K = 0.45: $pf of junctions under tension" ||
  fail "K = 0.45: positive fraction $pf"
# Fig. 2b: regular packing in the hard regime (shape index P / sqrt(A) near the regular
# hexagon's 3.722, narrow), irregular in the soft one
sh=$(key "$T/k0.45" shape_index); shs=$(key "$T/k0.45" shape_index_sd)
ss=$(key "$T/k0.2" shape_index); sss=$(key "$T/k0.2" shape_index_sd)
awk -v p="$sh" -v s="$shs" 'BEGIN { exit !(p > 3.72 && p < 3.9 && s < 0.15) }' &&
  ok "K = 0.45: regular packing, shape index $sh +- $shs" || fail "K = 0.45: shape index $sh +- $shs"
awk -v h="$sh" -v hs="$shs" -v p="$ss" -v s="$sss" 'BEGIN { exit !(p > h + 0.3 && s > 2 * hs) }' &&
  ok "K = 0.2: irregular packing, shape index $ss +- $sss" || fail "K = 0.2: shape index $ss +- $sss against $sh +- $shs"
echo "test_analysis_confluent: $fails failed"
[ "$fails" = 0 ]
