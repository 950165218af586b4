/* energy.c - Eq. 1/7 per cell (the ring measured once, the registered terms read the
 * measures), the total from scratch and the per-cell cache. */
#include "energy.h"

#include <math.h>

#include "energy_terms.h"

int epi_cell_evaluate(const double *x, const double *y, const epi_ring_slot *ring, int n, double J,
                      double K, const epi_params *p, const epi_box *box, int has_basal,
                      double bx, double by, epi_cell_eval *out)
{
  epi_ring_measures mz;
  const int convex = epi_ring_measure(x, y, ring, n, &mz);
  const epi_term_cell tc = {J, K, box, bx, by};
  out->energy = epi_terms_energy(&mz, &tc, p, has_basal);
  double cx = mz.cx, cy = mz.cy;
  epi_box_wrap_cheap(box, &cx, &cy);
  out->area = mz.area;
  out->perim = mz.perim;
  out->shared_len = mz.shared_len;
  out->sum_l2 = mz.sum_l2;
  out->cx = cx;
  out->cy = cy;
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

static double rel_diff(double a, double b, double scale) { return fabs(a - b) / fmax(1.0, scale); }

double epi_cell_cache_drift(const epi_mesh *m, size_t c, const epi_cell_eval *ev)
{
  const epi_cell *e = &m->cell[c];
  double dx = e->ax - ev->cx, dy = e->ay - ev->cy;
  epi_box_minimg(&m->box, &dx, &dy);
  const double A = fabs(ev->area);
  /* the centroid r = S / (3 A), S and A sums of cross products of size P^2: any evaluation
   * of it errs by ~eps P^3 / A, so its scale is sqrt(A) times the isoperimetric ratio */
  const double cond = fmax(1.0, ev->perim * ev->perim / (4.0 * M_PI * A));
  const double d[] = {rel_diff(e->area, ev->area, A),
                      rel_diff(hypot(dx, dy), 0.0, sqrt(A)) / cond,
                      rel_diff(e->perim, ev->perim, ev->perim),
                      rel_diff(e->shared_len, ev->shared_len, ev->shared_len),
                      rel_diff(e->sum_l2, ev->sum_l2, ev->sum_l2),
                      rel_diff(e->energy, ev->energy, fabs(ev->energy))};
  double worst = 0.0;
  for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) worst = fmax(worst, d[i]);
  return worst;
}

double epi_mesh_cache_resync(epi_mesh *m, const epi_params *p)
{
  double worst = 0.0;
  for (size_t c = 0; c < m->nc; c++) {
    epi_cell_eval ev;
    epi_mesh_cell_evaluate(m, p, c, &ev);
    worst = fmax(worst, epi_cell_cache_drift(m, c, &ev));
    epi_cell_store_eval(&m->cell[c], &ev);
  }
  return worst;
}
