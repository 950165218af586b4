# test_disk_full.sh - issue 9, item 2: a full disk is an error, never a silent truncation.
# On a 200 KB tmpfs mounted in a private mount namespace (unshare -m, as root):
#   - sim_node logging 2000 cycles of an island to file://...?mode=w stops when the disk is
#     full, names the log, the cycle and "No space left on device", exits 1 (it used to stop
#     logging at cycle 240 and exit 0), and what the log holds is a valid log of exactly the
#     complete events it reports (analysis_node reads it without an input error);
#   - --checkpoint-out onto the full disk: exit 1 with the errno text, no file, no temporary;
#   - analysis_node --out on the full disk: exit 1 naming profile.csv, nothing half-written;
#   - epi_render onto the full disk: exit 1 naming the picture.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
if ! unshare -m true 2>/dev/null; then
  echo "SKIP: cannot create a mount namespace (unshare -m needs root or CAP_SYS_ADMIN)"
  exit 0
fi
unshare -m bash -c '
  set -u
  . "$S/tests/lib.sh"
  D=$T/small
  mkdir -p "$D"
  if ! mount -t tmpfs -o size=200k tmpfs "$D" 2>"$T/mount.err"; then
    echo "SKIP: cannot mount a tmpfs in the mount namespace: $(cat "$T/mount.err")"; exit 0
  fi
  cfg="$S/config/island.yaml"
  "$B/sim_node" "$cfg" --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 2000 --quiet --set run.id=FULL --set run.params_every=0 --lcm-url "file://$D/run.lcmlog?mode=w" 2>"$T/sim.err"
  rc=$?
  msg=$(cat "$T/sim.err")
  check "sim_node exits 1 on a full disk (got $rc)" "[ $rc = 1 ]"
  check "the message names the log, the cycle and the errno text: $msg" \
    "echo \"\$msg\" | grep -q \"$D/run.lcmlog\" && echo \"\$msg\" | grep -q \"cycle [0-9]\" && echo \"\$msg\" | grep -q \"No space left on device\""
  n=$(echo "$msg" | sed -n "s/.*the log holds the \([0-9]*\) complete events.*/\1/p")
  check "it says how many complete events the log holds ($n)" "[ -n \"$n\" ] && [ \"$n\" -gt 5 ]"
  "$B/analysis_node" --lcm-url "file://$D/run.lcmlog?mode=r&speed=0" --out "$T/an" 2>"$T/an.err"
  arc=$?
  check "analysis_node reads the cut log without an input error (exit $arc: $(tail -1 "$T/an.err"))" "[ $arc = 0 ]"
  states=$(key "$T/an" cycles_analyzed)
  # the log holds PARAMS once, then the states
  check "the log holds exactly the $n complete events: 1 PARAMS + $states states" "[ \$((states + 1)) = \"$n\" ]"

  # fill what the cut freed: a checkpoint, the analysis outputs and a picture all fail loudly
  dd if=/dev/zero of="$D/fill" bs=1k 2>/dev/null
  "$B/sim_node" "$cfg" --set run.anneal_cycles=0 --set run.sample_from=0 --cycles 10 --quiet --lcm-url "file://$T/ok.lcmlog?mode=w" --checkpoint-out "$D/run.ckpt" 2>"$T/ck.err"
  crc=$?
  check "--checkpoint-out on a full disk: exit 1 with the errno text ($(cat "$T/ck.err"))" \
    "[ $crc = 1 ] && grep -q \"No space left on device\" \"$T/ck.err\""
  check "no checkpoint and no temporary file left" "[ ! -e \"$D/run.ckpt\" ] && ! ls -A \"$D\" | grep -q tmp"
  mkdir -p "$D/an" 2>/dev/null || true
  "$B/analysis_node" --lcm-url "file://$T/ok.lcmlog?mode=r&speed=0" --out "$D/an" 2>"$T/an2.err"
  a2=$?
  check "analysis_node --out on a full disk: exit 1 naming the file ($(grep -m1 -e profile -e summary -e space "$T/an2.err"))" \
    "[ $a2 = 1 ] && grep -q -e \"profile.csv\" -e \"No space\" \"$T/an2.err\""
  check "no half-written profile.csv" "[ ! -s \"$D/an/profile.csv\" ] || [ \$(wc -l < \"$D/an/profile.csv\") -gt 1 ]"
  "$B/epi_render" "$T/ok.lcmlog" "$D/pic.png" 2>"$T/r.err"
  rrc=$?
  check "epi_render onto a full disk: exit 1 naming the picture ($(cat "$T/r.err"))" \
    "[ $rrc = 1 ] && grep -q \"pic.png\" \"$T/r.err\""
  check "no picture and no temporary left" "[ ! -e \"$D/pic.png\" ] && ! ls -A \"$D\" | grep -q tmp"
  umount "$D"
  echo "test_disk_full: $fails failed"
  [ $fails = 0 ]
'
