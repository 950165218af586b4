/* ring_update.h - the O(1) evaluation of a move that changes a cell's ring locally: a run
 * of one or two ring slots replaced by one point.  A displacement replaces v by its new
 * position (mc_displace.c); a junction removal replaces (v, w) by their midpoint in the two
 * cells that share the edge v-w, and v or w alone by it in the others (mc_collapse.c).  The
 * cell's cached measures (epi_cell: area, centroid, shared length, sum of l^2, perimeter)
 * are updated from the edges of the run; the turns change only at the run's two ends and
 * the new point, so convexity and the winding are checked there; the terms (model/terms/)
 * give the energy from the updated measures.
 *
 * Every position is relative to one origin per attempt (the moved vertex's old position):
 * a vertex's relative position, and so an edge's length, are then the same doubles in every
 * cell that has it.  Internal to the moves (not part of the public API). */
#ifndef EPI_RING_UPDATE_H
#define EPI_RING_UPDATE_H

#include <math.h>

#include "energy_terms.h"
#include "mc_internal.h"

/* The box as a local move reads it, copied once per attempt (the proposal's stores could
 * otherwise alias it, and the compiler would reload it after each). */
typedef struct {
  double lx, ly, hx, hy; /* periods and half periods */
  double period;         /* the smallest wrapping period, or INFINITY */
} disp_box;

static inline void disp_box_init(const epi_box *b, disp_box *d)
{
  d->lx = b->lx;
  d->ly = b->ly;
  d->hx = 0.5 * b->lx;
  d->hy = 0.5 * b->ly;
  d->period = b->kind == EPI_BOX_OPEN ? INFINITY
              : epi_box_wraps_y(b)    ? (b->lx < b->ly ? b->lx : b->ly) /* fmin: a call */
                                      : b->lx;
}

/* The point (x, y) relative to (ox, oy), minimum image (epi_box_minimg) in a box of kind
 * `kind` (a constant where it is inlined). */
static inline __attribute__((always_inline)) void rel_point(double x, double y, double ox,
                                                            double oy, const disp_box *b,
                                                            epi_box_kind kind, double *rx,
                                                            double *ry)
{
  double dx = x - ox, dy = y - oy;
  if (kind != EPI_BOX_OPEN) dx = epi_box_minimg_near(dx, b->lx, b->hx);
  if (kind == EPI_BOX_PERIODIC) dy = epi_box_minimg_near(dy, b->ly, b->hy);
  *rx = dx;
  *ry = dy;
}

/* Position of vertex id relative to (ox, oy), as rel_point. */
static inline __attribute__((always_inline)) void rel(const double *vxy, int32_t id, double ox,
                                                      double oy, const disp_box *b,
                                                      epi_box_kind kind, double *x, double *y)
{
  rel_point(vxy[2 * id], vxy[2 * id + 1], ox, oy, b, kind, x, y);
}

/* The rule of epi_ring_measure at one vertex: the turn from the incoming edge (px, py) to
 * the outgoing (ex, ey) must be a left turn (or straight and not a spike). */
static inline int turn_ok(double px, double py, double ex, double ey)
{
  const double turn = px * ey - py * ex, dot = px * ex + py * ey;
  const double tol = EPI_STRAIGHT_TOL * (px * px + py * py + ex * ex + ey * ey);
  return !(turn < -tol || (turn <= tol && dot <= 0.0));
}

/* turn_ok's verdict where it needs no tolerance: a left turn (turn > 0 >= -tol, whatever the
 * tolerance) by less than a right angle (dot > 0), the case at nearly every vertex of a
 * tissue of pentagons to heptagons.  0: turn_ok must decide.  The same products as turn_ok's,
 * so the same bits. */
static inline int turn_clear(double px, double py, double ex, double ey)
{
  return (px * ey - py * ex > 0.0) & (px * ex + py * ey > 0.0);
}

/* The ring goes from downwards to upwards at a vertex (counted once for a ring that winds
 * once, epi_ring_measure).  Either sign is as likely: no branch (&, not &&). */
static inline int turns_up(double py, double ey) { return (py < 0.0) & (ey >= 0.0); }

enum { LOCAL_OK = 0, LOCAL_INVALID = 1, LOCAL_UNDECIDED = 2 };

/* How many times the ring ... aa, a, r[0], ..., r[nr-1], b, bb ... (nr = 1 or 2) goes
 * from downwards to upwards at a, the run and b (turns_up). */
static inline __attribute__((always_inline)) int
ring_run_turns_up(double aay, double ay, const double *ry, int nr, double by, double bby)
{
  int up = turns_up(ay - aay, ry[0] - ay) + turns_up(by - ry[nr - 1], bby - by);
  for (int i = 0; i < nr; i++) {
    const double py = i ? ry[i - 1] : ay, ny = i + 1 < nr ? ry[i + 1] : by;
    up += turns_up(ry[i] - py, ny - ry[i]);
  }
  return up;
}

/* The run between a and b replaced by the point w (... aa, a, w, b, bb ...): the turns at
 * a, w and b pass turn_ok (decided by turn_clear where it can: the same verdict).  Positions
 * relative to a common origin. */
static inline __attribute__((always_inline)) int
ring_replace_convex(double aax, double aay, double ax, double ay, double wx, double wy,
                    double bx, double by, double bbx, double bby)
{
  if (turn_clear(ax - aax, ay - aay, wx - ax, wy - ay) &
      turn_clear(wx - ax, wy - ay, bx - wx, by - wy) &
      turn_clear(bx - wx, by - wy, bbx - bx, bby - by))
    return 1;
  return turn_ok(ax - aax, ay - aay, wx - ax, wy - ay) &
         turn_ok(wx - ax, wy - ay, bx - wx, by - wy) &
         turn_ok(bx - wx, by - wy, bbx - bx, bby - by);
}

