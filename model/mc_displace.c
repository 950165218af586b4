/* mc_displace.c - move (i): displace a vertex by a distance uniform in [0, dr] in a uniform
 * direction.  The hot path, O(1): each cell around v has its ring's measures cached
 * (epi_cell: area, centroid, shared length, sum of l^2, perimeter); the displacement
 * updates them from v's two ring edges in that cell, checks convexity at v and its two
 * ring neighbours only, and the terms (model/terms/) give the new energy from the updated
 * measures.  The full evaluation of every cell around v (epi_displace_eval_full) stays as
 * the oracle (tests/test_mc_incremental.c) and as the fallback where the local rule cannot
 * decide (a cell that might span half a periodic box). */
/* GSL's inline gsl_rng_uniform (as mc.c) */
#define HAVE_INLINE 1
#include <math.h>
#include <string.h>

#include "energy_terms.h"
#include "mc_internal.h"

/* The box as the displacement reads it, copied once per attempt (the proposal's stores could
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

/* Position of vertex id relative to (ox, oy), minimum image (epi_box_minimg) in a box of
 * kind `kind` (a constant where it is inlined). */
static inline __attribute__((always_inline)) void rel(const double *vxy, int32_t id, double ox,
                                                      double oy, const disp_box *b,
                                                      epi_box_kind kind, double *x, double *y)
{
  double dx = vxy[2 * id] - ox, dy = vxy[2 * id + 1] - oy;
  if (kind != EPI_BOX_OPEN) dx = epi_box_minimg_near(dx, b->lx, b->hx);
  if (kind == EPI_BOX_PERIODIC) dy = epi_box_minimg_near(dy, b->ly, b->hy);
  *x = dx;
  *y = dy;
}

/* The rule of epi_ring_measure at one vertex: the turn from the incoming edge (px, py) to
 * the outgoing (ex, ey) must be a left turn (or straight and not a spike). */
static inline int turn_ok(double px, double py, double ex, double ey)
{
  const double turn = px * ey - py * ex, dot = px * ex + py * ey;
  const double tol = EPI_STRAIGHT_TOL * (px * px + py * py + ex * ex + ey * ey);
  return !(turn < -tol || (turn <= tol && dot <= 0.0));
}

/* The ring goes from downwards to upwards at a vertex (counted once for a ring that winds
 * once, epi_ring_measure).  Either sign is as likely: no branch (&, not &&). */
static inline int turns_up(double py, double ey) { return (py < 0.0) & (ey >= 0.0); }

enum { LOCAL_OK = 0, LOCAL_INVALID = 1, LOCAL_UNDECIDED = 2 };

/* Cell c with v moved by (ddx, ddy): the new measures from the cache, the validity at v and
 * its two ring neighbours, and the energy.  Also the edge vectors at v's new position to its
 * next and previous ring vertex (ang[0..3], for the angle closure) and whether an edge at v
 * is free (*free_at_v). */
