# test_limits.sh - issue 9, item 5: sizes the machine cannot hold, and energies unbounded
# below, are refused before the run starts.
#   - confluent nx = ny = 10000 (10^8 cells, ~58 GB): exit 2 at once, with the estimate, the
#     machine's MemAvailable and the keys to change (it used to allocate until it failed);
#   - a scene that passes the estimate but not `ulimit -v`: exit 3, "out of memory", not a
#     configuration error;
#   - K = 0 with J > 0 in an island (also with lambda = 0) or a stripe: exit 2, "unbounded
#     below"; the same in a periodic confluent box, or with J = 0, runs (bounded); live,
#     `simctl set params.K 0` on an island is refused and the run keeps K and its revision.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
netns_private # for the live part at the end
run() { "$B/sim_node" "$@" --cycles 5 --quiet --lcm-url "file://$T/l.lcmlog?mode=w" >"$T/out" 2>&1; echo $? >"$T/rc"; }
start=$(date +%s)
run "$S/config/confluent.yaml" --set scene.nx=10000 --set scene.ny=10000
rc=$(cat "$T/rc"); msg=$(cat "$T/out")
check "10^8 cells refused with exit 2 (got $rc): $msg" "[ $rc = 2 ]"
check "the message has the estimate, MemAvailable and the keys" \
  "echo \"\$msg\" | grep -q 'about 1e+08 cells needs an estimated 58' && echo \"\$msg\" | grep -q MemAvailable && echo \"\$msg\" | grep -q 'scene.nx, scene.ny'"
check "refused at once (no allocation): $(( $(date +%s) - start )) s" "[ $(( $(date +%s) - start )) -lt 5 ]"
run "$S/config/island.yaml" --set scene.radius=3000 --set substrate.contours=true
check "an island of radius 3000 with contours refused, naming params.m and contours: $(cat "$T/out")" \
  "[ $(cat "$T/rc") = 2 ] && grep -q 'substrate.contours = false' '$T/out'"
if [ -n "${ASAN_OPTIONS:-}" ]; then
  echo "skip: ulimit -v under AddressSanitizer (its shadow memory alone exceeds the limit)"
else
  (ulimit -v 200000; run "$S/config/confluent.yaml" --set scene.nx=700 --set scene.ny=700)
  rc=$(cat "$T/rc")
  check "a real allocation failure exits 3 with 'out of memory' (got $rc: $(cat "$T/out"))" \
    "[ $rc = 3 ] && grep -q 'sim_node: out of memory' '$T/out'"
fi
for a in "island.yaml --set params.K=0" "island.yaml --set params.K=0 --set params.lambda=0" "stripe.yaml --set params.K=0"; do
  run "$S/config/"$a
  check "$a: refused, unbounded below (exit $(cat "$T/rc")): $(head -c 200 "$T/out")" \
    "[ $(cat "$T/rc") = 2 ] && grep -q 'unbounded below' '$T/out'"
done
for a in "confluent.yaml --set params.K=0 --set scene.nx=6 --set scene.ny=6" "island.yaml --set params.K=0 --set params.J=0 --set scene.radius=3"; do
  run "$S/config/"$a
  check "$a: bounded, runs (exit $(cat "$T/rc"))" "[ $(cat "$T/rc") = 0 ]"
done
# live: a change that would make the energy unbounded is refused and leaves the run as it was
live=$(
  "$B/sim_node" "$S/config/island.yaml" --set scene.radius=3 --set run.id=L --quiet --paused & p=$!
  for _ in $(seq 50); do "$B/simctl" --run-id L --timeout 0.3 get run.id >/dev/null 2>&1 && break; done
  "$B/simctl" --run-id L set params.K 0 2>&1; echo "rc=$?"
  "$B/simctl" --run-id L get params.K 2>&1
  "$B/simctl" --run-id L stop >/dev/null 2>&1; wait $p)
check "live set params.K 0 refused, unbounded, revision 0, K still 0.45: $(echo $live | head -c 300)" \
  "echo \"\$live\" | grep -q 'unbounded below' && echo \"\$live\" | grep -q 'rc=1' && echo \"\$live\" | grep -q 'revision 0.*params.K = 0.45'"
echo "test_limits: $fails failed"
[ $fails = 0 ]
