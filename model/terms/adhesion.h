/* adhesion.h - the adhesion term of Eq. 7: -J_i sum over the cell's contacts of l.
 *
 * Free edges (island and stripe outline) have no partner to adhere to and carry no -J term
 * (MODEL.md, free-edge rule); J is per cell (scene.overrides, cells.<id>.J).
 * The parameter list is read by terms/registry.h: name, scope (CELL: per-cell value in
 * epi_cell, params.<name> its default; TISSUE: one value), default, min, max, min excluded,
 * live-tunable, help. */
#ifndef EPI_TERM_ADHESION_H
#define EPI_TERM_ADHESION_H

#include "ring_measure.h"

#define EPI_TERM_PARAMS_adhesion(P) \
  P(J, CELL, 0.375, 0, 10, 0, 1, "cell-cell adhesion (default for every cell)")

static inline double epi_term_adhesion_energy(const epi_ring_measures *m, const epi_term_cell *c,
                                              double J)
{
  (void)c;
  return -J * m->shared_len;
}

/* Adds d/dr_k of the energy into gx[k], gy[k]. */
static inline void epi_term_adhesion_gradient(const epi_ring_view *r, const epi_term_cell *c,
                                              double J, double *gx, double *gy)
{
  (void)c;
  const double *x = r->x, *y = r->y;
  const int n = r->n;
  for (int k = 0; k < n; k++) {
    if (r->slot[k].nbr == EPI_FREE) continue;
    int k1 = (k + 1) % n;
    double dx = x[k1] - x[k], dy = y[k1] - y[k];
    double l = hypot(dx, dy);
    if (l > 0.0) {
      /* d(-J l)/d r_{k+1} = -J u,  d/d r_k = +J u */
      double ux = dx / l, uy = dy / l;
      gx[k1] -= J * ux;
      gy[k1] -= J * uy;
      gx[k] += J * ux;
      gy[k] += J * uy;
    }
  }
}

/* The part of the energy that one edge of length l owns (shared: a cell across), and its
 * derivative in l: the edge's own terms that the ablation protocol removes (tension.h). */
static inline double epi_term_adhesion_edge(double l, int shared, const epi_term_cell *c, double J)
{
  (void)c;
  return shared ? -J * l : 0.0;
}

static inline double epi_term_adhesion_edge_tension(double l, int shared, const epi_term_cell *c,
                                                    double J)
{
  (void)l;
  (void)c;
  return shared ? -J : 0.0;
}

#endif