static inline __attribute__((always_inline)) int
displace_cell(const epi_mesh *m, const epi_params *p, const disp_box *b, epi_box_kind kind,
              int32_t c, int32_t v, double ddx, double ddy, epi_cell_eval *out, double *ang,
              int *free_at_v)
{
  const epi_cell *cell = &m->cell[c];
  const int n = cell->n;
  if (n < 3) return LOCAL_INVALID;
  const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
  const int k = epi_ring_find(r, n, v);
  if (k < 0) return LOCAL_INVALID; /* not in a valid mesh */
  const int km = epi_ring_prev(k, n), kmm = epi_ring_prev(km, n);
  const int kp = epi_ring_next(k, n), kpp = epi_ring_next(kp, n);
  /* the frame: the cached centroid, about which the old first moment is zero */
  const double ox = cell->ax, oy = cell->ay;
  const double *vxy = m->vxy;
  double ax, ay, px, py, vx, vy, qx, qy, bx, by;
  rel(vxy, r[kmm].v, ox, oy, b, kind, &ax, &ay);
  rel(vxy, r[km].v, ox, oy, b, kind, &px, &py);
  rel(vxy, v, ox, oy, b, kind, &vx, &vy);
  rel(vxy, r[kp].v, ox, oy, b, kind, &qx, &qy);
  rel(vxy, r[kpp].v, ox, oy, b, kind, &bx, &by);
  const double wx = vx + ddx, wy = vy + ddy; /* v's new position */

  /* convexity and winding at p, v, q: the turns elsewhere are unchanged */
  const int up_old = turns_up(py - ay, vy - py) + turns_up(vy - py, qy - vy) +
                     turns_up(qy - vy, by - qy);
  const int up_new = turns_up(py - ay, wy - py) + turns_up(wy - py, qy - wy) +
                     turns_up(qy - wy, by - qy);
  const int convex = turn_ok(px - ax, py - ay, wx - px, wy - py) &
                     turn_ok(wx - px, wy - py, qx - wx, qy - wy) &
                     turn_ok(qx - wx, qy - wy, bx - qx, by - qy);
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
  const int shared_a = r[km].nbr != EPI_FREE, shared_b = r[k].nbr != EPI_FREE;
  *free_at_v |= !(shared_a && shared_b);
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
  mz.shared_len = cell->shared_len + ((shared_a ? dla : 0.0) + (shared_b ? dlb : 0.0));
  mz.sum_l2 = cell->sum_l2 + ((m2a - l2a) + (m2b - l2b));
  mz.perim = cell->perim + (dla + dlb);
  mz.free_len = mz.perim - mz.shared_len;
  mz.convex = 1;
  /* minimum-image geometry: the cell must span less than half a wrapping period; its width
   * is at most half its perimeter, so below one period it does */
  if (!(mz.perim < b->period)) return LOCAL_UNDECIDED;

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
  ang[0] = qx - wx;
  ang[1] = qy - wy;
  ang[2] = px - wx;
  ang[3] = py - wy;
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

/* epi_displace_eval in a box of kind `kind` (a constant where it is inlined). */
static inline __attribute__((always_inline)) int
displace_eval(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v, double nx,
              double ny, epi_proposal *prop, epi_box_kind kind)
{
  if (!epi_confined_ok(o, nx, ny)) return EPI_EMESH;
  displace_init(m, v, nx, ny, prop);
  disp_box b;
  disp_box_init(&m->box, &b);
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const int nc = prop->ncell;
  double ang[EPI_MAX_VCELLS][4], dE = 0.0;
  int free_at_v = 0;
  for (int q = 0; q < nc; q++) {
    const int32_t c = prop->cell[q];
    int rc = displace_cell(m, p, &b, kind, c, v, nx - ox, ny - oy, &prop->eval[q], ang[q],
                           &free_at_v);
    if (rc == LOCAL_UNDECIDED) return epi_displace_eval_full(m, p, o, v, nx, ny, prop);
    if (rc) return EPI_EMESH;
    dE += prop->eval[q].energy - m->cell[c].energy;
  }
  /* v is on the outline when an edge at it is free (epi_mesh_vertex_on_outline) */
  const int outline = kind != EPI_BOX_PERIODIC && free_at_v;
  if (angles_needed(nc, outline)) {
    double asum = 0.0;
    for (int q = 0; q < nc; q++) {
      const double *a = ang[q];
      asum += atan2(a[0] * a[3] - a[1] * a[2], a[0] * a[2] + a[1] * a[3]);
    }
    if (!epi_angles_ok(asum, outline)) return EPI_EMESH;
  }
  if (outline) {
    const epi_pos_override ov = {{v, -1}, {nx, 0.0}, {ny, 0.0}};
    if (!displace_outline_ok(m, &ov, prop, ox, oy)) return EPI_EMESH;
  }
  prop->dE = dE;
  return EPI_OK;
}

int epi_displace_eval(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                      double nx, double ny, epi_proposal *prop)
{
  switch (m->box.kind) {
  case EPI_BOX_PERIODIC: return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_PERIODIC);
  case EPI_BOX_STRIPE: return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_STRIPE);
  default: return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_OPEN);
  }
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
 * theirs (the rest of the ring is not read); and the second line of each cell record
 * (shared_len, sum_l2), which the cycle's prefetch of the cells (three attempts earlier)
 * leaves out: prefetched there, with the first, it made displacements 30% slower at 10^4
 * cells; here 9% faster (docs/performance.md). */
static void prefetch_positions(const epi_mesh *m, int32_t v)
{
  const epi_vertex_cells *vc = &m->vcells[v];
  for (int q = 0; q < vc->n; q++) {
    const int32_t c = vc->cell[q];
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    const int k = epi_ring_find(r, n, v);
    __builtin_prefetch((const char *)&m->cell[c] + 64);
    if (k < 0 || n < 3) continue;
    const int km = epi_ring_prev(k, n), kmm = epi_ring_prev(km, n);
    const int kp = epi_ring_next(k, n), kpp = epi_ring_next(kp, n);
    __builtin_prefetch(&m->vxy[2 * r[kmm].v]);
    __builtin_prefetch(&m->vxy[2 * r[km].v]);
    __builtin_prefetch(&m->vxy[2 * r[kp].v]);
    __builtin_prefetch(&m->vxy[2 * r[kpp].v]);
  }
}

const epi_move_type epi_move_displace = {"displace", 0, propose, apply, NULL, NULL,
                                         prefetch_positions};
