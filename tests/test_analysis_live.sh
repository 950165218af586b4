# test_analysis_live.sh - item 6 of issue 4: the same log analysed from file:// and replayed
# live with lcm-logplayer into analysis_node (UDP multicast inside a private network
# namespace) gives an identical profile.csv; the live run stops on SIGTERM with exit 0, saw
# no drops, and published <prefix>PROFILE (captured with lcm-logger).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C
if ! command -v lcm-logplayer >/dev/null || ! command -v lcm-logger >/dev/null; then
  echo "FAIL: lcm-logplayer / lcm-logger not installed"; exit 1
fi
netns_private

# (the configuration's remodelling protocol off: the test is about file vs live analysis)
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --cycles 300 --set run.publish_every=5 \
  --set run.anneal_cycles=0 --set run.sample_from=0 \
  --seed 5 --quiet --lcm-url "file://$T/run.lcmlog?mode=w" || { echo "FAIL: sim_node"; exit 1; }
mkdir -p "$T/file" "$T/live"
"$B/analysis_node" --lcm-url "file://$T/run.lcmlog?speed=0" --out "$T/file" 2>"$T/file.err" ||
  { echo "FAIL: file analysis"; cat "$T/file.err"; exit 1; }

URL="$LCM_DEFAULT_URL&recv_buf_size=4194304"
# The comparison needs every datagram: when this namespace's kernel drops some (a loaded
# host, netns_udp_drops), the replay is repeated, at most 3 times, and said so.
for attempt in 1 2 3; do
  rm -rf "$T/live" "$T/profiles.lcmlog"; mkdir -p "$T/live"
  d0=$(netns_udp_drops)
  lcm-logger --lcm-url="$URL" -c "EPI_PROFILE" -q "$T/profiles.lcmlog" >/dev/null 2>&1 &
  logger=$!
  "$B/analysis_node" --lcm-url "$URL" --out "$T/live" --publish-every 5 --status-every 1 2>"$T/live.err" &
  an=$!
  wait_for "$T/live.err" "listening on"
  sleep 0.3   # the logger subscribes too
  lcm-logplayer --lcm-url="$URL" -s 1 "$T/run.lcmlog"
  sleep 1     # let the last datagrams be handled (the states are checked below)
  kill -TERM $an; wait $an; echo $? >"$T/live.rc"
  sleep 0.3
  kill -INT $logger; wait $logger 2>/dev/null
  drops=$(( $(netns_udp_drops) - d0 ))
  [ "$drops" = 0 ] && break
  echo "test_analysis_live: replay $attempt: the kernel dropped $drops datagrams; replaying again"
done
[ "$(cat "$T/live.rc" 2>/dev/null)" = 0 ] && ok "live analysis exits 0 on SIGTERM" ||
  { fail "live analysis exit $(cat "$T/live.rc" 2>/dev/null)"; cat "$T/live.err"; }
[ "$(key "$T/live" dropped)" = 0 ] && ok "no dropped messages" || fail "dropped $(key "$T/live" dropped)"
[ "$(key "$T/live" cycles_analyzed)" = "$(key "$T/file" cycles_analyzed)" ] &&
  ok "same number of states ($(key "$T/file" cycles_analyzed))" ||
  fail "states: live $(key "$T/live" cycles_analyzed), file $(key "$T/file" cycles_analyzed)"
cmp <(grep -v "^#" "$T/file/profile.csv") <(grep -v "^#" "$T/live/profile.csv") && ok "profile.csv identical below the header (file:// vs live replay)" ||
  { fail "profile.csv differs"; diff "$T/file/profile.csv" "$T/live/profile.csv" | head; }
grep -Eq "analysis_node: cycle [0-9]+ +states [0-9]+ +edge traction [0-9.e+-]+ +centre stress [0-9.e+-]+ +mean tension [0-9.e+-]+ +lost 0 +received [0-9]+" "$T/live.err" &&
  ok "live status line printed" || { fail "no live status line"; cat "$T/live.err"; }
np=$(grep -caF EPI_PROFILE "$T/profiles.lcmlog" 2>/dev/null || echo 0)
[ "$np" -ge 2 ] && ok "PROFILE published ($np messages captured)" || fail "PROFILE not published ($np)"
echo "test_analysis_live: $fails failed"
[ "$fails" = 0 ]
