/* mc_collapse.c - move (iii), junction removal: one of v's edges (uniformly chosen) is
 * collapsed to its midpoint; v takes the merged vertex, the other end is removed.  Refused
 * when it would pinch the tissue (an inner junction joining two outline vertices), merge
 * two edges (the ends share a neighbour) or leave a cell with < 3 sides.
 *
 * The evaluation is O(1) per cell, as the displacement's (ring_update.h): in the two cells
 * that share the edge v-w the run (a, v, w, b) of the ring becomes (a, m, b), in a cell
 * with only v (a, v, b) becomes (a, m, b), in one with only w (a, w, b) does (m the
 * midpoint, with v's id); the cached measures are updated from the run's edges, convexity
 * is checked at a, m and b, the angle closure at m.  The full evaluation of every new ring
 * (epi_collapse_eval_full) stays as the oracle (tests/test_mc_incremental.c) and as the
 * fallback where the local rule cannot decide (a cell that might span half a periodic box).
 * Metropolis rejects nearly every removal at the model's noise, so this evaluation is most
 * of what a removal costs (docs/performance.md, "Branch s7-collapse"). */
#include <string.h>

#include "ring_update.h"

static int32_t pick(const int32_t *nb, int d, double u)
{
  int k = (int)(u * d);
  return nb[k < d ? k : d - 1];
}

int epi_propose_collapse(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                         int32_t v, gsl_rng *rng, epi_proposal *prop)
{
  return epi_propose_collapse_u(m, p, o, v, gsl_rng_uniform(rng), prop);
}

/* w's ring neighbours, the next and the previous vertex in each of its cells, repeats
 * included: the test for a neighbour common to v and w needs only which vertices they are,
 * not epi_mesh_vertex_neighbours' list without repeats in its order (which picks w). */
static int ring_neighbours(const epi_mesh *m, int32_t w, int32_t *nb)
{
  const epi_vertex_cells *vc = &m->vcells[w];
  int d = 0;
  for (int q = 0; q < vc->n; q++) {
    const int32_t c = vc->cell[q];
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    const int s = epi_vertex_slot(vc, q);
    nb[d++] = r[epi_ring_next(s, n)].v;
    nb[d++] = r[epi_ring_prev(s, n)].v;
  }
  return d;
}

/* 1 when one of v's dv neighbours nbv other than w is among w's dw ring neighbours nbw: every
 * pair compared, without a branch (dv, dw constants where it is inlined). */
static inline __attribute__((always_inline)) int
shares_neighbour_n(const int32_t *nbv, int dv, const int32_t *nbw, int dw, int32_t w)
{
  int hit = 0;
  for (int k = 0; k < dv; k++) {
    int in = 0;
    for (int j = 0; j < dw; j++) in |= nbw[j] == nbv[k];
    hit |= in & (nbv[k] != w);
  }
  return hit;
}

/* shares_neighbour_n, unrolled where v and w have three cells each (nearly every removal in
 * a tissue; the search per neighbour it replaced mispredicted its exits). */
static int shares_neighbour(const int32_t *nbv, int dv, const int32_t *nbw, int dw, int32_t w)
{
  if (dv == 3 && dw == 6) return shares_neighbour_n(nbv, 3, nbw, 6, w);
  return shares_neighbour_n(nbv, dv, nbw, dw, w);
}

/* What the proposal replaces in each cell's ring (collapse_topo.run) */
enum { RUN_V = 0, RUN_W = 1, RUN_VW = 2, RUN_WV = 3 };

/* The topology of a removal, as both evaluations read it: for each cell k of the proposal,
 * the slot of the merged vertex in its new ring, the run of the old ring it replaces, and
 * whether the removed edge (cells with RUN_VW or RUN_WV) was free. */
typedef struct {
  int km[EPI_PROP_MAXC];
  uint8_t run[EPI_PROP_MAXC];
  uint8_t free_vw[EPI_PROP_MAXC];
  int outline; /* the merged vertex is on the outline */
} collapse_topo;

