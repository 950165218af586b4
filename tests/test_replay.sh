# test_replay.sh - issue 12 item 2: scripts/replay at --speed 0 reads the log itself and
# loses nothing; by default it takes the from_cycle of the run's own analysis (the
# summary.yaml beside the log); from cycle 0 no row reports n_junctions 0 beside a tension
# (a row of the first state only, e.g. the centre cell of the initial lattice); a live replay
# checks what it received against the log and reports a loss with exit 4.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C
mkdir -p "$T/run"
# radius 5: the initial lattice has a fifth row (its centre) that the first state alone has
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=5 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 1500 --set run.publish_every=10 \
  --seed 5 --quiet --lcm-url "file://$T/run/run.lcmlog?mode=w" || { echo "FAIL: sim_node"; exit 1; }
"$B/analysis_node" --lcm-url "file://$T/run/run.lcmlog?speed=0" --out "$T/run" --from-cycle 300 2>/dev/null
check "the run's analysis from cycle 300" '[ "$(key "$T/run" from_cycle)" = 300 ]'
data() { grep -v '^#' "$1/profile.csv"; }

"$S/scripts/replay" "$T/run/run.lcmlog" --speed 0 --out "$T/r0" >"$T/r0.out" 2>&1; rc=$?
check "--speed 0: exit 0, read directly" '[ $rc -eq 0 ] && grep -q "read directly, loss-free" "$T/r0.out"'
check "--speed 0: the run's from_cycle by default ($(key "$T/r0" from_cycle))" \
  '[ "$(key "$T/r0" from_cycle)" = 300 ] && grep -q "from-cycle 300, as the run.s analysis" "$T/r0.out"'
check "--speed 0: every state of the window, the run's profile" \
  '[ "$(key "$T/r0" cycles_analyzed)" = "$(key "$T/run" cycles_analyzed)" ] && [ "$(key "$T/r0" dropped)" = 0 ] && cmp -s <(data "$T/run") <(data "$T/r0")'

"$S/scripts/replay" "$T/run/run.lcmlog" --speed 0 --from-cycle 0 --out "$T/rz" >"$T/rz.out" 2>&1; rc=$?
check "--from-cycle 0: exit 0, all 151 states" '[ $rc -eq 0 ] && [ "$(key "$T/rz" cycles_analyzed)" = 151 ]'
check "from cycle 0 a row of the first state only is there (row 5, as many rows as the lattice)" \
  '[ "$(key "$T/rz" rows)" = 5 ]'
check "no row with n_junctions 0 and a tension: $(data "$T/rz" | awk -F, 'NR > 1 { printf "%s:%s,%s ", $1, $12, $14 }')" \
  '! data "$T/rz" | awk -F, '"'"'NR > 1 && $14 == 0 && $12 != "nan" { bad = 1 } END { exit !bad }'"'"''
check "row 5's junctions are those of the state that has it ($(data "$T/rz" | awk -F, '$1 == 5 { print $14 }'))" \
  '[ "$(data "$T/rz" | awk -F, '"'"'$1 == 5 { print ($14 >= 6) }'"'"')" = 1 ]'

"$S/scripts/replay" "$T/run/run.lcmlog" --speed 0 --out "$T/bad" -- --no-such >"$T/bad.out" 2>&1; rc=$?
check "an analysis option it refuses: analysis_node's exit 2" '[ $rc -eq 2 ]'
"$S/scripts/replay" "$T/run/run.lcmlog" --speed fast >"$T/bad.out" 2>&1; rc=$?
check "--speed fast: exit 2 naming it" '[ $rc -eq 2 ] && grep -q "speed .fast. is not a number" "$T/bad.out"'

# live: as fast as lcm-logplayer goes; whatever it loses is counted against the log
if unshare -n true 2>/dev/null; then
  "$S/scripts/replay" "$T/run/run.lcmlog" --live --speed 0 --out "$T/live" >"$T/live.out" 2>&1; rc=$?
  got=$(key "$T/live" cycles_analyzed)
  want=$(key "$T/r0" cycles_analyzed)
  if [ "${got:-0}" -lt "$want" ]; then
    check "live replay lost $((want - ${got:-0})) of $want: reported, exit 4" \
      '[ $rc -eq 4 ] && grep -q "replay: lost $((want - ${got:-0})) of $want states" "$T/live.out"'
  else
    check "live replay received all $want states: exit 0, the same profile" \
      '[ $rc -eq 0 ] && ! grep -q "replay: lost" "$T/live.out" && cmp -s <(data "$T/r0") <(data "$T/live")'
  fi
else
  echo "skip: no network namespace for the live replay"
fi
echo "test_replay: $fails failed"
[ "$fails" = 0 ]
