# test_restart_get.sh - issue 15, item 1: an analysis_node started late on a live bus asks
# sim_node for the parameters in force (a control `get`, as simctl sends) instead of waiting
# for the next PARAMS, which here never comes (run.params_every = 0: PARAMS at the start
# only).  Every state it receives is analysed, the states published before its first are
# counted as lost (exit 4), and the revision's configuration is the one PARAMS carried (the
# same SHA-256 as the analysis of the run's own record).  Against a sim_node that does not
# answer (--no-control) it says so after its timeout and goes on without the parameters.
# In a private network namespace.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_private
# (20000 cycles, some seconds even on a fast host: the run must still be going when the
# late analysis subscribes, 0.7 s in)
sim() { # sim RECORD [options]: the island run, PARAMS only at its start
  local rec=$1
  shift
  "$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --cycles 20000 \
    --set run.publish_every=10 --set run.params_every=0 --set run.id=R \
    --set run.anneal_cycles=0 --set run.sample_from=0 --quiet --record "$rec" "$@"
}
d0=$(netns_udp_drops)
sim "$T/run.lcmlog" &
s=$!
sleep 0.7 # the run is under way: its PARAMS went out before this analysis starts
"$B/analysis_node" --run-id R --out "$T/a" --publish-every 0 --status-every 0 2>"$T/a.err" &
a=$!
wait $s; rs=$?
sleep 0.5
kill -TERM $a; wait $a; ra=$?
check "sim_node finished (exit $rs)" "[ $rs = 0 ]"
grep -q "from a control get" "$T/a.err" && ok "asked sim_node for the parameters (control get)" ||
  { fail "no control get in its stderr"; cat "$T/a.err"; }
! grep -q "never received" "$T/a.err" && [ "$(key "$T/a" states_received)" = "$(key "$T/a" states_analysed)" ] &&
  ok "every state received analysed ($(key "$T/a" states_analysed)), none skipped for want of PARAMS" ||
  { fail "received $(key "$T/a" states_received), analysed $(key "$T/a" states_analysed)"; cat "$T/a.err"; }
lost=$(key "$T/a" states_lost)
# the states before its first are lost, and any later state missing must be a datagram that the
# kernel of this namespace dropped (a loaded CI host drops some)
before=$(( $(key "$T/a" first_cycle) / 10 )) drops=$(( $(netns_udp_drops) - d0 ))
check "the $before states before its first are lost, of 2001 published, $((lost - before)) more of the $drops datagrams the kernel dropped (exit 4: $ra)" \
  "[ \"$before\" -gt 0 ] && [ \"$(key "$T/a" states_published)\" = 2001 ] &&
   [ \$(( $(key "$T/a" states_received) + lost )) = 2001 ] && [ $lost -ge $before ] &&
   [ \$(( lost - before )) -le $drops ] && [ $ra = 4 ]"
"$B/analysis_node" --lcm-url "file://$T/run.lcmlog?speed=0" --out "$T/rec" 2>"$T/rec.err"
sha() { sed -n "s/^ *config_sha256: *//p" "$1/summary.yaml" | tr -d "\""; }
check "the configuration from the reply is the one PARAMS carried (sha256 $(sha "$T/a"))" \
  "[ -n \"$(sha "$T/a")\" ] && [ \"$(sha "$T/a")\" = \"$(sha "$T/rec")\" ]"
! grep -q "control get" "$T/rec.err" && ok "no control get on a file:// log" || fail "a log analysis asked"

# a sim_node that does not answer: the timeout, then on without the parameters
sim "$T/run2.lcmlog" --no-control &
s=$!
sleep 0.7
"$B/analysis_node" --run-id R --out "$T/b" --publish-every 0 --status-every 0 2>"$T/b.err" &
a=$!
wait $s
sleep 0.5
kill -TERM $a; wait $a; rb=$?
# (the wait ends at the timeout, at 256 states waiting, or at the end, whichever is first)
grep -q "no PARAMS revision 0 from a control get: .*waiting states go on without it" "$T/b.err" &&
  grep -q "never received" "$T/b.err" && [ "$(key "$T/b" states_analysed)" = 0 ] &&
  [ "$(key "$T/b" states_received)" -gt 0 ] &&
  ok "no reply: said so, and its $(key "$T/b" states_received) states skipped as before (exit $rb)" ||
  { fail "without a reply"; cat "$T/b.err"; }
echo "test_restart_get: $fails failed"
[ $fails = 0 ]
