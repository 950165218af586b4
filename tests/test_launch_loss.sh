# test_launch_loss.sh - issue 15, item 1: a launch whose analysis falls behind accounts for
# every state.  The reproduction was `scripts/launch config/confluent.yaml --set
# scene.nx=32 --set scene.ny=32 --set run.publish_every=1 --cycles 2000`: 276 of 2001 states
# analysed, "dropped: 0", exit 0 (the queue was thrown away on SIGTERM).  Here the same at
# 12 x 12 cells and 300 cycles (301 states; the analysis is several times slower than the
# simulation, so a backlog builds up):
#   1. launch lets analysis_node drain its queue (--drain 120, for a loaded machine): all 301 states analysed, none lost, exit 0;
#   2. with --drain 0 (and 3000 cycles) the queue is counted, not analysed: states_unanalysed
#      > 0, and analysed + unanalysed + lost = published = 3001; launch says so and exits 4;
#   3. Ctrl-C while the analysis drains a long backlog stops everything within 2 s, with
#      the rest counted as unanalysed.
set -u
set -m # job control: a background launch must not ignore SIGINT
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C EPI_BUILD_DIR="$B"
netns_available
run=("$S/scripts/launch" "$S/config/confluent.yaml" --set scene.nx=12 --set scene.ny=12
  --set run.publish_every=1 --set run.anneal_cycles=0 --set run.sample_from=0 --set params.chi=0.005 --cycles 300)
sum() { echo $(( $(key "$1" states_analysed) + $(key "$1" states_unanalysed) + $(key "$1" states_lost) )); }

# 1. drained
"${run[@]}" --out "$T/a" --run-id A --drain 120 >"$T/a.out" 2>&1
rc=$?
[ "$rc" = 0 ] && [ "$(key "$T/a" states_analysed)" = 301 ] && [ "$(key "$T/a" states_lost)" = 0 ] &&
  [ "$(key "$T/a" states_published)" = 301 ] && [ "$(key "$T/a" states_unanalysed)" = 0 ] &&
  ok "drained: all 301 states analysed, none lost, exit 0" ||
  { fail "drained: exit $rc, analysed $(key "$T/a" states_analysed), lost $(key "$T/a" states_lost), published $(key "$T/a" states_published)"; tail -5 "$T/a.out"; }
echo "note: $(grep "drained the queue in" "$T/a/analysis_node.log" || echo "the analysis kept up: nothing to drain")"

# 2. not drained: counted.  (3000 cycles: since issue 15's item 2 a 12 x 12 state is analysed
# in about 4 cycles' time, so the backlog of 300 cycles no longer outlasts the 0.5 s launch
# waits after sim_node ends; bench_analysis --cells 144)
"${run[@]}" --out "$T/b" --run-id B --drain 0 --cycles 3000 >"$T/b.out" 2>&1
rc=$?
un=$(key "$T/b" states_unanalysed)
[ "$rc" = 4 ] && [ "${un:-0}" -gt 0 ] && [ "$(key "$T/b" states_published)" = 3001 ] && [ "$(sum "$T/b")" = 3001 ] &&
  ok "--drain 0: $un states received but not analysed, $(key "$T/b" states_analysed) analysed, $(key "$T/b" states_lost) lost, of 3001; exit 4" ||
  { fail "--drain 0: exit $rc, unanalysed ${un:-?}, published $(key "$T/b" states_published), analysed+unanalysed+lost $(sum "$T/b")"; tail -5 "$T/b.out"; }
grep -q "launch: of 3001 states published, analysis_node received .* ${un:-x} received but not analysed" "$T/b.out" &&
  ok "launch reports the numbers" || { fail "no launch report"; tail -3 "$T/b.out"; }

# 3. Ctrl-C during a long drain
"${run[@]}" --out "$T/c" --run-id C --cycles 1500 >"$T/c.out" 2>&1 &
lp=$!
for _ in $(seq 600); do grep -q "run C done" "$T/c.out" 2>/dev/null && break; grep -q "sim_node: done" "$T/c/sim_node.log" 2>/dev/null && break; sleep 0.1; done
sleep 0.8 # sim_node has ended: launch waits for the draining analysis
t0=$(date +%s%N)
kill -INT $lp
for _ in $(seq 100); do kill -0 $lp 2>/dev/null || break; sleep 0.02; done
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
if kill -0 $lp 2>/dev/null; then fail "launch still running 2 s after Ctrl-C"; kill -KILL -- -$lp; fi
wait $lp; rc=$?
[ "$ms" -le 2000 ] && ok "Ctrl-C during the drain: everything stopped in $ms ms" || fail "stopped in $ms ms"
[ "$(key "$T/c" states_published)" = 1501 ] && [ "$(sum "$T/c")" = 1501 ] &&
  ok "the rest counted: $(key "$T/c" states_analysed) analysed, $(key "$T/c" states_unanalysed) not analysed, $(key "$T/c" states_lost) lost, of 1501 (exit $rc)" ||
  { fail "after Ctrl-C: published $(key "$T/c" states_published), sum $(sum "$T/c") (exit $rc)"; tail -5 "$T/c.out"; }
left=$(pgrep -f "$T/c" | grep -v "^$$\$" || true)
[ -z "$left" ] && ok "no process of the run left" || fail "left running: $(ps -o pid,args -p $left | tail -n +2)"
echo "test_launch_loss: $fails failed"
[ "$fails" = 0 ]
