#!/usr/bin/env bash
# test_launch_tools - around a run started by scripts/launch (private network namespace):
# DIR/simctl get prints YAML that sim_node takes back (choices by name, text keys, live
# changes included), scripts/lcm-spy --run DIR without a display says so in one line, and
# once the run is over DIR/simctl says "the run has ended" instead of an nsenter error.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C EPI_BUILD_DIR="$B"
netns_available

"$S/scripts/launch" "$S/config/island.yaml" --out "$T/run" --set scene.radius=3 \
  --cycles 100000000 --run-id TOOLS >"$T/launch.out" 2>&1 &
lp=$!
for _ in $(seq 100); do [ -x "$T/run/simctl" ] && "$T/run/simctl" --timeout 0.3 get run.id >/dev/null 2>&1 && break; sleep 0.05; done
check "the wrapper reaches the run" '"$T/run/simctl" get run.id 2>/dev/null | grep -q "run.id = TOOLS"'

"$T/run/simctl" get >"$T/p.yaml" 2>"$T/err"; rc=$?
check "simctl get exits 0" '[ $rc -eq 0 ]'
check "its first line is a YAML comment naming the run" 'head -1 "$T/p.yaml" | grep -q "^# run TOOLS (instance [0-9a-f]*), cycle [0-9]*, revision 0"'
check "choices by name and the text keys" \
  'grep -q "^  type: island$" "$T/p.yaml" && grep -q "^  mc_order: uniform$" "$T/p.yaml" && grep -q "^  id: TOOLS$" "$T/p.yaml" && grep -q "^  prefix: EPI_$" "$T/p.yaml"'
"$B/sim_node" "$T/p.yaml" --print-config >"$T/p2.yaml" 2>"$T/err"; rc=$?
check "sim_node takes it back: the same configuration" '[ $rc -eq 0 ] && diff <(grep -v "^#" "$T/p.yaml") "$T/p2.yaml" >/dev/null'
check "sim_node --get reads it" '[ "$("$B/sim_node" "$T/p.yaml" --get scene.radius)" = 3 ]'

"$T/run/simctl" set params.K 0.3 >/dev/null && "$T/run/simctl" set cells.2.J 0.5 >/dev/null
"$T/run/simctl" get >"$T/q.yaml"
check "after live changes, get says revision 2" 'head -1 "$T/q.yaml" | grep -q "revision 2"'
check "the changed K is in the YAML" '[ "$("$B/sim_node" "$T/q.yaml" --get params.K)" = 0.3 ]'
check "the per-cell J is an override" 'grep -A3 "^  overrides:" "$T/q.yaml" | grep -q "J: 0.5"'
"$B/sim_node" "$T/q.yaml" --cycles 20 --quiet --set run.id=NEW --lcm-url "file://$T/new.lcmlog?mode=w"; rc=$?
check "a new run from it runs" '[ $rc -eq 0 ] && [ -s "$T/new.lcmlog" ]'
"$B/epi_loginfo" "$T/new.lcmlog" --config >"$T/new.yaml"
check "with the live run's parameters" '[ "$("$B/sim_node" "$T/new.yaml" --get params.K)" = 0.3 ]'

# lcm-spy attaches to the run's namespace; without a display it says so, no stack trace
env -u DISPLAY "$S/scripts/lcm-spy" --run "$T/run" >"$T/spy.out" 2>&1; rc=$?
check "lcm-spy --run without DISPLAY: exit 2, one clear line" \
  '[ $rc -eq 2 ] && grep -q "no display" "$T/spy.out" && [ "$(wc -l <"$T/spy.out")" -le 2 ] && ! grep -q "Exception\|	at " "$T/spy.out"'
if [ -f "$EPI_BUILD_DIR/epi_types.jar" ]; then
  DISPLAY=:97 timeout 60 "$S/scripts/lcm-spy" --run "$T/run" >"$T/spy.out" 2>&1; rc=$?
  check "lcm-spy --run with a display that is not there: exit 2, no stack trace" \
    '[ $rc -eq 2 ] && grep -q "cannot open a window on display :97" "$T/spy.out" && ! grep -q "	at " "$T/spy.out"'
fi

"$T/run/simctl" stop >/dev/null
for _ in $(seq 200); do kill -0 $lp 2>/dev/null || break; sleep 0.05; done
wait $lp
"$T/run/simctl" get >"$T/out" 2>"$T/err"; rc=$?
check "after the run, the wrapper says the run has ended (exit 3)" \
  '[ $rc -eq 3 ] && grep -q "the run TOOLS has ended" "$T/err" && ! grep -qi "nsenter" "$T/err"'
"$S/scripts/lcm-spy" --run "$T/run" >"$T/spy.out" 2>&1; rc=$?
check "so does lcm-spy --run" '[ $rc -eq 3 ] && grep -q "has ended" "$T/spy.out"'
# a subscriber that never listens is an error, not a run started without it
broken="$T/brokenbin"
mkdir -p "$broken"
for f in "$B"/*; do [ -x "$f" ] && [ -f "$f" ] && ln -s "$f" "$broken/"; done
rm -f "$broken/analysis_node"
printf '#!/bin/sh\necho "analysis_node: broken on purpose" >&2\nexit 1\n' >"$broken/analysis_node"
chmod +x "$broken/analysis_node"
EPI_BUILD_DIR="$broken" timeout 120 "$S/scripts/launch" "$S/config/island.yaml" --out "$T/broken" \
  --set scene.radius=3 --cycles 100 --run-id BROKEN >"$T/broken.out" 2>&1; rc=$?
check "launch with an analysis_node that ends at once: exit 1, says so, sim_node never started" \
  '[ $rc -eq 1 ] && grep -q "analysis_node (and lcm-logger) ended before it was listening" "$T/broken.out" && [ ! -s "$T/broken/sim_node.log" ]'

echo "test_launch_tools: $fails failed"
[ "$fails" = 0 ]
