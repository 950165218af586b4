# test_analysis_window.sh - analysis_node's window checks (analysis_node/window.h): on stderr
# and in summary.yaml's `warnings:` list it says when the window starts before the burn-in
# that MSER-5 detects, and when it is shorter than 20 autocorrelation times; a long
# stationary window gets no warning.  Confluent 12x12 (K = 0.45, seed 3):
#  - states every 20 cycles, cycles 500..6000: no warnings (`warnings: []`);
#  - the same run from cycle 0 (the square lattice relaxing): mean_tension starts before
#    the detected burn-in, which ends in cycles 20..500 (the polygon counts settle later,
#    so suggested_from_cycle, the latest over the estimates, is up to 1000);
#  - states every cycle, cycles 500..650 (151 states; tau_int of the mean tension ~15
#    cycles): shorter than 20 autocorrelation times, but no burn-in warning.
# The run is a fixture: how long the square lattice takes to relax at chi = 0.005 varies from
# seed to seed (the mean tension's detected burn-in ended at cycle 100-2300 in 26 runs of seeds
# 5-14: the earlier program, and today's with either generator), so the seed is one whose run
# has these properties.  It was 5 until the re-baseline of 2026-12-15 (docs/numerics.md),
# after which seed 5 relaxes until cycle 1500; with the earlier program seeds 2 and 8 failed
# here as 5 does now.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
sim() { # log publish_every cycles
  "$B/sim_node" "$S/config/confluent.yaml" --set scene.nx=12 --set scene.ny=12 --seed 3 --set run.anneal_cycles=0 --set run.sample_from=0 --set params.chi=0.005 \
    --set run.publish_every=$2 --cycles $3 --quiet --lcm-url "file://$T/$1?mode=w" ||
    fail "sim_node $1"
}
an() { # dir log from [to]
  "$B/analysis_node" --lcm-url "file://$T/$2?mode=r&speed=0" --out "$T/$1" --from-cycle $3 \
    ${4:+--to-cycle $4} 2>"$T/$1.err" || fail "analysis_node $1 (exit $?)"
}
sim every20.lcmlog 20 6000 &
p1=$!
sim every1.lcmlog 1 650
wait $p1
an long every20.lcmlog 500
check "long stationary window: no warning on stderr" '! grep -q warning "$T/long.err"'
check "long stationary window: warnings: [] in summary.yaml" 'grep -qx "warnings: \[\]" "$T/long/summary.yaml"'
check "long window: tau_int and burn-in reported" \
  '[ -n "$(key "$T/long" mean_tension_tau_int_cycles)" ] && [ "$(key "$T/long" suggested_from_cycle)" = -1 ]'

an early every20.lcmlog 0
check "from cycle 0: mean_tension starts before the detected burn-in (stderr)" \
  'grep -q "warning: mean_tension: window starts before the detected burn-in" "$T/early.err"'
check "from cycle 0: the warning is in summary.yaml" \
  'sed -n "/^warnings:/,\$p" "$T/early/summary.yaml" | grep -q "mean_tension: window starts before the detected burn-in"'
mbc=$(key "$T/early" mean_tension_burn_in_cycle) sfc=$(key "$T/early" suggested_from_cycle)
check "from cycle 0: mean tension's burn-in ends at cycle $mbc, in 20..500" '[ "$mbc" -ge 20 ] && [ "$mbc" -le 500 ]'
check "from cycle 0: suggested_from_cycle $sfc (the latest estimate's) in $mbc..1000" \
  '[ "$sfc" -ge "$mbc" ] && [ "$sfc" -le 1000 ]'

an short every1.lcmlog 500 650
check "151 states: shorter than 20 autocorrelation times (stderr)" \
  'grep -q "warning: mean_tension: window of 151 states is shorter than 20 autocorrelation times" "$T/short.err"'
check "151 states: the warning is in summary.yaml" \
  'sed -n "/^warnings:/,\$p" "$T/short/summary.yaml" | grep -q "mean_tension: window of 151 states is shorter"'
check "151 states after the burn-in: no burn-in warning" '! grep -q "mean_tension: window starts before" "$T/short.err"'
"$B/analysis_node" --lcm-url "file://$T/every1.lcmlog?mode=r&speed=0" --out "$T/bad" --from-cycle 600 \
  --to-cycle 500 2>"$T/bad.err"
rc=$?
check "--to-cycle before --from-cycle: usage error (exit $rc)" \
  '[ "$rc" = 2 ] && grep -q "to-cycle 500 is before --from-cycle 600" "$T/bad.err"'
[ "$fails" = 0 ] || { for f in "$T"/*.err; do echo "== $f"; cat "$f"; done; }
echo "test_analysis_window: $fails failed"
[ "$fails" = 0 ]
