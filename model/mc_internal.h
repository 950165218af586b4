/* mc_internal.h - pieces shared by the three moves (not part of the public API). */
#ifndef EPI_MC_INTERNAL_H
#define EPI_MC_INTERNAL_H

#include <math.h>

#include "mc.h"

/* Position of vertex id, with up to two overridden vertices (moved or new). */
typedef struct {
  int32_t id[2];
  double x[2], y[2];
} epi_pos_override;

static inline void epi_pos_lookup(const epi_mesh *m, const epi_pos_override *ov, int32_t id,
                                  double *x, double *y)
{
  if (id == ov->id[0]) {
    *x = ov->x[0];
    *y = ov->y[0];
  } else if (id == ov->id[1]) {
    *x = ov->x[1];
    *y = ov->y[1];
  } else {
    *x = m->vxy[2 * id];
    *y = m->vxy[2 * id + 1];
  }
}

/* Unwrapped coordinates of a ring around the reference point (rx, ry). */
void epi_ring_unwrap(const epi_mesh *m, const epi_pos_override *ov, const epi_ring_slot *ring, int n,
                     double rx, double ry, double *x, double *y);

/* The interior angles at the (up to two) modified vertices of a proposal, one per cell
 * evaluated, in the order of evaluation: for vertex t, entry i holds the edge vectors from
 * the vertex to its next (a) and previous (b) ring vertex in that cell; the angle is
 * atan2(a x b, a . b).  Filled by epi_prop_eval_cell, judged by epi_angles_close. */
typedef struct {
  int n[2];
  double ax[2][EPI_PROP_MAXC], ay[2][EPI_PROP_MAXC], bx[2][EPI_PROP_MAXC], by[2][EPI_PROP_MAXC];
} epi_angle_acc;

static inline void epi_angle_acc_init(epi_angle_acc *acc) { acc->n[0] = acc->n[1] = 0; }

/* Evaluate cell k of the proposal from a ring (vertex ids and neighbour slots): convexity check
 * then energy.  Returns 0 or EPI_EMESH. Also records into acc (unless NULL), for the
 * vertices in ov, the interior angle they make in this cell. */
int epi_prop_eval_cell(const epi_mesh *m, const epi_params *p, const epi_pos_override *ov,
                       double rx, double ry, int32_t c, const epi_ring_slot *ring, int n,
                       epi_cell_eval *out, epi_angle_acc *acc);

/* The angles around a modified vertex must close once: sum < 3 pi for an interior vertex
 * (the sum is a multiple of 2 pi), sum < 2 pi for an outline vertex (the outside sector
 * is then positive). */
static inline int epi_angles_ok(double sum, int on_outline)
{
  const double pi = 3.14159265358979323846;
  return on_outline ? (sum < 2.0 * pi - 1e-12) : (sum < 3.0 * pi);
}

/* epi_angles_ok on the sum of vertex t's recorded angles, the same verdict bit for bit, mostly
 * without atan2 (mc_valid.c). */
int epi_angles_close(const epi_angle_acc *acc, int t, int on_outline);

/* Outline check: the free edges at the vertices in ov (new positions) must not cross any
 * edge of the cells near the proposal that the proposal does not touch, and those vertices
 * must not lie inside such a cell.  cells[0..ncell-1] are the touched cells. */
int epi_prop_outline_ok(const epi_mesh *m, const epi_pos_override *ov, const int32_t *cells,
                        int ncell, const uint8_t *n, epi_ring_slot (*ring)[EPI_MAX_SIDES],
                        double rx, double ry);

/* Writing an accepted proposal into the mesh: the new cell caches, the new rings, the cell
 * sets of the listed vertices (from the proposal's rings), a position (wrapped into the
 * box).  The cache and position writers are inline (every accepted displacement takes
 * them: model/mc_displace.h); the ring writers are in mc_apply.c. */
static inline void epi_prop_store_eval(epi_mesh *m, const epi_proposal *prop)
{
  for (int k = 0; k < prop->ncell; k++) epi_cell_store_eval(&m->cell[prop->cell[k]], &prop->eval[k]);
}
void epi_prop_store_rings(epi_mesh *m, const epi_proposal *prop);
void epi_prop_rebuild_vertex_cells(epi_mesh *m, const epi_proposal *prop, const int32_t *verts,
                                   int nverts);
