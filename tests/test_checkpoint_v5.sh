#!/usr/bin/env bash
# test_checkpoint_v5 - a real checkpoint of format version 5 (the hand-kept binary layout
# before checkpoint_t; tests/data/island_r3_v5.ckpt, written by the sim_node of commit
# 83b5ce4, tests/data/README.md) is refused, not misread: sim_node --resume exits 2 with a
# message naming the file, its version, the version read today and what to do, as
# docs/clients.md says; the Python reader (epi.read_checkpoint) refuses it the same way.
# test_checkpoint.c and tests/py/check_checkpoint.py only see synthesized headers.
set -u
. "${EPI_SOURCE_DIR:?}/tests/lib.sh"
PY=${EPI_PYTHON:-/usr/bin/python3}
export LC_ALL=C
V5=$S/tests/data/island_r3_v5.ckpt
# the file is what the test says it is: the old magic, version 5, the byte-order mark
check "the data file is a version-5 binary checkpoint" \
  '[ "$(head -c 16 "$V5" | od -An -tx1 | tr -d " \n")" = "455049434b50540a0500000004030201" ]'

want_what="finish that run with the program that wrote it, or start it again"
"$B/sim_node" --resume "$V5" --cycles 40 --quiet --no-control \
  --lcm-url "file://$T/x.lcmlog?mode=w" >"$T/sim.out" 2>"$T/sim.err"
rc=$?
check "sim_node --resume of a version-5 checkpoint: exit 2 (got $rc)" '[ "$rc" = 2 ]'
check "sim_node names the file, version 5 and version 6: $(head -c 300 "$T/sim.err")" \
  'grep -qF "$V5: checkpoint version 5, this program reads version 6 (epi.checkpoint_t)" "$T/sim.err"'
check "sim_node says what to do (docs/clients.md)" \
  'grep -qF "$want_what (docs/clients.md)" "$T/sim.err"'
check "sim_node published nothing" '[ ! -s "$T/x.lcmlog" ]'

PYTHONPATH="$B/python" "$PY" - "$V5" "$want_what" >"$T/py.out" 2>&1 <<'PY'
import sys
import epi
path, what = sys.argv[1], sys.argv[2]
try:
    epi.read_checkpoint(path)
except epi.CheckpointError as e:
    msg = str(e)
    print(msg)
    want = "%s: checkpoint version 5, this reader reads version 6" % path
    sys.exit(0 if msg.startswith(want) and what in msg and "docs/clients.md" in msg else 1)
print("read without an error")
sys.exit(1)
PY
rc=$?
check "epi.read_checkpoint refuses it naming the file, versions 5 and 6 and what to do: $(head -c 400 "$T/py.out")" \
  '[ "$rc" = 0 ]'
echo "test_checkpoint_v5: $fails failed"
[ "$fails" = 0 ]
