# test_provenance.sh - issue 12 item 1: profile.csv and summary.yaml say what made them
# (version, run id, instance, input, window options, and each PARAMS revision's cycles, state
# count, configuration and its SHA-256), and a run steered live (simctl set params.J 0.3
# in the middle, inside a private network namespace) gives a summary with two revisions and
# a warning; --revision R and --split-revisions separate them, each output with its own
# state counts and its own revision's J in K0 (k0_hexagon).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C
netns_private
want=$(sed -n 's/.*return "\(.*\)"; }$/\1/p' "$B/version/epi_version.c")

# ---- one revision: the header and the provenance map ------------------------------------
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 100 --set run.publish_every=5 \
  --seed 3 --quiet --lcm-url "file://$T/one.lcmlog?mode=w" || { echo "FAIL: sim_node"; exit 1; }
"$B/analysis_node" --lcm-url "file://$T/one.lcmlog?speed=0" --out "$T/one" --from-cycle 20 2>"$T/one.err"
check "analysis of one revision: exit 0" '[ $? -eq 0 ]'
P=$T/one/profile.csv
check "profile.csv: version line '# analysis_node (epi-cil) $want'" '[ "$(head -1 "$P")" = "# analysis_node (epi-cil) $want" ]'
check "profile.csv: run id and instance as in summary.yaml" \
  'grep -qx "# run_id: $(key "$T/one" run_id)" "$P" && grep -qx "# instance: $(key "$T/one" instance)" "$P"'
check "profile.csv: the window options" 'grep -qx "# window: from_cycle 20, to_cycle none, revision all" "$P"'
check "profile.csv: revision 0 with its cycles and states" \
  'grep -Eq "^# revision 0: cycles 20\.\.100, $(key "$T/one" cycles_analyzed) states, config sha256 [0-9a-f]{64} " "$P"'
check "profile.csv: units of the columns" 'grep -q "^# units: traction, traction_sem = " "$P"'
check "profile.csv: the column line follows the comments" \
  '[ "$(grep -v "^#" "$P" | head -1 | cut -d, -f1-3)" = "row,n_cells,traction" ]'
# the configuration beside its hash: the hash is the configuration's, and sim_node takes it back
python3 - "$T/one/summary.yaml" "$T/one.yaml" >"$T/one.py" 2>&1 <<'PY'
import hashlib, sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
p = s["provenance"]
r = p["revisions"]
assert p["program"] == "analysis_node" and p["version"], p
assert p["options"]["from_cycle"] == 20 and p["revisions_in_window"] == 1 and len(r) == 1, p
assert r[0]["states"] == s["cycles_analyzed"], r[0]
assert hashlib.sha256(r[0]["config"].encode()).hexdigest() == r[0]["config_sha256"], "hash"
open(sys.argv[2], "w").write(r[0]["config"])
print("ok")
PY
check "summary.yaml: provenance map, hash of the config beside it ($(tail -1 "$T/one.py"))" '[ "$(tail -1 "$T/one.py")" = ok ]'
check "the recorded config is one sim_node takes (K $("$B/sim_node" "$T/one.yaml" --get params.K 2>&1))" \
  '[ "$("$B/sim_node" "$T/one.yaml" --get params.K)" = 0.45 ]'
check "one revision: no span warning" '! grep -q "parameter revisions" "$T/one.err"'

# ---- J steered live in the middle of a run ----------------------------------------------
URL=$LCM_DEFAULT_URL
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 200 --set run.publish_every=5 \
  --seed 3 --quiet --paused --lcm-url "$URL" --record "$T/steer.lcmlog" 2>"$T/sim.err" &
