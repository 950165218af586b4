#include "tension.h"

#include <math.h>
#include <string.h>

#include "energy.h"
#include "geometry.h"

/* ---- per-term energies and gradients -------------------------------------------------- */

double epi_term_adhesion(const double *x, const double *y, const epi_ring_slot *ring, int n, double J,
                         double *gx, double *gy)
{
  double e = 0.0;
  for (int k = 0; k < n; k++) {
    if (ring[k].nbr == EPI_FREE) continue;
    int k1 = (k + 1) % n;
    double dx = x[k1] - x[k], dy = y[k1] - y[k];
    double l = hypot(dx, dy);
    e -= J * l;
    if (gx && l > 0.0) {
      /* d(-J l)/d r_{k+1} = -J u,  d/d r_k = +J u */
      double ux = dx / l, uy = dy / l;
      gx[k1] -= J * ux;
      gy[k1] -= J * uy;
      gx[k] += J * ux;
      gy[k] += J * uy;
    }
  }
  return e;
}

double epi_term_contractility(const double *x, const double *y, int n, double K, double *gx,
                              double *gy)
{
  double e = 0.0;
  for (int k = 0; k < n; k++) {
    int k1 = (k + 1) % n;
    double dx = x[k1] - x[k], dy = y[k1] - y[k];
    e += K * (dx * dx + dy * dy);
    if (gx) {
      gx[k1] += 2.0 * K * dx;
      gy[k1] += 2.0 * K * dy;
      gx[k] -= 2.0 * K * dx;
      gy[k] -= 2.0 * K * dy;
    }
  }
  return e;
}

double epi_term_area(const double *x, const double *y, int n, double lambda, double a0,
                     double *gx, double *gy)
{
  double a = epi_polygon_area(x, y, n);
  double d = a - a0;
  if (gx) {
    /* da/dx_k = (y_{k+1} - y_{k-1}) / 2,  da/dy_k = (x_{k-1} - x_{k+1}) / 2 */
    double f = lambda * d; /* 2 lambda d * 1/2 */
    for (int k = 0; k < n; k++) {
      int kp = (k + 1) % n, km = (k + n - 1) % n;
      gx[k] += f * (y[kp] - y[km]);
      gy[k] += f * (x[km] - x[kp]);
    }
  }
  return lambda * d * d;
}

double epi_centroid_gradient(const double *x, const double *y, int n, double *dcx_dx,
                             double *dcx_dy, double *dcy_dx, double *dcy_dy)
{
  /* C = S / (6 a) with S_x = sum (x_i + x_{i+1}) w_i, S_y = sum (y_i + y_{i+1}) w_i,
   * w_i = x_i y_{i+1} - x_{i+1} y_i, a = sum w_i / 2.  Coordinates are shifted to the first
   * vertex (translation leaves dC/dr unchanged) to keep the products small. */
  const double x0 = x[0], y0 = y[0];
#define X(i) (x[(i)] - x0)
#define Y(i) (y[(i)] - y0)
  double a = 0.0, sx = 0.0, sy = 0.0;
  for (int i = 0; i < n; i++) {
    int j = (i + 1) % n;
    double w = X(i) * Y(j) - X(j) * Y(i);
    a += w;
    sx += (X(i) + X(j)) * w;
    sy += (Y(i) + Y(j)) * w;
  }
  a *= 0.5;
  if (a == 0.0) {
    for (int k = 0; k < n; k++) dcx_dx[k] = dcx_dy[k] = dcy_dx[k] = dcy_dy[k] = 0.0;
    return 0.0;
  }
  double cx = sx / (6.0 * a), cy = sy / (6.0 * a); /* shifted frame */
  for (int k = 0; k < n; k++) {
    int kp = (k + 1) % n, km = (k + n - 1) % n;
    double xk = X(k), yk = Y(k), xp = X(kp), yp = Y(kp), xm = X(km), ym = Y(km);
    double wk = xk * yp - xp * yk;  /* w_k   (edge k -> k+1) */
    double wm = xm * yk - xk * ym;  /* w_{k-1} (edge k-1 -> k) */
    double dsx_dx = wk + (xk + xp) * yp + wm - (xm + xk) * ym;
    double dsx_dy = -(xk + xp) * xp + (xm + xk) * xm;
    double dsy_dx = (yk + yp) * yp - (ym + yk) * ym;
    double dsy_dy = wk - (yk + yp) * xp + wm + (ym + yk) * xm;
    double da_dx = 0.5 * (yp - ym), da_dy = 0.5 * (xm - xp);
    /* dC/dr = (dS/dr - 6 C da/dr) / (6 a) */
    dcx_dx[k] = (dsx_dx - 6.0 * cx * da_dx) / (6.0 * a);
    dcx_dy[k] = (dsx_dy - 6.0 * cx * da_dy) / (6.0 * a);
    dcy_dx[k] = (dsy_dx - 6.0 * cy * da_dx) / (6.0 * a);
    dcy_dy[k] = (dsy_dy - 6.0 * cy * da_dy) / (6.0 * a);
  }
#undef X
#undef Y
  return a;
}

