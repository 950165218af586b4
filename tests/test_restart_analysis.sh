# test_restart_analysis.sh - issue 5, item 6: analysis_node killed (SIGKILL) mid-run and
# started again picks the run up: it follows the same run id, gets the parameters from the
# periodic PARAMS and analyses the states from its start to the run's last cycle.  The
# states published before it started are lost to it and counted so (issue 15: gaps are
# counted from the stream's seq 0, not from the first state it sees), with exit status 4.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_private
d0=$(netns_udp_drops)
"$B/analysis_node" --run-id R --out "$T/a1" --publish-every 0 2>"$T/a1.err" &
a1=$!
wait_for "$T/a1.err" "listening on"
# (the remodelling protocol of the configuration off: this test is about restarting the analysis;
# 24000 cycles, ~4.5 s on a quiet host, so that the run outlasts the restarted analysis_node's
# start at ~1.3 s under load: 12000 ended before it on a loaded host once the substrate got
# faster, issue 13)
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --cycles 24000 --set run.publish_every=10 \
  --set run.params_every=100 --set run.id=R --set run.anneal_cycles=0 --set run.sample_from=0 \
  --quiet &
sim=$!
sleep 1
kill -KILL $a1; wait $a1 2>/dev/null
kill -0 $sim 2>/dev/null && ok "analysis_node killed while the run goes on" || fail "run ended too early"
sleep 0.3
"$B/analysis_node" --run-id R --out "$T/a2" --publish-every 0 2>"$T/a2.err" &
a2=$!
wait $sim; rs=$?
[ $rs = 0 ] && ok "run finished" || fail "sim_node exit $rs"
sleep 0.5
kill -TERM $a2; wait $a2; r2=$?
[ $r2 = 4 ] && ok "restarted analysis_node exits 4 (states lost before its start)" || { fail "exit $r2"; cat "$T/a2.err"; }
line=$(grep "states analysed" "$T/a2.err")
first=$(echo "$line" | sed -n "s/.*(cycles \([0-9]*\)\.\.\([0-9]*\)).*/\1/p")
last=$(echo "$line" | sed -n "s/.*(cycles \([0-9]*\)\.\.\([0-9]*\)).*/\2/p")
n=$(key "$T/a2" cycles_analyzed)
[ "${first:-0}" -gt 0 ] && [ "$last" = 24000 ] && ok "followed the run from cycle $first to its end ($n states)" ||
  fail "cycles ${first:-?}..${last:-?}: $line"
[ "$(key "$T/a2" run_id)" = R ] && ok "same run id" || fail "run_id $(key "$T/a2" run_id)"
# the first states it received may wait for PARAMS (at most 10, below): the loss is the
# states before the first received, between first/10 - 10 and first/10, plus at most the
# datagrams this namespace's kernel dropped (a loaded host drops some mid-stream)
lost=$(key "$T/a2" states_lost) drops=$(( $(netns_udp_drops) - d0 ))
[ -n "$first" ] && [ "$(key "$T/a2" dropped)" = "$lost" ] && [ "$(key "$T/a2" states_published)" = 2401 ] &&
  [ $(( $(key "$T/a2" states_received) + lost )) = 2401 ] && [ "$lost" -le $((first / 10 + drops)) ] &&
  [ "$lost" -ge $((first / 10 - 10)) ] &&
  ok "the $lost states before its first counted as lost, of 2401 published (first analysed: cycle $first; kernel drops $drops)" ||
  fail "lost $lost, dropped $(key "$T/a2" dropped), published $(key "$T/a2" states_published), received $(key "$T/a2" states_received) (first cycle ${first:-?}, kernel drops $drops)"
[ -n "$first" ] && [ -n "$n" ] && [ $(( (last - first) / 10 + 1 - n )) -le $((10 + drops)) ] &&
  ok "states analysed from the first full PARAMS on (at most 10 skipped waiting for PARAMS, $drops dropped by the kernel)" ||
  fail "states: $n for cycles $first..$last (kernel drops $drops)"
echo "test_restart_analysis: $fails failed"
[ $fails = 0 ]