/* The edge, the cells and their new rings, the midpoint: everything but the geometry of the
 * new rings.  Returns 0, or the refusal. */
static int collapse_setup(const epi_mesh *m, const epi_mc_opts *o, int32_t v, double u,
                          const epi_move_hint *h, epi_proposal *prop, collapse_topo *topo)
{
  /* v's neighbour list: the one the cycle's prefetch stage found (h: the mesh's topology
   * unchanged since, so the same list) or a fresh one */
  int32_t own[EPI_MAX_VCELLS + 1], nbw[2 * EPI_MAX_VCELLS];
  const int32_t *nbv = h ? h->nb : own;
  const int dv = h ? h->n : epi_mesh_vertex_neighbours(m, v, own);
  if (dv < 1) return EPI_EINVAL;
  const int32_t w = pick(nbv, dv, u);
  const int dw = ring_neighbours(m, w, nbw);
  if (shares_neighbour(nbv, dv, nbw, dw, w)) return EPI_EMESH;

  /* The cells around the merged vertex: the union of both sets, and the slots of v and of
   * w in each (-1: not in that ring), as stored in their records (equal to a search of the
   * rings in a mesh that passes epi_mesh_check; tests/test_mc_incremental.c). */
  const epi_vertex_cells *vcv = &m->vcells[v], *vcw = &m->vcells[w];
  int32_t *cells = prop->cell;
  int slot_v[EPI_PROP_MAXC], slot_w[EPI_PROP_MAXC];
  int ncell = 0;
  for (int q = 0; q < vcv->n; q++) {
    cells[ncell] = vcv->cell[q];
    slot_v[ncell] = epi_vertex_slot(vcv, q);
    slot_w[ncell++] = -1;
  }
  const int nv_cells = ncell;
  for (int q = 0; q < vcw->n; q++) {
    const int32_t c = vcw->cell[q];
    int j = -1;
    for (int k = 0; k < nv_cells; k++) j = cells[k] == c ? k : j;
    if (j < 0) {
      j = ncell++;
      cells[j] = c;
      slot_v[j] = -1;
    }
    slot_w[j] = epi_vertex_slot(vcw, q);
  }
  if (ncell > EPI_MAX_VCELLS) return EPI_ECAP;

  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  double dx = m->vxy[2 * w] - ox, dy = m->vxy[2 * w + 1] - oy;
  epi_box_minimg(&m->box, &dx, &dy);
  prop->type = &epi_move_collapse;
  prop->v = v;
  prop->w = w;
  prop->pair[0] = prop->pair[1] = EPI_FREE; /* set below from the rings with the edge */
  prop->pv[0] = ox + 0.5 * dx;
  prop->pv[1] = oy + 0.5 * dy;
  if (!epi_confined_ok(o, prop->pv[0], prop->pv[1])) return EPI_EMESH;

  int edge_free = 0, outline = 0;
  for (int k = 0; k < ncell; k++) {
    const int32_t c = cells[k];
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    const int sv = slot_v[k], sw = slot_w[k];
    epi_ring_slot *nr = prop->ring[k];
    int first = -1; /* the collapsing edge first -> first + 1 in this ring */
    topo->run[k] = sv >= 0 ? RUN_V : RUN_W;
    topo->free_vw[k] = 0;
    if (sv >= 0 && sw >= 0) {
      if (epi_ring_next(sv, n) == sw) {
        first = sv;
        topo->run[k] = RUN_VW;
      } else if (epi_ring_next(sw, n) == sv) {
        first = sw;
        topo->run[k] = RUN_WV;
      } else {
        return EPI_EMESH; /* both in the ring but not adjacent: it would pinch this cell */
      }
      topo->free_vw[k] = r[first].nbr == EPI_FREE;
      edge_free |= topo->free_vw[k];
      prop->pair[0] = c; /* the cell on this side of the edge, and the one across */
      prop->pair[1] = r[first].nbr;
      if (n - 1 < 3) return EPI_EMESH;
    }
    /* the ring without slot `first`, w renamed v: a copy of the ring (its first line, for
     * rings of up to 8 sides: a few moves instead of a select per slot), the slots after
     * `first` moved down by one, and v's id in the merged slot (that of v or w that stays) */
    if (n <= 8) memcpy(nr, r, 8 * sizeof *nr);
    else memcpy(nr, r, (size_t)n * sizeof *nr);
    int km = sv >= 0 ? sv : sw, len = n;
    if (first >= 0) {
      for (int t = first; t + 1 < n; t++) nr[t] = r[t + 1];
      len = n - 1;
      km = first + 1 == n ? 0 : first; /* the slot after `first`, moved down */
    }
    nr[km].v = v;
    prop->n[k] = (uint8_t)len;
    topo->km[k] = km;
    /* m is on the outline when an edge at it is free (none is in a periodic box) */
    if (m->box.kind != EPI_BOX_PERIODIC)
      outline |= (nr[km].nbr == EPI_FREE) | (nr[epi_ring_prev(km, len)].nbr == EPI_FREE);
  }
  if (!edge_free && epi_mesh_vertex_on_outline(m, v) && epi_mesh_vertex_on_outline(m, w))
    return EPI_EMESH; /* an inner junction across the tissue: merging would pinch it */
  prop->ncell = ncell;
  topo->outline = outline;
  return EPI_OK;
}

