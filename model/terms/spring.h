/* spring.h - the apical-basal spring of Eq. 7: c s |r_a - r_b|^2, r_a the area-weighted
 * centroid, r_a - r_b a minimum-image vector.  A coupling term (EPI_TERMS_COUPLING): it
 * enters only when the mesh has basal centres.  s is also the basal layer's restoring
 * stiffness (Eq. 6, model/substrate.c).  Parameter list: see adhesion.h. */
#ifndef EPI_TERM_SPRING_H
#define EPI_TERM_SPRING_H

#include "ring_measure.h"

#define EPI_TERM_PARAMS_spring(P)                                      \
  P(c, TISSUE, 400.0, 0, 1e6, 0, 1, "apical spring scale (Eq. 7)")     \
  P(s, TISSUE, 0.001, 0, 100, 0, 1, "intracellular stiffness (Eq. 6, 7)")

static inline double epi_term_spring_energy(const epi_ring_measures *m, const epi_term_cell *t,
                                            double c, double s)
{
  double dx = m->cx - t->bx, dy = m->cy - t->by;
  epi_box_minimg(t->box, &dx, &dy);
  return c * s * (dx * dx + dy * dy);
}

static inline void epi_term_spring_gradient(const epi_ring_view *r, const epi_term_cell *t,
                                            double c, double s, double *gx, double *gy)
{
  const double *x = r->x, *y = r->y;
  const int n = r->n;
  const double cs = c * s;
  double cx, cy;
  epi_polygon_centroid(x, y, n, &cx, &cy);
  double dx = cx - t->bx, dy = cy - t->by;
  epi_box_minimg(t->box, &dx, &dy);
  double dxx[EPI_MAX_SIDES], dxy[EPI_MAX_SIDES], dyx[EPI_MAX_SIDES], dyy[EPI_MAX_SIDES];
  epi_centroid_gradient(x, y, n, dxx, dxy, dyx, dyy);
  for (int k = 0; k < n; k++) {
    gx[k] += 2.0 * cs * (dx * dxx[k] + dy * dyx[k]);
    gy[k] += 2.0 * cs * (dx * dxy[k] + dy * dyy[k]);
  }
}

static inline double epi_term_spring_edge(double l, int shared, const epi_term_cell *t, double c,
                                          double s)
{
  (void)l, (void)shared, (void)t, (void)c, (void)s;
  return 0.0;
}

static inline double epi_term_spring_edge_tension(double l, int shared, const epi_term_cell *t,
                                                  double c, double s)
{
  (void)l, (void)shared, (void)t, (void)c, (void)s;
  return 0.0;
}

#endif
