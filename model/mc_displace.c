/* mc_displace.c - move (i): displace a vertex by a distance uniform in [0, dr] in a uniform
 * direction.  The hot path, O(1): each cell around v has its ring's measures cached
 * (epi_cell: area, centroid, shared length, sum of l^2, perimeter); the displacement
 * updates them from v's two ring edges in that cell, checks convexity at v and its two
 * ring neighbours only, and the terms (model/terms/) give the new energy from the updated
 * measures.  The full evaluation of every cell around v (epi_displace_eval_full) stays as
 * the oracle (tests/test_mc_incremental.c) and as the fallback where the local rule cannot
 * decide (a cell that might span half a periodic box). */
#include <math.h>
#include <string.h>

#include "energy_terms.h"
#include "mc_internal.h"

/* Position of vertex id relative to (cx, cy), minimum image. */
static inline void rel(const epi_mesh *m, int32_t id, double cx, double cy, double *x, double *y)
{
  double dx = m->vxy[2 * id] - cx, dy = m->vxy[2 * id + 1] - cy;
  epi_box_minimg(&m->box, &dx, &dy);
  *x = dx;
  *y = dy;
}

/* The rule of epi_ring_measure at one vertex: the turn from the incoming edge (px, py) to
 * the outgoing (ex, ey) must be a left turn (or straight and not a spike); *up counts the
 * edges where the ring goes from downwards to upwards (once for a ring that winds once). */
static inline int turn_ok(double px, double py, double ex, double ey, int *up)
{
  const double turn = px * ey - py * ex, dot = px * ex + py * ey;
  const double tol = EPI_STRAIGHT_TOL * (px * px + py * py + ex * ex + ey * ey);
  *up += (py < 0.0 && ey >= 0.0);
  return !(turn < -tol || (turn <= tol && dot <= 0.0));
}

/* The smallest box period that wraps, or INFINITY. */
static inline double wrap_period(const epi_box *b)
{
  if (b->kind == EPI_BOX_OPEN) return INFINITY;
  return epi_box_wraps_y(b) ? fmin(b->lx, b->ly) : b->lx;
}

enum { LOCAL_OK = 0, LOCAL_INVALID = 1, LOCAL_UNDECIDED = 2 };

/* Cell c with v moved by (ddx, ddy): the new measures from the cache, the validity at v and
 * its two ring neighbours, and the energy.  Adds v's interior angle into *angle when not
 * NULL. */
