#!/usr/bin/env bash
# test_loginfo - epi_loginfo summarises a sim_node log (channels, counts, cycles, gaps,
# revisions and their changes), dumps the configuration of revision 0 as YAML that reruns
# the same trajectory, and refuses damaged logs with the offset and a nonzero status.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
I=$B/epi_loginfo
run() { "$B/sim_node" "$@" --quiet; }

# a run of 100 cycles with a checkpoint, resumed to 200 with K changed: one log of both
run "$S/config/island.yaml" --set scene.radius=3 --cycles 100 --set run.publish_every=20 \
  --set run.id=li --lcm-url "file://$T/a.lcmlog?mode=w" --checkpoint-out "$T/ck.bin"
run --resume "$T/ck.bin" --cycles 200 --set params.K=0.3 --lcm-url "file://$T/b.lcmlog?mode=w"
cat "$T/a.lcmlog" "$T/b.lcmlog" >"$T/ab.lcmlog"
"$I" "$T/ab.lcmlog" >"$T/info.yaml" 2>"$T/err"; rc=$?
check "loginfo exits 0 on a good log" '[ $rc -eq 0 ] && [ ! -s "$T/err" ]'
check "11 states on EPI_STATE, typed by fingerprint" \
  'grep -q "\"EPI_STATE\": {type: epi.state_t, messages: 11," "$T/info.yaml"'
# each process's first and its end-of-run PARAMS (io/end_of_run.h)
check "4 PARAMS messages" 'grep -q "\"EPI_PARAMS\": {type: epi.params_t, messages: 4," "$T/info.yaml"'
check "a rate from the timestamps" 'grep "EPI_STATE" "$T/info.yaml" | grep -q "rate_hz: [0-9]"'
check "the run id" 'grep -q "^  \"li\":$" "$T/info.yaml"'
check "first and last cycle" 'grep -q "first_cycle: 0$" "$T/info.yaml" && grep -q "last_cycle: 200$" "$T/info.yaml"'
check "no gaps" 'grep -q "missing_states: 0$" "$T/info.yaml" && grep -q "gaps: \[\]" "$T/info.yaml"'
check "revision 0 at cycle 0" 'grep -q "{revision: 0, cycle: 0}" "$T/info.yaml"'
check "revision 1 at cycle 100 with K 0.45 -> 0.3" \
  'grep -q "{revision: 1, cycle: 100, changed: {params.K: \[0.45, 0.3\]" "$T/info.yaml"'
check "the config of revision 0 is in the summary" 'grep -q "^    K: 0.45$" "$T/info.yaml"'
check "two instances: the run and its resumed process" \
  '[ "$(grep -c -- "- {instance: \"[0-9a-f]\{16\}\", states: " "$T/info.yaml")" = 2 ] && grep -q "states: 6, first_cycle: 0, last_cycle: 100}" "$T/info.yaml" && grep -q "states: 5, first_cycle: 120, last_cycle: 200}" "$T/info.yaml"'
"$I" "$S/tests/data/island_r3_v1.lcmlog.v1" >"$T/v1.yaml"; rc=$?
check "a version-1 log (before types v2): its types by the old fingerprints, no instances" \
  '[ $rc -eq 0 ] && grep -q "\"EPI_STATE\": {type: epi.state_t, messages: 11, .*version: 1}" "$T/v1.yaml" && grep -q "instances: \[\]" "$T/v1.yaml" && grep -q "last_cycle: 200" "$T/v1.yaml"'
# PROFILE in its three versions: the old ones named (version 1, 2), today's (3) not
for v in 1 2; do
  "$I" "$S/tests/data/island_r3_profile_v$v.lcmlog.v$v" >"$T/p$v.yaml"
  check "a version-$v PROFILE log: epi.profile_t, version $v" \
    'grep -q "\"EPI_PROFILE\": {type: epi.profile_t, messages: 3, .*version: $v}" "$T/p$v.yaml"'
done
"$B/analysis_node" --lcm-url "file://$S/tests/data/island_r3_v1.lcmlog.v1?mode=r&speed=0" --out "$T/an" \
  --publish-every 4 --profile-url "file://$T/p3.lcmlog?mode=w" 2>/dev/null
"$I" "$T/p3.lcmlog" >"$T/p3.yaml"
check "today's PROFILE: epi.profile_t, no version named" \
  'grep "\"EPI_PROFILE\": {type: epi.profile_t, messages: 3" "$T/p3.yaml" | grep -qv version'
n_events=$(sed -n 's/^events: //p' "$T/info.yaml")
check "15 events" '[ "$n_events" = 15 ]'

