# test_view_window.sh - issue 16, the window: view_node's GTK 3 window on a virtual display
# (Xvfb), with a live run (sim_node + analysis_node over UDP multicast) inside a private
# network namespace.  Driven as a user drives it, with xdotool's keys:
#   - Step N (Alt+T) runs the paused run 10 cycles; the window then shows cycle 10, and a
#     screenshot of it holds the very pixels epi_render draws of cycle 10 from the run's log
#     (cells drawn, varying where they are), and the profile plots beside them;
#   - Ctrl+F finds params.K, 0.3 typed into its entry is taken by the run (simctl get);
#   - -1 is refused: the reply's reason is shown beside the entry (red on the screen, and
#     on stderr) and the entry springs back to 0.3 (its text read from the X selection);
#   - K's slider spans the schema's range: its end (End key) sets K = 10;
#   - Checkpoint (Alt+C) writes the file in the run's --checkpoint-dir, and a second one of
#     the same name is refused with sim_node's reason;
#   - Resume / Pause (Alt+R, Alt+P); a run faster than the view makes it drop frames, and
#     its counts add up (frames + dropped = states);
#   - scripts/launch CONFIG --view starts the window next to the others.
# Exit 77 (skipped) only when Xvfb is not installed; scripts/setup.sh installs it.
# EPI_VIEW_SCREENSHOT=PATH: a copy of the window with the refusal (docs/img/view-window.png).
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
export LC_ALL=C
if ! command -v Xvfb >/dev/null; then
  echo "SKIP: Xvfb is not installed (scripts/setup.sh installs xvfb, xdotool, imagemagick, xclip)"
  exit 77
fi
for tool in xdotool import xclip; do
  command -v $tool >/dev/null || { echo "FAIL: $tool is not installed (scripts/setup.sh installs it)"; exit 1; }
done
# without a display view_node stops at once: "cannot open the display", or, built without
# GTK, that it has no window
if env -u DISPLAY "$B/view_node" 2>&1 | grep -q "built without GTK"; then
  echo "FAIL: Xvfb is here but view_node was built without GTK 3 (libgtk-3-dev, scripts/setup.sh)"
  exit 1
fi
netns_private
PY=${EPI_PYTHON:-python3}
export PY

