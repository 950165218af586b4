#!/usr/bin/env bash
# test_outputs_stable.sh - today's analysis_node writes, for a fixed log, the very bytes that
# the analysis_node of commit 60905d2 (before the observables became a table,
# analysis_node/observables.h) wrote: tests/data/island_r3_main/ holds its profile.csv and
# summary.yaml for tests/data/island_r3_v1.lcmlog.v1 (tests/data/README.md).  Only the
# version line and profile.csv's "# units:" lines (one per observable since, from the
# table: a documented change, docs/analysis.md) may differ.  The same comparison for any
# log and two builds: scripts/compare-analysis.
set -u
. "$EPI_SOURCE_DIR/tests/lib.sh"
D="$S/tests/data"
E="$D/island_r3_main"
# run where the expected files were made, so that the input URL in the provenance matches
(cd "$D" && "$B/analysis_node" --lcm-url "file://island_r3_v1.lcmlog.v1?mode=r&speed=0" \
  --out "$T/a") 2>"$T/a.err"
rc=$?
check "analysed (exit 0)" '[ "$rc" = 0 ]'
strip_csv() { grep -v -e '^# analysis_node (epi-cil) ' -e '^# units: ' "$1"; }
strip_yaml() { grep -v '^  version: ' "$1"; }
strip_csv "$E/profile.csv" >"$T/e.csv"
strip_csv "$T/a/profile.csv" >"$T/a.csv"
strip_yaml "$E/summary.yaml" >"$T/e.yaml"
strip_yaml "$T/a/summary.yaml" >"$T/a.yaml"
check "profile.csv byte for byte but its version and units lines ($(grep -vc '^#' "$T/a.csv") lines)" \
  'cmp -s "$T/e.csv" "$T/a.csv"'
check "summary.yaml byte for byte but its version line ($(wc -l <"$T/a.yaml") lines)" \
  'cmp -s "$T/e.yaml" "$T/a.yaml"'
check "profile.csv has a units line for every column" \
  '[ "$(grep -c "^# units: " "$T/a/profile.csv")" = "$(grep -v "^#" "$T/a/profile.csv" | head -1 | tr , "\n" | grep -vc _sem)" ]'
if [ "$fails" != 0 ]; then
  cat "$T/a.err"
  diff "$T/e.csv" "$T/a.csv" | head -20
  diff "$T/e.yaml" "$T/a.yaml" | head -20
  exit 1
fi
