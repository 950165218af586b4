/* contractility.h - the contractility term of Eq. 7: K_i sum over all the cell's edges of
 * l^2, free edges included (MODEL.md, free-edge rule: the cortex of a free edge is
 * contractile).  K is per cell.  Parameter list: see adhesion.h. */
#ifndef EPI_TERM_CONTRACTILITY_H
#define EPI_TERM_CONTRACTILITY_H

#include "ring_measure.h"

#define EPI_TERM_PARAMS_contractility(P) \
  P(K, CELL, 0.45, 0, 10, 0, 1, "junctional contractility (default for every cell)")

static inline double epi_term_contractility_energy(const epi_ring_measures *m,
                                                   const epi_term_cell *c, double K)
{
  (void)c;
  return K * m->sum_l2;
}

static inline void epi_term_contractility_gradient(const epi_ring_view *r, const epi_term_cell *c,
                                                   double K, double *gx, double *gy)
{
  (void)c;
  const double *x = r->x, *y = r->y;
  const int n = r->n;
  for (int k = 0; k < n; k++) {
    int k1 = (k + 1) % n;
    double dx = x[k1] - x[k], dy = y[k1] - y[k];
    gx[k1] += 2.0 * K * dx;
    gy[k1] += 2.0 * K * dy;
    gx[k] -= 2.0 * K * dx;
    gy[k] -= 2.0 * K * dy;
  }
}

static inline double epi_term_contractility_edge(double l, int shared, const epi_term_cell *c,
                                                 double K)
{
  (void)shared;
  (void)c;
  return K * l * l;
}

static inline double epi_term_contractility_edge_tension(double l, int shared,
                                                         const epi_term_cell *c, double K)
{
  (void)shared;
  (void)c;
  return 2.0 * K * l;
}

#endif
