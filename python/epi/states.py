"""Tissue states of a log as numpy arrays."""
import collections

import numpy as np

from .messages import read_log


class State(collections.namedtuple("State", [
        "run_id", "instance", "seq", "cycle", "revision", "boundary", "box", "energy", "height",
        "vertices", "cell_nv", "ring_offset", "ring", "apical", "area", "perimeter",
        "cell_energy", "J", "K", "basal", "traction", "contour"])):
    """One STATE message.  vertices (nv, 2); cell c's ring (CCW vertex indices) is
    ring[ring_offset[c]:ring_offset[c] + cell_nv[c]]; apical, basal, traction (nc, 2) (basal
    and traction (0, 2) without a substrate layer); contour (nb, m) or (0, 0); box (lx, ly);
    boundary 0 periodic, 1 stripe, 2 open (island); instance "" in a version-1 log."""
    __slots__ = ()

    @property
    def nc(self):
        return len(self.cell_nv)

    def cell(self, c):
        """Vertex indices of cell c's ring."""
        o = self.ring_offset[c]
        return self.ring[o:o + self.cell_nv[c]]

    def polygon(self, c):
        """(n, 2) vertex positions of cell c as stored (wrapped in periodic directions)."""
        return self.vertices[self.cell(c)]


def _xy(x, y):
    return np.column_stack([np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)]) \
        if len(x) else np.zeros((0, 2))


def from_message(s):
    """A State from a decoded state_t of either version."""
    m = s.m if s.ncontour else 0
    return State(
        s.run_id, getattr(s, "instance", ""), s.seq, s.cycle, s.param_revision, s.boundary, (s.box_lx, s.box_ly),
        s.energy, s.height, _xy(s.vx, s.vy), np.asarray(s.cell_nv, dtype=np.int64),
        np.asarray(s.ring_offset, dtype=np.int64), np.asarray(s.ring, dtype=np.int64),
        _xy(s.apical_x, s.apical_y), np.asarray(s.area), np.asarray(s.perimeter),
        np.asarray(s.cell_energy), np.asarray(s.J), np.asarray(s.K),
        _xy(s.basal_x, s.basal_y), _xy(s.traction_x, s.traction_y),
        np.asarray(s.contour, dtype=np.float32).reshape(-1, m) if m else np.zeros((0, 0)))


def states(path, run_id=None, channels=None):
    """The states of the log in order as a list of State (of run_id only, if given)."""
    out = []
    for m in read_log(path, kinds=("state",), channels=channels):
        if run_id is None or m.msg.run_id == run_id:
            out.append(from_message(m.msg))
    return out
