# test_analysis_fixed.sh - analysis_node's numbers on a fixed log stay what they were
# (issue 15, item 2: the per-state computation was made faster without changing them).
# tests/data/island_r5.lcmlog.v2 (tests/data/README.md) is analysed and its profile.csv and
# summary.yaml compared byte for byte with tests/data/island_r5_v2/, less the lines that
# name this build and this input (the version and the input URL).  Those files are what
# analysis_node wrote at commit 60905d2, before the change, except the four tension_fd_*
# lines: the finite-difference cross-check of the tension now runs on at most
# ANALYSIS_FD_SAMPLE (128) junctions per state (docs/analysis.md), here 583 of 1165, and the
# `# units:` comment lines of profile.csv, one per observable since the table of observables
# (analysis_node/observables.h) writes them.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
D="$S/tests/data"
"$B/analysis_node" --lcm-url "file://$D/island_r5.lcmlog.v2?mode=r&speed=0" --out "$T/a" 2>"$T/a.err"
rc=$?
check "fixed log analysed (exit 0)" '[ "$rc" = 0 ]'
grep -v "^# analysis_node (epi-cil)\|^# input: " "$T/a/profile.csv" >"$T/profile.csv"
# (the input line is folded when the path is long: its continuation lines go with it)
awk '/^  version: / { next } /^  input: / { skip = 1; next } skip && /^    / { next } { skip = 0; print }' \
  "$T/a/summary.yaml" >"$T/summary.yaml"
for f in profile.csv summary.yaml; do
  if cmp -s "$D/island_r5_v2/$f" "$T/$f"; then
    ok "$f identical to tests/data/island_r5_v2/$f"
  else
    fail "$f differs from tests/data/island_r5_v2/$f:"
    diff "$D/island_r5_v2/$f" "$T/$f" | head -20
  fi
done
# the sample: 6 states of about 250 junctions, every 2nd checked; all of them converged
check "finite-difference check sampled: 583 junctions of 6 states (at most 128 each)" \
  '[ "$(key "$T/a" tension_fd_junctions)" = 583 ] && [ "$(key "$T/a" tension_fd_unconverged)" = 0 ]'
check "the sampled check agrees with the analytic tension to 1e-6" \
  'num "$(key "$T/a" tension_fd_max_abs_diff)" "<" 1e-6'
[ "$fails" = 0 ] || { cat "$T/a.err"; exit 1; }
