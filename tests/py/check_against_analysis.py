"""check_against_analysis.py RUN_LOG PROFILE_LOG|- OUT_DIR - the epi reader against analysis_node.

Recomputes from the states that epi.states() gives (numpy arrays) what analysis_node wrote
into OUT_DIR/summary.yaml and OUT_DIR/profile.csv, with definitions written out here
independently of the C code (docs/analysis.md): the pooled polygon fractions, area ratios
and shape index; row 1 (the cells with a free edge: an edge of its ring that no other ring
has reversed), its cell count and its mean apical-basal offset (the mean over states of the
per-state row mean); and that the last PROFILE message of PROFILE_LOG (unless "-") is
profile.csv.  OUT_DIR is only read.
Prints one line per check and exits 1 if any failed.
"""
import csv
import math
import os
import sys
import tempfile

import numpy as np

import epi

run_log, prof_log, out = sys.argv[1:4]
fails = 0


def check(what, ok):
    global fails
    print(("ok: " if ok else "FAIL: ") + what)
    fails += not ok


def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


def summary(path):
    """The top-level scalars and one level of maps of summary.yaml (its simple layout)."""
    top, cur = {}, None
    for line in open(path):
        if not line.strip() or line.startswith("#"):
            continue
        k, _, v = line.strip().partition(":")
        v = v.strip().strip('"')
        if line.startswith(" "):
            # the polygon maps' "n: value"; deeper maps (provenance) are not read here
            if cur is not None and k.isdigit():
                top[cur][int(k)] = float(v)
        elif v == "":
            cur = k
            top[cur] = {}
        else:
            cur = None
            top[k] = v
    return top


S = summary(out + "/summary.yaml")
prof = list(csv.DictReader(l for l in open(out + "/profile.csv") if not l.startswith("#")))  # skip the provenance header
states = epi.states(run_log)
check("%d states read, as many as analysed (%s)" % (len(states), S["cycles_analyzed"]),
      len(states) == int(S["cycles_analyzed"]))
check("cycles %d..%d as in the summary" % (states[0].cycle, states[-1].cycle),
      states[0].cycle == int(S["first_cycle"]) and states[-1].cycle == int(S["last_cycle"]))
s0 = states[0]
check("arrays: vertices (nv, 2), basal and traction (nc, 2), rings cover ring_len",
      s0.vertices.shape[1] == 2 and s0.basal.shape == (s0.nc, 2) and
      s0.traction.shape == (s0.nc, 2) and int(s0.cell_nv.sum()) == len(s0.ring))

# pooled polygon statistics
sides = np.concatenate([s.cell_nv for s in states])
area = np.concatenate([s.area for s in states])
perim = np.concatenate([s.perimeter for s in states])
hexf = float(np.mean(sides == 6))
check("hexagon fraction %.12g = summary %s" % (hexf, S["hexagon_fraction"]),
      close(hexf, float(S["hexagon_fraction"])))
pf = {int(n): float(np.mean(sides == n)) for n in np.unique(sides)}
check("polygon fractions %s" % {n: round(v, 6) for n, v in pf.items()},
      set(pf) == set(S["polygon_fraction"]) and
      all(close(pf[n], S["polygon_fraction"][n]) for n in pf))
ar = {n: float(area[sides == n].mean() / area.mean()) for n in pf}
check("area ratios <a_n>/<a>", all(close(ar[n], S["area_ratio"][n]) for n in pf))
si = float(np.mean(perim / np.sqrt(area)))
check("shape index %.12g = summary %s" % (si, S["shape_index"]), close(si, float(S["shape_index"])))


# row 1: cells with a free edge
def row1(s):
    edges = set()
    for c in range(s.nc):
        r = s.cell(c)
        edges.update(zip(r.tolist(), np.roll(r, -1).tolist()))
    out = []
    for c in range(s.nc):
        r = s.cell(c)
        if any((b, a) not in edges for a, b in zip(r.tolist(), np.roll(r, -1).tolist())):
            out.append(c)
    return np.array(out)


