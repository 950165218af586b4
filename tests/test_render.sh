#!/usr/bin/env bash
# test_render - epi_render draws a state from a sim_node log as a PNG of the asked size,
# picks the requested cycle, and refuses bad input with a clear message.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
tmp=$T
[ -x "$B/epi_render" ] || { echo "epi_render not built (no cairo)"; exit 1; }

"$B/sim_node" "$S/config/island.yaml" --set scene.radius=3 --set substrate.contours=true \
  --cycles 40 --set run.publish_every=20 --quiet --set run.anneal_cycles=0 --set run.sample_from=0 --lcm-url "file://$tmp/run.lcmlog?mode=w"
check "sim_node wrote a log" '[ -s "$tmp/run.lcmlog" ]'
"$B/epi_render" "$tmp/run.lcmlog" "$tmp/last.png" --size 400 2>"$tmp/err"; rc=$?
check "render exits 0" '[ $rc -eq 0 ]'
sig=$(head -c 8 "$tmp/last.png" | od -An -tx1 | tr -d ' \n')
check "output is a PNG" '[ "$sig" = "89504e470d0a1a0a" ]'
w=$(od -An -j16 -N4 -tu1 "$tmp/last.png" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
h=$(od -An -j20 -N4 -tu1 "$tmp/last.png" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
check "largest side is the asked size (got ${w}x${h})" '[ "$w" -eq 400 -o "$h" -eq 400 ] && [ "$w" -le 400 ] && [ "$h" -le 400 ]'
"$B/epi_render" "$tmp/run.lcmlog" "$tmp/c20.png" --cycle 20 --color aspect
check "a chosen cycle renders" '[ -s "$tmp/c20.png" ]'
check "an earlier cycle is a different picture" '! cmp -s "$tmp/c20.png" "$tmp/last.png"'
"$B/epi_render" "$tmp/run.lcmlog" "$tmp/sides.png" --size 400 --color sides
check "colour by number of sides renders another picture of the same state" '[ -s "$tmp/sides.png" ] && ! cmp -s "$tmp/sides.png" "$tmp/last.png"'
"$B/epi_render" "$tmp/run.lcmlog" "$tmp/x.png" --cycle 99999 2>"$tmp/err"; rc=$?
check "a cycle past the log is refused" '[ $rc -eq 1 ] && grep -q "no EPI_STATE state at or after" "$tmp/err"'
"$B/epi_render" "$tmp/run.lcmlog" "$tmp/x.png" --color blue 2>"$tmp/err"; rc=$?
check "a bad colour is refused" '[ $rc -eq 2 ] && grep -q "not one of row, aspect, sides" "$tmp/err"'
"$B/epi_render" "$tmp/missing.lcmlog" "$tmp/x.png" 2>"$tmp/err"; rc=$?
check "a missing log is refused" '[ $rc -eq 1 ] && grep -q "cannot open log" "$tmp/err"'
echo "test_render: $fails failed"
[ "$fails" = 0 ]
