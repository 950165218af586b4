/* ring_measure.h - one pass over a cell's ring gives every geometric sum an energy term
 * reads (model/terms/): twice the area and the centroid moments of the shoelace, the shared
 * and free edge lengths, the sum of l^2, the perimeter, and convexity.
 *
 * The terms are functions of these measures (and of the cell's and tissue's parameters), so
 * that a move that updates the measures, or one that recomputes them, gives every term's
 * energy without walking the ring again.  Gradients need the vertices themselves and read the
 * ring (epi_ring_view).
 */
#ifndef EPI_RING_MEASURE_H
#define EPI_RING_MEASURE_H

#include <math.h>

#include "box.h"
#include "geometry.h"
#include "mesh.h"

typedef struct {
  double x0, y0;          /* the reference of the moments: the ring's first vertex */
  double a2;              /* twice the signed area: sum of the shoelace cross products */
  double sx, sy;          /* centroid moments about (x0, y0): sum (r_k + r_k+1) cross_k */
  double area;            /* a2 / 2 */
  double cx, cy;          /* area-weighted centroid, unwrapped (the ring's frame) */
  double shared_len;      /* length of the edges with a cell across */
  double free_len;        /* length of the free edges (outline) */
  double sum_l2;          /* sum over all edges of l^2 */
  double perim;           /* sum over all edges of l */
  int convex;             /* the rule of epi_polygon_is_convex */
} epi_ring_measures;

/* A cell's ring as the gradients read it: unwrapped CCW coordinates and the slots
 * (slot[k].nbr == EPI_FREE: edge k -> k+1 is free). */
typedef struct {
  const double *x, *y;
  const epi_ring_slot *slot;
  int n;
} epi_ring_view;

/* What a term may read of its cell besides the measures: the per-cell parameters (scope
 * CELL in a term's parameter list) and the basal centre for the terms that couple to the
 * basal layer (EPI_TERMS_COUPLING). */
typedef struct {
  double J, K;          /* per-cell adhesion and contractility (epi_cell) */
  const epi_box *box;   /* minimum image of r_a - r_b */
  double bx, by;        /* basal centre r_b (coupling terms only) */
} epi_term_cell;

/* Measure the unwrapped CCW ring x, y (n vertices, slots ring[]); returns m->convex. */
static inline int epi_ring_measure(const double *x, const double *y, const epi_ring_slot *ring,
                                   int n, epi_ring_measures *m)
{
  /* Shoelace area and centroid relative to the first vertex (for precision far from the
   * origin), lengths, and the turn at every vertex for the convexity test of
   * epi_polygon_is_convex (same rule), in one pass. */
  const double x0 = x[0], y0 = y[0];
  double a2 = 0.0, sx = 0.0, sy = 0.0, shared_len = 0.0, free_len = 0.0, sum_l2 = 0.0;
  double perim = 0.0;
  double px = x[0] - x[n - 1], py = y[0] - y[n - 1]; /* the edge into vertex 0 */
  int convex = n >= 3, up_crossings = 0;
  for (int k = 0; k < n; k++) {
    int k1 = (k + 1 == n) ? 0 : k + 1;
    double xi = x[k] - x0, yi = y[k] - y0, xj = x[k1] - x0, yj = y[k1] - y0;
    double cr = xi * yj - xj * yi;
    a2 += cr;
    sx += (xi + xj) * cr;
    sy += (yi + yj) * cr;
    double ex = xj - xi, ey = yj - yi, l2 = ex * ex + ey * ey, l = sqrt(l2);
    sum_l2 += l2;
    perim += l;
    if (ring[k].nbr != EPI_FREE) shared_len += l;
    else free_len += l;
    /* turn at vertex k from the incoming edge (px, py) to the outgoing (ex, ey) */
    double turn = px * ey - py * ex, dot = px * ex + py * ey;
    double tol = EPI_STRAIGHT_TOL * (px * px + py * py + l2);
    if (turn < -tol || (turn <= tol && dot <= 0.0)) convex = 0;
    up_crossings += (py < 0.0) & (ey >= 0.0); /* no branch: either sign is as likely */
    px = ex;
    py = ey;
  }
  if (up_crossings != 1) convex = 0;
  m->x0 = x0;
  m->y0 = y0;
  m->a2 = a2;
  m->sx = sx;
  m->sy = sy;
  m->area = 0.5 * a2;
  m->cx = x0;
  m->cy = y0;
  if (a2 != 0.0) {
    m->cx = x0 + sx / (3.0 * a2);
    m->cy = y0 + sy / (3.0 * a2);
  }
  m->shared_len = shared_len;
  m->free_len = free_len;
  m->sum_l2 = sum_l2;
  m->perim = perim;
  m->convex = convex;
  return convex;
}

#endif