static inline void epi_mesh_set_position(epi_mesh *m, int32_t v, double x, double y)
{
  epi_box_wrap_cheap(&m->box, &x, &y);
  m->vxy[2 * v] = x;
  m->vxy[2 * v + 1] = y;
}

/* The Metropolis verdict on a proposal of x = dE / chi > 0 with the uniform u: 1 (rejected)
 * when u >= exp(-x), bit for bit the test the MC has always made, but exp is called only
 * where two cheap bounds leave the verdict open: for x >= 0 (Taylor's remainders)
 *   1 - x + x^2/2 - x^3/6  <=  exp(-x)  <=  1 / (1 + x + x^2/2 + x^3/6),
 * and the margins of 1e-9 cover the rounding of the bounds and of exp (a few ulps), so a
 * verdict from a bound is the verdict of u >= exp(-x) as computed.  The window left to exp
 * is ~x^4/24 wide: in a relaxed tissue nearly every verdict comes from a bound
 * (docs/performance.md, "Branch s9-drv").  Non-finite x (and u = 0 with x = inf) reach
 * exp, as before.  tests/test_mc_metropolis.c compares it with u >= exp(-x). */
static inline int epi_metropolis_rejects(double u, double x)
{
  const double s = 1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6.0)));
  if (u * s >= 1.0 + 1e-9) return 1;
  const double l = 1.0 - x * (1.0 - x * (0.5 - x * (1.0 / 6.0)));
  if (u < l - 1e-9) return 0;
  return u >= exp(-x);
}

/* Confinement of the expanding island before release. */
static inline int epi_confined_ok(const epi_mc_opts *o, double x, double y)
{
  return !o->confined || (x >= o->box_x0 && x <= o->box_x1 && y >= o->box_y0 && y <= o->box_y1);
}

int epi_propose_displace(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                         int32_t v, gsl_rng *rng, epi_proposal *prop);
/* The displacement of v to (nx, ny) evaluated from the cells' cached measures (O(1), the
 * MC's) and by the full evaluation of every cell around v (the oracle; also the fallback of
 * the first).  Same returns as epi_mc_propose. */
int epi_displace_eval(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                      double nx, double ny, epi_proposal *prop);
int epi_displace_eval_full(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double nx, double ny, epi_proposal *prop);
/* epi_displace_eval with the minimum image taken at every position it reads, also where
 * v lies too far from the box's ends for any to need it (which epi_displace_eval skips):
 * the oracle that the skip changes no bit (tests/test_mc_incremental.c). */
int epi_displace_eval_minimg(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                             int32_t v, double nx, double ny, epi_proposal *prop);
int epi_propose_split(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                      gsl_rng *rng, epi_proposal *prop);
/* 1 when v's degree is < 4 (no split possible) by its cell count alone: an interior vertex
 * has as many edges as cells, an outline vertex one more; in a periodic box every vertex is
 * interior.  0 when the rings must be read to know. */
static inline int epi_split_impossible(const epi_mesh *m, int32_t v)
{
  const int n = m->vcells[v].n;
  return n < 3 || (n == 3 && m->box.kind == EPI_BOX_PERIODIC);
}
int epi_propose_collapse(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                         int32_t v, gsl_rng *rng, epi_proposal *prop);
/* The same with the edge chosen by u in [0, 1): the (int)(u d)-th of v's d neighbours in
 * the order of epi_mesh_vertex_neighbours (the MC cycle draws u ahead, mc.c). */
int epi_propose_collapse_u(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double u, epi_proposal *prop);
/* The same by the full evaluation of every new ring (the oracle of the O(1) one that
 * epi_propose_collapse_u makes, and its fallback). */
int epi_collapse_eval_full(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double u, epi_proposal *prop);
/* epi_propose_collapse_u with the minimum image taken at every position it reads, also where
 * v lies too far from the box's ends for any to need it (which epi_propose_collapse_u
 * skips): the oracle that the skip changes no bit (tests/test_mc_incremental.c). */
int epi_collapse_eval_minimg(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                             int32_t v, double u, epi_proposal *prop);

#endif
