# test_with_analysis.sh - issue 15, item 3: sim_node --with-analysis runs analysis_node's
# analysis in its own process (memq://).  In a private network namespace, at 1024 cells:
# STATE stays off the bus while PROFILE reaches a subscriber in another process (lcm-logger);
# the in-process summary.yaml and profile.csv equal analysis_node's on the run's recorded log
# (but the input line); nothing is lost.  A queue too small for the rate loses states, and
# they are counted (sim_node and the summary agree, exit 4); a queue bounded by bytes holds
# at most that many of the states queued.  scripts/launch --in-process.
# Bad option combinations are refused with a message.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_private
cfg="$S/config/confluent.yaml"
base=(--set run.anneal_cycles=0 --set run.sample_from=0 --set scene.nx=32 --set scene.ny=32 --quiet)
channel() { sed -n "s/^  \"EPI_$2\": {.*messages: \([0-9]*\).*/\1/p" "$1"; }

# 1. a live run: a logger on the bus, the analysis in sim_node
lcm-logger --lcm-url="$LCM_DEFAULT_URL" -q "$T/bus.lcmlog" >"$T/logger.out" 2>&1 &
lgr=$!
for _ in $(seq 100); do [ "$(wc -l </proc/net/udp)" -gt 1 ] && break; sleep 0.05; done
"$B/sim_node" "$cfg" "${base[@]}" --set run.id=WA --cycles 200 --with-analysis "$T/wa" \
  --record "$T/run.lcmlog" --analysis-arg=--publish-every=2 2>"$T/wa.err"
src=$?
sleep 0.5
kill -INT $lgr; wait $lgr
check "sim_node --with-analysis exit 0" "[ $src = 0 ]" || cat "$T/wa.err"
"$B/epi_loginfo" "$T/bus.lcmlog" >"$T/bus.info" 2>&1
np=$(channel "$T/bus.info" PROFILE) ns=$(channel "$T/bus.info" STATE)
# 11 states (cycles 0, 20, ..., 200): a PROFILE every 2 analysed, and one at the end
check "a subscriber on the bus got the PROFILEs (6 expected: ${np:-none})" "[ \"${np:-0}\" = 6 ]"
check "no STATE on the bus (${ns:-none})" "[ -z \"$ns\" ]"
check "PARAMS on the bus" "[ -n \"$(channel "$T/bus.info" PARAMS)\" ]"
for k in states_published states_received states_analysed; do
  check "$k = 11 ($(key "$T/wa" $k))" "[ \"$(key "$T/wa" $k)\" = 11 ]"
done
for k in states_lost states_unanalysed; do
  check "$k = 0 ($(key "$T/wa" $k))" "[ \"$(key "$T/wa" $k)\" = 0 ]"
done

# 2. the same analysis: analysis_node on the recorded log writes the same files
"$B/analysis_node" --lcm-url "file://$T/run.lcmlog?mode=r&speed=0" --out "$T/ref" 2>"$T/ref.err" ||
  { fail "analysis_node on the log"; cat "$T/ref.err"; }
for f in summary.yaml profile.csv; do
  grep -v "input: " "$T/wa/$f" >"$T/a" && grep -v "input: " "$T/ref/$f" >"$T/b"
  if [ -s "$T/a" ] && cmp -s "$T/a" "$T/b"; then ok "$f equals analysis_node's on the log ($(wc -l <"$T/a") lines but the input)"
  else fail "$f differs from analysis_node's on the log"; diff "$T/a" "$T/b" | head -20; fi
done
grep -q "input: .*memq://" "$T/wa/summary.yaml" && ok "its provenance names the in-process input" ||
  fail "no memq:// input in the provenance"

# 3. a queue of 1 state at a state per cycle: the analysis (about 10 MC cycles a state)
# cannot keep up, and every state not queued is counted, by sim_node and by the analysis
"$B/sim_node" "$cfg" "${base[@]}" --set run.id=WQ --set run.publish_every=1 --cycles 300 \
  --lcm-url "file://$T/q.lcmlog?mode=w" --with-analysis "$T/q" --analysis-queue 1 2>"$T/q.err"
qrc=$?
over=$(sed -n "s/^sim_node: \([0-9]*\) states were not given.*/\1/p" "$T/q.err")
lost=$(key "$T/q" states_lost) rec=$(key "$T/q" states_received) pub=$(key "$T/q" states_published)
check "a full queue loses states, counted (sim_node ${over:-none}, summary $lost)" \
  "[ -n \"$over\" ] && [ \"$over\" -gt 0 ] && [ \"$over\" = \"$lost\" ]"
check "received $rec + lost $lost = published $pub = 301" "[ \$((rec + lost)) = 301 ] && [ \"$pub\" = 301 ]"
check "exit status 4 for the loss ($qrc)" "[ $qrc = 4 ]"

# 3c. the queue bounded by bytes (--analysis-queue-mb 1), counted by the states queued: a
# confluent 32 x 32 sheet's states grow as it remodels (~97 KB at cycle 0, ~120 KB by cycle
# 300), so a count sized from the first state (1 MB / 97 KB = 10 states) would hold more
# than 1 MB of the later ones; the queue fills to within a state of 1 MB and never over it
"$B/sim_node" "$cfg" "${base[@]}" --set run.id=WM --set run.publish_every=1 --cycles 300 \
  --lcm-url "file://$T/m.lcmlog?mode=w" --with-analysis "$T/m" --analysis-queue-mb 1 2>"$T/m.err"
