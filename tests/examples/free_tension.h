/* free_tension.h - the worked example of docs/contributing.md, "Add an energy term": a line
 * tension of the free edges, E = sigma_free * (length of the cell's free edges), the
 * outline's own cortical tension beyond K l^2.  Not part of the model: CI builds the model
 * a second time with this term registered (CMakeLists.txt, "worked examples") and runs the
 * generic term test (tests/test_terms.c) and the example's own test on it.
 *
 * In the tree this file would be model/terms/free_tension.h, registered by one line
 * X(free_tension, arg) in EPI_TERMS_APICAL (model/terms/registry.h) and its #include there;
 * the example build does the same through EPI_TERMS_EXTRA_APICAL (the last lines below). */
#ifndef EPI_TERM_FREE_TENSION_H
#define EPI_TERM_FREE_TENSION_H

#include "ring_measure.h"

/* name, scope, default, min, max, min excluded, live, help (see model/terms/adhesion.h) */
#define EPI_TERM_PARAMS_free_tension(P) \
  P(sigma_free, TISSUE, 0.1, 0, 10, 0, 1, "line tension of free edges (example term)")

/* From the measures: the free length is one of them. */
static inline double epi_term_free_tension_energy(const epi_ring_measures *m,
                                                  const epi_term_cell *c, double sigma_free)
{
  (void)c;
  return sigma_free * m->free_len;
}

/* d/dr of sigma l over the free edges: -sigma u at the edge's start, +sigma u at its end. */
static inline void epi_term_free_tension_gradient(const epi_ring_view *r, const epi_term_cell *c,
                                                  double sigma_free, double *gx, double *gy)
{
  (void)c;
  for (int k = 0; k < r->n; k++) {
    if (r->slot[k].nbr != EPI_FREE) continue;
    const int k1 = (k + 1) % r->n;
    const double dx = r->x[k1] - r->x[k], dy = r->y[k1] - r->y[k], l = hypot(dx, dy);
    if (l > 0.0) {
      gx[k1] += sigma_free * dx / l;
      gy[k1] += sigma_free * dy / l;
      gx[k] -= sigma_free * dx / l;
      gy[k] -= sigma_free * dy / l;
    }
  }
}

/* A free edge owns its whole term; a cell-cell junction owns none of it. */
static inline double epi_term_free_tension_edge(double l, int shared, const epi_term_cell *c,
                                                double sigma_free)
{
  (void)c;
  return shared ? 0.0 : sigma_free * l;
}

static inline double epi_term_free_tension_edge_tension(double l, int shared,
                                                        const epi_term_cell *c, double sigma_free)
{
  (void)l, (void)c;
  return shared ? 0.0 : sigma_free;
}

/* the registry line, from outside the tree */
#define EPI_TERMS_EXTRA_APICAL(X, arg) X(free_tension, arg)

#endif
