/* energy.h - the energy of Eq. 1/7, one cell at a time.
 *
 * E_i = -J_i sum_{shared edges} l + K_i sum_{all edges} l^2 + lambda (a_i - a0)^2
 *       + c s |r_a - r_b|^2          (last term only when the mesh has basal centres)
 * Free edges (no cell across) carry the K term but not the -J term.  A junction shared by
 * two cells appears in both cells' sums.
 */
#ifndef EPI_ENERGY_H
#define EPI_ENERGY_H

#include "mesh.h"
#include "params.h"

typedef struct {
  double area, perim, cx, cy, energy;
  double shared_len, sum_l2; /* the measures a displacement updates (epi_cell) */
} epi_cell_eval;

/* epi_box_wrap, bit for bit, without its divisions for a coordinate already inside the box
 * (nearly always, for a centroid or a vertex that moved by < dr): x in [0, l (1 - 1e-12))
 * has x / l < 1 after rounding, so floor gives 0 and x - l * 0 is x. */
static inline void epi_box_wrap_cheap(const epi_box *b, double *x, double *y)
{
  const int in_x = !epi_box_wraps_x(b) || (*x >= 0.0 && *x < b->lx * (1.0 - 1e-12));
  const int in_y = !epi_box_wraps_y(b) || (*y >= 0.0 && *y < b->ly * (1.0 - 1e-12));
  if (!(in_x && in_y)) epi_box_wrap(b, x, y);
}

/* Write an evaluation into a cell's cache fields. */
static inline void epi_cell_store_eval(epi_cell *cell, const epi_cell_eval *e)
{
  cell->area = e->area;
  cell->perim = e->perim;
  cell->ax = e->cx;
  cell->ay = e->cy;
  cell->energy = e->energy;
  cell->shared_len = e->shared_len;
  cell->sum_l2 = e->sum_l2;
}

/* Geometry and energy of one cell from its unwrapped ring x,y (n vertices) and its ring
 * slots (only ring[k].nbr is read: EPI_FREE = free edge).  has_basal: include c s |dr|^2 with the
 * basal centre (bx, by); the centroid is returned wrapped into the box.  Returns 1 when the
 * ring is a convex polygon by the rule of epi_polygon_is_convex (computed in the same pass,
 * for the MC's hot path), else 0. */
int epi_cell_evaluate(const double *x, const double *y, const epi_ring_slot *ring, int n, double J,
                      double K, const epi_params *p, const epi_box *box, int has_basal,
                      double bx, double by, epi_cell_eval *out);

/* Same, for cell c as it stands in the mesh. */
void epi_mesh_cell_evaluate(const epi_mesh *m, const epi_params *p, size_t c, epi_cell_eval *out);

/* E_T recomputed from scratch (long double accumulation), without touching the cache. */
double epi_mesh_energy_total(const epi_mesh *m, const epi_params *p);
/* Sum of the cached per-cell energies. */
double epi_mesh_energy_cached(const epi_mesh *m);
/* Rebuild the per-cell cache (area, perimeter, r_a, shared length, sum of l^2, E_i) from
 * scratch: after a parameter change or a basal-centre update. */
void epi_mesh_cache_refresh(epi_mesh *m, const epi_params *p);
/* How far cell c's cached measures are from ev, a fresh evaluation of it: the largest
 * relative difference (lengths, areas and the energy relative to max(1, value); the centroid
 * to max(1, sqrt(area)) times its conditioning, the isoperimetric ratio max(1, P^2 / (4 pi A)):
 * 1.10 for a regular hexagon, ~10^4 for the slivers an outline tension makes, whose centroid
 * no evaluation knows better).  What the resync reports and tests/test_mc_incremental.c
 * bounds. */
double epi_cell_cache_drift(const epi_mesh *m, size_t c, const epi_cell_eval *ev);
/* The same, returning the largest drift it corrected (epi_cell_cache_drift over the cells).
 * Displacements update the cache incrementally (mc_displace.c), so it drifts by rounding; a
 * run resyncs on a schedule (EPI_MESH_RESYNC_EVERY) and reports this. */
double epi_mesh_cache_resync(epi_mesh *m, const epi_params *p);
/* How often (in MC cycles) sim_node resyncs the cache; part of the trajectory, so fixed. */
#define EPI_MESH_RESYNC_EVERY 100

#endif
