"""check_export.py LOG VTK_DIR [SUMMARY_YAML] - epi_export's files against the log.

For every state of LOG (read with the epi Python reader): the cells file has one polygon per
cell, the cell's ring as its points, the STATE's areas, sides and traction, row 1 = the
cells with a free edge; the junctions file has one line per edge shared by two cells; every
DataArray holds tuples x components values and the offsets end at the connectivity's
length.  With SUMMARY_YAML (analysis_node of the same log), the mean over states of the
per-state mean junction tension equals its mean_tension.  Exit 1 if any check failed.
"""
import sys
import xml.etree.ElementTree as ET

import numpy as np

import epi

log, d = sys.argv[1], sys.argv[2]
summary = sys.argv[3] if len(sys.argv) > 3 else None
fails = 0


def check(what, ok):
    global fails
    if not ok:
        print("FAIL: " + what)
        fails += 1
    return ok


def piece(path):
    root = ET.parse(path).getroot()
    p = root.find("PolyData/Piece")
    arrays = {}
    for sec in ("PointData", "CellData", "Points", "Lines", "Polys"):
        for a in p.findall(sec + "/DataArray"):
            v = np.array(a.text.split(), dtype=float)
            k = int(a.get("NumberOfComponents", "1"))
            arrays[(sec, a.get("Name"))] = v.reshape(-1, k) if k > 1 else v
    return {k: int(v) for k, v in p.attrib.items()}, arrays


def shared_edges(s):
    edges = set()
    for c in range(s.nc):
        r = s.cell(c).tolist()
        edges.update(zip(r, r[1:] + r[:1]))
    return edges


states = epi.states(log)
pvd = ET.parse(d + "/run.pvd").getroot().findall("Collection/DataSet")
check("the .pvd lists two parts per state (%d for %d)" % (len(pvd), len(states)),
      len(pvd) == 2 * len(states))
mean_T = []
for i, s in enumerate(states):
    cycle = "%08d" % s.cycle
    check("pvd entry %d is cycle %d" % (2 * i, s.cycle),
          float(pvd[2 * i].get("timestep")) == s.cycle and pvd[2 * i].get("part") == "0" and
          pvd[2 * i + 1].get("part") == "1")
    n, a = piece(d + "/cells_%s.vtp" % cycle)
    ok = check("cycle %d: %d polygons for %d cells" % (s.cycle, n["NumberOfPolys"], s.nc),
               n["NumberOfPolys"] == s.nc and n["NumberOfLines"] == 0)
    check("cycle %d: points are the rings" % s.cycle, n["NumberOfPoints"] == int(s.cell_nv.sum())
          and a[("Points", "Points")].shape == (n["NumberOfPoints"], 3)
          and np.array_equal(a[("PointData", "vertex")], s.ring))
    off = a[("Polys", "offsets")]
    check("cycle %d: offsets end at the connectivity" % s.cycle,
          len(off) == s.nc and off[-1] == len(a[("Polys", "connectivity")]))
    for name in ("id", "row", "sides", "area", "perimeter", "aspect", "pressure", "J", "K"):
        check("cycle %d: %s has a value per cell" % (s.cycle, name), len(a[("CellData", name)]) == s.nc)
    check("cycle %d: areas are the STATE's" % s.cycle,
          np.allclose(a[("CellData", "area")], s.area, rtol=1e-12, atol=0))
    check("cycle %d: sides are the rings' lengths" % s.cycle,
          np.array_equal(a[("CellData", "sides")], s.cell_nv))
    check("cycle %d: traction is the STATE's" % s.cycle,
          np.array_equal(a[("CellData", "traction")][:, :2], s.traction) if len(s.traction)
          else not a[("CellData", "traction")].any())
    check("cycle %d: aspect >= 1" % s.cycle, (a[("CellData", "aspect")] >= 1 - 1e-12).all())
    edges = shared_edges(s)
    free = [c for c in range(s.nc)
            if any((v, u) not in edges for u, v in zip(s.cell(c).tolist(), np.roll(s.cell(c), -1).tolist()))]
    rows = a[("CellData", "row")]
    if s.boundary == 2:
        check("cycle %d: row 1 is the cells with a free edge" % s.cycle,
              sorted(np.nonzero(rows == 1)[0].tolist()) == free and (rows >= 1).all())
    elif s.boundary == 0:
        check("cycle %d: a periodic tissue has no rows" % s.cycle, (rows == 0).all())
    nj = sum(1 for (u, v) in edges if (v, u) in edges) // 2
    m, b = piece(d + "/junctions_%s.vtp" % cycle)
    check("cycle %d: %d lines for %d shared edges" % (s.cycle, m["NumberOfLines"], nj),
          m["NumberOfLines"] == nj and m["NumberOfPolys"] == 0 and m["NumberOfPoints"] == 2 * nj)
    check("cycle %d: tension, length and cells per junction" % s.cycle,
          len(b[("CellData", "tension")]) == nj and len(b[("CellData", "length")]) == nj and
          b[("CellData", "cells")].shape == (nj, 2))
    check("cycle %d: junction lengths match their end points (unwrapped)" % s.cycle,
          np.allclose(np.hypot(*(b[("Points", "Points")][1::2, :2] - b[("Points", "Points")][0::2, :2]).T),
                      b[("CellData", "length")], rtol=1e-9))
    mean_T.append(float(np.mean(b[("CellData", "tension")])))
if summary:
    want = float([l.split(":")[1] for l in open(summary) if l.startswith("mean_tension:")][0])
    got = float(np.mean(mean_T))
    check("mean tension %.12g = analysis_node's %.12g" % (got, want),
          abs(got - want) <= 1e-9 * max(1, abs(want)))
print("check_export: %d states, %d failed checks" % (len(states), fails))
sys.exit(1 if fails else 0)
