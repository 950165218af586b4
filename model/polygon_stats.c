/* polygon_stats.c - polygon classes, areas and shapes of the cells (see polygon_stats.h). */
#include "polygon_stats.h"

#include <gsl/gsl_fit.h>
#include <math.h>
#include <string.h>

void epi_polygon_stats_init(epi_polygon_stats *s) { memset(s, 0, sizeof *s); }

int epi_polygon_stats_add(epi_polygon_stats *s, int n, double area)
{
  if (n < 0 || n > EPI_MAX_SIDES) return EPI_EINVAL;
  s->count[n]++;
  s->area_sum[n] += area;
  s->total++;
  s->area_total += area;
  return EPI_OK;
}

int epi_polygon_stats_add_shape(epi_polygon_stats *s, double area, double perimeter)
{
  if (!(area > 0.0) || !isfinite(perimeter)) return EPI_EINVAL;
  const double q = perimeter / sqrt(area);
  s->shape_n++;
  s->shape_sum += q;
  s->shape_sq += q * q;
  return EPI_OK;
}

static int has_free_edge(const epi_mesh *m, size_t c)
{
  const epi_ring_slot *r = epi_mesh_ring(m, c);
  for (int k = 0; k < m->cell[c].n; k++)
    if (r[k].nbr == EPI_FREE) return 1;
  return 0;
}

/* every cell, or only those with no free edge */
static void add_cells(epi_polygon_stats *s, const epi_mesh *m, int interior_only)
{
  for (size_t c = 0; c < m->nc; c++) {
    if (interior_only && has_free_edge(m, c)) continue;
    epi_polygon_stats_add(s, m->cell[c].n, m->cell[c].area);
    epi_polygon_stats_add_shape(s, m->cell[c].area, m->cell[c].perim);
  }
}

void epi_polygon_stats_add_mesh(epi_polygon_stats *s, const epi_mesh *m) { add_cells(s, m, 0); }

void epi_polygon_stats_add_interior(epi_polygon_stats *s, const epi_mesh *m)
{
  add_cells(s, m, 1);
}

void epi_polygon_stats_shape(const epi_polygon_stats *s, double *mean, double *sd)
{
  if (s->shape_n == 0) {
    *mean = *sd = NAN;
    return;
  }
  const double n = (double)s->shape_n, mu = s->shape_sum / n;
  *mean = mu;
  *sd = sqrt(fmax(0.0, s->shape_sq / n - mu * mu));
}

double epi_polygon_stats_fraction(const epi_polygon_stats *s, int n)
{
  if (s->total == 0 || n < 0 || n > EPI_MAX_SIDES) return NAN;
  return (double)s->count[n] / (double)s->total;
}

double epi_polygon_stats_area_ratio(const epi_polygon_stats *s, int n)
{
  if (n < 0 || n > EPI_MAX_SIDES || s->count[n] == 0 || s->area_total == 0.0) return NAN;
  double an = s->area_sum[n] / (double)s->count[n];
  double a = s->area_total / (double)s->total;
  return an / a;
}

int epi_polygon_stats_lewis(const epi_polygon_stats *s, uint64_t min_count, epi_lewis_fit *fit)
{
  double xs[EPI_MAX_SIDES + 1], ys[EPI_MAX_SIDES + 1];
  size_t k = 0;
  if (min_count < 1) min_count = 1;
  for (int n = 0; n <= EPI_MAX_SIDES; n++) {
    if (s->count[n] < min_count) continue;
    xs[k] = n;
    ys[k] = epi_polygon_stats_area_ratio(s, n);
    k++;
  }
  fit->npoints = k;
  fit->slope = fit->intercept = fit->slope_err = NAN;
  if (k < 2) return EPI_EINVAL;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(xs, 1, ys, 1, k, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  fit->intercept = c0;
  fit->slope = c1;
  fit->slope_err = (k > 2) ? sqrt(cov11) : NAN; /* two points fit exactly: no residual */
  return EPI_OK;
}
