#include "rows.h"

#include <math.h>
#include <stdlib.h>

#include "geometry.h"

epi_rows *epi_rows_alloc(size_t nc)
{
  epi_rows *r = calloc(1, sizeof *r);
  if (!r) return NULL;
  size_t cap = nc ? nc : 1;
  r->row = malloc(cap * sizeof *r->row);
  r->rx = malloc(cap * sizeof *r->rx);
  r->ry = malloc(cap * sizeof *r->ry);
  if (!r->row || !r->rx || !r->ry) {
    epi_rows_free(r);
    return NULL;
  }
  r->cap = cap;
  r->nc = nc;
  return r;
}

void epi_rows_free(epi_rows *r)
{
  if (!r) return;
  free(r->row);
  free(r->rx);
  free(r->ry);
  free(r);
}

static int rows_reserve(epi_rows *r, size_t nc)
{
  if (nc <= r->cap) return EPI_OK;
  int *row = realloc(r->row, nc * sizeof *row);
  if (!row) return EPI_ENOMEM;
  r->row = row;
  double *rx = realloc(r->rx, nc * sizeof *rx);
  if (!rx) return EPI_ENOMEM;
  r->rx = rx;
  double *ry = realloc(r->ry, nc * sizeof *ry);
  if (!ry) return EPI_ENOMEM;
  r->ry = ry;
  r->cap = nc;
  return EPI_OK;
}

/* Breadth-first search from the cells with a free edge; queue in cell-id order so the
 * result does not depend on anything but the mesh. */
static int assign_rows(epi_rows *r, const epi_mesh *m)
{
  size_t nc = m->nc;
  int32_t *queue = malloc((nc ? nc : 1) * sizeof *queue);
  if (!queue) return EPI_ENOMEM;
  size_t head = 0, tail = 0;
  for (size_t c = 0; c < nc; c++) {
    r->row[c] = 0;
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    for (int k = 0; k < m->cell[c].n; k++)
      if (ring[k].nbr == EPI_FREE) {
        r->row[c] = 1;
        queue[tail++] = (int32_t)c;
        break;
      }
  }
  r->nrows = tail ? 1 : 0;
  while (head < tail) {
    int32_t c = queue[head++];
    const epi_ring_slot *ring = epi_mesh_ring(m, (size_t)c);
    for (int k = 0; k < m->cell[c].n; k++) {
      int32_t d = ring[k].nbr;
      if (d == EPI_FREE || r->row[d] != 0) continue;
      r->row[d] = r->row[c] + 1;
      if (r->row[d] > r->nrows) r->nrows = r->row[d];
      queue[tail++] = d;
    }
  }
  free(queue);
  return EPI_OK;
}

static void assign_directions(epi_rows *r, const epi_mesh *m)
{
  double sa = 0.0, sx = 0.0, sy = 0.0;
  for (size_t c = 0; c < m->nc; c++) {
    sa += m->cell[c].area;
    sx += m->cell[c].area * m->cell[c].ax;
    sy += m->cell[c].area * m->cell[c].ay;
  }
  r->cx = sa > 0.0 ? sx / sa : 0.0;
  r->cy = sa > 0.0 ? sy / sa : 0.0;
  for (size_t c = 0; c < m->nc; c++) {
    double dx = 0.0, dy = 0.0;
    switch (m->box.kind) {
    case EPI_BOX_OPEN:
      dx = m->cell[c].ax - r->cx;
      dy = m->cell[c].ay - r->cy;
      break;
    case EPI_BOX_STRIPE: dy = (m->cell[c].ay >= r->cy) ? 1.0 : -1.0; break;
    case EPI_BOX_PERIODIC: break;
    }
    double l = hypot(dx, dy);
    r->rx[c] = l > 0.0 ? dx / l : 0.0;
    r->ry[c] = l > 0.0 ? dy / l : 0.0;
  }
}

int epi_rows_compute(epi_rows *r, const epi_mesh *m)
{
  int rc = rows_reserve(r, m->nc);
  if (rc) return rc;
  r->nc = m->nc;
  rc = assign_rows(r, m);
  if (rc) return rc;
  assign_directions(r, m);
  return EPI_OK;
}

void epi_rows_mean(const epi_rows *rows, const double *per_cell, double *mean, int *count)
{
  for (int i = 0; i < rows->nrows; i++) {
    mean[i] = 0.0;
    count[i] = 0;
  }
  for (size_t c = 0; c < rows->nc; c++) {
    int r = rows->row[c];
    if (r < 1 || r > rows->nrows || isnan(per_cell[c])) continue;
    mean[r - 1] += per_cell[c];
    count[r - 1]++;
  }
  for (int i = 0; i < rows->nrows; i++) mean[i] = count[i] ? mean[i] / count[i] : NAN;
}

void epi_rows_cumsum(const double *tr, int nrows, double *sigma)
{
  double s = 0.0;
  for (int i = 0; i < nrows; i++) {
    s += tr[i];
    sigma[i] = s;
  }
}

double epi_polygon_orientation(const double *x, const double *y, int n, double rx, double ry,
                               double *cos2, double *abscos)
{
  double aspect;
  double phi = epi_polygon_long_axis(x, y, n, &aspect);
  if (!(aspect - 1.0 >= EPI_ISOTROPIC_TOL)) {
    *cos2 = *abscos = NAN;
    return aspect;
  }
  double theta = phi - atan2(ry, rx);
  *cos2 = cos(2.0 * theta);
  *abscos = fabs(cos(theta));
  return aspect;
}