mrc=$?
peak=$(sed -n "s/^sim_node: the in-process analysis's queue held at most [0-9]* states and \([0-9]*\) bytes at once$/\1/p" "$T/m.err")
over=$(sed -n "s/^sim_node: \([0-9]*\) states were not given.*/\1/p" "$T/m.err")
read -r first largest < <(PYTHONPATH="$B/python" "${EPI_PYTHON:-/usr/bin/python3}" -c '
import sys, epi
s = [len(e.data) for e in epi.read_events(sys.argv[1]) if e.channel.endswith("STATE")]
print(s[0], max(s))' "$T/m.lcmlog" 2>&1)
check "states grow: 1 MB / the first ($first bytes) of the largest ($largest) is over 1 MB" \
  "[ \$(( (1048576 / first) * largest )) -gt 1048576 ]"
check "bytes bound: the queue held at most ${peak:-?} bytes, within the largest state of 1 MB and not over it; ${over:-no} states not queued, exit $mrc" \
  "[ -n \"$peak\" ] && [ $peak -le 1048576 ] && [ \$((peak + largest)) -gt 1048576 ] && [ \"${over:-0}\" -gt 0 ] && [ \"$over\" = \"$(key "$T/m" states_lost)\" ] && [ $mrc = 4 ]" ||
  cat "$T/m.err"

# 3b. a signal ends the run: the analysis counts its queue (SIGINT) and writes its summary;
# every published state is received (analysed or counted unanalysed) or lost
"$B/sim_node" "$cfg" "${base[@]}" --set run.id=WS --set run.publish_every=1 --cycles 1000000 \
  --lcm-url "file://$T/s.lcmlog?mode=w" --with-analysis "$T/s" --analysis-queue 20 2>"$T/s.err" &
sp=$!
for _ in $(seq 200); do [ "$(grep -c "analysis_node: cycle" "$T/s.err")" -ge 1 ] && break; sleep 0.05; done
kill -INT $sp; wait $sp
src=$?
pub=$(key "$T/s" states_published) rec=$(key "$T/s" states_received) lost=$(key "$T/s" states_lost)
an=$(key "$T/s" states_analysed) un=$(key "$T/s" states_unanalysed)
nlog=$("$B/epi_loginfo" "$T/s.lcmlog" | sed -n "s/^  \"EPI_STATE\": {.*messages: \([0-9]*\).*/\1/p")
check "SIGINT: exit 1, summary written: published $pub = the log's $nlog = received $rec + lost $lost; received = analysed $an + unanalysed $un" \
  "[ $src = 1 ] && [ -n \"$pub\" ] && [ \"$pub\" = \"$nlog\" ] && [ \$((rec + lost)) = \"$pub\" ] && [ \$((an + un)) = \"$rec\" ]" || tail -5 "$T/s.err"

# 4. scripts/launch --in-process: the log has the states, the bus log the profile
"$S/scripts/launch" "$cfg" --in-process --set run.anneal_cycles=0 --set run.sample_from=0 \
  --set scene.nx=12 --set scene.ny=12 --cycles 100 --out "$T/L" >"$T/L.out" 2>&1
lrc=$?
"$B/epi_loginfo" "$T/L/run.lcmlog" >"$T/L.info" 2>&1
"$B/epi_loginfo" "$T/L/bus.lcmlog" >"$T/Lbus.info" 2>&1
check "launch --in-process: exit 0, 6 states analysed, none lost ($lrc, $(key "$T/L" states_analysed), $(key "$T/L" states_lost))" \
  "[ $lrc = 0 ] && [ \"$(key "$T/L" states_analysed)\" = 6 ] && [ \"$(key "$T/L" states_lost)\" = 0 ]" || tail -20 "$T/L.out"
check "launch --in-process: 6 STATE in run.lcmlog, a PROFILE per state and one at the end in bus.lcmlog ($(channel "$T/Lbus.info" PROFILE))" \
  "[ \"$(channel "$T/L.info" STATE)\" = 6 ] && [ \"$(channel "$T/Lbus.info" PROFILE)\" = 7 ] && [ -z \"$(channel "$T/Lbus.info" STATE)\" ]"

# 5. bad combinations: exit 2 and a message naming the option
bad() {
  want=$1; shift
  "$B/sim_node" "$cfg" "${base[@]}" --cycles 1 --lcm-url "file://$T/bad.lcmlog?mode=w" "$@" >/dev/null 2>"$T/bad.err"
  r=$?
  if [ $r = 2 ] && grep -q -- "$want" "$T/bad.err"; then ok "refused ($*): $(grep -m1 -- "$want" "$T/bad.err")"
  else fail "$* : exit $r, wanted 2 and \"$want\""; cat "$T/bad.err"; fi
  rm -f "$T/bad.lcmlog"
}
bad "--analysis-arg needs --with-analysis DIR" --analysis-arg=--from-cycle=10
bad "--analysis-queue needs --with-analysis DIR" --analysis-queue 5
bad "--analysis-arg .--out=x.: sim_node sets it" --with-analysis "$T/b1" --analysis-arg=--out=x
bad "--analysis-arg .--help.: analysis_node --help" --with-analysis "$T/b2" --analysis-arg=--help
bad "--analysis-arg .--prof=x.: sim_node sets it" --with-analysis "$T/b6" --analysis-arg=--prof=x
bad "analysis_node: unknown option .--bogus." --with-analysis "$T/b3" --analysis-arg=--bogus
bad "--analysis-queue 0: out of range" --with-analysis "$T/b4" --analysis-queue 0
bad "--analysis-queue-mb needs --with-analysis DIR" --analysis-queue-mb 5
bad "--analysis-queue-mb 0: out of range" --with-analysis "$T/b7" --analysis-queue-mb 0
bad "did not start" --with-analysis "$T/b5" --analysis-arg=--from-cycle=-3
echo "test_with_analysis: $fails failed"
[ $fails = 0 ]