static int displace_cell(const epi_mesh *m, const epi_params *p, int32_t c, int32_t v,
                         double ddx, double ddy, epi_cell_eval *out, double *angle)
{
  const epi_cell *cell = &m->cell[c];
  const int n = cell->n;
  if (n < 3) return LOCAL_INVALID;
  const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
  int k = 0;
  while (r[k].v != v) k++;
  const int km = k ? k - 1 : n - 1, kmm = km ? km - 1 : n - 1;
  const int kp = k + 1 == n ? 0 : k + 1, kpp = kp + 1 == n ? 0 : kp + 1;
  /* the frame: the cached centroid, about which the old first moment is zero */
  const double ox = cell->ax, oy = cell->ay;
  double ax, ay, px, py, vx, vy, qx, qy, bx, by;
  rel(m, r[kmm].v, ox, oy, &ax, &ay);
  rel(m, r[km].v, ox, oy, &px, &py);
  rel(m, v, ox, oy, &vx, &vy);
  rel(m, r[kp].v, ox, oy, &qx, &qy);
  rel(m, r[kpp].v, ox, oy, &bx, &by);
  const double wx = vx + ddx, wy = vy + ddy; /* v's new position */

  /* convexity and winding at p, v, q: the turns elsewhere are unchanged */
  int up_old = 0, up_new = 0;
  turn_ok(px - ax, py - ay, vx - px, vy - py, &up_old);
  turn_ok(vx - px, vy - py, qx - vx, qy - vy, &up_old);
  turn_ok(qx - vx, qy - vy, bx - qx, by - qy, &up_old);
  const int convex = turn_ok(px - ax, py - ay, wx - px, wy - py, &up_new) &
                     turn_ok(wx - px, wy - py, qx - wx, qy - wy, &up_new) &
                     turn_ok(qx - wx, qy - wy, bx - qx, by - qy, &up_new);
  if (!convex || up_new != up_old) return LOCAL_INVALID;

  /* the two edges' old and new contributions */
  const double c1 = px * vy - vx * py, c2 = vx * qy - qx * vy;  /* p x v, v x q */
  const double n1 = px * wy - wx * py, n2 = wx * qy - qx * wy;  /* p x w, w x q */
  const double a2 = 2.0 * cell->area + ((n1 + n2) - (c1 + c2));
  const double dsx = ((px + wx) * n1 + (wx + qx) * n2) - ((px + vx) * c1 + (vx + qx) * c2);
  const double dsy = ((py + wy) * n1 + (wy + qy) * n2) - ((py + vy) * c1 + (vy + qy) * c2);
  const double l2a = (vx - px) * (vx - px) + (vy - py) * (vy - py);
  const double l2b = (qx - vx) * (qx - vx) + (qy - vy) * (qy - vy);
  const double m2a = (wx - px) * (wx - px) + (wy - py) * (wy - py);
  const double m2b = (qx - wx) * (qx - wx) + (qy - wy) * (qy - wy);
  const double dla = sqrt(m2a) - sqrt(l2a), dlb = sqrt(m2b) - sqrt(l2b);
  epi_ring_measures mz;
  mz.a2 = a2;
  mz.area = 0.5 * a2;
  mz.cx = ox;
  mz.cy = oy;
  if (a2 != 0.0) {
    mz.cx = ox + dsx / (3.0 * a2);
    mz.cy = oy + dsy / (3.0 * a2);
  }
  mz.x0 = ox;
  mz.y0 = oy;
  mz.sx = dsx;
  mz.sy = dsy;
  mz.shared_len = cell->shared_len + ((r[km].nbr != EPI_FREE ? dla : 0.0) +
                                      (r[k].nbr != EPI_FREE ? dlb : 0.0));
  mz.sum_l2 = cell->sum_l2 + ((m2a - l2a) + (m2b - l2b));
  mz.perim = cell->perim + (dla + dlb);
  mz.free_len = mz.perim - mz.shared_len;
  mz.convex = 1;
  /* minimum-image geometry: the cell must span less than half a wrapping period; its width
   * is at most half its perimeter, so below one period it does */
  if (!(mz.perim < wrap_period(&m->box))) return LOCAL_UNDECIDED;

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
  if (angle) {
    const double ex = qx - wx, ey = qy - wy, fx = px - wx, fy = py - wy;
    *angle += atan2(ex * fy - ey * fx, ex * fx + ey * fy);
  }
  return LOCAL_OK;
}

/* Angles must be summed only where convexity alone does not guarantee that they close
 * once (see epi_angles_ok): interior vertices of degree >= 4, outline ones with >= 3 cells. */
static inline int angles_needed(int ncell, int outline)
{
  return outline ? (ncell >= 3) : (ncell >= 4);
}

/* The outline check of a displacement (free edges crossing nothing). */
static int displace_outline_ok(const epi_mesh *m, const epi_pos_override *ov, epi_proposal *prop,
                               double ox, double oy)
{
  for (int q = 0; q < prop->ncell; q++) {
    int32_t c = prop->cell[q];
    prop->n[q] = m->cell[c].n;
    memcpy(prop->ring[q], epi_mesh_ring(m, (size_t)c), prop->n[q] * sizeof prop->ring[q][0]);
  }
  return epi_prop_outline_ok(m, ov, prop->cell, prop->ncell, prop->n, prop->ring, ox, oy);
}

static void displace_init(const epi_mesh *m, int32_t v, double nx, double ny, epi_proposal *prop)
{
  prop->type = &epi_move_displace;
  prop->v = v;
  prop->w = -1;
  prop->pv[0] = nx;
  prop->pv[1] = ny;
  prop->ncell = m->vcells[v].n;
  for (int q = 0; q < prop->ncell; q++) prop->cell[q] = m->vcells[v].cell[q];
}

