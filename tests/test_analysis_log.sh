# test_analysis_log.sh - analysis_node on a sim_node log: outputs, Eq. 26 on the output,
# determinism, --from-cycle, --run-id, a lost STATE (the first one too) counted as dropped
# with exit 4, and damaged logs
# (truncated, bad sync word, corrupt payload,
# garbage, empty, missing) giving a clear error naming the event and byte offset, exit 3,
# and outputs holding what was valid.  No network: file:// only.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C

# (the configuration's remodelling protocol off: 300 cycles of the quenched island are enough
# for what this test checks, the reading of logs)
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --cycles 300 --set run.publish_every=10 \
  --set run.anneal_cycles=0 --set run.sample_from=0 \
  --set run.params_every=100 --seed 3 --quiet --lcm-url "file://$T/run.lcmlog?mode=w" ||
  { echo "FAIL: sim_node could not write the log"; exit 1; }

an() { # an OUTDIR URL-or-path [args...] ; sets rc, stderr in OUTDIR.err
  local out=$1 log=$2
  shift 2
  mkdir -p "$out"
  "$B/analysis_node" --lcm-url "file://$log?speed=0" --out "$out" "$@" 2>"$out.err"
  rc=$?
}

# ---- a good log ----------------------------------------------------------------------------
an "$T/a" "$T/run.lcmlog"
[ "$rc" = 0 ] && ok "clean log: exit 0" || { fail "clean log: exit $rc"; cat "$T/a.err"; }
hdr='row,n_cells,traction,traction_sem,stress,stress_sem,offset,offset_normal,offset_parallel,cos2theta,abscos,tension,tension_sem,n_junctions,cos2theta_sem,abscos_sem,aspect,aspect_sem'
[ "$(grep -v "^#" "$T/a/profile.csv" | head -1)" = "$hdr" ] && ok "profile.csv header" || fail "profile.csv header: $(grep -v "^#" "$T/a/profile.csv" | head -1)"
nrows=$(($(grep -vc "^#" "$T/a/profile.csv") - 1))
[ "$nrows" -ge 2 ] && ok "$nrows rows" || fail "expected >= 2 rows, got $nrows"
# Eq. 26 on the output: stress(r) = sum_{r'<=r} traction(r')
awk -F, '/^#/ { next } !h { h = 1; next } { s += $3; d = s - $5; if (d < 0) d = -d; if (d > 1e-9 * (1 + (s < 0 ? -s : s))) bad = 1 }
         END { exit bad }' "$T/a/profile.csv" && ok "stress is the cumulative sum of traction" ||
  fail "stress is not the cumulative sum of traction"
# traction is outward at the edge and larger there than at the centre (the paper's Fig. 4c)
awk -F, '/^#/ { next } !h { h = 1; next } !r { r = 1; e = $3 } END { exit !(e > 0 && e > $3) }' "$T/a/profile.csv" &&
  ok "edge traction positive and above the centre's" || fail "edge traction profile"
for k in scene cycles_analyzed mean_tension mean_tension_sem tension_positive_fraction \
  hexagon_fraction polygon_fraction lewis_slope edge_traction center_traction center_stress \
  center_tension; do
  grep -q "^$k:" "$T/a/summary.yaml" || fail "summary.yaml lacks $k"
done
[ "$(key "$T/a" scene)" = island ] && ok "scene: island" || fail "scene: $(key "$T/a" scene)"
states=$(key "$T/a" cycles_analyzed)
[ "$states" = 31 ] && ok "31 states (cycles 0..300 every 10)" || fail "cycles_analyzed $states, expected 31"
[ "$(key "$T/a" dropped)" = 0 ] && ok "no drops" || fail "dropped $(key "$T/a" dropped)"
awk -v d="$(key "$T/a" tension_fd_max_abs_diff)" 'BEGIN { exit !(d < 1e-5) }' &&
  ok "analytic and refined finite-difference tension agree (max diff $(key "$T/a" tension_fd_max_abs_diff))" ||
  fail "tension_fd_max_abs_diff $(key "$T/a" tension_fd_max_abs_diff)"

# ---- determinism, --from-cycle ----------------------------------------------------------
an "$T/b" "$T/run.lcmlog"
cmp -s "$T/a/profile.csv" "$T/b/profile.csv" && cmp -s "$T/a/summary.yaml" "$T/b/summary.yaml" &&
  ok "second analysis identical" || fail "analysis is not deterministic"
an "$T/c" "$T/run.lcmlog" --from-cycle 150
[ "$(key "$T/c" cycles_analyzed)" = 16 ] && [ "$(key "$T/c" burn_in_states)" = 15 ] &&
  ok "--from-cycle 150: 16 states, 15 burn-in" ||
  fail "--from-cycle 150: $(key "$T/c" cycles_analyzed) analysed, $(key "$T/c" burn_in_states) burn-in"

# ---- damaged logs ------------------------------------------------------------------------
size=$(stat -c %s "$T/run.lcmlog")
# byte offsets of every event's sync word
mapfile -t offs < <(grep -obUaP '\xED\xA1\xDA\x01' "$T/run.lcmlog" | cut -d: -f1)
nev=${#offs[@]}
[ "$nev" -gt 30 ] || fail "expected > 30 events in the log, found $nev"

# truncated in the middle of the last event
cp "$T/run.lcmlog" "$T/trunc.lcmlog"
truncate -s $((size - 50)) "$T/trunc.lcmlog"
an "$T/d" "$T/trunc.lcmlog"
last=$((nev - 1))
[ "$rc" = 3 ] && ok "truncated log: exit 3" || fail "truncated log: exit $rc"
grep -q "event $last at byte offset ${offs[$last]}: truncated event" "$T/d.err" &&
  ok "truncated log: names event $last at byte ${offs[$last]}" || { fail "truncated log message"; cat "$T/d.err"; }
[ -s "$T/d/profile.csv" ] && grep -q '^input_error:' "$T/d/summary.yaml" &&
  ok "truncated log: outputs written, input_error recorded" || fail "truncated log: outputs"

# bad sync word at event 12: everything before it is analysed
cp "$T/run.lcmlog" "$T/sync.lcmlog"
printf '\x00' | dd of="$T/sync.lcmlog" bs=1 seek=$((offs[12] + 1)) conv=notrunc status=none
an "$T/e" "$T/sync.lcmlog"
[ "$rc" = 3 ] && grep -q "event 12 at byte offset ${offs[12]}: bad sync word 0xed00da01" "$T/e.err" &&
  ok "bad sync word: exit 3, names event 12 at byte ${offs[12]}" || { fail "bad sync word (exit $rc)"; cat "$T/e.err"; }
n_e=$(key "$T/e" cycles_analyzed)
[ "$n_e" -gt 0 ] && [ "$n_e" -lt "$states" ] && ok "bad sync word: $n_e states before it analysed" ||
  fail "bad sync word: cycles_analyzed $n_e"

# corrupt payload: the type fingerprint of a STATE message (framing intact) -> that message
# is rejected with its event index, the rest is analysed
# the index of the first EPI_STATE event from event $1 on in found, its channel's length in chlen
first_state_from() {
  found=-1
  for ((i = $1; i < nev; i++)); do
    o=${offs[$i]}
    chlen=$(od -An -tu1 -j $((o + 20)) -N4 "$T/run.lcmlog" | awk '{ print $1*16777216 + $2*65536 + $3*256 + $4 }')
    ch=$(dd if="$T/run.lcmlog" bs=1 skip=$((o + 28)) count="$chlen" status=none)
    if [ "$ch" = EPI_STATE ]; then found=$i; return; fi
  done
}
first_state_from 20
victim=$found
cp "$T/run.lcmlog" "$T/payload.lcmlog"
printf '\xff\xff' | dd of="$T/payload.lcmlog" bs=1 seek=$((offs[victim] + 28 + chlen + 2)) conv=notrunc status=none
an "$T/f" "$T/payload.lcmlog"
[ "$rc" = 3 ] && grep -q "event $victim (channel EPI_STATE): .* not a valid epi.state_t" "$T/f.err" &&
  ok "corrupt STATE payload: exit 3, names event $victim" || { fail "corrupt payload (exit $rc)"; cat "$T/f.err"; }
[ "$(key "$T/f" cycles_analyzed)" = $((states - 1)) ] && [ "$(key "$T/f" rejected)" = 1 ] &&
  ok "corrupt STATE payload: the other $((states - 1)) states analysed" ||
  fail "corrupt payload: cycles_analyzed $(key "$T/f" cycles_analyzed), rejected $(key "$T/f" rejected)"

# a STATE removed from the log (as a lossy transport would): one lost message, exit 4
# (issue 15: any loss makes the exit status nonzero), every state accounted for
cut0=${offs[$victim]}
cut1=${offs[$((victim + 1))]}
{ head -c "$cut0" "$T/run.lcmlog"; tail -c +$((cut1 + 1)) "$T/run.lcmlog"; } >"$T/gap.lcmlog"
an "$T/k" "$T/gap.lcmlog"
[ "$rc" = 4 ] && [ "$(key "$T/k" dropped)" = 1 ] && [ "$(key "$T/k" cycles_analyzed)" = $((states - 1)) ] &&
  [ "$(key "$T/k" states_lost)" = 1 ] && [ "$(key "$T/k" states_published)" = "$states" ] &&
  [ "$(key "$T/k" states_received)" = $((states - 1)) ] && [ "$(key "$T/k" states_unanalysed)" = 0 ] &&
  ok "missing STATE: counted as 1 lost of $states published, exit 4" ||
  { fail "missing STATE: exit $rc, dropped $(key "$T/k" dropped)"; cat "$T/k.err"; }

# the first STATE removed (issue 15: the gap is counted from seq 0, not from the first state
# received; the analysis used to start counting there and report nothing)
first_state_from 0
first=$found
{ head -c "${offs[$first]}" "$T/run.lcmlog"; tail -c +$((offs[$((first + 1))] + 1)) "$T/run.lcmlog"; } >"$T/nofirst.lcmlog"
an "$T/nf" "$T/nofirst.lcmlog"
[ "$rc" = 4 ] && [ "$(key "$T/nf" states_lost)" = 1 ] && [ "$(key "$T/nf" states_published)" = "$states" ] &&
  [ "$(key "$T/nf" cycles_analyzed)" = $((states - 1)) ] && [ "$(key "$T/nf" first_cycle)" = 10 ] &&
  ok "missing first STATE (event $first): counted as 1 lost, exit 4" ||
  { fail "missing first STATE: exit $rc, lost $(key "$T/nf" states_lost), published $(key "$T/nf" states_published)"; cat "$T/nf.err"; }
# --run-id: another run is ignored and counted
an "$T/l" "$T/run.lcmlog" --run-id not-this-run
[ "$rc" = 0 ] && [ "$(key "$T/l" cycles_analyzed)" = 0 ] && [ "$(key "$T/l" other_run_messages)" = "$nev" ] &&
  ok "--run-id of another run: all $nev messages ignored" ||
  fail "--run-id: exit $rc, analysed $(key "$T/l" cycles_analyzed), other $(key "$T/l" other_run_messages)"
an "$T/m" "$T/run.lcmlog" --run-id "$(key "$T/a" run_id)"
[ "$(key "$T/m" cycles_analyzed)" = "$states" ] && ok "--run-id of this run: all states" || fail "--run-id of this run"

# garbage, empty, missing
head -c 5000 /dev/urandom >"$T/garbage.lcmlog"
an "$T/g" "$T/garbage.lcmlog"
[ "$rc" = 3 ] && grep -q "event 0 at byte offset 0: bad sync word" "$T/g.err" &&
  [ "$(grep -v "^#" "$T/g/profile.csv" | head -1)" = "$hdr" ] && [ "$(key "$T/g" cycles_analyzed)" = 0 ] &&
  ok "garbage: exit 3 at event 0, empty profile written" || { fail "garbage (exit $rc)"; cat "$T/g.err"; }
: >"$T/empty.lcmlog"
an "$T/h" "$T/empty.lcmlog"
[ "$rc" = 0 ] && [ "$(key "$T/h" cycles_analyzed)" = 0 ] && ok "empty log: nothing to analyse, exit 0" ||
  fail "empty log: exit $rc"
an "$T/i" "$T/does-not-exist.lcmlog"
[ "$rc" = 1 ] && grep -q "does-not-exist.lcmlog: cannot open" "$T/i.err" && ok "missing log: exit 1 with the path" ||
  { fail "missing log (exit $rc)"; cat "$T/i.err"; }
"$B/analysis_node" --from-cycle -3 2>"$T/j.err"
[ $? = 2 ] && grep -q -- "--from-cycle -3: out of range" "$T/j.err" && ok "bad option: exit 2" || fail "bad option"

echo "test_analysis_log: $fails failed"
[ "$fails" = 0 ]
