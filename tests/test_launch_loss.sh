# test_launch_loss.sh - issue 15, item 1: a launch whose analysis falls behind accounts for
# every state.  The reproduction was `scripts/launch config/confluent.yaml --set
# scene.nx=32 --set scene.ny=32 --set run.publish_every=1 --cycles 2000`: 276 of 2001 states
# analysed, "dropped: 0", exit 0 (the queue was thrown away on SIGTERM).  Here the same at
# 12 x 12 cells and 300 cycles (301 states; the analysis is several times slower than the
# simulation, so a backlog builds up):
#   1. launch lets analysis_node drain its queue (--drain 120, for a loaded machine): every
#      state received is analysed, none lost, exit 0;
#   2. with --drain 0 (and 3000 cycles) the queue is counted, not analysed: states_unanalysed
#      > 0, and analysed + unanalysed + lost = published; launch says so and exits 4;
#   3. Ctrl-C while the analysis drains a long backlog (--drain 600: only the Ctrl-C can cut
#      it short) stops everything: launch ends (waited for up to 60 s), the rest of the queue
#      is counted as received but not analysed, every state accounted for, exit 4, no
#      process left.  How long the stop took is printed, not asserted (a wall-clock bound
#      failed on a loaded host; launch's header says "about 2 s").
# "None lost" is exact but for what the kernel dropped: at publish_every 1 sim_node sends
# ~16 MB/s, and on a loaded host (load 15-20) the analysis's LCM reading thread waits long
# enough for its 4 MB socket buffer to fill (measured: 64 of 3001 states lost with 110
# datagrams counted dropped, 150 with 151).  So launch runs here in the test's own namespace
# (--no-netns inside `unshare -n`, launch's own URL), where the kernel's count of datagrams
# dropped for a full receive buffer (/proc/net/snmp Udp RcvbufErrors, per namespace; the
# logger's socket counts too) bounds the states that may be missing: on an idle host it is
# 0 and so must the loss be.
set -u
set -m # job control: a background launch must not ignore SIGINT
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C EPI_BUILD_DIR="$B"
netns_private
URL="udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304" # launch's own, in its namespace
run=("$S/scripts/launch" "$S/config/confluent.yaml" --no-netns --lcm-url "$URL"
  --set scene.nx=12 --set scene.ny=12
  --set run.publish_every=1 --set run.anneal_cycles=0 --set run.sample_from=0 --set params.chi=0.005 --cycles 300)
sum() { echo $(( $(key "$1" states_analysed) + $(key "$1" states_unanalysed) + $(key "$1" states_lost) )); }
# datagrams the kernel of this namespace dropped for a full receive buffer, so far
kdrops() { netns_udp_drops; }
# after a launch of N states (DIR, N, drops before): every state not received is one the
# kernel dropped, and the states the analysis saw missing are counted as lost
kernel_bound() {
  local d=$(( $(kdrops) - $3 )) miss=$(( $2 - $(key "$1" states_received) ))
  echo "note: $1: $miss of $2 states not received, the kernel dropped $d datagrams (lost $(key "$1" states_lost))"
  [ "$miss" -le "$d" ] && [ "$(key "$1" states_lost)" -le "$miss" ] &&
    ok "$(basename "$1"): every state missing ($miss) is a datagram the kernel dropped ($d)" ||
    fail "$(basename "$1"): $miss states not received, $(key "$1" states_lost) counted lost, but the kernel dropped only $d datagrams"
  # with sim_node's end-of-run count every missing state is counted, those after the last
  # one received too (io/end_of_run.h); without it launch exits 4 (not asserted here: the
  # kernel may drop its copies too)
  if [ "$(key "$1" end_of_run_seen)" = true ]; then
    [ "$(key "$1" states_lost)" = "$miss" ] && [ "$(key "$1" states_published)" = "$2" ] &&
      ok "$(basename "$1"): end of run seen: all $2 states published, the $miss missing counted lost" ||
      fail "$(basename "$1"): end of run seen, but $(key "$1" states_lost) lost of $miss missing, $(key "$1" states_published) published of $2"
  else
    echo "note: $1: sim_node's end-of-run count not received"
    grep -q "did not receive sim_node's end-of-run count" "$1.out" &&
      ok "$(basename "$1"): launch says the end of run was not seen" ||
      fail "$(basename "$1"): end of run not seen, and launch does not say so"
  fi
}

# 1. drained
d0=$(kdrops)
"${run[@]}" --out "$T/a" --run-id A --drain 120 >"$T/a.out" 2>&1
rc=$?
lost=$(key "$T/a" states_lost)
want=$([ "${lost:-0}" = 0 ] && [ "$(key "$T/a" end_of_run_seen)" = true ] && echo 0 || echo 4)
[ "$rc" = "$want" ] && [ "$(key "$T/a" states_analysed)" = "$(key "$T/a" states_received)" ] &&
  [ "$(key "$T/a" states_unanalysed)" = 0 ] && [ "$(sum "$T/a")" = "$(key "$T/a" states_published)" ] &&
  ok "drained: every state received analysed ($(key "$T/a" states_analysed) of 301, $lost lost), exit $rc" ||
  { fail "drained: exit $rc (want $want), analysed $(key "$T/a" states_analysed), received $(key "$T/a" states_received), lost $lost, published $(key "$T/a" states_published)"; tail -5 "$T/a.out"; }