/* The full evaluation of every new ring (the oracle and the fallback). */
static int collapse_eval_full(const epi_mesh *m, const epi_params *p, epi_proposal *prop,
                              const collapse_topo *topo)
{
  const int32_t v = prop->v;
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const epi_pos_override ov = {{v, -1}, {prop->pv[0], 0.0}, {prop->pv[1], 0.0}};
  epi_angle_acc acc;
  epi_angle_acc_init(&acc);
  double dE = 0.0;
  for (int k = 0; k < prop->ncell; k++) {
    int rc = epi_prop_eval_cell(m, p, &ov, ox, oy, prop->cell[k], prop->ring[k], prop->n[k],
                                &prop->eval[k], &acc);
    if (rc) return rc;
    dE += prop->eval[k].energy - m->cell[prop->cell[k]].energy;
  }
  if (!epi_angles_close(&acc, 0, topo->outline)) return EPI_EMESH;
  if (topo->outline &&
      !epi_prop_outline_ok(m, &ov, prop->cell, prop->ncell, prop->n, prop->ring, ox, oy))
    return EPI_EMESH;
  prop->dE = dE;
  return EPI_OK;
}

/* P^2 / A above which a new ring is a sliver: P^2 / (4 pi A) = 100 (1.10 for a regular
 * hexagon, 1.27 for a square) */
#define SLIVER (400.0 * M_PI)

static inline double cross(double px, double py, double qx, double qy)
{
  return px * qy - qx * py;
}

/* The O(1) evaluation: every position relative to v's old position (so v = (0, 0)), the
 * merged vertex m at the midpoint.  In each cell the run r (v, w or both, in ring order)
 * between a and b is replaced by m: the edges a-r ... r-b by a-m, m-b; the edge a-m keeps
 * the face across a-r, m-b that across r-b. */