counts, offsets = [], []
for s in states:
    c = row1(s)
    counts.append(len(c))
    offsets.append(float(np.mean(np.hypot(*(s.apical[c] - s.basal[c]).T))))
n1 = int(round(np.mean(counts)))
check("row 1 has %d cells, as profile.csv (%s)" % (n1, prof[0]["n_cells"]), n1 == int(prof[0]["n_cells"]))
off1 = float(np.mean(offsets))
check("row 1 mean offset %.12g = profile.csv %s" % (off1, prof[0]["offset"]),
      close(off1, float(prof[0]["offset"])))
if "area" in prof[0]:
    # the worked example of docs/contributing.md (tests/examples/obs_area.h): row 1's mean
    # cell area, the mean over states of the per-state row mean
    area1 = float(np.mean([np.mean(s.area[row1(s)]) for s in states]))
    check("row 1 mean area %.12g = profile.csv %s (the example observable)" % (area1, prof[0]["area"]),
          close(area1, float(prof[0]["area"])))
if "mean_area" in S:
    # its per-tissue observable: the mean over states of the mean cell area
    ma = float(np.mean([np.mean(s.area) for s in states]))
    check("mean cell area %.12g = summary %s (the example observable)" % (ma, S["mean_area"]),
          close(ma, float(S["mean_area"])))
# n_cells is each row's mean count over the states, rounded: the means add up to nc, the
# rounded ones to within half a cell per row (exactly nc only as the trajectory happens)
ncount = sum(int(r["n_cells"]) for r in prof)
check("the rows' cell counts add up to the cells of a state (%d; %d, within %d rows / 2)"
      % (s0.nc, ncount, len(prof)), abs(ncount - s0.nc) <= len(prof) // 2)

# the PROFILE message is profile.csv
msgs = [m for m in epi.read_log(prof_log) if m.kind == "profile"] if prof_log != "-" else []
if prof_log != "-":
    check("PROFILE messages in the profile log (%d)" % len(msgs), len(msgs) >= 1)
if msgs:
    p = msgs[-1].msg
    cols = epi.profile_columns(msgs[-1])
    header = [k for k in prof[0] if k != "row"] if prof else []
    same = p.nrows == len(prof) and list(cols) == header and all(
        close(cols[k][i], float(prof[i][k])) or (math.isnan(cols[k][i]) and prof[i][k] == "nan")
        for i in range(p.nrows) for k in header)
    check("the last PROFILE (version %d, %d rows, %d states) is profile.csv, all %d columns by name"
          % (msgs[-1].version, p.nrows, p.states, len(header)), same)
    sc = epi.profile_scalars(msgs[-1])
    check("its scalars are summary.yaml's (mean_tension %s, center_row %s)"
          % (sc.get("mean_tension"), sc.get("center_row")),
          all(close(sc[k], float(S[k])) for k in ("mean_tension", "mean_tension_sem", "bulk_tension",
                                                  "hexagon_fraction", "shape_index", "center_row")
              + (("mean_area", "mean_area_sem") if "mean_area" in S else ())))

# damage: a truncated copy raises LogError at the offset of the cut event
data = open(run_log, "rb").read()
evs = list(epi.read_events(run_log))
cut = evs[-1].offset + 40
fd, cut_path = tempfile.mkstemp(suffix=".lcmlog")
os.write(fd, data[:cut])
os.close(fd)
try:
    list(epi.read_events(cut_path))
    check("a truncated log raises LogError", False)
except epi.LogError as e:
    check("a truncated log raises LogError at offset %d, event %d: %s" % (e.offset, e.event, e.what),
          e.offset == evs[-1].offset and e.event == len(evs) - 1 and "truncated" in e.what)
finally:
    os.unlink(cut_path)
versions = sorted({m.version for m in epi.read_log(run_log)})
print("message versions in the log: %s" % versions)
sys.exit(1 if fails else 0)