sim=$!
ok=0
for _ in $(seq 50); do "$B/simctl" --timeout 0.5 step 100 >/dev/null 2>&1 && { ok=1; break; }; sleep 0.1; done
[ $ok = 1 ] || echo "simctl step failed" >>"$T/steer.fail"
# wait until the step is done (the reply says "cycle 100, revision 0, paused")
for _ in $(seq 100); do "$B/simctl" --timeout 1 get params.K 2>/dev/null | grep -q "cycle 100, revision 0, paused" && break; sleep 0.05; done
"$B/simctl" set params.J 0.3 >/dev/null || echo "simctl set failed" >>"$T/steer.fail"
"$B/simctl" resume >/dev/null || echo "simctl resume failed" >>"$T/steer.fail"
wait $sim || echo "sim_node exit $?" >>"$T/steer.fail"
check "steered run recorded ($(cat "$T/steer.fail" 2>/dev/null))" '[ ! -e "$T/steer.fail" ] && [ -s "$T/steer.lcmlog" ]'
"$B/analysis_node" --lcm-url "file://$T/steer.lcmlog?speed=0" --out "$T/both" 2>"$T/both.err"
check "steered: exit 0" '[ $? -eq 0 ]'
check "steered: analysis_node warns on stderr" \
  'grep -q "warning: the window spans 2 parameter revisions (0 at cycles 0\.\.[0-9]*, 1 at cycles [0-9]*\.\.200)" "$T/both.err"'
python3 - "$T/both/summary.yaml" >"$T/both.py" 2>&1 <<'PY'
import sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
p = s["provenance"]
r = p["revisions"]
assert p["revisions_in_window"] == 2 and [x["revision"] for x in r] == [0, 1], p
assert sum(x["states"] for x in r) == s["cycles_analyzed"], r
assert r[0]["last_cycle"] < r[1]["first_cycle"], r
assert yaml.safe_load(r[0]["config"])["params"]["J"] == 0.375, r[0]["config"]
assert yaml.safe_load(r[1]["config"])["params"]["J"] == 0.3, r[1]["config"]
assert [yaml.safe_load(x["config"])["params"]["K"] for x in r] == [0.45, 0.45], r
assert r[0]["config_sha256"] != r[1]["config_sha256"]
assert any("spans 2 parameter revisions" in w for w in s["warnings"]), s["warnings"]
print("ok %d+%d states" % (r[0]["states"], r[1]["states"]))
PY
check "steered: summary.yaml reports two revisions (J 0.375, then 0.3) and the warning ($(tail -1 "$T/both.py"))" \
  '[ "$(tail -1 "$T/both.py" | cut -c1-2)" = ok ]'
check "steered: profile.csv names both revisions" \
  '[ "$(grep -c "^# revision [01]: cycles" "$T/both/profile.csv")" = 2 ]'
n0=$(grep "^# revision 0:" "$T/both/profile.csv" | sed 's/.*, \([0-9]*\) states.*/\1/')
n1=$(grep "^# revision 1:" "$T/both/profile.csv" | sed 's/.*, \([0-9]*\) states.*/\1/')

"$B/analysis_node" --lcm-url "file://$T/steer.lcmlog?speed=0" --out "$T/r1" --revision 1 2>"$T/r1.err"
check "--revision 1: exit 0, only its $n1 states, the others counted ($(key "$T/r1" other_revision_states))" \
  '[ $? -eq 0 ] && [ "$(key "$T/r1" cycles_analyzed)" = "$n1" ] && [ "$(key "$T/r1" other_revision_states)" = "$n0" ] && ! grep -q "spans" "$T/r1.err"'
check "--revision 1: one revision in the header" \
  'grep -q "^# window: .*revision 1$" "$T/r1/profile.csv" && [ "$(grep -c "^# revision" "$T/r1/profile.csv")" = 1 ]'
"$B/analysis_node" --lcm-url "file://$T/steer.lcmlog?speed=0" --out "$T/split" --split-revisions 2>"$T/split.err"
check "--split-revisions: exit 0, rev-0 and rev-1 with $n0 and $n1 states" \
  '[ $? -eq 0 ] && [ "$(key "$T/split/rev-0" cycles_analyzed)" = "$n0" ] && [ "$(key "$T/split/rev-1" cycles_analyzed)" = "$n1" ]'
