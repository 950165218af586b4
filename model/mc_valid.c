/* mc_valid.c - evaluating the cells a proposal touches, and the mesh-validity rules of
 * MODEL.md: convex cells (interior angles in (0, pi]), >= 3 sides, angles closing once
 * around every modified vertex, free edges crossing nothing. */
#include <math.h>

#include "geometry.h"
#include "mc_internal.h"

/* epi_ring_unwrap in a box of kind `kind` (a constant where it is inlined); the periods are
 * read once (the stores into x, y could alias them). */
static inline __attribute__((always_inline)) void
ring_unwrap(const epi_mesh *m, const epi_pos_override *ov, const epi_ring_slot *ring, int n,
            double rx, double ry, double *x, double *y, epi_box_kind kind)
{
  const double lx = m->box.lx, ly = m->box.ly, hx = 0.5 * lx, hy = 0.5 * ly;
  for (int k = 0; k < n; k++) {
    double px, py;
    epi_pos_lookup(m, ov, ring[k].v, &px, &py);
    double dx = px - rx, dy = py - ry;
    if (kind != EPI_BOX_OPEN) dx = epi_box_minimg_near(dx, lx, hx);
    if (kind == EPI_BOX_PERIODIC) dy = epi_box_minimg_near(dy, ly, hy);
    x[k] = rx + dx;
    y[k] = ry + dy;
  }
}

void epi_ring_unwrap(const epi_mesh *m, const epi_pos_override *ov, const epi_ring_slot *ring, int n,
                     double rx, double ry, double *x, double *y)
{
  switch (m->box.kind) {
  case EPI_BOX_PERIODIC: ring_unwrap(m, ov, ring, n, rx, ry, x, y, EPI_BOX_PERIODIC); break;
  case EPI_BOX_STRIPE: ring_unwrap(m, ov, ring, n, rx, ry, x, y, EPI_BOX_STRIPE); break;
  default: ring_unwrap(m, ov, ring, n, rx, ry, x, y, EPI_BOX_OPEN); break;
  }
}

/* Minimum-image geometry needs every cell to span less than half the box in each wrapping
 * direction (else its unwrapping is ambiguous). */
static int epi_ring_fits_box(const epi_box *b, const double *x, const double *y, int n)
{
  double x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
  for (int k = 1; k < n; k++) { /* plain comparisons: fmin/fmax are library calls here */
    x0 = x[k] < x0 ? x[k] : x0;
    x1 = x[k] > x1 ? x[k] : x1;
    y0 = y[k] < y0 ? y[k] : y0;
    y1 = y[k] > y1 ? y[k] : y1;
  }
  if (epi_box_wraps_x(b) && x1 - x0 >= 0.5 * b->lx) return 0;
  if (epi_box_wraps_y(b) && y1 - y0 >= 0.5 * b->ly) return 0;
  return 1;
}

int epi_prop_eval_cell(const epi_mesh *m, const epi_params *p, const epi_pos_override *ov,
                       double rx, double ry, int32_t c, const epi_ring_slot *ring, int n,
                       epi_cell_eval *out, epi_angle_acc *acc)
{
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  if (n < 3) return EPI_EMESH;
  epi_ring_unwrap(m, ov, ring, n, rx, ry, x, y);
  if (m->box.kind != EPI_BOX_OPEN && !epi_ring_fits_box(&m->box, x, y, n)) return EPI_EMESH;
  const int has_basal = m->bx != NULL;
  if (!epi_cell_evaluate(x, y, ring, n, m->cell[c].J, m->cell[c].K, p, &m->box, has_basal,
                         has_basal ? m->bx[c] : 0.0, has_basal ? m->by[c] : 0.0, out))
    return EPI_EMESH; /* not convex */
  if (acc) {
    /* the slots of ov's vertices, as masks (a loop that branches on every slot's id
     * mispredicts at the matches), then their entries in ring order, each vertex's own */
    unsigned hit[2] = {0, 0};
    for (int k = 0; k < n; k++) {
      hit[0] |= (unsigned)(ring[k].v == ov->id[0]) << k;
      hit[1] |= (unsigned)(ring[k].v == ov->id[1] && ring[k].v != ov->id[0]) << k;
    }
    for (int t = 0; t < 2; t++)
      for (unsigned h = hit[t]; h && acc->n[t] < EPI_PROP_MAXC; h &= h - 1) {
        const int k = __builtin_ctz(h);
        const int kn = epi_ring_next(k, n), kp = epi_ring_prev(k, n);
        const int i = acc->n[t]++;
        acc->ax[t][i] = x[kn] - x[k];
        acc->ay[t][i] = y[kn] - y[k];
        acc->bx[t][i] = x[kp] - x[k];
        acc->by[t][i] = y[kp] - y[k];
      }
  }
  return EPI_OK;
}