double epi_term_spring(const double *x, const double *y, int n, double cs, double bx,
                       double by, const epi_box *box, double *gx, double *gy)
{
  double cx, cy;
  epi_polygon_centroid(x, y, n, &cx, &cy);
  double dx = cx - bx, dy = cy - by;
  epi_box_minimg(box, &dx, &dy);
  if (gx) {
    double dxx[EPI_MAX_SIDES], dxy[EPI_MAX_SIDES], dyx[EPI_MAX_SIDES], dyy[EPI_MAX_SIDES];
    epi_centroid_gradient(x, y, n, dxx, dxy, dyx, dyy);
    for (int k = 0; k < n; k++) {
      gx[k] += 2.0 * cs * (dx * dxx[k] + dy * dyx[k]);
      gy[k] += 2.0 * cs * (dx * dxy[k] + dy * dyy[k]);
    }
  }
  return cs * (dx * dx + dy * dy);
}

double epi_cell_energy_gradient(const double *x, const double *y, const epi_ring_slot *ring, int n,
                                double J, double K, const epi_params *p, const epi_box *box,
                                int has_basal, double bx, double by, double *gx, double *gy)
{
  double e = epi_term_adhesion(x, y, ring, n, J, gx, gy);
  e += epi_term_contractility(x, y, n, K, gx, gy);
  e += epi_term_area(x, y, n, p->lambda, p->a0, gx, gy);
  if (has_basal) e += epi_term_spring(x, y, n, p->c * p->s, bx, by, box, gx, gy);
  return e;
}

/* ---- junctions ------------------------------------------------------------------------- */

size_t epi_mesh_junctions(const epi_mesh *m, epi_junction *out, size_t cap)
{
  size_t count = 0;
  for (size_t c = 0; c < m->nc; c++) {
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    int n = m->cell[c].n;
    for (int k = 0; k < n; k++) {
      if (ring[k].nbr == EPI_FREE || (size_t)ring[k].nbr <= c) continue;
      if (out && count < cap) {
        out[count].c1 = (int32_t)c;
        out[count].c2 = ring[k].nbr;
        out[count].k1 = k;
        out[count].a = ring[k].v;
        out[count].b = ring[(k + 1) % n].v;
      }
      count++;
    }
  }
  return count;
}

int epi_junction_at(const epi_mesh *m, size_t c, int k, epi_junction *j)
{
  if (c >= m->nc || k < 0 || k >= m->cell[c].n) return EPI_EINVAL;
  const epi_ring_slot *ring = epi_mesh_ring(m, c);
  if (ring[k].nbr == EPI_FREE) return EPI_EINVAL;
  j->c1 = (int32_t)c;
  j->c2 = ring[k].nbr;
  j->k1 = k;
  j->a = ring[k].v;
  j->b = ring[(k + 1) % m->cell[c].n].v;
  return EPI_OK;
}

/* Unit vector and length of a -> b (minimum image). */
static double junction_dir(const epi_mesh *m, const epi_junction *j, double *ux, double *uy)
{
  double dx = m->vxy[2 * j->b] - m->vxy[2 * j->a], dy = m->vxy[2 * j->b + 1] - m->vxy[2 * j->a + 1];
  epi_box_minimg(&m->box, &dx, &dy);
  double l = hypot(dx, dy);
  *ux = (l > 0.0) ? dx / l : 0.0;
  *uy = (l > 0.0) ? dy / l : 0.0;
  return l;
}

double epi_junction_length(const epi_mesh *m, const epi_junction *j)
{
  double ux, uy;
  return junction_dir(m, j, &ux, &uy);
}

double epi_junction_line_tension(const epi_mesh *m, const epi_junction *j)
{
  double l = epi_junction_length(m, j);
  const epi_cell *c1 = &m->cell[j->c1], *c2 = &m->cell[j->c2];
  return (-c1->J + 2.0 * c1->K * l) + (-c2->J + 2.0 * c2->K * l);
}

/* The distinct cells around a or b (at most 2 EPI_MAX_VCELLS). */
static int affected_cells(const epi_mesh *m, const epi_junction *j, int32_t *cells)
{
  int nc = 0;
  const int32_t vs[2] = {j->a, j->b};
  for (int t = 0; t < 2; t++) {
    const epi_vertex_cells *around = &m->vcells[vs[t]];
    const int32_t *vc = around->cell;
    for (int q = 0; q < around->n; q++) {
      int dup = 0;
      for (int r = 0; r < nc; r++) dup |= (cells[r] == vc[q]);
      if (!dup) cells[nc++] = vc[q];
    }
  }
  return nc;
}

static int junction_valid(const epi_mesh *m, const epi_junction *j)
{
  if (j->c1 < 0 || (size_t)j->c1 >= m->nc || j->c2 < 0 || (size_t)j->c2 >= m->nc) return 0;
  if (j->a < 0 || (size_t)j->a >= m->nv || j->b < 0 || (size_t)j->b >= m->nv) return 0;
  return 1;
}