check "--split-revisions: rev-1 is the --revision 1 analysis (numbers below the header)" \
  'cmp -s <(grep -v "^#" "$T/split/rev-1/profile.csv") <(grep -v "^#" "$T/r1/profile.csv")'
# each revision's output counts its own states, the states of the other revision beside them
# (they add up to the states received), and the run's totals on stderr are of both
check "--split-revisions: rev-0 states_analysed $(key "$T/split/rev-0" states_analysed) = $n0, other_revision_states $(key "$T/split/rev-0" other_revision_states) = $n1" \
  '[ "$(key "$T/split/rev-0" states_analysed)" = "$n0" ] && [ "$(key "$T/split/rev-0" other_revision_states)" = "$n1" ]'
check "--split-revisions: rev-1 states_analysed $(key "$T/split/rev-1" states_analysed) = $n1, other_revision_states $(key "$T/split/rev-1" other_revision_states) = $n0" \
  '[ "$(key "$T/split/rev-1" states_analysed)" = "$n1" ] && [ "$(key "$T/split/rev-1" other_revision_states)" = "$n0" ]'
# K0 (Eq. 24) of each revision from its own J: rev-0 as the unsteered run (J 0.375), rev-1
# as --revision 1 (J 0.3); before, every output took the last revision's
check "--split-revisions: rev-0 k0_hexagon $(key "$T/split/rev-0" k0_hexagon) is J 0.375's ($(key "$T/one" k0_hexagon))" \
  '[ -n "$(key "$T/one" k0_hexagon)" ] && [ "$(key "$T/split/rev-0" k0_hexagon)" = "$(key "$T/one" k0_hexagon)" ]'
check "--split-revisions: rev-1 k0_hexagon $(key "$T/split/rev-1" k0_hexagon) is J 0.3's ($(key "$T/r1" k0_hexagon)), not J 0.375's" \
  '[ "$(key "$T/split/rev-1" k0_hexagon)" = "$(key "$T/r1" k0_hexagon)" ] && [ "$(key "$T/split/rev-1" k0_hexagon)" != "$(key "$T/one" k0_hexagon)" ]'
check "--split-revisions: both received $((n0 + n1)) states" \
  '[ "$(key "$T/split/rev-0" states_received)" = $((n0 + n1)) ] && [ "$(key "$T/split/rev-1" states_received)" = $((n0 + n1)) ]'
check "--split-revisions: stderr, a line per revision ($(grep -c "^analysis_node: revision [01]:" "$T/split.err"))" \
  'grep -q "^analysis_node: revision 0: $n0 states analysed (cycles 0\.\.[0-9]*), in $T/split/rev-0$" "$T/split.err" &&
   grep -q "^analysis_node: revision 1: $n1 states analysed (cycles [0-9]*\.\.200), in $T/split/rev-1$" "$T/split.err"'
check "--split-revisions: stderr, the run's $((n0 + n1)) states analysed ($(grep "^analysis_node: states:" "$T/split.err"))" \
  'grep -q "^analysis_node: run .*: $((n0 + n1)) states analysed (cycles 0\.\.200)" "$T/split.err" &&
   grep -q "^analysis_node: states: $((n0 + n1)) published, $((n0 + n1)) received, $((n0 + n1)) analysed, 0 lost" "$T/split.err"'
"$B/analysis_node" --revision 1 --split-revisions --lcm-url "file://$T/steer.lcmlog?speed=0" --out "$T/x" 2>"$T/x.err"
check "--revision with --split-revisions: exit 2" '[ $? -eq 2 ] && grep -q "exclude each other" "$T/x.err"'
"$B/analysis_node" --revision=-1 --lcm-url "file://$T/one.lcmlog?speed=0" --out "$T/x" 2>"$T/x.err"
check "--revision -1: exit 2 naming the option" '[ $? -eq 2 ] && grep -q -- "--revision" "$T/x.err"'
echo "test_provenance: $fails failed"
[ "$fails" = 0 ]
