#include "cell_grid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

epi_cell_grid *epi_cell_grid_alloc(size_t n_cap)
{
  epi_cell_grid *g = calloc(1, sizeof *g);
  if (!g) return NULL;
  if (n_cap < 1) n_cap = 1;
  g->n_cap = n_cap;
  g->item = malloc(n_cap * sizeof *g->item);
  g->bin_of = malloc(n_cap * sizeof *g->bin_of);
  g->bins_cap = 1;
  g->start = calloc(g->bins_cap + 1, sizeof *g->start);
  if (!g->item || !g->bin_of || !g->start) {
    epi_cell_grid_free(g);
    return NULL;
  }
  return g;
}

void epi_cell_grid_free(epi_cell_grid *g)
{
  if (!g) return;
  free(g->start);
  free(g->item);
  free(g->bin_of);
  free(g);
}

/* Bins along one direction: a wrapping period L is cut into floor(L / reach) equal bins
 * (>= reach each); an open extent into as many bins of size reach as it takes. */
static void grid_axis(int wraps, double period, double lo, double hi, double reach,
                      int *nb, double *origin, double *h)
{
  if (wraps) {
    double k = floor(period / reach);
    *nb = k < 1 ? 1 : (k > 1e6 ? 1000000 : (int)k);
    *origin = 0.0;
    *h = period / *nb;
  } else {
    double k = floor((hi - lo) / reach) + 1;
    *nb = k > 1e6 ? 1000000 : (int)k;
    *origin = lo;
    *h = reach;
  }
}

static inline int axis_index(double v, double origin, double h, int nb, int wraps, double period)
{
  if (wraps) v -= period * floor(v / period);
  int k = (int)((v - origin) / h);
  if (k < 0) k = 0; /* round-off at the edges */
  if (k >= nb) k = nb - 1;
  return k;
}

int epi_cell_grid_build(epi_cell_grid *g, const epi_box *box, size_t n, const double *x,
                        const double *y, double reach)
{
  if (!(reach > 0) || !isfinite(reach)) return EPI_EINVAL;
  int wx = epi_box_wraps_x(box), wy = epi_box_wraps_y(box);
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(x[i]) || !isfinite(y[i])) return EPI_EINVAL;
    if (i == 0 || x[i] < xlo) xlo = x[i];
    if (i == 0 || x[i] > xhi) xhi = x[i];
    if (i == 0 || y[i] < ylo) ylo = y[i];
    if (i == 0 || y[i] > yhi) yhi = y[i];
  }
  g->box = *box;
  /* Cap the bin count at ~2N + 9 so that sparse open scenes do not blow up memory; larger
   * bins only make queries visit more points, never miss one. */
  double r = reach;
  for (;;) {
    grid_axis(wx, box->lx, xlo, xhi, r, &g->nx, &g->x0, &g->hx);
    grid_axis(wy, box->ly, ylo, yhi, r, &g->ny, &g->y0, &g->hy);
    if ((double)g->nx * g->ny <= 2.0 * (double)n + 9.0) break;
    r *= 1.5;
  }
  size_t nbins = (size_t)g->nx * (size_t)g->ny;
  if (nbins + 1 > g->bins_cap + 1) {
    int32_t *s = realloc(g->start, (nbins + 1) * sizeof *s);
    if (!s) return EPI_ENOMEM;
    g->start = s;
    g->bins_cap = nbins;
  }
  if (n > g->n_cap) {
    int32_t *it = realloc(g->item, n * sizeof *it);
    if (!it) return EPI_ENOMEM;
    g->item = it;
    int32_t *bo = realloc(g->bin_of, n * sizeof *bo);
    if (!bo) return EPI_ENOMEM;
    g->bin_of = bo;
    g->n_cap = n;
  }
  g->n = n;
  /* counting sort: start[b+1] counts, prefix sums, then scatter */
  memset(g->start, 0, (nbins + 1) * sizeof *g->start);
  for (size_t i = 0; i < n; i++) {
    int ix = axis_index(x[i], g->x0, g->hx, g->nx, wx, box->lx);
    int iy = axis_index(y[i], g->y0, g->hy, g->ny, wy, box->ly);
    int32_t b = (int32_t)(iy * g->nx + ix);
    g->bin_of[i] = b;
    g->start[b + 1]++;
  }
  for (size_t b = 0; b < nbins; b++) g->start[b + 1] += g->start[b];
  /* scatter using start[b] as a running cursor, then shift back */
  for (size_t i = 0; i < n; i++) g->item[g->start[g->bin_of[i]]++] = (int32_t)i;
  for (size_t b = nbins; b > 0; b--) g->start[b] = g->start[b - 1];
  g->start[0] = 0;
  return EPI_OK;
}

/* The distinct indices k-1, k, k+1 along an axis of nb bins (wrapping or clipped). */
static int axis_block(int k, int nb, int wraps, int *out)
{
  int c = 0;
  for (int d = -1; d <= 1; d++) {
    int j = k + d;
    if (wraps) {
      j = ((j % nb) + nb) % nb;
    } else if (j < 0 || j >= nb) {
      continue;
    }
    int dup = 0;
    for (int q = 0; q < c; q++) dup |= out[q] == j;
    if (!dup) out[c++] = j;
  }
  return c;
}

int epi_cell_grid_block(const epi_cell_grid *g, size_t i, int32_t *bins)
{
  int32_t b = g->bin_of[i];
  int ix = b % g->nx, iy = b / g->nx;
  int xs[3], ys[3];
  int cx = axis_block(ix, g->nx, epi_box_wraps_x(&g->box), xs);
  int cy = axis_block(iy, g->ny, epi_box_wraps_y(&g->box), ys);
  int c = 0;
  for (int a = 0; a < cy; a++)
    for (int q = 0; q < cx; q++) bins[c++] = (int32_t)(ys[a] * g->nx + xs[q]);
  return c;
}