# the X session, a function: without a display it returns, and the checks below say what
# did not happen
x_session() {
  export NO_AT_BRIDGE=1 # no accessibility bus to look for (no D-Bus session here)
  # poll SECONDS CONDITION: generous waits on a loaded host, never a timing assertion
  poll() { local end=$((SECONDS + $1)); while [ $SECONDS -lt $end ]; do eval "$2" && return 0; sleep 0.1; done; eval "$2"; }
  step() { echo "$*" >>"$T/steps"; }
  # every X client under `timeout`: a wedged one fails the test, it does not hang it
  shot() { timeout 20 import -window root "$T/$1.png" 2>>"$T/import.err"; }
  keys() { timeout 10 xdotool windowfocus --sync "$W" 2>/dev/null; timeout 20 xdotool "$@"; }
  title() { timeout 10 xdotool getwindowname "$W" 2>/dev/null; }
  # Xvfb picks a free display itself (-displayfd), so parallel tests do not collide
  Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 3>"$T/display" 2>"$T/xvfb.err" &
  xvfb=$!
  poll 30 "[ -s \"$T/display\" ]" || { step "no Xvfb display"; kill $xvfb; return; }
  export DISPLAY=:$(cat "$T/display")
  "$B/analysis_node" --out "$T/an" --publish-every 1 2>"$T/an.err" &
  an=$!
  "$B/view_node" --size 500 2>"$T/view.err" &
  view=$!
  wait_for "$T/an.err" "listening on"
  poll 30 "grep -q \"listening on\" \"$T/view.err\"" || step "view_node did not start"
  mkdir -p "$T/ck"
  "$B/sim_node" "$S/config/island.yaml" --set scene.radius=4 --set run.anneal_cycles=0 \
    --set run.sample_from=0 --cycles 100000000 --set run.publish_every=5 --seed 7 --quiet \
    --record "$T/run.lcmlog" --checkpoint-dir "$T/ck" --paused 2>"$T/sim.err" &
  sim=$!
  poll 30 "W=\$(timeout 10 xdotool search --onlyvisible --name \"^view_node: run\" 2>/dev/null | head -1); [ -n \"\$W\" ]"
  echo "$W" >"$T/window"
  if [ -n "$W" ]; then
    # the pointer off the window (no tooltips in the pictures); keys go to the focused window
    timeout 10 xdotool mousemove 1919 1079
    # the paused run: one step of 10 cycles through the window
    keys key alt+t
    poll 60 "title | grep -q \"cycle 10\$\"" && echo 10 >"$T/shown_cycle"
    title >"$T/title"
    # the plots come with the PROFILE of the state (the frame is composed again for it)
    poll 30 "shot frame && \"$PY\" \"$S/tests/py/view_shot.py\" panel \"$T/frame.png\" 500 >/dev/null 2>&1"
    # K through its control
    keys key ctrl+f
    keys type --delay 30 params.K
    keys key Return
    keys key ctrl+a
    keys type --delay 30 0.3
    keys key Return
    poll 30 "\"$B/simctl\" get params.K --timeout 5 2>/dev/null | grep -q \"^params.K = 0.3\$\"" &&
      echo 0.3 >"$T/K_taken"
    poll 30 "grep -q \"view_node: params.K: ok:\" \"$T/view.err\""
    shot accepted
    keys key ctrl+a
    keys type --delay 30 -- -1
    keys key Return
    poll 30 "grep -q \"view_node: params.K: refused\" \"$T/view.err\""
    sleep 0.5 # the label is drawn (the stderr line is written as it is set)
    shot refused
    timeout 20 import -window "$W" "$T/window.png" 2>>"$T/import.err" # the window alone, for the README
    keys key ctrl+a
    sleep 0.3
    timeout 10 xclip -o -selection primary >"$T/K_entry" 2>"$T/xclip.err"
    "$B/simctl" get params.K >"$T/K_after" 2>&1
    # the slider spans the range of the schema: its end (End key) is K = 10, the top of
    # [0, 10]; then back to 0.3 through the entry before the run goes on
    keys key shift+Tab
    keys key End
    poll 30 "\"$B/simctl\" get params.K --timeout 5 2>/dev/null | grep -q \"^params.K = 10\$\"" &&
      echo 10 >"$T/K_slider"
    keys key Tab
    keys key ctrl+a
    keys type --delay 30 0.3
    keys key Return
    poll 30 "\"$B/simctl\" get params.K --timeout 5 2>/dev/null | grep -q \"^params.K = 0.3\$\"" &&
      echo 0.3 >"$T/K_back"
    # checkpoint: written into the checkpoint directory; the same name again is refused
    keys key alt+c
    poll 30 "[ -s \"$T/ck/view.ckpt\" ]"
    poll 30 "grep -q \"view_node: checkpoint: ok\" \"$T/view.err\""
    keys key alt+c
    poll 30 "grep -q \"view_node: checkpoint: refused\" \"$T/view.err\""
    # resume until the window shows cycle 500 or later, then pause
    keys key alt+r
    poll 120 "c=\$(title | sed -n \"s/.*cycle //p\"); [ \"\${c:-0}\" -ge 500 ]"
    keys key alt+p
    poll 30 "grep -q \"view_node: pause: ok\" \"$T/view.err\""
  fi
  "$B/simctl" stop >/dev/null 2>&1 || kill -TERM $sim
  wait $sim; echo $? >"$T/sim.rc"
  sleep 0.5
  kill -TERM $view; wait $view; echo $? >"$T/view.rc"
  kill -TERM $an; wait $an
  # scripts/launch --view: the window next to the others (launch makes its own namespace
  # inside this one; the display is reached through its socket in /tmp/.X11-unix)
  "$S/scripts/launch" "$S/config/island.yaml" --set scene.radius=3 --set run.anneal_cycles=0 \
    --set run.sample_from=0 --cycles 100 --set run.publish_every=10 --run-id VIEWLAUNCH \
    --out "$T/launch" --view >"$T/launch.out" 2>&1
  echo $? >"$T/launch.rc"
  kill $xvfb; wait $xvfb
}
x_session
cat "$T/steps" 2>/dev/null
check "the window opened" '[ -s "$T/window" ]'
check "Step N (Alt+T) ran the paused run to cycle 10, and the window shows it ($(cat "$T/title" 2>/dev/null))" \
  '[ "$(cat "$T/shown_cycle" 2>/dev/null)" = 10 ]'
