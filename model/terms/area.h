/* area.h - the area elasticity term of Eq. 7: lambda (a_i - a0)^2, a_i the polygon area.
 * A cell-level term: no edge owns a part of it.  Parameter list: see adhesion.h. */
#ifndef EPI_TERM_AREA_H
#define EPI_TERM_AREA_H

#include "ring_measure.h"

#define EPI_TERM_PARAMS_area(P)                                \
  P(lambda, TISSUE, 0.5, 0, 100, 0, 1, "area elasticity")      \
  P(a0, TISSUE, 1.0, 0, 100, 1, 1, "preferred apical area")

static inline double epi_term_area_energy(const epi_ring_measures *m, const epi_term_cell *c,
                                          double lambda, double a0)
{
  (void)c;
  double da = m->area - a0;
  return lambda * da * da;
}

static inline void epi_term_area_gradient(const epi_ring_view *r, const epi_term_cell *c,
                                          double lambda, double a0, double *gx, double *gy)
{
  (void)c;
  const double *x = r->x, *y = r->y;
  const int n = r->n;
  double d = epi_polygon_area(x, y, n) - a0;
  /* da/dx_k = (y_{k+1} - y_{k-1}) / 2,  da/dy_k = (x_{k-1} - x_{k+1}) / 2 */
  double f = lambda * d; /* 2 lambda d * 1/2 */
  for (int k = 0; k < n; k++) {
    int kp = (k + 1) % n, km = (k + n - 1) % n;
    gx[k] += f * (y[kp] - y[km]);
    gy[k] += f * (x[km] - x[kp]);
  }
}

static inline double epi_term_area_edge(double l, int shared, const epi_term_cell *c,
                                        double lambda, double a0)
{
  (void)l, (void)shared, (void)c, (void)lambda, (void)a0;
  return 0.0;
}

static inline double epi_term_area_edge_tension(double l, int shared, const epi_term_cell *c,
                                                double lambda, double a0)
{
  (void)l, (void)shared, (void)c, (void)lambda, (void)a0;
  return 0.0;
}

#endif
