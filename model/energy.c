/* energy.c - Eq. 1/7 per cell, the total from scratch and the per-cell cache. */
#include "energy.h"

#include <math.h>

#include "geometry.h"

int epi_cell_evaluate(const double *x, const double *y, const epi_ring_slot *ring, int n, double J,
                      double K, const epi_params *p, const epi_box *box, int has_basal,
                      double bx, double by, epi_cell_eval *out)
{
  /* One pass over the edges: shoelace area and centroid relative to the first vertex (for
   * precision far from the origin), lengths for the adhesion and contractility terms, and the
   * turn at every vertex for the convexity test of epi_polygon_is_convex (same rule). */
  const double x0 = x[0], y0 = y[0];
  double a2 = 0.0, sx = 0.0, sy = 0.0, shared_len = 0.0, sum_l2 = 0.0, perim = 0.0;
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
    /* turn at vertex k from the incoming edge (px, py) to the outgoing (ex, ey) */
    double turn = px * ey - py * ex, dot = px * ex + py * ey;
    double tol = EPI_STRAIGHT_TOL * (px * px + py * py + l2);
    if (turn < -tol || (turn <= tol && dot <= 0.0)) convex = 0;
    if (py < 0.0 && ey >= 0.0) up_crossings++;
    px = ex;
    py = ey;
  }
  if (up_crossings != 1) convex = 0;
  double area = 0.5 * a2;
  double cx = x0, cy = y0;
  if (a2 != 0.0) {
    cx = x0 + sx / (3.0 * a2);
    cy = y0 + sy / (3.0 * a2);
  }
  double da = area - p->a0;
  double e = -J * shared_len + K * sum_l2 + p->lambda * da * da;
  if (has_basal) {
    double dx = cx - bx, dy = cy - by;
    epi_box_minimg(box, &dx, &dy);
    e += p->c * p->s * (dx * dx + dy * dy);
  }
  epi_box_wrap(box, &cx, &cy);
  out->area = area;
  out->perim = perim;
  out->cx = cx;
  out->cy = cy;
  out->energy = e;
  return convex;
}

void epi_mesh_cell_evaluate(const epi_mesh *m, const epi_params *p, size_t c, epi_cell_eval *out)
{
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  int n = epi_mesh_cell_unwrap(m, c, x, y);
  int has_basal = m->bx != NULL;
  epi_cell_evaluate(x, y, epi_mesh_ring(m, c), n, m->cell[c].J, m->cell[c].K, p, &m->box,
                    has_basal, has_basal ? m->bx[c] : 0.0, has_basal ? m->by[c] : 0.0, out);
}

double epi_mesh_energy_total(const epi_mesh *m, const epi_params *p)
{
  long double e = 0.0L;
  for (size_t c = 0; c < m->nc; c++) {
    epi_cell_eval ev;
    epi_mesh_cell_evaluate(m, p, c, &ev);
    e += ev.energy;
  }
  return (double)e;
}

double epi_mesh_energy_cached(const epi_mesh *m)
{
  long double e = 0.0L;
  for (size_t c = 0; c < m->nc; c++) e += m->cell[c].energy;
  return (double)e;
}

void epi_mesh_cache_refresh(epi_mesh *m, const epi_params *p)
{
  for (size_t c = 0; c < m->nc; c++) {
    epi_cell_eval ev;
    epi_mesh_cell_evaluate(m, p, c, &ev);
    epi_cell_store_eval(&m->cell[c], &ev);
  }
}
