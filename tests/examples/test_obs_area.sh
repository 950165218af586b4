#!/usr/bin/env bash
# test_obs_area.sh - the worked example "Add an observable" (docs/contributing.md): the
# analysis_node built with tests/examples/obs_area.h registered (analysis_node_example)
# writes the new column pair area, area_sem after the others, with its units line, and the
# per-tissue mean_area, mean_area_sem after summary.yaml's numbers, and publishes them in
# PROFILE by name; row 1's area and the tissue's are the means of the cells' areas that the
# Python reader computes (tests/py/check_against_analysis.py); every other column and every
# other line of summary.yaml are what the shipped analysis_node writes.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
PY=${EPI_PYTHON:-/usr/bin/python3}
export PYTHONPATH="$B/python"
L=$S/tests/data/island_r3_v1.lcmlog.v1
"$B/analysis_node_example" --lcm-url "file://$L?mode=r&speed=0" --out "$T/x" \
  --profile-url "file://$T/prof.lcmlog?mode=w" 2>"$T/x.err"
rc=$?
"$B/analysis_node" --lcm-url "file://$L?mode=r&speed=0" --out "$T/a" 2>"$T/a.err"
check "both analyse the log (exit $rc and $?)" '[ "$rc" = 0 ] && [ -s "$T/a/profile.csv" ]'
hdr=$(grep -v '^#' "$T/x/profile.csv" | head -1)
check "profile.csv ends with area,area_sem ($hdr)" '[ "${hdr%,area,area_sem}" != "$hdr" ]'
check "its units line" 'grep -qx "# units: area, area_sem = apical cell area (model area)" "$T/x/profile.csv"'
n=$(grep -v '^#' "$T/a/profile.csv" | head -1 | tr , '\n' | wc -l)
check "the other $n columns are the shipped analysis_node's" \
  'cmp -s <(grep -v "^#" "$T/a/profile.csv") <(grep -v "^#" "$T/x/profile.csv" | cut -d, -f1-$n)'
# the per-tissue one: two keys after the table's last (edge_aspect_sem), nothing else
added=$(diff "$T/a/summary.yaml" "$T/x/summary.yaml" | grep '^[<>]' | cut -c3- | cut -d: -f1 | tr '\n' ' ')
check "summary.yaml is the shipped analysis_node's plus mean_area, mean_area_sem (${added:-nothing})" \
  '[ "$added" = "mean_area mean_area_sem " ] &&
   grep -A2 "^edge_aspect_sem:" "$T/x/summary.yaml" | sed -n 2p | grep -q "^mean_area: 0\."'
check "area per row is positive and finite" \
  '[ "$(grep -v "^#" "$T/x/profile.csv" | awk -F, -v n=$((n + 1)) "NR > 1 && !(\$n > 0 && \$n < 100)" | wc -l)" = 0 ]'
"$PY" "$S/tests/py/check_against_analysis.py" "$L" "$T/prof.lcmlog" "$T/x" >"$T/py.out"; prc=$?
cat "$T/py.out"
check "the Python reader agrees, the area of row 1 and PROFILE's columns by name included" \
  '[ $prc -eq 0 ] && grep -q "^ok: row 1 mean area" "$T/py.out" && grep -q "^ok: mean cell area" "$T/py.out" &&
   grep -q "all 19 columns by name" "$T/py.out"'
[ "$fails" = 0 ] || { cat "$T/x.err"; exit 1; }