"$B/epi_render" "$T/run.lcmlog" "$T/ref.png" --cycle 10 --size 500 >/dev/null 2>&1 || fail "epi_render of cycle 10"
"$PY" "$S/tests/py/view_shot.py" tissue "$T/frame.png" "$T/ref.png" &&
  ok "the screenshot shows cycle 10 as epi_render draws it, with cells and plots" ||
  fail "pixels of the screenshot $T/frame.png"
check "params.K set to 0.3 through its entry, taken by the run (simctl get)" '[ -s "$T/K_taken" ]'
check "the reply is shown: accepted" \
  'grep -q "view_node: params.K: ok: params.K = 0.3 (was 0.45)" "$T/view.err"'
check "-1 refused with its reason, and the control back at the value in force" \
  'grep -q "view_node: params.K: refused: key '"'"'params.K'"'"': value '"'"'-1'"'"' out of range, allowed \[0, 10\]; back to 0.3" "$T/view.err"'
check "the entry springs back: it reads 0.3 (X selection: $(cat "$T/K_entry" 2>/dev/null))" \
  '[ "$(cat "$T/K_entry" 2>/dev/null)" = 0.3 ]'
check "the run kept K = 0.3" 'grep -q "^params.K = 0.3$" "$T/K_after"'
"$PY" "$S/tests/py/view_shot.py" refusal "$T/accepted.png" "$T/refused.png" 500 &&
  ok "the refusal is on the screen (red text beside the control)" || fail "no refusal on the screen"
check "K's slider spans its range: its end set K = 10 (the top of [0, 10])" '[ -s "$T/K_slider" ]'
check "and K back to 0.3 through the entry" '[ -s "$T/K_back" ]'
check "Checkpoint (Alt+C) wrote view.ckpt into --checkpoint-dir" '[ -s "$T/ck/view.ckpt" ]'
check "a second checkpoint of that name is refused with sim_node's reason" \
  'grep -q "view_node: checkpoint: refused: .*exists" "$T/view.err"'
check "Resume and Pause (Alt+R, Alt+P) reached the run" \
  'grep -q "view_node: resume: ok" "$T/view.err" && grep -q "view_node: pause: ok: paused at cycle" "$T/view.err"'
check "sim_node ran and stopped" '[ "$(cat "$T/sim.rc")" = 0 ]'
check "view_node exits 0 on SIGTERM" '[ "$(cat "$T/view.rc")" = 0 ]'
line=$(grep -E "view_node: run [^ ]+: [0-9]+ states, [0-9]+ frames in the window, [0-9]+ dropped frames" "$T/view.err")
read -r st fr dr <<<"$(echo "$line" | sed -E 's/.*: ([0-9]+) states, ([0-9]+) frames in the window, ([0-9]+) dropped.*/\1 \2 \3/')"
check "a view slower than the run drops frames, and counts them: $fr frames + $dr dropped = $st states" \
  '[ -n "$st" ] && [ "$dr" -gt 0 ] && [ $((fr + dr)) = "$st" ]'
check "scripts/launch --view ran (status $(cat "$T/launch.rc"))" '[ "$(cat "$T/launch.rc")" = 0 ]'
check "launch --view: view_node followed the run and drew it in its window" \
  'grep -q "view_node: following run VIEWLAUNCH" "$T/launch/view_node.log" &&
   grep -Eq "view_node: run VIEWLAUNCH: [1-9][0-9]* states, [1-9][0-9]* frames in the window" "$T/launch/view_node.log"'
# the picture of the README (docs/img/view-window.png) is this test's screenshot
if [ -n "${EPI_VIEW_SCREENSHOT:-}" ] && [ -s "$T/window.png" ]; then
  cp "$T/window.png" "$EPI_VIEW_SCREENSHOT" && echo "screenshot: $EPI_VIEW_SCREENSHOT"
fi
[ "$fails" = 0 ] || { tail -n 30 "$T/view.err" "$T/sim.err" "$T/an.err" "$T/xvfb.err" "$T/import.err" "$T/xclip.err" "$T/launch.out" "$T/launch/view_node.log" 2>/dev/null; }
echo "test_view_window: $fails failed"
[ "$fails" = 0 ]
