# test_isolation.sh - issue 5, item 2: two runs with different run ids on one LCM network
# and one prefix stay apart (private network namespace).  simctl addressed to run A
# changes only A; without --run-id simctl refuses to steer while two runs are up; an
# analysis_node told to follow B analyses only B's states and counts A's as other runs.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_private
"$B/analysis_node" --run-id B --out "$T/an" --publish-every 0 2>"$T/an.err" &
an=$!
wait_for "$T/an.err" "listening on"
common="$S/config/island.yaml --set scene.radius=4 --set run.cycles=1000 --set run.publish_every=10 --quiet --paused --set run.anneal_cycles=0 --set run.sample_from=0"
"$B/sim_node" $common --set run.id=A --seed 1 & a=$!
"$B/sim_node" $common --set run.id=B --seed 2 & b=$!
for i in $(seq 50); do "$B/simctl" --run-id A --timeout 0.2 get run.id >/dev/null 2>&1 &&
  "$B/simctl" --run-id B --timeout 0.2 get run.id >/dev/null 2>&1 && break; done
out=$("$B/simctl" --run-id A set params.K 0.6 2>&1) && case "$out" in *"run A"*"revision 1"*) ok "A changed: $out";; *) fail "A: $out";; esac
out=$("$B/simctl" --run-id B get params.K 2>&1)
case "$out" in *"run B"*"revision 0"*"params.K = 0.45"*) ok "B untouched: $(echo $out | head -c 80)";; *) fail "B: $out";; esac
out=$("$B/simctl" --run-id A get params.K 2>&1)
case "$out" in *"params.K = 0.6"*) ok "A has K 0.6";; *) fail "A: $out";; esac
out=$("$B/simctl" set params.K 0.1 2>&1); rc=$?
[ $rc = 1 ] && case "$out" in *"2 runs are up"*) true;; *) false;; esac && ok "no --run-id with two runs up: refused ($out)" || fail "exit $rc: $out"
for r in A B; do "$B/simctl" --run-id $r get params.K 2>&1 | grep -q "revision $([ $r = A ] && echo 1 || echo 0)" ||
  fail "run $r revision changed by the unaddressed request"; done
"$B/simctl" --run-id A resume >/dev/null && "$B/simctl" --run-id B resume >/dev/null || fail "resume"
wait $a; ra=$?; wait $b; rb=$?
[ $ra = 0 ] && [ $rb = 0 ] && ok "both runs finish" || fail "exit A $ra, B $rb"
sleep 0.5
kill -TERM $an; wait $an
[ "$(key "$T/an" cycles_analyzed)" = 101 ] && ok "analysis followed B only (101 states)" || fail "states analysed: $(key "$T/an" cycles_analyzed)"
[ "$(key "$T/an" run_id)" = B ] && ok "summary names run B" || fail "run_id: $(key "$T/an" run_id)"
n=$(key "$T/an" other_run_messages); [ "${n:-0}" -ge 101 ] && ok "A messages counted as other run ($n)" || fail "other_run_messages: $n"
[ "$(key "$T/an" dropped)" = 0 ] && ok "nothing dropped" || fail "dropped: $(key "$T/an" dropped)"
echo "test_isolation: $fails failed"
[ $fails = 0 ]