/* The sum of the angles as the moves have always computed it (atan2 each, in order). */
static double angle_sum(const epi_angle_acc *acc, int t)
{
  double sum = 0.0;
  for (int i = 0; i < acc->n[t]; i++) {
    const double ax = acc->ax[t][i], ay = acc->ay[t][i], bx = acc->bx[t][i], by = acc->by[t][i];
    sum += atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return sum;
}

/* Around an interior vertex the sum is 2 pi W, W the number of times the fan of its edges
 * winds, up to the rounding of the atan2s (~1e-15): the verdict sum < 3 pi is W == 1.  W is
 * exact without atan2 when (1) the fan closes: every "previous" direction b of one cell is
 * the "next" direction a of another (the same doubles: every cell unwraps the shared vertex
 * from the same reference), so the angles telescope, and (2) every angle lies in (0, pi):
 * a x b > 0 beyond its rounding.  Then each cell's angle, a counter-clockwise turn of less
 * than pi from a to b, passes the +x direction at most once, exactly when a points below the
 * x axis and b does not, and W is the number of such cells.  Anything else (an outline
 * vertex, whose sum is not a multiple of 2 pi; an angle near 0 or pi; a fan that does not
 * close) takes the atan2 sum. */
int epi_angles_close(const epi_angle_acc *acc, int t, int on_outline)
{
  const int n = acc->n[t];
  if (on_outline || n < 2) return epi_angles_ok(angle_sum(acc, t), on_outline);
  int w = 0;
  for (int i = 0; i < n; i++) {
    const double ax = acc->ax[t][i], ay = acc->ay[t][i], bx = acc->bx[t][i], by = acc->by[t][i];
    const double p = ax * by, q = ay * bx;
    if (!(p - q > 1e-14 * (fabs(p) + fabs(q)))) return epi_angles_ok(angle_sum(acc, t), 0);
    int closes = 0;
    for (int j = 0; j < n && !closes; j++) closes = acc->ax[t][j] == bx && acc->ay[t][j] == by;
    if (!closes) return epi_angles_ok(angle_sum(acc, t), 0);
    w += (ay < 0.0 && by >= 0.0);
  }
  return w == 1;
}

#define NEAR_CAP 96

int epi_prop_outline_ok(const epi_mesh *m, const epi_pos_override *ov, const int32_t *cells,
                        int ncell, const uint8_t *n, epi_ring_slot (*ring)[EPI_MAX_SIDES],
                        double rx, double ry)
{
  /* Free edges that moved: those with an overridden endpoint. */
  double sx0[2 * EPI_PROP_MAXC], sy0[2 * EPI_PROP_MAXC], sx1[2 * EPI_PROP_MAXC], sy1[2 * EPI_PROP_MAXC];
  int nseg = 0;
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  for (int k = 0; k < ncell; k++) {
    int nk = n[k];
    int moved_free = 0;
    for (int s = 0; s < nk; s++) {
      int32_t a = ring[k][s].v, b = ring[k][(s + 1) % nk].v;
      int ova = (a == ov->id[0] || a == ov->id[1]), ovb = (b == ov->id[0] || b == ov->id[1]);
      if (ring[k][s].nbr == EPI_FREE && (ova || ovb)) moved_free = 1;
    }
    if (!moved_free) continue;
    epi_ring_unwrap(m, ov, ring[k], nk, rx, ry, x, y);
    for (int s = 0; s < nk && nseg < 2 * EPI_PROP_MAXC; s++) {
      int32_t a = ring[k][s].v, b = ring[k][(s + 1) % nk].v;
      int ova = (a == ov->id[0] || a == ov->id[1]), ovb = (b == ov->id[0] || b == ov->id[1]);
      if (ring[k][s].nbr != EPI_FREE || !(ova || ovb)) continue;
      int s1 = (s + 1) % nk;
      sx0[nseg] = x[s];
      sy0[nseg] = y[s];
      sx1[nseg] = x[s1];
      sy1[nseg] = y[s1];
      nseg++;
    }
  }
  /* Untouched cells sharing a vertex with a touched cell. */
  int32_t near[NEAR_CAP];
  int nnear = 0;
  for (int k = 0; k < ncell; k++)
    for (int s = 0; s < n[k]; s++) {
      int32_t u = ring[k][s].v;
      if ((size_t)u >= m->nv) continue; /* the vertex a split creates */
      for (int q = 0; q < m->vcells[u].n; q++) {
        int32_t c = m->vcells[u].cell[q];
        int skip = 0;
        for (int t = 0; t < ncell && !skip; t++) skip = cells[t] == c;
        for (int t = 0; t < nnear && !skip; t++) skip = near[t] == c;
        if (!skip && nnear < NEAR_CAP) near[nnear++] = c;
      }
    }
  const epi_pos_override none = {{-1, -1}, {0, 0}, {0, 0}};
  for (int q = 0; q < nnear; q++) {
    int32_t c = near[q];
    int nc = m->cell[c].n;
    epi_ring_unwrap(m, &none, epi_mesh_ring(m, (size_t)c), nc, rx, ry, x, y);
    for (int t = 0; t < 2; t++) {
      if (ov->id[t] < 0) continue;
      double dx = ov->x[t] - rx, dy = ov->y[t] - ry;
      epi_box_minimg(&m->box, &dx, &dy);
      if (epi_point_in_convex(x, y, nc, rx + dx, ry + dy)) return 0;
    }
    for (int e = 0; e < nseg; e++)
      for (int s = 0; s < nc; s++) {
        int s1 = (s + 1) % nc;
        if (epi_segments_cross(sx0[e], sy0[e], sx1[e], sy1[e], x[s], y[s], x[s1], y[s1])) return 0;
      }
  }
  return 1;
}
