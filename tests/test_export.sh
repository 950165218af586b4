#!/usr/bin/env bash
# test_export - epi_export writes every state of a log as VTK XML PolyData (cells as
# polygons, junctions as lines) with a .pvd time series; every file validates with xmllint
# against tests/vtk/vtk_polydata_subset.xsd; counts and values match the log and the mean
# tension matches analysis_node (tests/py/check_export.py); an island and a periodic tissue.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
PY=${EPI_PYTHON:-/usr/bin/python3}
export PYTHONPATH="$B/python"
XSD=$S/tests/vtk/vtk_polydata_subset.xsd
command -v xmllint >/dev/null || { echo "FAIL: xmllint missing (libxml2-utils)"; exit 1; }

"$B/sim_node" "$S/config/island.yaml" --set scene.radius=3 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 200 --set run.publish_every=20 \
  --quiet --lcm-url "file://$T/island.lcmlog?mode=w"
"$B/analysis_node" --lcm-url "file://$T/island.lcmlog?mode=r&speed=0" --out "$T/a" 2>/dev/null
"$B/epi_export" "$T/island.lcmlog" "$T/vtk" 2>"$T/err"; rc=$?
check "epi_export exits 0 and says what it wrote" '[ $rc -eq 0 ] && grep -q "11 states of run" "$T/err"'
check "11 cells and 11 junctions files and a .pvd" \
  '[ "$(ls "$T/vtk"/cells_*.vtp | wc -l)" = 11 ] && [ "$(ls "$T/vtk"/junctions_*.vtp | wc -l)" = 11 ] && [ -s "$T/vtk/run.pvd" ]'
xmllint --noout --schema "$XSD" "$T"/vtk/*.vtp "$T/vtk/run.pvd" 2>"$T/xml.err"; rc=$?
check "every file validates against the VTK PolyData schema (subset)" \
  '[ $rc -eq 0 ] && [ "$(grep -c " validates$" "$T/xml.err")" = 23 ]'
"$PY" "$S/tests/py/check_export.py" "$T/island.lcmlog" "$T/vtk" "$T/a/summary.yaml"; rc=$?
check "island: counts and values match the log, mean tension matches analysis_node" '[ $rc -eq 0 ]'

# the schema can fail: a NaN and a missing attribute are refused
sed '0,/format="ascii">/s//format="ascii">nan /' "$T/vtk/cells_00000000.vtp" >"$T/nan.vtp"
sed 's/ NumberOfPolys="[0-9]*"//' "$T/vtk/cells_00000000.vtp" >"$T/noattr.vtp"
! xmllint --noout --schema "$XSD" "$T/nan.vtp" 2>/dev/null && ! xmllint --noout --schema "$XSD" "$T/noattr.vtp" 2>/dev/null
check "the schema refuses a nan value and a missing NumberOfPolys" '[ $? -eq 0 ]'

# a periodic tissue: cells across the box drawn whole
"$B/sim_node" "$S/config/confluent.yaml" --set scene.nx=6 --set scene.ny=6 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 20 \
  --set run.publish_every=10 --quiet --lcm-url "file://$T/conf.lcmlog?mode=w"
"$B/epi_export" "$T/conf.lcmlog" "$T/cvtk" --every 2 2>/dev/null; rc=$?
check "periodic: --every 2 exports 2 of 3 states" '[ $rc -eq 0 ] && [ "$(ls "$T/cvtk"/cells_*.vtp | wc -l)" = 2 ]'
xmllint --noout --schema "$XSD" "$T"/cvtk/*.vtp "$T/cvtk/run.pvd" 2>/dev/null
check "periodic: files validate" '[ $? -eq 0 ]'
"$B/epi_export" "$T/conf.lcmlog" "$T/cvtk1" 2>/dev/null
"$PY" "$S/tests/py/check_export.py" "$T/conf.lcmlog" "$T/cvtk1"; rc=$?
check "periodic: counts and values match the log" '[ $rc -eq 0 ]'

# a log written before types v2 (old fingerprints)
"$B/epi_export" "$S/tests/data/island_r3_v1.lcmlog.v1" "$T/v1" 2>/dev/null &&
  "$PY" "$S/tests/py/check_export.py" "$S/tests/data/island_r3_v1.lcmlog.v1" "$T/v1" \
    "$S/tests/data/island_r3_v1/summary.yaml"
check "a version-1 log exports, and its tensions give that commit's mean tension" '[ $? -eq 0 ]'

# bad input
"$B/epi_export" "$T/island.lcmlog" "$T/x" --every 0 2>"$T/err"; rc=$?
check "--every 0 is a usage error" '[ $rc -eq 2 ] && grep -q "allowed a whole number >= 1" "$T/err"'
"$B/epi_export" "$T/none.lcmlog" "$T/x" 2>"$T/err"; rc=$?
check "a missing log exits 1" '[ $rc -eq 1 ] && grep -q "cannot open log" "$T/err"'
head -c 30000 "$T/island.lcmlog" >"$T/cut.lcmlog"
"$B/epi_export" "$T/cut.lcmlog" "$T/cut" 2>"$T/err"; rc=$?
check "a truncated log exits 1 with the offset" '[ $rc -eq 1 ] && grep -q "damaged log at offset [0-9]* (event [0-9]*): truncated" "$T/err"'
"$B/epi_export" "$T/island.lcmlog" "$T/x" --run nosuch 2>"$T/err"; rc=$?
check "an unknown --run exits 1" '[ $rc -eq 1 ] && grep -q "no state of run nosuch" "$T/err"'
echo "test_export: $fails failed"
[ "$fails" = 0 ]