static inline __attribute__((always_inline)) int
collapse_eval_local(const epi_mesh *m, const epi_params *p, epi_proposal *prop,
                    const collapse_topo *topo, epi_box_kind kind)
{
  disp_box b;
  disp_box_init(&m->box, &b);
  const int32_t v = prop->v;
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const double mx = prop->pv[0] - ox, my = prop->pv[1] - oy; /* as the full unwrap has it */
  double wx, wy;
  rel(m->vxy, prop->w, ox, oy, &b, kind, &wx, &wy);
  const double reach = fabs(mx) + fabs(my); /* >= |m|: m is in every new ring */
  epi_angle_acc acc;
  acc.n[0] = prop->ncell;
  acc.n[1] = 0;
  double dE = 0.0;
  for (int k = 0; k < prop->ncell; k++) {
    const int32_t c = prop->cell[k];
    const epi_ring_slot *nr = prop->ring[k];
    const int len = prop->n[k], km = topo->km[k];
    if (len < 3) return EPI_EMESH;
    const int ka = epi_ring_prev(km, len), kb = epi_ring_next(km, len);
    double aax, aay, ax, ay, bx, by, bbx, bby;
    rel(m->vxy, nr[epi_ring_prev(ka, len)].v, ox, oy, &b, kind, &aax, &aay);
    rel(m->vxy, nr[ka].v, ox, oy, &b, kind, &ax, &ay);
    rel(m->vxy, nr[kb].v, ox, oy, &b, kind, &bx, &by);
    rel(m->vxy, nr[epi_ring_next(kb, len)].v, ox, oy, &b, kind, &bbx, &bby);
    /* the old run, in ring order */
    const int run = topo->run[k], nrun = run >= RUN_VW ? 2 : 1;
    double rx[2], ry[2];
    const int w_first = run == RUN_W || run == RUN_WV;
    rx[0] = w_first ? wx : 0.0;
    ry[0] = w_first ? wy : 0.0;
    rx[1] = w_first ? 0.0 : wx;
    ry[1] = w_first ? 0.0 : wy;
    const int up_old = ring_run_turns_up(aay, ay, ry, nrun, by, bby);
    if (!ring_replace_ok(aax, aay, ax, ay, mx, my, bx, by, bbx, bby, up_old)) return EPI_EMESH;

    const double lx = rx[nrun - 1], ly = ry[nrun - 1]; /* the run's last point */
    /* the shoelace terms and first moments, new (a-m, m-b) minus old (a-r0, [r0-r1,] r-b) */
    const double c1 = cross(ax, ay, mx, my), c2 = cross(mx, my, bx, by);
    const double o1 = cross(ax, ay, rx[0], ry[0]), o3 = cross(lx, ly, bx, by);
    const double o2 = nrun == 2 ? cross(rx[0], ry[0], rx[1], ry[1]) : 0.0;
    const double da2 = (c1 + c2) - (o1 + o2 + o3);
    const double s1x = ((ax + mx) * c1 + (mx + bx) * c2) -
                       ((ax + rx[0]) * o1 + (rx[0] + rx[1]) * o2 + (lx + bx) * o3);
    const double s1y = ((ay + my) * c1 + (my + by) * c2) -
                       ((ay + ry[0]) * o1 + (ry[0] + ry[1]) * o2 + (ly + by) * o3);
    /* the lengths: a-m replaces a-r0 (the same face across), m-b replaces r-b */
    const double na2 = (mx - ax) * (mx - ax) + (my - ay) * (my - ay);
    const double nb2 = (bx - mx) * (bx - mx) + (by - my) * (by - my);
    const double oa2 = (rx[0] - ax) * (rx[0] - ax) + (ry[0] - ay) * (ry[0] - ay);
    const double ob2 = (bx - lx) * (bx - lx) + (by - ly) * (by - ly);
    const double ovw2 = nrun == 2 ? wx * wx + wy * wy : 0.0; /* the removed edge */
    const double dla = sqrt(na2) - sqrt(oa2), dlb = sqrt(nb2) - sqrt(ob2);
    const double lvw = sqrt(ovw2);
    const int shared_a = nr[ka].nbr != EPI_FREE, shared_b = nr[km].nbr != EPI_FREE;
    const int shared_vw = nrun == 2 && !topo->free_vw[k];
    const int rc = ring_update_eval(m, p, &b, kind, c, ox, oy, da2, s1x, s1y,
                                    ((shared_a ? dla : 0.0) + (shared_b ? dlb : 0.0)) -
                                        (shared_vw ? lvw : 0.0),
                                    ((na2 - oa2) + (nb2 - ob2)) - ovw2, (dla + dlb) - lvw,
                                    reach, &prop->eval[k]);
    /* A sliver's centroid is known only to ~eps P^3 / A by any evaluation, and the update's
     * rounding differs from the full one's by as much (2e-11 relative on an outline triangle
     * of area 3e-7, perimeter 1.7, and so its energy with a basal spring): the full
     * evaluation gives such a cell's dE.  Below the bound the two agree within 1e-14. */
    const epi_cell_eval *e = &prop->eval[k];
    if (rc == LOCAL_UNDECIDED || e->perim * e->perim > SLIVER * fabs(e->area))
      return collapse_eval_full(m, p, prop, topo);
    dE += prop->eval[k].energy - m->cell[c].energy;
    /* the angle at m: to the next ring vertex (b) and the previous one (a) */
    acc.ax[0][k] = bx - mx;
    acc.ay[0][k] = by - my;
    acc.bx[0][k] = ax - mx;
    acc.by[0][k] = ay - my;
  }
  if (!epi_angles_close(&acc, 0, topo->outline)) return EPI_EMESH;
  if (topo->outline) {
    const epi_pos_override ov = {{v, -1}, {prop->pv[0], 0.0}, {prop->pv[1], 0.0}};
    if (!epi_prop_outline_ok(m, &ov, prop->cell, prop->ncell, prop->n, prop->ring, ox, oy))
      return EPI_EMESH;
  }
  prop->dE = dE;
  return EPI_OK;
}

