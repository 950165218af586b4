# test_instances.sh - issue 9, item 4: one run, one stream (private network namespace).
# A. Two sim_nodes given the same run.id: simctl refuses to steer the ambiguous run and
#    lists both instances; addressed by --instance, only that process changes; an
#    analysis_node following the run analyses one process's states only (101, not a merge of
#    the two streams) and reports the other instance.
# B. Two runs resumed from one checkpoint (same run id, new instances): the same, and the
#    analysis follows the first of them to its end (50 states after the checkpoint).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_private
common="$S/config/island.yaml --set scene.radius=4 --set run.publish_every=10 --quiet --paused --set run.id=SAME --set run.anneal_cycles=0 --set run.sample_from=0"
up() { for _ in $(seq 50); do n=$("$B/simctl" --run-id SAME --timeout 0.3 get run.id 2>&1 | grep -c "ambiguous"); [ "$n" = 1 ] && return 0; done; return 1; }
# followed_one DIR N WHAT: the analysis in DIR followed one stream of N states, not a merge.
# A loaded host's kernel may drop datagrams of the two streams (netns_udp_drops since d0):
# the states the analysis misses are counted as dropped and bounded by those drops.
followed_one() {
  local drops=$(( $(netns_udp_drops) - d0 )) n d
  n=$(key "$1" cycles_analyzed) d=$(key "$1" dropped)
  check "the analysis followed $3: $2 states, not a merge ($n analysed, $d dropped, kernel drops $drops)" \
    "[ \"\$(( ${n:-0} + ${d:-999} ))\" = $2 ] && [ ${d:-999} -le $drops ]"
}
instances() { "$B/simctl" --run-id SAME get run.id 2>&1 | sed -n "s/.*one of: //p"; }

# ---- A: two sim_nodes, one run id
d0=$(netns_udp_drops)
"$B/analysis_node" --run-id SAME --out "$T/anA" --publish-every 0 2>"$T/anA.err" &
an=$!
wait_for "$T/anA.err" "listening on"
"$B/sim_node" $common --cycles 1000 --seed 1 & a=$!
"$B/sim_node" $common --cycles 1000 --seed 2 & b=$!
check "both processes answer (simctl sees the run as ambiguous)" "up"
out=$("$B/simctl" --run-id SAME set params.K 0.6 2>&1); rc=$?
check "simctl --run-id SAME refuses: ambiguous, both instances listed (exit $rc: $out)" \
  "[ $rc = 1 ] && echo \"\$out\" | grep -q \"ambiguous: 2 processes\""
out=$("$B/simctl" set params.K 0.6 2>&1); rc=$?
check "simctl without --run-id refuses too (exit $rc: $out)" "[ $rc = 1 ] && echo \"\$out\" | grep -q ambiguous"
set -- $(instances)
i1=${1:-none} i2=${2:-none}
check "two distinct 16-digit instances ($i1, $i2)" "[ \${#i1} = 16 ] && [ \${#i2} = 16 ] && [ $i1 != $i2 ]"
out=$("$B/simctl" --run-id SAME --instance $i1 set params.K 0.6 2>&1)
check "addressed by instance, one process changes: $out" "echo \"\$out\" | grep -q \"ok: run SAME (instance $i1).*revision 1\""
out=$("$B/simctl" --run-id SAME --instance $i2 get params.K 2>&1)
check "the other is untouched: $out" "echo \"\$out\" | grep -q \"instance $i2).*revision 0.*params.K = 0.45\""
"$B/simctl" --run-id SAME --instance $i1 resume >/dev/null && "$B/simctl" --run-id SAME --instance $i2 resume >/dev/null || fail "resume"
wait $a; ra=$?; wait $b; rb=$?
check "both finish (exit $ra, $rb)" "[ $ra = 0 ] && [ $rb = 0 ]"
sleep 0.5; kill -TERM $an; wait $an
followed_one "$T/anA" 101 "one process"
n=$(key "$T/anA" other_instance_messages)
check "the other instance reported ($n messages; $(grep -m1 "second process" "$T/anA.err"))" \
  "[ \"\${n:-0}\" -ge 101 ] && grep -q \"other_instances\" \"$T/anA/summary.yaml\" && grep -q \"second process\" \"$T/anA.err\""
followed=$(key "$T/anA" instance)
check "summary.yaml names the instance followed ($followed) and the other" \
  "{ [ \"$followed\" = $i1 ] && grep -q $i2 \"$T/anA/summary.yaml\"; } || { [ \"$followed\" = $i2 ] && grep -q $i1 \"$T/anA/summary.yaml\"; }"

# ---- B: two runs resumed from one checkpoint
"$B/sim_node" $common --cycles 500 --seed 3 --checkpoint-dir "$T" & c=$!
for _ in $(seq 50); do "$B/simctl" --run-id SAME --timeout 0.3 get run.id >/dev/null 2>&1 && break; done
"$B/simctl" --run-id SAME checkpoint mid.ckpt >/dev/null || fail "checkpoint"
"$B/simctl" --run-id SAME stop >/dev/null; wait $c
d0=$(netns_udp_drops)
"$B/analysis_node" --run-id SAME --out "$T/anB" --publish-every 0 2>"$T/anB.err" &
an=$!
wait_for "$T/anB.err" "listening on"
"$B/sim_node" --resume "$T/mid.ckpt" --cycles 500 --quiet --paused & a=$!
"$B/sim_node" --resume "$T/mid.ckpt" --cycles 500 --quiet --paused & b=$!
check "both resumed processes answer (ambiguous)" "up"
set -- $(instances)
i1=${1:-none} i2=${2:-none}
check "resumed runs have new, distinct instances ($i1, $i2)" "[ \${#i1} = 16 ] && [ $i1 != $i2 ]"
out=$("$B/simctl" --run-id SAME stop 2>&1); rc=$?
check "stop to the ambiguous run refused (exit $rc)" "[ $rc = 1 ]"
"$B/simctl" --run-id SAME --instance $i1 resume >/dev/null; sleep 0.3
"$B/simctl" --run-id SAME --instance $i2 resume >/dev/null
wait $a; ra=$?; wait $b; rb=$?
check "both resumed runs finish (exit $ra, $rb)" "[ $ra = 0 ] && [ $rb = 0 ]"
sleep 0.5; kill -TERM $an; wait $an
followed_one "$T/anB" 50 "one resumed process"
n=$(key "$T/anB" other_instance_messages)
check "and reported the other ($n messages)" "[ \"\${n:-0}\" -ge 50 ]"
echo "test_instances: $fails failed"
[ $fails = 0 ]
