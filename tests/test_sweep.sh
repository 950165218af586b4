#!/usr/bin/env bash
# test_sweep - scripts/sweep runs one batch run per value (GNU parallel), analyses each, and
# tabulates the summaries; a bad value is refused before anything starts.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
tmp=$T
export EPI_BUILD_DIR="$B"
"$S/scripts/sweep" "$S/config/island.yaml" scene.radius 2 4 --out "$tmp/sw" --jobs 2 \
  --set run.cycles=300 --set run.publish_every=10 --set run.anneal_cycles=0 --set run.sample_from=0 >"$tmp/out" 2>&1; rc=$?
check "sweep exits 0" '[ $rc -eq 0 ]'
check "one analysed run per value" '[ -s "$tmp/sw/scene.radius=2/summary.yaml" ] && [ -s "$tmp/sw/scene.radius=4/summary.yaml" ]'
check "sweep.csv has a header and two rows" '[ "$(wc -l < "$tmp/sw/sweep.csv")" -eq 3 ]'
r2=$(awk -F, '$1==2{print $4}' "$tmp/sw/sweep.csv"); r4=$(awk -F, '$1==4{print $4}' "$tmp/sw/sweep.csv")
check "centre stress is a number for both sizes ($r2, $r4)" '[[ "$r2" =~ ^[0-9.e+-]+$ ]] && [[ "$r4" =~ ^[0-9.e+-]+$ ]]'
check "the larger island has the larger centre stress (Fig. 5a)" 'awk -v a="$r2" -v b="$r4" "BEGIN{exit !(b > a)}"'
"$S/scripts/sweep" "$S/config/island.yaml" scene.radius 3 -2 --out "$tmp/bad" >"$tmp/err" 2>&1; rc=$?
check "a bad value is refused (rc $rc)" '[ $rc -ne 0 ] && grep -q "scene.radius" "$tmp/err"'
check "nothing ran for the refused sweep" '[ ! -e "$tmp/bad/scene.radius=3/run.lcmlog" ]'
echo "test_sweep: $fails failed"
[ "$fails" = 0 ]
