#!/usr/bin/env bash
# test_python - the pure-Python reader (python/epi, with lcm-gen -p's types from the build)
# reads a log made by sim_node; what it recomputes from the numpy arrays agrees with
# analysis_node's summary.yaml and profile.csv (tests/py/check_against_analysis.py); the
# example plots the PROFILE of a log (a gnuplot table, and a PNG with matplotlib); the
# run's checkpoint reads from Python and agrees with its last STATE
# (tests/py/check_checkpoint.py), and lcm-spy's types jar holds every type.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
PY=${EPI_PYTHON:-/usr/bin/python3}
export PYTHONPATH="$B/python"
"$PY" -c "import numpy" 2>/dev/null || { echo "FAIL: $PY has no numpy (scripts/setup.sh installs python3-numpy)"; exit 1; }

"$B/sim_node" "$S/config/island.yaml" --set scene.radius=3 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 300 --set run.publish_every=20 \
  --quiet --lcm-url "file://$T/run.lcmlog?mode=w" --checkpoint-out "$T/run.ckpt"
"$B/analysis_node" --lcm-url "file://$T/run.lcmlog?mode=r&speed=0" --out "$T/a" \
  --profile-url "file://$T/prof.lcmlog?mode=w" 2>"$T/analysis.err"
check "analysis_node wrote profile.csv and a PROFILE log" '[ -s "$T/a/profile.csv" ] && [ -s "$T/prof.lcmlog" ]'
"$PY" "$S/tests/py/check_against_analysis.py" "$T/run.lcmlog" "$T/prof.lcmlog" "$T/a"; rc=$?
check "the Python reader agrees with analysis_node" '[ $rc -eq 0 ]'

# a log written before types v2 (old fingerprints), against that commit's analysis
V1=$S/tests/data/island_r3_v1.lcmlog.v1
"$PY" "$S/tests/py/check_against_analysis.py" "$V1" - "$S/tests/data/island_r3_v1" >"$T/v1.out"; rc=$?
cat "$T/v1.out"
check "a version-1 log reads and agrees with the analysis made of it then" \
  '[ $rc -eq 0 ] && grep -q "message versions in the log: \[1\]" "$T/v1.out"'
"$PY" -c "import epi, sys; print(sorted({m.version for m in epi.read_log(sys.argv[1])}))" "$T/run.lcmlog" >"$T/v2.out"
check "today's log is version 2" 'grep -qx "\[2\]" "$T/v2.out"'
# PROFILE logs of versions 1 and 2 read by name like today's (3): columns and scalars
for v in 1 2; do
  "$PY" -c "
import epi, sys
m = [m for m in epi.read_log(sys.argv[1])][-1]
c, s = epi.profile_columns(m), epi.profile_scalars(m)
print(m.version, len(c), c['tension'][0], s['mean_tension'])" \
    "$S/tests/data/island_r3_profile_v$v.lcmlog.v$v" >"$T/pv$v.out"
  want=$([ $v = 1 ] && echo 13 || echo 17)
  d=$([ $v = 1 ] && echo island_r3_v1 || echo island_r3_main)
  t1=$(grep -v '^#' "$S/tests/data/$d/profile.csv" | awk -F, 'NR == 2 { print $12 }')
  check "a version-$v PROFILE by name: $want columns, row 1 tension and mean_tension of its time ($(cat "$T/pv$v.out"))" \
    'read -r ver nc tens mt <"$T/pv$v.out" && [ "$ver" = $v ] && [ "$nc" = $want ] &&
     awk -v a="$tens" -v b="$t1" "BEGIN { exit !(a - b < 1e-11 && b - a < 1e-11) }" &&
     awk -v a="$mt" -v b="$(key "$S/tests/data/$d" mean_tension)" "BEGIN { exit !(a - b < 1e-11 && b - a < 1e-11) }"'
done

"$PY" "$S/python/examples/plot_profile.py" "$T/prof.lcmlog" --table "$T/p.dat"; rc=$?
rows=$(sed -n 's/^rows: //p' "$T/a/summary.yaml")
check "the example writes a table of $rows rows" '[ $rc -eq 0 ] && [ "$(grep -vc "^#" "$T/p.dat")" = "$rows" ]'
t1=$(awk '!/^#/ { print $3; exit }' "$T/p.dat"); c1=$(grep -v '^#' "$T/a/profile.csv" | awk -F, 'NR == 2 { print $3 }')
check "its row 1 traction is profile.csv's ($t1, $c1)" '[ "$t1" = "$c1" ]'
if "$PY" -c "import matplotlib" 2>/dev/null; then
  "$PY" "$S/python/examples/plot_profile.py" "$T/prof.lcmlog" --out "$T/p.png"; rc=$?
  sig=$(head -c 8 "$T/p.png" | od -An -tx1 | tr -d ' \n')
  check "the example draws a PNG" '[ $rc -eq 0 ] && [ "$sig" = "89504e470d0a1a0a" ]'
fi
"$PY" "$S/python/examples/plot_profile.py" "$T/run.lcmlog" 2>"$T/err"; rc=$?
check "a log without PROFILE is refused with a message" '[ $rc -ne 0 ] && grep -q "no epi.profile_t message" "$T/err"'
"$PY" "$S/tests/py/check_checkpoint.py" "$T/run.ckpt" "$T/run.lcmlog" >"$T/ck.out" 2>&1; rc=$?
cat "$T/ck.out"
check "the checkpoint reads from Python and agrees with the last STATE" '[ $rc -eq 0 ]'

# lcm-spy decodes with the jar of lcm-gen -j's classes: one per .lcm file, checkpoint_t too
if [ -f "$B/epi_types.jar" ]; then
  unzip -Z1 "$B/epi_types.jar" | sed -n 's|^epi/\(.*\)\.class$|\1|p' | sort >"$T/jar.txt"
  ls "$S"/lcmtypes/*.lcm "$S"/lcmtypes/legacy/*.lcm | sed 's|.*/||; s|\.lcm$||' | sort >"$T/lcm.txt"
  check "epi_types.jar has a class for every .lcm file ($(wc -l <"$T/lcm.txt"))" 'cmp -s "$T/jar.txt" "$T/lcm.txt" && grep -qx checkpoint_t "$T/jar.txt"'
else
  echo "SKIP: no epi_types.jar (the build found no javac: scripts/setup.sh installs it)"
fi
echo "test_python: $fails failed"
[ "$fails" = 0 ]