/* How far the positions the O(1) evaluation reads may lie from v: a ring vertex of a cell
 * with v lies within half its perimeter P of v (along the shorter arc of the ring), one of
 * a cell with w only within P / 2 of w and so within P / 2 + |w - v| of v; a convex cell's
 * centroid lies within its farthest vertex.  The reach is therefore COLLAPSE_NEAR times the
 * largest P plus |w - v| (bounded by |dx| + |dy|, twice the midpoint's offset): 0.6 rather
 * than 0.5 leaves room for the rounding of the cached perimeters (and their drift between
 * re-synchronisations, ~1e-12 relative) and of the offset, which is far smaller. */
#define COLLAPSE_NEAR 0.6

/* The O(1) evaluation in the box's kind.  As the displacement's (mc_displace.c,
 * displace_eval): wrapped positions lie in [0, l] in a periodic direction, so when v lies
 * farther than the reach R (above) from both ends of the box, every position read (within
 * R of v) is its own minimum image about v, and epi_box_minimg_near would return each
 * difference unchanged: the evaluation is then the open box's (the kind is read only by the
 * minimum image; the box's periods still decide LOCAL_UNDECIDED), the same bits.
 * always_minimg: take the minimum image everywhere (the oracle that the skip changes no bit,
 * epi_collapse_eval_minimg). */
static int collapse_eval_box(const epi_mesh *m, const epi_params *p, epi_proposal *prop,
                             const collapse_topo *topo, int always_minimg)
{
  const epi_box_kind kind = m->box.kind;
  double most = 0.0, sum = 0.0; /* the largest perimeter; the sum, to catch a NaN */
  for (int k = 0; k < prop->ncell; k++) {
    const double per = m->cell[prop->cell[k]].perim;
    most = per > most ? per : most;
    sum += per;
  }
  const double ox = m->vxy[2 * prop->v], oy = m->vxy[2 * prop->v + 1];
  const double reach =
      COLLAPSE_NEAR * most + 2.0 * (fabs(prop->pv[0] - ox) + fabs(prop->pv[1] - oy));
  int inside = !always_minimg & (ox >= reach) & (ox + reach < m->box.lx) & (sum < INFINITY);
  if (kind == EPI_BOX_PERIODIC) inside &= (oy >= reach) & (oy + reach < m->box.ly);
  switch (inside ? EPI_BOX_OPEN : kind) {
  case EPI_BOX_PERIODIC: return collapse_eval_local(m, p, prop, topo, EPI_BOX_PERIODIC);
  case EPI_BOX_STRIPE: return collapse_eval_local(m, p, prop, topo, EPI_BOX_STRIPE);
  default: return collapse_eval_local(m, p, prop, topo, EPI_BOX_OPEN);
  }
}

