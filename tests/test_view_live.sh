# test_view_live.sh - issue 16, headless view: a live run (sim_node + analysis_node + two
# view_nodes over UDP multicast inside a private network namespace).  The frames exist;
# their tissue part is the very picture epi_render draws of the same cycle from the log
# sim_node --record wrote (one renderer); cells are drawn (pixels vary where they are) and
# the profile plots are drawn once a PROFILE has arrived; a view far slower than the run
# (huge frames, every state) drops frames, reports how many, and its counts add up.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C
netns_private
PY=${EPI_PYTHON:-python3}

"$B/analysis_node" --out "$T/an" --publish-every 5 2>"$T/an.err" &
an=$!
"$B/view_node" --png-every 3 "$T/view" 2>"$T/view.err" &
v1=$!
"$B/view_node" --png-every 1 --size 3000 --color tension "$T/slow" 2>"$T/slow.err" &
v2=$!
wait_for "$T/an.err" "listening on"; wait_for "$T/view.err" "listening on"
wait_for "$T/slow.err" "listening on"
"$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 400 \
  --set run.publish_every=4 --seed 7 --quiet --record "$T/run.lcmlog" 2>"$T/sim.err"
echo $? >"$T/sim.rc"
sleep 1.5   # the last datagrams, and the slow view its last frame
kill -TERM $v1 $v2 $an
wait $v1; echo $? >"$T/v1.rc"; wait $v2; echo $? >"$T/v2.rc"; wait $an
check "sim_node ran" '[ "$(cat "$T/sim.rc")" = 0 ]'
check "view_node exits 0 on SIGTERM" '[ "$(cat "$T/v1.rc")" = 0 ] && [ "$(cat "$T/v2.rc")" = 0 ]'
yk() { sed -n "s/^$2: *//p" "$1/view.yaml"; }
# every state of the run (400 cycles / 4, and cycle 0) either arrived or is counted lost: an
# unpaced run over UDP on a loaded machine can overflow a starved receiver's socket buffer.
# States lost at the very end leave no gap: sim_node's end-of-run count (sent 3 times) gives
# them, so with it the sum is exact; only if all 3 datagrams were lost may a few be missing
st=$(yk "$T/view" states); seen=$(yk "$T/view" end_of_run_seen)
check "the view accounts for all 101 states ($st received, $(yk "$T/view" lost) lost, end seen: $seen)" \
  '[ "$st" -gt 50 ] && n=$(( st + $(yk "$T/view" lost) )) && [ "$n" -le 101 ] &&
   if [ "$seen" = true ]; then [ "$n" = 101 ]; else [ "$seen" = false ] && [ "$n" -ge 98 ]; fi'
nf=$(ls "$T/view"/frame-*.png 2>/dev/null | wc -l)
check "frames written ($nf = frames $(yk "$T/view" frames))" '[ "$nf" -ge 2 ] && [ "$nf" = "$(yk "$T/view" frames)" ]'
check "frames + dropped = states / 3" \
  '[ $(( $(yk "$T/view" frames) + $(yk "$T/view" dropped_frames) )) = $(( st / 3 )) ]'
# the slow view: drops, and says so (view.yaml, the closing line, and in the frames)
sd=$(yk "$T/slow" dropped_frames)
check "a slow view drops frames ($sd) and its counts add up" \
  '[ "$sd" -gt 0 ] && [ $(( $(yk "$T/slow" frames) + sd )) = "$(yk "$T/slow" states)" ]'
check "dropped frames reported on stderr" \
  'grep -Eq "view_node: run [^ ]+: [0-9]+ states, [0-9]+ frames in .*, $sd dropped frames" "$T/slow.err"'

# the last frame drawn: its cycle from the name; epi_render draws the same cycle from the log
last=$(ls "$T/view"/frame-*.png | tail -1)
cyc=$(basename "$last" .png | sed "s/frame-0*//"); cyc=${cyc:-0}
"$B/epi_render" "$T/run.lcmlog" "$T/ref.png" --cycle "$cyc" --size 700 >/dev/null 2>&1 ||
  fail "epi_render of cycle $cyc"
"$PY" - "$last" "$T/ref.png" <<'PYEOF' && ok "cycle $cyc: tissue as epi_render draws it, cells and plots drawn" || fail "pixels of $last"
import sys
import numpy as np
from PIL import Image
v = np.asarray(Image.open(sys.argv[1]).convert("RGB")).astype(int)
r = np.asarray(Image.open(sys.argv[2]).convert("RGB")).astype(int)
h, w = r.shape[:2]
assert v.shape[0] >= h and v.shape[1] > w, (v.shape, r.shape)
tissue = v[:h, :w]
diff = np.abs(tissue - r).max()
print("max difference from epi_render:", diff)
assert diff == 0, diff
# cells: red-shaded pixels (R high, G and B lower) cover a good part, in many shades
red = (tissue[..., 0] > 150) & (tissue[..., 1] < tissue[..., 0] - 40)
print("cell pixels:", red.mean(), "shades:", len({tuple(p) for p in tissue[red][::7]}))
assert red.mean() > 0.1
assert len({tuple(p) for p in tissue[red][::7]}) > 20
# the panel: the plotted points (blue) of the four profile plots
panel = v[:, w:]
blue = (panel[..., 2] > 120) & (panel[..., 0] < 80)
print("panel plot pixels:", int(blue.sum()))
assert blue.sum() > 100
# and the tissue varies: not one colour where cells are
assert tissue[red].std(axis=0).max() > 5
PYEOF
check "analysis_node analysed the run (its PROFILE is what the panel plots)" '[ "$(key "$T/an" cycles_analyzed)" -gt 0 ]'
[ "$fails" = 0 ] || { cat "$T/view.err" "$T/slow.err" "$T/an.err" "$T/sim.err" 2>/dev/null | tail -20; }
echo "test_view_live: $fails failed"
[ "$fails" = 0 ]
