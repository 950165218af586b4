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

#include "mc_displace.h"
#include "ring_update.h"

/* The edge from v to the next vertex of its ring in one cell, in the frame of v's old
 * position (below): that vertex, its position, and the edge's squared length and length
 * before (l2, l) and after (m2, lm) v moves to w.  Around an interior vertex every such edge
 * is also the edge into v of the cell across it, which then takes it from here. */
typedef struct {
  int32_t v;             /* the next ring vertex */
  int k, n;              /* v's slot in the ring, the ring's length */
  double x, y, l2, m2, l, lm;
} edge_at_v;

/* The edge from v to ring vertex id (position relative to v's old position (ox, oy)). */
static inline __attribute__((always_inline)) void
edge_from_v(const double *vxy, int32_t id, double ox, double oy, const disp_box *b,
            epi_box_kind kind, double wx, double wy, edge_at_v *e)
{
  e->v = id;
  rel(vxy, id, ox, oy, b, kind, &e->x, &e->y);
  e->l2 = e->x * e->x + e->y * e->y;
  e->m2 = (e->x - wx) * (e->x - wx) + (e->y - wy) * (e->y - wy);
  e->l = sqrt(e->l2);
  e->lm = sqrt(e->m2);
}

/* Cell c with v moved to (wx, wy): the new measures from the cache, the validity at v and
 * its two ring neighbours, and the energy.  eq: the edge from v to its next ring vertex q in
 * c; ep: the edge from v to its previous one, p (another cell's eq where that cell is across
 * the edge p-v).  Also the edge vectors at v's new position to q and p (ang[0..3], for the
 * angle closure) and whether an edge at v is free (*free_at_v).
 *
 * One frame for every cell around v: v's old position (ox, oy) is the origin, so v is
 * (0, 0) and its new position (wx, wy), and an edge v-p that two cells share is computed
 * once for both: its length and its change enter both cells' sums with the same bits.
 * Until 2026-12-15 each cell was evaluated about its own cached centroid, the shared edge
 * twice with different rounding (docs/numerics.md, "The re-baseline of 2026-12-15"). */
