#!/usr/bin/env bash
# test_render - epi_render draws a state from a sim_node log as a PNG of the asked size,
# picks the requested cycle, and refuses bad input with a clear message; --help; junctions
# coloured by tension with the sign of the tension; a periodic scene fills its box with no
# cell sticking out; a legend under the tissue; --frames of one size; scripts/movie.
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
check "a bad colour is refused" '[ $rc -eq 2 ] && grep -q "not one of row, aspect, sides, tension" "$tmp/err"'
"$B/epi_render" "$tmp/missing.lcmlog" "$tmp/x.png" 2>"$tmp/err"; rc=$?
check "a missing log is refused" '[ $rc -eq 1 ] && grep -q "cannot open log" "$tmp/err"'
"$B/epi_render" --help >"$tmp/help" 2>&1; rc=$?
check "--help prints the usage and exits 0" '[ $rc -eq 0 ] && grep -q "^usage: epi_render LOG OUT.png" "$tmp/help" && grep -q tension "$tmp/help"'
"$B/epi_render" "$tmp/run.lcmlog" "$tmp/x.png" --bogus 2>"$tmp/err"; rc=$?
check "an unknown option is refused with the usage (rc $rc)" '[ $rc -eq 2 ] && grep -q "unknown option .--bogus." "$tmp/err" && grep -q "^usage:" "$tmp/err"'

# Pixels of a PNG as "R G B" lines (ffmpeg to raw RGB), in rows y0..y1-1 and columns
# x0..x1-1 of a picture of width w.
rgb_rows() { ffmpeg -loglevel error -i "$1" -f rawvideo -pix_fmt rgb24 - | od -An -v -tu1 -w3 |
  awk -v w="$2" -v y0="$3" -v y1="$4" -v x0="${5:-0}" -v x1="${6:-100000}" \
    '{ y = int((NR - 1) / w); x = (NR - 1) % w } y >= y0 && y < y1 && x >= x0 && x < x1'; }
png_w() { od -An -j16 -N4 -tu1 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4}'; }
png_h() { od -An -j20 -N4 -tu1 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4}'; }
# Confluent (periodic): hard (K = 0.45, tension > 0) and soft (K = 0.1, tension < 0).
for K in 0.45 0.1; do
  "$B/sim_node" "$S/config/confluent.yaml" --set scene.nx=6 --set scene.ny=6 --set params.K=$K --set run.anneal_cycles=0 --set run.sample_from=0 \
    --cycles 300 --quiet --lcm-url "file://$tmp/conf$K.lcmlog?mode=w"
  "$B/epi_render" "$tmp/conf$K.lcmlog" "$tmp/t$K.png" --color tension --size 300
done
w=$(png_w "$tmp/t0.45.png"); h=$(png_h "$tmp/t0.45.png")
# the tissue is rows 28 .. h-74 (title and legend bands, render.h); red: R > 150 > G + 60
count() { rgb_rows "$1" "$w" "$2" "$3" "${5:-0}" "${6:-100000}" | awk "$4 { n++ } END { print n + 0 }"; }
tw=$((h - 28 - 74)); tx=$(((w - tw) / 2))   # the square box, centred (a legend's minimum width)
red_hard=$(count "$tmp/t0.45.png" 28 $((h - 74)) '$1 > 150 && $1 > $2 + 60 && $1 > $3 + 60')
blue_hard=$(count "$tmp/t0.45.png" 28 $((h - 74)) '$3 > 130 && $3 > $1 + 60')
red_soft=$(count "$tmp/t0.1.png" 28 $((h - 74)) '$1 > 150 && $1 > $2 + 60 && $1 > $3 + 60')
blue_soft=$(count "$tmp/t0.1.png" 28 $((h - 74)) '$3 > 130 && $3 > $1 + 60')
check "tension colours: hard regime red ($red_hard red, $blue_hard blue pixels)" '[ "$red_hard" -gt 2000 ] && [ "$red_hard" -gt $((20 * blue_hard)) ]'
check "tension colours: soft regime blue ($blue_soft blue, $red_soft red pixels)" '[ "$blue_soft" -gt 1000 ] && [ "$blue_soft" -gt "$red_soft" ]'
white=$(count "$tmp/t0.45.png" 30 $((h - 76)) '$1 == 255 && $2 == 255 && $3 == 255' $((tx + 2)) $((tx + tw - 2)))
check "periodic scene: the box is filled to its edges, nothing white inside ($white pixels)" '[ "$white" -eq 0 ]'
outside=$(count "$tmp/t0.45.png" 30 $((h - 76)) '$1 < 250 || $2 < 250 || $3 < 250' 0 $((tx - 1)))
check "periodic scene: nothing drawn left of the box ($outside pixels)" '[ "$outside" -eq 0 ]'
ink=$(count "$tmp/t0.45.png" $((h - 74)) "$h" '$1 < 200 || $2 < 200 || $3 < 200')
check "a legend is drawn under the tissue ($ink pixels)" '[ "$ink" -gt 300 ]'

"$B/epi_render" "$tmp/run.lcmlog" --frames "$tmp/f-%03d.png" --size 300 >"$tmp/frames.out"; rc=$?
check "--frames draws every state (3 of cycles 0, 20, 40)" '[ $rc -eq 0 ] && [ -s "$tmp/f-002.png" ] && [ ! -e "$tmp/f-003.png" ]'
check "--frames: one size for all" '[ "$(png_w "$tmp/f-000.png")x$(png_h "$tmp/f-000.png")" = "$(png_w "$tmp/f-002.png")x$(png_h "$tmp/f-002.png")" ]'
"$B/epi_render" "$tmp/run.lcmlog" --frames "$tmp/f.png" 2>"$tmp/err"; rc=$?
check "--frames without %d is refused" '[ $rc -eq 2 ] && grep -q "needs one %d" "$tmp/err"'
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=2 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 200 --set run.publish_every=10 \
  --quiet --lcm-url "file://$tmp/m.lcmlog?mode=w"
"$S/scripts/movie" "$tmp/m.lcmlog" "$tmp/m.mp4" --every 2 --size 240 >"$tmp/movie.out" 2>&1; rc=$?
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/m.mp4" 2>/dev/null)
check "scripts/movie: an MP4 of 11 frames (21 states, every 2nd; got '$frames')" '[ $rc -eq 0 ] && [ "$frames" = 11 ]'
echo "test_render: $fails failed"
[ "$fails" = 0 ]