int epi_displace_eval_full(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double nx, double ny, epi_proposal *prop)
{
  if (!epi_confined_ok(o, nx, ny)) return EPI_EMESH;
  displace_init(m, v, nx, ny, prop);
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const epi_pos_override ov = {{v, -1}, {nx, 0.0}, {ny, 0.0}};
  const int nc = prop->ncell;
  const int outline = epi_mesh_vertex_on_outline(m, v);
  const int need_angles = angles_needed(nc, outline);
  epi_angle_acc acc;
  epi_angle_acc_init(&acc);
  double dE = 0.0;
  for (int q = 0; q < nc; q++) {
    const int32_t c = prop->cell[q];
    int rc = epi_prop_eval_cell(m, p, &ov, ox, oy, c, epi_mesh_ring(m, (size_t)c), m->cell[c].n,
                                &prop->eval[q], need_angles ? &acc : NULL);
    if (rc) return rc;
    dE += prop->eval[q].energy - m->cell[c].energy;
  }
  if (need_angles && !epi_angles_close(&acc, 0, outline)) return EPI_EMESH;
  if (outline && !displace_outline_ok(m, &ov, prop, ox, oy)) return EPI_EMESH;
  prop->dE = dE;
  return EPI_OK;
}

int epi_displace_eval(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                      double nx, double ny, epi_proposal *prop)
{
  if (!epi_confined_ok(o, nx, ny)) return EPI_EMESH;
  displace_init(m, v, nx, ny, prop);
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const int nc = prop->ncell;
  const int outline = epi_mesh_vertex_on_outline(m, v);
  const int need_angles = angles_needed(nc, outline);
  double asum = 0.0, dE = 0.0;
  for (int q = 0; q < nc; q++) {
    const int32_t c = prop->cell[q];
    int rc = displace_cell(m, p, c, v, nx - ox, ny - oy, &prop->eval[q],
                           need_angles ? &asum : NULL);
    if (rc == LOCAL_UNDECIDED) return epi_displace_eval_full(m, p, o, v, nx, ny, prop);
    if (rc) return EPI_EMESH;
    dE += prop->eval[q].energy - m->cell[c].energy;
  }
  if (need_angles && !epi_angles_ok(asum, outline)) return EPI_EMESH;
  if (outline) {
    const epi_pos_override ov = {{v, -1}, {nx, 0.0}, {ny, 0.0}};
    if (!displace_outline_ok(m, &ov, prop, ox, oy)) return EPI_EMESH;
  }
  prop->dE = dE;
  return EPI_OK;
}

int epi_propose_displace(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                         int32_t v, gsl_rng *rng, epi_proposal *prop)
{
  const double r = p->dr * gsl_rng_uniform(rng);
  const double th = 2.0 * M_PI * gsl_rng_uniform(rng);
  const double nx = m->vxy[2 * v] + r * cos(th), ny = m->vxy[2 * v + 1] + r * sin(th);
  return epi_displace_eval(m, p, o, v, nx, ny, prop);
}

static int propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                   const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  (void)u_ahead;
  return epi_propose_displace(m, p, o, v, rng, prop);
}

static void apply(epi_mesh *m, const epi_proposal *prop)
{
  epi_mesh_set_position(m, prop->v, prop->pv[0], prop->pv[1]);
  epi_prop_store_eval(m, prop);
}

/* The positions displace_cell reads: in each cell around v, v's two ring neighbours and
 * theirs (the rest of the ring is not read). */
static void prefetch_positions(const epi_mesh *m, int32_t v)
{
  const epi_vertex_cells *vc = &m->vcells[v];
  for (int q = 0; q < vc->n; q++) {
    const int32_t c = vc->cell[q];
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    int k = 0;
    while (k < n && r[k].v != v) k++;
    if (k == n || n < 3) continue;
    const int km = k ? k - 1 : n - 1, kmm = km ? km - 1 : n - 1;
    const int kp = k + 1 == n ? 0 : k + 1, kpp = kp + 1 == n ? 0 : kp + 1;
    __builtin_prefetch(&m->vxy[2 * r[kmm].v]);
    __builtin_prefetch(&m->vxy[2 * r[km].v]);
    __builtin_prefetch(&m->vxy[2 * r[kp].v]);
    __builtin_prefetch(&m->vxy[2 * r[kpp].v]);
  }
}

const epi_move_type epi_move_displace = {"displace", 0, propose, apply, NULL, NULL,
                                         prefetch_positions};