/* ring_replace_convex with each turn decided on its own, by turn_clear where it can (which
 * implies turn_ok: the same verdict): where one turn is not clear only its own tolerance is
 * computed.  The junction removal's: in each cell with v or w alone the merged vertex lies
 * half an edge outside the old corner, a right angle or sharper (in a regular hexagonal
 * tissue 82 degrees), so turn_clear fails there at nearly every removal. */
static inline __attribute__((always_inline)) int
ring_replace_convex_each(double aax, double aay, double ax, double ay, double wx, double wy,
                         double bx, double by, double bbx, double bby)
{
  const double p0x = ax - aax, p0y = ay - aay, p1x = wx - ax, p1y = wy - ay;
  const double p2x = bx - wx, p2y = by - wy, p3x = bbx - bx, p3y = bby - by;
  return (turn_clear(p0x, p0y, p1x, p1y) || turn_ok(p0x, p0y, p1x, p1y)) &
         (turn_clear(p1x, p1y, p2x, p2y) || turn_ok(p1x, p1y, p2x, p2y)) &
         (turn_clear(p2x, p2y, p3x, p3y) || turn_ok(p2x, p2y, p3x, p3y));
}

/* The new ring's count of upward turns at a, w and b (as ring_run_turns_up). */
static inline int ring_replace_turns_up(double aay, double ay, double wy, double by, double bby)
{
  return turns_up(ay - aay, wy - ay) + turns_up(wy - ay, by - wy) + turns_up(by - wy, bby - by);
}

/* The run between a and b replaced by the point w (the junction removal's): convex at a, w
 * and b (ring_replace_convex_each), and the ring must still go from downwards to upwards
 * once: up_old, the old ring's count at a, the run and b, must be the new one's at a, w and b
 * (the turns elsewhere are unchanged).  1 when the new ring is valid. */
static inline __attribute__((always_inline)) int
ring_replace_ok(double aax, double aay, double ax, double ay, double wx, double wy, double bx,
                double by, double bbx, double bby, int up_old)
{
  return ring_replace_convex_each(aax, aay, ax, ay, wx, wy, bx, by, bbx, bby) &&
         ring_replace_turns_up(aay, ay, wy, by, bby) == up_old;
}

/* Cell c's measures after the change of its ring, from its cache and the change of each
 * sum: da2 of twice the area, (s1x, s1y) of the first moment sum (r_k + r_k+1) cross_k about
 * the origin (ox, oy), dshared, dl2, dperim of the shared length, the sum of l^2 and the
 * perimeter; then its energy and new cache into out.  reach: a bound on the distance from
 * the origin to the nearest vertex of the new ring.  LOCAL_UNDECIDED when the full
 * evaluation might find the cell spanning half a wrapping period, else LOCAL_OK.
 *
 * The full evaluation unwraps every vertex by its minimum image about the origin and
 * refuses a ring whose extent is half a period or more.  Every vertex of the new ring lies
 * within P/2 of its nearest one to the origin, so within reach + P/2 of the origin: when
 * P + 2 reach is below the period, that unwrapping is the true one and the extent (at most
 * P/2) below half a period, so the full evaluation accepts the ring's geometry as the
 * update does.  Otherwise the full evaluation decides (a removal in an 8 x 8 box found a
 * 9-sided cell of perimeter 6.8, not around the origin, that it refuses). */
static inline __attribute__((always_inline)) int
ring_update_eval(const epi_mesh *m, const epi_params *p, const disp_box *b, epi_box_kind kind,
                 int32_t c, double ox, double oy, double da2, double s1x, double s1y,
                 double dshared, double dl2, double dperim, double reach,
                 epi_cell_eval *out)
{
  const epi_cell *cell = &m->cell[c];
  const double a2 = 2.0 * cell->area + da2;
  /* The centroid moves from the cached one, g (relative to the origin), by
   * (S' - 3 da2 g) / (3 a2'), S' the change of the first moment about the origin. */
  double gx, gy;
  rel_point(cell->ax, cell->ay, ox, oy, b, kind, &gx, &gy);
  const double dsx = s1x - 3.0 * da2 * gx;
  const double dsy = s1y - 3.0 * da2 * gy;
  epi_ring_measures mz;
  mz.a2 = a2;
  mz.area = 0.5 * a2;
  mz.cx = cell->ax;
  mz.cy = cell->ay;
  if (a2 != 0.0) {
    mz.cx += dsx / (3.0 * a2);
    mz.cy += dsy / (3.0 * a2);
  }
  mz.x0 = cell->ax;
  mz.y0 = cell->ay;
  mz.sx = dsx;
  mz.sy = dsy;
  mz.shared_len = cell->shared_len + dshared;
  mz.sum_l2 = cell->sum_l2 + dl2;
  mz.perim = cell->perim + dperim;
  mz.free_len = mz.perim - mz.shared_len;
  mz.convex = 1;
  if (!(mz.perim < b->period - 2.0 * reach)) return LOCAL_UNDECIDED;

  const int has_basal = m->bx != NULL;
  const epi_term_cell tc = {cell->J, cell->K, &m->box, has_basal ? m->bx[c] : 0.0,
                            has_basal ? m->by[c] : 0.0};
  out->energy = epi_terms_energy(&mz, &tc, p, has_basal);
  double cx = mz.cx, cy = mz.cy;
  epi_box_wrap_cheap(&m->box, &cx, &cy);
  out->area = mz.area;
  out->perim = mz.perim;
  out->cx = cx;
  out->cy = cy;
  out->shared_len = mz.shared_len;
  out->sum_l2 = mz.sum_l2;
  return LOCAL_OK;
}

#endif
