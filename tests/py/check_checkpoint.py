"""check_checkpoint.py CKPT LOG - the Python reader's checkpoint against the run's own log.

CKPT is the checkpoint sim_node wrote at the end of the run whose STATE/PARAMS log is LOG
(its last STATE is of the same cycle).  Checks: the format version; the cycle and run id of the
last STATE; the vertex positions, rings, areas and basal
centres bit for bit; every registered move by name with the STATE's counters
mc.attempted/invalid/accepted.<move>; a damaged copy and a truncated one refused with a
reason.  Exit 1 if any check failed.
"""
import sys

import numpy as np

import epi

ckpt, log = sys.argv[1], sys.argv[2]
fails = 0


def check(ok, what):
    global fails
    print("%s: %s" % ("ok" if ok else "FAIL", what))
    fails += 0 if ok else 1


ck = epi.read_checkpoint(ckpt)
last = [m.msg for m in epi.read_log(log, kinds=("state",))][-1]
check(ck.version == ck.VERSION == 6, "format version %d" % ck.version)
check(ck.cycle == last.cycle and ck.run_id == last.run_id,
      "cycle %d and run id %s are the last STATE's (%d, %s)" % (ck.cycle, ck.run_id, last.cycle, last.run_id))
xy = epi.checkpoint_vertices(ck)
check(ck.nv == last.nv and np.array_equal(xy[:, 0], last.vx) and np.array_equal(xy[:, 1], last.vy),
      "%d vertex positions bit for bit" % ck.nv)
check(ck.nc == last.nc and list(ck.cell_nv) == list(last.cell_nv) and list(ck.ring_vertex) == list(last.ring),
      "%d cell rings" % ck.nc)
check(np.array_equal(ck.cell_area, last.area) and np.array_equal(ck.cell_J, last.J),
      "cached areas and J bit for bit")
check(ck.nb == last.nb and np.array_equal(ck.basal_x, last.basal_x), "basal centres (%d)" % ck.nb)
counters = dict(zip(last.counter_name, last.counter))
# every registered move (STATE names their counters in the registry's order), the shipped
# three first: a move added to the registry is not a format break, nor a failure here
registered = [n[len("mc.attempted."):] for n in last.counter_name if n.startswith("mc.attempted.")]
check(list(ck.move_name) == registered and registered[:3] == ["displace", "split", "collapse"],
      "the moves by name: %s, STATE's %s" % (list(ck.move_name), registered))
for k, name in enumerate(ck.move_name):
    for what, vals in (("attempted", ck.move_attempted), ("invalid", ck.move_invalid),
                       ("accepted", ck.move_accepted)):
        key = "mc.%s.%s" % (what, name)
        check(counters.get(key) == vals[k], "%s = %s, the STATE's %s" % (key, vals[k], counters.get(key)))
check(ck.move_attempted[0] > 0, "the run attempted displacements (%d)" % ck.move_attempted[0])

data = open(ckpt, "rb").read()
for what, bad in (("one byte flipped", data[:100] + bytes([data[100] ^ 1]) + data[101:]),
                  ("truncated", data[: len(data) // 2])):
    try:
        epi.decode_checkpoint(bad, what)
        check(False, "%s refused" % what)
    except epi.CheckpointError as e:
        check("checksum" in str(e), "%s refused: %s" % (what, e))
try:
    epi.decode_checkpoint(b"EPICKPT\n\x05\x00\x00\x00\x04\x03\x02\x01", "old")
    check(False, "a version-5 checkpoint refused")
except epi.CheckpointError as e:
    check("checkpoint version 5" in str(e), "a version-5 checkpoint refused: %s" % e)
sys.exit(1 if fails else 0)
