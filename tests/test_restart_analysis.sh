# test_restart_analysis.sh - issue 5, item 6: analysis_node killed (SIGKILL) mid-run and
# started again picks the run up: it follows the same run id, gets the parameters from the
# periodic PARAMS, analyses the states from its start to the run's last cycle and counts
# no dropped messages (gaps are counted from the first state it sees).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_available
unshare -n bash -c '
  set -u
  . "$S/tests/lib.sh"
  netns_lo
  "$B/analysis_node" --run-id R --out "$T/a1" --publish-every 0 2>"$T/a1.err" &
  a1=$!
  wait_for "$T/a1.err" "listening on"
  # (the remodelling protocol of the configuration off: this test is about restarting the analysis)
  "$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --cycles 12000 --set run.publish_every=10 \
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
  [ $r2 = 0 ] && ok "restarted analysis_node exits 0" || { fail "exit $r2"; cat "$T/a2.err"; }
  line=$(grep "states analysed" "$T/a2.err")
  first=$(echo "$line" | sed -n "s/.*(cycles \([0-9]*\)\.\.\([0-9]*\)).*/\1/p")
  last=$(echo "$line" | sed -n "s/.*(cycles \([0-9]*\)\.\.\([0-9]*\)).*/\2/p")
  n=$(key "$T/a2" cycles_analyzed)
  [ "${first:-0}" -gt 0 ] && [ "$last" = 12000 ] && ok "followed the run from cycle $first to its end ($n states)" ||
    fail "cycles ${first:-?}..${last:-?}: $line"
  [ "$(key "$T/a2" run_id)" = R ] && ok "same run id" || fail "run_id $(key "$T/a2" run_id)"
  [ "$(key "$T/a2" dropped)" = 0 ] && ok "no dropped messages" || fail "dropped $(key "$T/a2" dropped)"
  [ -n "$first" ] && [ -n "$n" ] && [ $(( (last - first) / 10 + 1 - n )) -le 10 ] &&
    ok "states analysed from the first full PARAMS on (at most 10 skipped waiting for PARAMS)" ||
    fail "states: $n for cycles $first..$last"
  echo "test_restart_analysis: $fails failed"
  [ $fails = 0 ]
'
