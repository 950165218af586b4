# test_end_to_end.sh - issue 5, items 4 and 6: scripts/launch starts sim_node, analysis_node
# and lcm-logger in a private network namespace (it creates it: unshare -n) and stops them
# when the run ends; the log replayed with scripts/replay (lcm-logplayer into analysis_node,
# again in a private namespace) reproduces profile.csv byte for byte; nothing is dropped at
# the default rate.  Then a long run steered live through the wrapper DIR/simctl (nsenter
# into launch's namespace) and stopped with SIGINT (Ctrl-C): all three processes end, the
# outputs are written, the log holds the change (PARAMS revision 1) and the reply.
set -u
set -m # job control: a background launch must not ignore SIGINT
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C EPI_BUILD_DIR="$B"
netns_available

# 1. a run that ends by itself
# (the configuration's remodelling protocol off: the test is about the nodes together)
"$S/scripts/launch" "$S/config/island.yaml" --out "$T/run" --set scene.radius=4 --cycles 1500 \
  --set run.anneal_cycles=0 --set run.sample_from=0 \
  --set run.publish_every=10 --run-id E2E >"$T/launch.out" 2>&1
rc=$?
[ "$rc" = 0 ] && ok "launch exits 0 when the run ends" || { fail "launch exit $rc"; cat "$T/launch.out"; }
grep -q "log .*run.lcmlog" "$T/launch.out" && ok "launch says where the log goes" || fail "no log line"
[ -s "$T/run/run.lcmlog" ] && ok "log written" || fail "no log"
[ -s "$T/run/profile.csv" ] && ok "profile.csv written" || fail "no profile.csv"
[ "$(key "$T/run" dropped)" = 0 ] && ok "no dropped messages live" || fail "dropped: $(key "$T/run" dropped)"
[ "$(key "$T/run" cycles_analyzed)" = 151 ] && ok "151 states analysed live" ||
  fail "states analysed live: $(key "$T/run" cycles_analyzed)"

"$S/scripts/replay" "$T/run/run.lcmlog" --out "$T/replay" --run-id E2E >"$T/replay.out" 2>&1 ||
  { fail "replay exit $?"; cat "$T/replay.out"; }
cmp -s <(grep -v "^#" "$T/run/profile.csv") <(grep -v "^#" "$T/replay/profile.csv") && ok "replayed log reproduces profile.csv (below its header)" ||
  { fail "profile.csv differs after replay"; diff "$T/run/profile.csv" "$T/replay/profile.csv" | head -5; }
[ "$(key "$T/replay" dropped)" = 0 ] && ok "no drops in the replay" || fail "replay dropped $(key "$T/replay" dropped)"

# 2. a long run, steered, then Ctrl-C
"$S/scripts/launch" "$S/config/island.yaml" --out "$T/long" --set scene.radius=4 --cycles 100000000 \
  --set run.anneal_cycles=0 --set run.sample_from=0 \
  --run-id LONG >"$T/long.out" 2>&1 &
lp=$!
for _ in $(seq 100); do [ -x "$T/long/simctl" ] && grep -q "listening" "$T/long/analysis_node.log" 2>/dev/null && break; sleep 0.05; done
for _ in $(seq 50); do "$T/long/simctl" --timeout 0.3 get run.id >/dev/null 2>&1 && break; done # sim_node is up
out=$("$T/long/simctl" --timeout 5 set params.K 0.3 2>&1)
case "$out" in *"ok: run LONG"*"revision 1"*) ok "steered through DIR/simctl: $out" ;; *) fail "simctl via the wrapper: $out" ;; esac
sleep 0.5
kill -INT $lp
for _ in $(seq 200); do kill -0 $lp 2>/dev/null || break; sleep 0.05; done
if kill -0 $lp 2>/dev/null; then fail "launch still running 10 s after SIGINT"; kill -KILL -- -$lp; fi
wait $lp; rc=$?
[ "$rc" = 130 ] && ok "launch exits 130 after Ctrl-C" || { fail "launch exit $rc after SIGINT"; cat "$T/long.out"; }
left=$(pgrep -f "$T/long" | grep -v "^$$\$" || true)
[ -z "$left" ] && ok "no process of the run left" || fail "left running: $(ps -o pid,args -p $left | tail -n +2)"
[ -s "$T/long/summary.yaml" ] && ok "analysis wrote its outputs on the way out" || fail "no summary.yaml"
grep -qa "EPI_REPLY" "$T/long/run.lcmlog" && ok "the log holds the reply" || fail "no REPLY in the log"
grep -q "interrupted by signal" "$T/long/sim_node.log" && ok "sim_node published its last state and stopped" ||
  fail "sim_node.log: $(tail -2 "$T/long/sim_node.log")"
echo "test_end_to_end: $fails failed"
[ "$fails" = 0 ]