# a gap: drop the third state event from the first log (events are STATE/PARAMS in order)
python3 - "$T/a.lcmlog" "$T/gap.lcmlog" <<'PY'
import struct, sys
d = open(sys.argv[1], 'rb').read(); out = bytearray(); off = 0; k = 0
while off < len(d):
    cl, dl = struct.unpack('>ii', d[off + 20:off + 28]); n = 28 + cl + dl
    ch = d[off + 28:off + 28 + cl]
    if not (ch == b'EPI_STATE' and (k := k + 1) in (3, 4)): out += d[off:off + n]
    off += n
open(sys.argv[2], 'wb').write(out)
PY
"$I" "$T/gap.lcmlog" >"$T/gap.yaml"
check "a gap of two states is reported with its sequence numbers" \
  'grep -q "missing_states: 2$" "$T/gap.yaml" && grep -q -- "- seq 2..3 (2 states) before cycle 80" "$T/gap.yaml"'

# --config: YAML that sim_node takes, and that reruns the same trajectory
"$I" "$T/a.lcmlog" --config >"$T/dump.yaml"; rc=$?
check "--config exits 0" '[ $rc -eq 0 ] && [ -s "$T/dump.yaml" ]'
"$B/sim_node" "$T/dump.yaml" --print-config >"$T/again.yaml" 2>"$T/err"
check "sim_node accepts the dump and prints it back unchanged" 'cmp -s "$T/dump.yaml" "$T/again.yaml"'
check "the dump is the run's configuration (scene by name, text keys)" \
  '[ "$("$B/sim_node" "$T/dump.yaml" --get scene.type)" = island ] && [ "$("$B/sim_node" "$T/dump.yaml" --get run.id)" = li ] && [ "$("$B/sim_node" "$T/dump.yaml" --get run.cycles)" = 100 ]'
run "$T/dump.yaml" --lcm-url "file://$T/rerun.lcmlog?mode=w"
"$I" "$T/rerun.lcmlog" --config >"$T/dump2.yaml"
check "the rerun's log carries the same configuration" 'cmp -s "$T/dump.yaml" "$T/dump2.yaml"'
if [ -x "$B/epi_render" ]; then
  "$B/epi_render" "$T/a.lcmlog" "$T/a.png" --size 200 && "$B/epi_render" "$T/rerun.lcmlog" "$T/r.png" --size 200
  check "the rerun ends in the same state (same picture of cycle 100)" 'cmp -s "$T/a.png" "$T/r.png"'
fi

# damage: truncated, bytes inserted, empty, missing
size=$(stat -c %s "$T/ab.lcmlog")
head -c $((size - 100)) "$T/ab.lcmlog" >"$T/trunc.lcmlog"
"$I" "$T/trunc.lcmlog" >"$T/out" 2>"$T/err"; rc=$?
check "a truncated log exits 1 naming the offset and event" \
  '[ $rc -eq 1 ] && grep -q "damaged log at offset [0-9]* (event 14): truncated event" "$T/err"'
check "the summary of what came before is still printed, marked damaged" \
  'grep -q "^damaged: " "$T/out" && grep -q "^events: 14$" "$T/out"'
first=$(python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(); cl,dl=struct.unpack('>ii',d[20:28]); print(28+cl+dl)" "$T/ab.lcmlog")
{ head -c "$first" "$T/ab.lcmlog"; printf 'JUNKJUNK'; tail -c +$((first + 1)) "$T/ab.lcmlog"; } >"$T/junk.lcmlog"
"$I" "$T/junk.lcmlog" >/dev/null 2>"$T/err"; rc=$?
check "bytes between events exit 1 with their offset" \
  '[ $rc -eq 1 ] && grep -q "offset $first (event 1): no sync word (0x4a554e4b, expected 0xEDA1DA01)" "$T/err"'
"$I" "$T/junk.lcmlog" --config >"$T/out" 2>/dev/null; rc=$?
check "--config on a damaged log exits 1 and prints nothing" '[ $rc -eq 1 ] && [ ! -s "$T/out" ]'
: >"$T/empty.lcmlog"
"$I" "$T/empty.lcmlog" >"$T/out"; rc=$?
check "an empty log is a log of no events" '[ $rc -eq 0 ] && grep -q "^events: 0$" "$T/out"'
"$I" "$T/empty.lcmlog" --config 2>"$T/err"; rc=$?
check "--config without PARAMS says so" '[ $rc -eq 1 ] && grep -q "no PARAMS message of revision 0" "$T/err"'
"$I" "$T/none.lcmlog" 2>"$T/err"; rc=$?
check "a missing file exits 2" '[ $rc -eq 2 ] && grep -q "cannot open log" "$T/err"'
"$I" "$T/ab.lcmlog" --run nosuch 2>"$T/err"; rc=$?
check "an unknown --run is refused" '[ $rc -eq 1 ] && grep -q "no run .nosuch. in the log" "$T/err"'
"$I" 2>/dev/null; rc=$?
check "no LOG is a usage error" '[ $rc -eq 2 ]'
echo "test_loginfo: $fails failed"
[ "$fails" = 0 ]