kernel_bound "$T/a" 301 "$d0"
echo "note: $(grep "drained the queue in" "$T/a/analysis_node.log" || echo "the analysis kept up: nothing to drain")"

# 2. not drained: counted.  (3000 cycles: since issue 15's item 2 a 12 x 12 state is analysed
# in about 4 cycles' time, so the backlog of 300 cycles no longer outlasts the 0.5 s launch
# waits after sim_node ends; bench_analysis --cells 144)
d0=$(kdrops)
"${run[@]}" --out "$T/b" --run-id B --drain 0 --cycles 3000 >"$T/b.out" 2>&1
rc=$?
un=$(key "$T/b" states_unanalysed)
pub=$(key "$T/b" states_published)
[ "$rc" = 4 ] && [ "${un:-0}" -gt 0 ] && [ "${pub:-0}" -le 3001 ] && [ "$(sum "$T/b")" = "$pub" ] &&
  ok "--drain 0: $un states received but not analysed, $(key "$T/b" states_analysed) analysed, $(key "$T/b" states_lost) lost, of $pub published; exit 4" ||
  { fail "--drain 0: exit $rc, unanalysed ${un:-?}, published ${pub:-?}, analysed+unanalysed+lost $(sum "$T/b")"; tail -5 "$T/b.out"; }
grep -q "launch: of $pub states published, analysis_node received .* ${un:-x} received but not analysed" "$T/b.out" &&
  ok "launch reports the numbers" || { fail "no launch report"; tail -3 "$T/b.out"; }
kernel_bound "$T/b" 3001 "$d0"

# 3. Ctrl-C during a long drain (3000 cycles).  The analysis keeps up with sim_node on an idle host (issue
# 15), so a backlog is made on purpose: both run on one CPU and the analysis at nice 19, so
# that it gets ~1.5% of that CPU while sim_node runs and drains the backlog after it ends.
slow="$T/slowbin"
mkdir -p "$slow"
cpu=$(taskset -pc $$ | awk -F'[:,-] *' '{ print $NF+0 }')
printf '#!/bin/sh\nexec taskset -c %s "%s/sim_node" "$@"\n' "$cpu" "$B" >"$slow/sim_node"
printf '#!/bin/sh\nexec nice -n 19 taskset -c %s "%s/analysis_node" "$@"\n' "$cpu" "$B" >"$slow/analysis_node"
ln -s "$B/simctl" "$slow/simctl"
chmod +x "$slow/sim_node" "$slow/analysis_node"
d0=$(kdrops)
EPI_BUILD_DIR="$slow" "${run[@]}" --out "$T/c" --run-id C --cycles 3000 --drain 600 >"$T/c.out" 2>&1 &
lp=$!
for _ in $(seq 1200); do grep -q "run C done" "$T/c.out" 2>/dev/null && break; grep -q "sim_node: done" "$T/c/sim_node.log" 2>/dev/null && break; sleep 0.1; done
if ! kill -0 $lp 2>/dev/null || grep -q "drained the queue in" "$T/c/analysis_node.log" 2>/dev/null; then
  # the analysis kept up with sim_node on this host: there was no drain to interrupt
  fail "no drain to interrupt: the analysis finished before the Ctrl-C ($(grep "drained the queue in" "$T/c/analysis_node.log"))"
fi
t0=$(date +%s%N)
kill -INT $lp
for _ in $(seq 600); do kill -0 $lp 2>/dev/null || break; sleep 0.1; done
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
if kill -0 $lp 2>/dev/null; then
  fail "launch still running 60 s after Ctrl-C"; kill -KILL -- -$lp 2>/dev/null
else
  ok "Ctrl-C during the drain: launch ended"
fi
wait $lp; rc=$?
echo "note: launch ended $ms ms after the Ctrl-C (a measurement on this host, not asserted)"
un=$(key "$T/c" states_unanalysed)
pub=$(key "$T/c" states_published)
[ "$rc" = 4 ] && [ "${un:-0}" -gt 0 ] &&
  grep -q "launch: of $pub states published, .* ${un} received but not analysed" "$T/c.out" &&
  ok "the drain was cut short: $un not analysed, $(key "$T/c" states_analysed) analysed, $(key "$T/c" states_lost) lost; launch says so and exits 4" ||
  { fail "after Ctrl-C: exit $rc (want 4), unanalysed ${un:-?} (want > 0)"; tail -5 "$T/c.out"; tail -3 "$T/c/analysis_node.log"; }
[ "${pub:-0}" -le 3001 ] && [ "$(sum "$T/c")" = "$pub" ] &&
  ok "every state accounted for: $(key "$T/c" states_analysed) + $(key "$T/c" states_unanalysed) + $(key "$T/c" states_lost) = $pub published" ||
  { fail "after Ctrl-C: published ${pub:-?}, sum $(sum "$T/c") (exit $rc)"; tail -5 "$T/c.out"; }
kernel_bound "$T/c" 3001 "$d0"
left=$(pgrep -f "$T/c" | grep -v "^$$\$" || true)
[ -z "$left" ] && ok "no process of the run left" || fail "left running: $(ps -o pid,args -p $left | tail -n +2)"
echo "test_launch_loss: $fails failed"
[ "$fails" = 0 ]
