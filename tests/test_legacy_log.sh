#!/usr/bin/env bash
# test_legacy_log.sh - a log written before types v2 (tests/data/island_r3_v1.lcmlog.v1,
# version-1 STATE/PARAMS fingerprints) is analysed by today's analysis_node through the v1
# fallback (io/msg_decode.h), with the same profile.csv and the same summary numbers as the
# analysis_node of that time wrote (tests/data/island_r3_v1/), and rendered by epi_render.
set -u
. "$EPI_SOURCE_DIR/tests/lib.sh"
D="$S/tests/data"
"$B/analysis_node" --lcm-url "file://$D/island_r3_v1.lcmlog.v1?mode=r&speed=0" --out "$T/a" \
  2>"$T/a.err"
rc=$?
check "v1 log analysed (exit 0)" '[ "$rc" = 0 ]'
check "no message rejected" '[ "$(key "$T/a" rejected)" = 0 ] && [ "$(key "$T/a" cycles_analyzed)" = 11 ]'
# the columns of that time byte for byte (the Fig. 4e errors and aspect ratio were appended
# after them since)
check "profile.csv identical to the v1-era analysis in its 14 columns" \
  'cmp -s "$D/island_r3_v1/profile.csv" <(grep -v "^#" "$T/a/profile.csv" | cut -d, -f1-14)'
# every key of the old summary.yaml with the same value (new keys may have been added since);
# the nested maps (polygon_fraction, area_ratio) are compared line by line in their blocks
bad=$(awk 'NR == FNR { old[FNR] = $0; n = FNR; next } { new[$0] = 1 }
           END { for (i = 1; i <= n; i++) if (!(old[i] in new)) print old[i] }' \
      "$D/island_r3_v1/summary.yaml" "$T/a/summary.yaml")
check "summary.yaml keeps every v1-era line (missing: ${bad:-none})" '[ -z "$bad" ]'
if [ -x "$B/epi_render" ]; then
  "$B/epi_render" "$D/island_r3_v1.lcmlog.v1" "$T/r.png" --cycle 100 2>"$T/r.err"
  rrc=$?
  check "epi_render draws a v1 state" '[ "$rrc" = 0 ] && [ -s "$T/r.png" ]'
fi
[ "$fails" = 0 ] || { cat "$T/a.err"; exit 1; }