static inline __attribute__((always_inline)) int
displace_cell(const epi_mesh *m, const epi_params *p, const disp_box *b, epi_box_kind kind,
              int32_t c, double ox, double oy, double wx, double wy, const edge_at_v *eq,
              const edge_at_v *ep, epi_cell_eval *out, double *ang, int *free_at_v)
{
  const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
  const int n = eq->n, k = eq->k;
  const int km = epi_ring_prev(k, n), kmm = epi_ring_prev(km, n);
  const int kpp = epi_ring_next(epi_ring_next(k, n), n);
  const double *vxy = m->vxy;
  const double px = ep->x, py = ep->y, qx = eq->x, qy = eq->y;
  double ax, ay, bx, by;
  rel(vxy, r[kmm].v, ox, oy, b, kind, &ax, &ay);
  rel(vxy, r[kpp].v, ox, oy, b, kind, &bx, &by);

  /* convexity and winding at p, v, q: the turns elsewhere are unchanged (v = 0) */
  if (!ring_replace_convex(ax, ay, px, py, wx, wy, qx, qy, bx, by)) return LOCAL_INVALID;
  /* the count of upward turns at p, v and q reads the sides of the horizontal the edges a-p,
   * p-v, v-q and q-b point to; only p-v and v-q move, and mostly stay on their side */
  if (((-py < 0.0) != (wy - py < 0.0)) | ((qy < 0.0) != (qy - wy < 0.0))) {
    const int up_old = turns_up(py - ay, -py) + turns_up(-py, qy) + turns_up(qy, by - qy);
    if (ring_replace_turns_up(ay, py, wy, qy, by) != up_old) return LOCAL_INVALID;
  }

  /* the two edges' new shoelace terms (the old ones, p x v and v x q, are 0 at v = 0) */
  const double n1 = px * wy - wx * py, n2 = wx * qy - qx * wy; /* p x w, w x q */
  const double da2 = n1 + n2;
  const double dla = ep->lm - ep->l, dlb = eq->lm - eq->l;
  const int shared_a = r[km].nbr != EPI_FREE, shared_b = r[k].nbr != EPI_FREE;
  *free_at_v |= !(shared_a && shared_b);
  /* S' = (p + w) n1 + (w + q) n2, the change of the first moment about v */
  const int rc = ring_update_eval(m, p, b, kind, c, ox, oy, da2,
                                  (px + wx) * n1 + (wx + qx) * n2,
                                  (py + wy) * n1 + (wy + qy) * n2,
                                  (shared_a ? dla : 0.0) + (shared_b ? dlb : 0.0),
                                  (ep->m2 - ep->l2) + (eq->m2 - eq->l2), dla + dlb,
                                  fabs(wx) + fabs(wy) /* >= |w|: w is in the new ring */, out);
  if (rc != LOCAL_OK) return rc;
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

/* ncell: v's cell count where the caller knows it as a constant (0: read it). */
static inline __attribute__((always_inline)) void
displace_init(const epi_mesh *m, int32_t v, double nx, double ny, epi_proposal *prop, int ncell)
{
  prop->type = &epi_move_displace;
  prop->v = v;
  prop->w = -1;
  prop->pv[0] = nx;
  prop->pv[1] = ny;
  const int nc = ncell ? ncell : m->vcells[v].n;
  prop->ncell = nc;
  for (int q = 0; q < nc; q++) prop->cell[q] = m->vcells[v].cell[q];
}

int epi_displace_eval_full(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double nx, double ny, epi_proposal *prop)
{
  if (!epi_confined_ok(o, nx, ny)) return EPI_EMESH;
  displace_init(m, v, nx, ny, prop, 0);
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

/* epi_displace_eval in a box of kind `kind` (a constant where it is inlined), after the
 * slots k[q] of v in its cells are known; wrap: whether the positions read need the minimum
 * image (0: the box's periods are not looked at, see displace_eval). */
static inline __attribute__((always_inline)) int
displace_local(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
               double nx, double ny, epi_proposal *prop, epi_box_kind kind, int wrap,
               const int *slot, int ncell)
{
  const epi_box_kind mkind = wrap ? kind : EPI_BOX_OPEN; /* the minimum image's */
  disp_box b;
  disp_box_init(&m->box, &b);
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const int nc = ncell ? ncell : prop->ncell;
  const double wx = nx - ox, wy = ny - oy; /* v's new position in the frame of its old one */
  double ang[EPI_MAX_VCELLS][4], dE = 0.0;
  int free_at_v = 0;
  /* the edges from v to its next ring vertex in each cell */
  edge_at_v eq[EPI_MAX_VCELLS];
  for (int q = 0; q < nc; q++) {
    const int32_t c = prop->cell[q];
    const int n = m->cell[c].n, k = slot[q];
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    eq[q].k = k;
    eq[q].n = n;
    edge_from_v(m->vxy, r[epi_ring_next(k, n)].v, ox, oy, &b, mkind, wx, wy, &eq[q]);
  }
  for (int q = 0; q < nc; q++) {
    const int32_t c = prop->cell[q];
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    const epi_ring_slot *sp = &r[epi_ring_prev(eq[q].k, eq[q].n)];
    /* the edge into v from p is the next edge of the cell across it, if any */
    int j = -1;
    for (int t = 0; t < nc; t++) j = prop->cell[t] == sp->nbr ? t : j;
    edge_at_v own;
    const edge_at_v *ep = &eq[j < 0 ? q : j];
    if (j < 0 || ep->v != sp->v) {
      edge_from_v(m->vxy, sp->v, ox, oy, &b, mkind, wx, wy, &own);
      ep = &own;
    }
    int rc = displace_cell(m, p, &b, mkind, c, ox, oy, wx, wy, &eq[q], ep, &prop->eval[q],
                           ang[q], &free_at_v);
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

/* How far, as a multiple of a cell's perimeter, the positions the displacement reads in
 * that cell may lie from v: any ring vertex lies within half the perimeter of v (along the
 * shorter arc of the ring), and the centroid of a convex cell within its farthest vertex.
 * 0.6 rather than 0.5 leaves room for the rounding of the cached perimeter (and its drift
 * between re-synchronisations, ~1e-12 relative), which is far smaller. */
#define NEAR_REACH 0.6

/* epi_displace_eval in a box of kind `kind`.  Wrapped positions lie in [0, l] in a periodic
 * direction (l itself only by the rounding of epi_box_wrap; a checkpoint with others is
 * refused); when v lies farther than every cell's reach R from both ends of the box
 * (ox - R >= 0 and ox + R < l: this cannot hold for R >= l / 2), every position read, at
 * most half a perimeter from v, is also within the box's image around v, so the plain
 * difference x - ox is already its minimum image (|x - ox| < R < l / 2) and
 * epi_box_minimg_near would return it unchanged: the same bits without the minimum image
 * (~250 of ~2300 instructions per displacement, skipped at ~90% of the vertices at 10^4
 * cells).  Near the ends (or with a non-finite perimeter) the minimum image is taken. */
static inline __attribute__((always_inline)) int
displace_eval(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v, double nx,
              double ny, epi_proposal *prop, epi_box_kind kind, int always_minimg, int ncell)
{
  if (!epi_confined_ok(o, nx, ny)) return EPI_EMESH;
  displace_init(m, v, nx, ny, prop, ncell);
  const epi_vertex_cells *vc = &m->vcells[v];
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const int nc = ncell ? ncell : prop->ncell;
  int slot[EPI_MAX_VCELLS];
  double most = 0.0, sum = 0.0; /* the largest perimeter; the sum, to catch a NaN */
  for (int q = 0; q < nc; q++) {
    const epi_cell *cell = &m->cell[prop->cell[q]];
    if (cell->n < 3) return EPI_EMESH; /* not in a valid mesh */
    slot[q] = epi_vertex_slot(vc, q);
    most = cell->perim > most ? cell->perim : most;
    sum += cell->perim;
  }
  if (always_minimg) return displace_local(m, p, o, v, nx, ny, prop, kind, 1, slot, ncell);
  if (kind == EPI_BOX_OPEN) return displace_local(m, p, o, v, nx, ny, prop, kind, 0, slot, ncell);
  const double reach = NEAR_REACH * most;
  int inside = (ox >= reach) & (ox + reach < m->box.lx) & (sum < INFINITY);
  if (kind == EPI_BOX_PERIODIC) inside &= (oy >= reach) & (oy + reach < m->box.ly);
  if (!inside) return displace_local(m, p, o, v, nx, ny, prop, kind, 1, slot, ncell);
  return displace_local(m, p, o, v, nx, ny, prop, kind, 0, slot, ncell);
}

/* epi_displace_eval in each kind of box, and for a vertex of 3 cells (nearly all of them)
 * with that count a constant: the loops over the cells are then unrolled (a constant in
 * each inlined copy). */
static int displace_eval_box(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                             int32_t v, double nx, double ny, epi_proposal *prop,
                             int always_minimg)
{
  const int three = m->vcells[v].n == 3;
  switch (m->box.kind) {
  case EPI_BOX_PERIODIC:
    if (three) return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_PERIODIC, always_minimg, 3);
    return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_PERIODIC, always_minimg, 0);
  case EPI_BOX_STRIPE:
    if (three) return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_STRIPE, always_minimg, 3);
    return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_STRIPE, always_minimg, 0);
  default:
    if (three) return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_OPEN, always_minimg, 3);
    return displace_eval(m, p, o, v, nx, ny, prop, EPI_BOX_OPEN, always_minimg, 0);
  }
}

int epi_displace_eval_minimg(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                             int32_t v, double nx, double ny, epi_proposal *prop)
{
  return displace_eval_box(m, p, o, v, nx, ny, prop, 1);
}

int epi_displace_eval(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                      double nx, double ny, epi_proposal *prop)
{
  return displace_eval_box(m, p, o, v, nx, ny, prop, 0);
}

int epi_propose_displace(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                         int32_t v, gsl_rng *rng, epi_proposal *prop)
{
  double nx, ny;
  epi_displace_draw(m, p, v, rng, &nx, &ny);
  return epi_displace_eval(m, p, o, v, nx, ny, prop);
}

static int propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                   const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  (void)u_ahead;
  return epi_propose_displace(m, p, o, v, rng, prop);
}

static void apply(epi_mesh *m, const epi_proposal *prop) { epi_displace_apply(m, prop); }

static void prefetch_positions(const epi_mesh *m, int32_t v) { epi_displace_prefetch(m, v); }

const epi_move_type epi_move_displace = {"displace", 0, propose, apply, NULL, NULL,
                                         prefetch_positions, NULL};