/* The proposal: its topology, then the O(1) evaluation (always_minimg: collapse_eval_box;
 * h: v's neighbour list, or NULL). */
static inline __attribute__((always_inline)) int
collapse_propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                 double u, const epi_move_hint *h, epi_proposal *prop, int always_minimg)
{
  collapse_topo topo;
  const int rc = collapse_setup(m, o, v, u, h, prop, &topo);
  if (rc) return rc;
  prop->params = p;
  return collapse_eval_box(m, p, prop, &topo, always_minimg);
}

int epi_propose_collapse_u(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double u, epi_proposal *prop)
{
  return collapse_propose(m, p, o, v, u, NULL, prop, 0);
}

int epi_collapse_eval_minimg(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                             int32_t v, double u, epi_proposal *prop)
{
  return collapse_propose(m, p, o, v, u, NULL, prop, 1);
}

int epi_collapse_eval_full(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double u, epi_proposal *prop)
{
  collapse_topo topo;
  const int rc = collapse_setup(m, o, v, u, NULL, prop, &topo);
  prop->params = p;
  return rc ? rc : collapse_eval_full(m, p, prop, &topo);
}

static int propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                   const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  (void)rng;
  return epi_propose_collapse_u(m, p, o, v, u_ahead[0], prop);
}

/* With the neighbour list other_end kept (the mesh's topology unchanged since: the cycle,
 * mc.c): ~150 instructions fewer per removal (docs/performance.md, "Branch s9-rm"). */
static int propose_hinted(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                          int32_t v, const double *u_ahead, const epi_move_hint *h, gsl_rng *rng,
                          epi_proposal *prop)
{
  (void)rng;
  return collapse_propose(m, p, o, v, u_ahead[0], h, prop, 0);
}

/* An accepted removal stores the caches of the full evaluation of its new rings, not the
 * update's: bit for bit those the removal stored before it had the O(1) evaluation, so that
 * the trajectories stay the same (the basal layer reads the cached centroids, and the
 * update's differ from the full ones in the last bits).  Accepted removals are rare (at the
 * model's noise ~10^-2 per cell per 1000 cycles): this costs nothing measurable. */
static void apply(epi_mesh *m, const epi_proposal *prop)
{
  const int32_t v = prop->v;
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const epi_pos_override ov = {{v, -1}, {prop->pv[0], 0.0}, {prop->pv[1], 0.0}};
  epi_cell_eval ev[EPI_PROP_MAXC];
  for (int k = 0; k < prop->ncell; k++)
    if (!prop->params || epi_prop_eval_cell(m, prop->params, &ov, ox, oy, prop->cell[k],
                                            prop->ring[k], prop->n[k], &ev[k], NULL))
      ev[k] = prop->eval[k]; /* (valid by the verdict: not reached) */
  epi_mesh_set_position(m, v, prop->pv[0], prop->pv[1]);
  epi_prop_store_rings(m, prop);
  epi_prop_rebuild_vertex_cells(m, prop, &prop->v, 1);
  m->vcells[prop->w].n = 0;
  epi_mesh_vertex_remove(m, prop->w);
  for (int k = 0; k < prop->ncell; k++) epi_cell_store_eval(&m->cell[prop->cell[k]], &ev[k]);
}

/* The edge's other end, and v's neighbour list (which picked it) kept for propose_hinted. */
static int32_t other_end(const epi_mesh *m, int32_t v, const double *u_ahead,
                         epi_move_hint *keep)
{
  keep->n = epi_mesh_vertex_neighbours(m, v, keep->nb);
  return keep->n < 1 ? -1 : pick(keep->nb, keep->n, u_ahead[0]);
}

/* one uniform ahead: the one that picks the edge (the cycle prefetches its other end) */
const epi_move_type epi_move_collapse = {"collapse", 1,    propose,       apply, NULL, other_end,
                                         NULL,       propose_hinted};