int epi_tension_analytic(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                         double *T, double *dEdl)
{
  if (!junction_valid(m, j)) return EPI_EINVAL;
  double ux, uy;
  junction_dir(m, j, &ux, &uy);
  int32_t cells[2 * EPI_MAX_VCELLS];
  int ncell = affected_cells(m, j, cells);
  const int has_basal = m->bx != NULL;
  double d = 0.0;
  for (int q = 0; q < ncell; q++) {
    size_t c = (size_t)cells[q];
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES], gx[EPI_MAX_SIDES] = {0}, gy[EPI_MAX_SIDES] = {0};
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    epi_cell_energy_gradient(x, y, ring, n, m->cell[c].J, m->cell[c].K, p, &m->box, has_basal,
                             has_basal ? m->bx[c] : 0.0, has_basal ? m->by[c] : 0.0, gx, gy);
    for (int k = 0; k < n; k++) {
      double gu = gx[k] * ux + gy[k] * uy;
      if (ring[k].v == j->a) d -= 0.5 * gu; /* a moves by -u dl/2 */
      if (ring[k].v == j->b) d += 0.5 * gu; /* b moves by +u dl/2 */
    }
  }
  if (dEdl) *dEdl = d;
  /* E_rest = E_T - own terms: dE_rest/dl = dE_T/dl - sum_i (-J_i + 2 K_i l). */
  *T = epi_junction_line_tension(m, j) - d;
  return EPI_OK;
}

/* Slot of the edge (a -> b) in cell c's ring, or -1. */
static int edge_slot(const epi_ring_slot *ring, int n, int32_t a, int32_t b)
{
  for (int k = 0; k < n; k++)
    if (ring[k].v == a && ring[(k + 1) % n].v == b) return k;
  return -1;
}

int epi_tension_fd(const epi_mesh *m, const epi_params *p, const epi_junction *j, double dl,
                   double *T)
{
  if (!junction_valid(m, j) || !(dl > 0.0)) return EPI_EINVAL;
  double ux, uy;
  junction_dir(m, j, &ux, &uy);
  int32_t cells[2 * EPI_MAX_VCELLS];
  int ncell = affected_cells(m, j, cells);
  const int has_basal = m->bx != NULL;
  double dE = 0.0;
  for (int q = 0; q < ncell; q++) {
    size_t c = (size_t)cells[q];
    double x0[EPI_MAX_SIDES], y0[EPI_MAX_SIDES], x1[EPI_MAX_SIDES], y1[EPI_MAX_SIDES];
    int n = epi_mesh_cell_unwrap(m, c, x0, y0);
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    const double J = m->cell[c].J, K = m->cell[c].K;
    memcpy(x1, x0, sizeof(double) * (size_t)n);
    memcpy(y1, y0, sizeof(double) * (size_t)n);
    for (int k = 0; k < n; k++) {
      if (ring[k].v == j->a) {
        x1[k] -= 0.5 * dl * ux;
        y1[k] -= 0.5 * dl * uy;
      }
      if (ring[k].v == j->b) {
        x1[k] += 0.5 * dl * ux;
        y1[k] += 0.5 * dl * uy;
      }
    }
    double bx = has_basal ? m->bx[c] : 0.0, by = has_basal ? m->by[c] : 0.0;
    epi_cell_eval e0, e1;
    epi_cell_evaluate(x0, y0, ring, n, J, K, p, &m->box, has_basal, bx, by, &e0);
    epi_cell_evaluate(x1, y1, ring, n, J, K, p, &m->box, has_basal, bx, by, &e1);
    double own0 = 0.0, own1 = 0.0;
    /* e's own terms: a -> b in c1's ring, b -> a in c2's. */
    int ks = -1;
    if ((int32_t)c == j->c1) ks = edge_slot(ring, n, j->a, j->b);
    else if ((int32_t)c == j->c2) ks = edge_slot(ring, n, j->b, j->a);
    if (ks >= 0) {
      int k2 = (ks + 1) % n;
      double l0 = hypot(x0[k2] - x0[ks], y0[k2] - y0[ks]);
      double l1 = hypot(x1[k2] - x1[ks], y1[k2] - y1[ks]);
      own0 = -J * l0 + K * l0 * l0;
      own1 = -J * l1 + K * l1 * l1;
    }
    /* difference per cell first: the big per-cell energies cancel before summing */
    dE += (e1.energy - e0.energy) - (own1 - own0);
  }
  *T = -dE / dl;
  return EPI_OK;
}

int epi_tension_fd_refined(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                           double dl0, double dl_min, double rtol, double *T, double *dl_used)
{
  double dl = dl0, prev;
  int rc = epi_tension_fd(m, p, j, dl, &prev);
  if (rc) return rc;
  *T = prev;
  if (dl_used) *dl_used = dl;
  for (;;) {
    dl /= 10.0;
    if (dl < dl_min) return EPI_EINVAL;
    double t;
    rc = epi_tension_fd(m, p, j, dl, &t);
    if (rc) return rc;
    *T = t;
    if (dl_used) *dl_used = dl;
    if (fabs(t - prev) <= rtol * fmax(1.0, fabs(t))) return EPI_OK;
    prev = t;
  }
}
