/* test_substrate_cil.c - stage 2 (contact inhibition) and stage 3 (traction) on given
 * centres, against brute force:
 * - the O(1) sector / inside test against a crossing-number point-in-polygon test;
 * - the sector walk of the retraction against intersecting the ray with every edge;
 * - the whole epi_cil_apply (grid + filters) against an O(N^2 m^2) reference, in open,
 *   stripe and periodic boxes, including boxes only a few bins wide;
 * - the uniform grid's 3x3 blocks against all pairs within reach;
 * - order independence: permuting the cells permutes the result, bit for bit;
 * - two overlapping cells: retracted tips lie on the other contour, tractions point away
 *   from each other; symmetric contours have zero traction, a cos(phi) mode the exact one.
 */
#include <float.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell_grid.h"
#include "cil.h"
#include "params.h"
#include "substrate.h"
#include "testlib.h"

/* ---- brute-force references ---------------------------------------------------------- */

static void tips(const epi_cil *w, const double *P, double cx, double cy, double *x, double *y)
{
  for (int k = 0; k < w->m; k++) {
    x[k] = cx + P[k] * cos(2 * M_PI * k / w->m);
    y[k] = cy + P[k] * sin(2 * M_PI * k / w->m);
  }
}

static int pip(const double *x, const double *y, int n, double px, double py)
{
  int in = 0;
  for (int i = 0, j = n - 1; i < n; j = i++)
    if (((y[i] > py) != (y[j] > py)) &&
        (px < (x[j] - x[i]) * (py - y[i]) / (y[j] - y[i]) + x[i]))
      in = !in;
  return in;
}

static double seg_dist(double px, double py, double ax, double ay, double bx, double by)
{
  double ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey;
  double t = l2 > 0 ? ((px - ax) * ex + (py - ay) * ey) / l2 : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  double dx = ax + t * ex - px, dy = ay + t * ey - py;
  return sqrt(dx * dx + dy * dy);
}

static double poly_dist(const double *x, const double *y, int n, double px, double py)
{
  double d = INFINITY;
  for (int i = 0; i < n; i++) {
    int j = (i + 1) % n;
    double e = seg_dist(px, py, x[i], y[i], x[j], y[j]);
    if (e < d) d = e;
  }
  return d;
}

/* Largest t in [0, L) where a + t u meets the polygon (walking back from the tip); 0 if none. */
static double brute_retract(const double *x, const double *y, int n, double ax, double ay,
                            double ux, double uy, double L)
{
  double best = 0;
  for (int i = 0; i < n; i++) {
    int j = (i + 1) % n;
    double ex = x[j] - x[i], ey = y[j] - y[i];
    double den = ux * ey - uy * ex;
    if (fabs(den) < 1e-300) continue;
    double wx = x[i] - ax, wy = y[i] - ay;
    double t = (wx * ey - wy * ex) / den;  /* along the ray */
    double s = (wx * uy - wy * ux) / den;  /* along the edge */
    if (s >= 0 && s <= 1 && t >= 0 && t < L && t > best) best = t;
  }
  return best;
}

static void random_contour(gsl_rng *r, int m, double *P)
{
  for (int k = 0; k < m; k++) {
    double u = gsl_rng_uniform(r);
    P[k] = u < 0.1 ? 0 : 0.3 + 0.7 * gsl_rng_uniform(r);
  }
}

/* ---- tests ---------------------------------------------------------------------------- */

static void test_sector_contains(gsl_rng *r)
{
  const int m = 50;
  epi_cil *w = epi_cil_alloc(10, m);
  int bad_sector = 0, bad_in = 0, n_in = 0, tested = 0;
  for (int it = 0; it < 200000; it++) {
    double a = 2 * M_PI * gsl_rng_uniform(r), rr = 1.2 * gsl_rng_uniform(r);
    double dx = rr * cos(a), dy = rr * sin(a);
    int k = epi_cil_sector(w, dx, dy);
    double ang = atan2(dy, dx);
    if (ang < 0) ang += 2 * M_PI;
    double f = ang / w->dphi;
    if (fabs(f - nearbyint(f)) > 1e-9 && k != (int)floor(f) % m) bad_sector++;
  }
  CHECK_EQ_INT(bad_sector, 0, "sector of a direction agrees with atan2");
  double P[50], x[50], y[50];
  for (int it = 0; it < 2000; it++) {
    random_contour(r, m, P);
    tips(w, P, 0, 0, x, y);
    for (int q = 0; q < 100; q++) {
      double px = 2.2 * gsl_rng_uniform(r) - 1.1, py = 2.2 * gsl_rng_uniform(r) - 1.1;
      if (poly_dist(x, y, m, px, py) < 1e-9) continue;
      tested++;
      int want = pip(x, y, m, px, py), got = epi_cil_contains(w, P, px, py);
      n_in += want;
      bad_in += want != got;
    }
  }
  CHECK_EQ_INT(bad_in, 0, "O(1) inside test agrees with crossing number (%d points, %d in)",
               tested, n_in);
  CHECK(n_in > tested / 10, "a fair share of points inside (%d)", n_in);
  epi_cil_free(w);
}

static void test_retract(gsl_rng *r)
{
  const int m = 50;
  epi_cil *w = epi_cil_alloc(10, m);
  double PB[50], x[50], y[50];
  int n = 0, bad = 0, zeros = 0;
  double worst = 0;
  for (int it = 0; it < 200000 && n < 50000; it++) {
    random_contour(r, m, PB);
    tips(w, PB, 0, 0, x, y);
    double Dx = 2.4 * gsl_rng_uniform(r) - 1.2, Dy = 2.4 * gsl_rng_uniform(r) - 1.2;
    int j = (int)gsl_rng_uniform_int(r, m);
    double L = 1.5 * gsl_rng_uniform(r);
    double ux = cos(2 * M_PI * j / m), uy = sin(2 * M_PI * j / m);
    double tx = Dx + L * ux, ty = Dy + L * uy;
    if (poly_dist(x, y, m, tx, ty) < 1e-9 || !pip(x, y, m, tx, ty)) continue;
    n++;
    double want = brute_retract(x, y, m, Dx, Dy, ux, uy, L);
    double got = epi_cil_retract(w, PB, Dx, Dy, j, L);
    zeros += want == 0;
    double e = fabs(want - got);
    if (e > worst) worst = e;
    if (e > 1e-9) bad++;
  }
  CHECK_EQ_INT(bad, 0, "sector walk = brute-force ray/contour intersection (%d rays, %d to 0, "
               "worst %.2e)", n, zeros, worst);
  CHECK(n > 10000, "enough tips inside (%d)", n);
  /* a ray through B's centre */
  for (int k = 0; k < m; k++) PB[k] = 0.8;
  tips(w, PB, 0, 0, x, y);
  double got = epi_cil_retract(w, PB, -1.0, 0.0, 0, 1.5); /* A at (-1,0), ray +x to (0.5,0) */
  double want = brute_retract(x, y, m, -1.0, 0.0, 1, 0, 1.5);
  CHECK_CLOSE(got, want, 1e-12, "ray through B's centre retracted to B's near side (%.6f)",
              got);
  CHECK_CLOSE(got, 0.2, 1e-12, "... at distance 1 - 0.8");
  epi_cil_free(w);
}

/* Reference CIL: every ray of every cell against every other cell's polygon. */
static void brute_cil(const epi_box *box, int m, size_t nc, const double *cx, const double *cy,
                      const double *Pin, double *Pout)
{
  double *x = malloc(m * sizeof *x), *y = malloc(m * sizeof *y);
  memcpy(Pout, Pin, nc * m * sizeof *Pout);
  for (size_t b = 0; b < nc; b++) {
    for (size_t a = 0; a < nc; a++) {
      if (a == b) continue;
      double Dx = cx[a] - cx[b], Dy = cy[a] - cy[b];
      epi_box_minimg(box, &Dx, &Dy);
      for (int k = 0; k < m; k++) {
        x[k] = Pin[b * m + k] * cos(2 * M_PI * k / m);
        y[k] = Pin[b * m + k] * sin(2 * M_PI * k / m);
      }
      for (int j = 0; j < m; j++) {
        double L = Pin[a * m + j], ux = cos(2 * M_PI * j / m), uy = sin(2 * M_PI * j / m);
        if (L == 0 || !pip(x, y, m, Dx + L * ux, Dy + L * uy)) continue;
        double t = brute_retract(x, y, m, Dx, Dy, ux, uy, L);
        if (t < Pout[a * m + j]) Pout[a * m + j] = t;
      }
    }
  }
  free(x);
  free(y);
}

static void random_tissue(gsl_rng *r, const epi_box *box, int nside, int m, double *cx,
                          double *cy, double *P)
{
  size_t nc = (size_t)nside * nside;
  for (size_t c = 0; c < nc; c++) {
    double x = (c % nside) + 0.5 + 0.3 * (gsl_rng_uniform(r) - 0.5);
    double y = (c / nside) + 0.5 + 0.3 * (gsl_rng_uniform(r) - 0.5);
    epi_box_wrap(box, &x, &y);
    cx[c] = x;
    cy[c] = y;
    for (int j = 0; j < m; j++) {
      double v = 0.8 + gsl_ran_gaussian(r, 0.15);
      P[c * m + j] = v > 0 ? v : 0;
    }
  }
}

static void test_apply_vs_brute(gsl_rng *r)
{
  const int m = 50;
  const struct { epi_box_kind kind; int nside; } cases[] = {
    {EPI_BOX_OPEN, 8}, {EPI_BOX_STRIPE, 8}, {EPI_BOX_PERIODIC, 8}, {EPI_BOX_PERIODIC, 4},
    {EPI_BOX_STRIPE, 5}};
  for (size_t ci = 0; ci < sizeof cases / sizeof cases[0]; ci++) {
    int ns = cases[ci].nside;
    size_t nc = (size_t)ns * ns;
    epi_box box = {cases[ci].kind, ns, ns};
    double *cx = malloc(nc * sizeof *cx), *cy = malloc(nc * sizeof *cy);
    double *P = malloc(nc * m * sizeof *P), *Q = malloc(nc * m * sizeof *Q);
    double *R = malloc(nc * m * sizeof *R);
    random_tissue(r, &box, ns, m, cx, cy, P);
    epi_cil *w = epi_cil_alloc(4, m); /* grows on demand */
    int rc = epi_cil_apply(w, &box, nc, cx, cy, P, Q);
    CHECK_EQ_INT(rc, 0, "apply ok");
    brute_cil(&box, m, nc, cx, cy, P, R);
    double worst = 0;
    size_t changed = 0;
    for (size_t i = 0; i < nc * m; i++) {
      double e = fabs(Q[i] - R[i]);
      if (e > worst) worst = e;
      changed += R[i] < P[i];
    }
    CHECK(worst < 1e-9, "%s %dx%d: grid CIL = brute force (worst %.2e, %zu of %zu rays "
          "retracted, grid %dx%d)", epi_box_kind_name(box.kind), ns, ns, worst, changed,
          nc * m, w->grid->nx, w->grid->ny);
    CHECK(changed > nc * m / 10, "a good share of rays retracted (%zu)", changed);
    CHECK_EQ_INT(w->n_retracted, changed, "retraction count");
    CHECK(epi_cil_apply(w, &box, nc, cx, cy, P, P) == EPI_EINVAL, "in-place refused");
    epi_cil_free(w);
    free(cx); free(cy); free(P); free(Q); free(R);
  }
}

static void test_permutation(gsl_rng *r)
{
  const int m = 50, ns = 12;
  const size_t nc = ns * ns;
  const epi_box_kind kinds[] = {EPI_BOX_OPEN, EPI_BOX_STRIPE, EPI_BOX_PERIODIC};
  for (int kk = 0; kk < 3; kk++) {
    epi_box box = {kinds[kk], ns, ns};
    double *cx = malloc(nc * sizeof *cx), *cy = malloc(nc * sizeof *cy);
    double *px = malloc(nc * sizeof *px), *py = malloc(nc * sizeof *py);
    double *P = malloc(nc * m * sizeof *P), *Q = malloc(nc * m * sizeof *Q);
    double *PP = malloc(nc * m * sizeof *PP), *QP = malloc(nc * m * sizeof *QP);
    random_tissue(r, &box, ns, m, cx, cy, P);
    gsl_permutation *perm = gsl_permutation_alloc(nc);
    gsl_permutation_init(perm);
    gsl_ran_shuffle(r, perm->data, nc, sizeof(size_t));
    for (size_t i = 0; i < nc; i++) { /* new cell i is old cell perm[i] */
      size_t o = gsl_permutation_get(perm, i);
      px[i] = cx[o];
      py[i] = cy[o];
      memcpy(PP + i * m, P + o * m, m * sizeof *P);
    }
    epi_cil *w = epi_cil_alloc(nc, m);
    epi_cil_apply(w, &box, nc, cx, cy, P, Q);
    size_t nret = w->n_retracted;
    epi_cil_apply(w, &box, nc, px, py, PP, QP);
    size_t differ = 0;
    for (size_t i = 0; i < nc; i++)
      for (int j = 0; j < m; j++)
        differ += QP[i * m + j] != Q[gsl_permutation_get(perm, i) * m + j];
    CHECK_EQ_INT(differ, 0, "%s: permuted cells give the permuted result bit for bit "
                 "(%zu rays retracted)", epi_box_kind_name(box.kind), nret);
    CHECK(nret > 0, "something was retracted");
    gsl_permutation_free(perm);
    epi_cil_free(w);
    free(cx); free(cy); free(px); free(py); free(P); free(Q); free(PP); free(QP);
  }
}

static void test_grid(gsl_rng *r)
{
  const struct { epi_box_kind kind; double lx, ly; size_t n; double reach; } cases[] = {
    {EPI_BOX_OPEN, 10, 10, 300, 1.0},    {EPI_BOX_PERIODIC, 10, 7, 300, 1.0},
    {EPI_BOX_PERIODIC, 2.5, 2.2, 40, 1.0}, {EPI_BOX_STRIPE, 1.5, 9, 60, 0.7},
    {EPI_BOX_OPEN, 1000, 1000, 50, 0.5}};
  for (size_t ci = 0; ci < sizeof cases / sizeof cases[0]; ci++) {
    epi_box box = {cases[ci].kind, cases[ci].lx, cases[ci].ly};
    size_t n = cases[ci].n;
    double reach = cases[ci].reach;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    for (size_t i = 0; i < n; i++) {
      x[i] = box.lx * gsl_rng_uniform(r) * (box.kind == EPI_BOX_OPEN ? 1.0 : 1.0);
      y[i] = box.ly * gsl_rng_uniform(r);
      if (i % 7 == 0 && i > 0) { /* clusters, so pairs exist even in sparse boxes */
        x[i] = x[i - 1] + 0.3 * reach;
        y[i] = y[i - 1];
        epi_box_wrap(&box, &x[i], &y[i]);
      }
    }
    epi_cell_grid *g = epi_cell_grid_alloc(1);
    CHECK_EQ_INT(epi_cell_grid_build(g, &box, n, x, y, reach), 0, "build");
    int *seen = calloc(n, sizeof *seen);
    size_t missing = 0, dup = 0, pairs = 0;
    for (size_t i = 0; i < n; i++) {
      memset(seen, 0, n * sizeof *seen);
      int32_t bins[9];
      int nb = epi_cell_grid_block(g, i, bins);
      for (int q = 0; q < nb; q++)
        for (int32_t t = g->start[bins[q]]; t < g->start[bins[q] + 1]; t++) seen[g->item[t]]++;
      for (size_t j = 0; j < n; j++) {
        double dx = x[j] - x[i], dy = y[j] - y[i];
        epi_box_minimg(&box, &dx, &dy);
        dup += seen[j] > 1;
        if (j != i && dx * dx + dy * dy < reach * reach) {
          pairs++;
          missing += !seen[j];
        }
      }
    }
    CHECK(missing == 0 && dup == 0, "%s %gx%g: 3x3 blocks hold every pair within reach "
          "(%zu pairs, %zu missing, %zu duplicates, grid %dx%d, bins %.3gx%.3g)",
          epi_box_kind_name(box.kind), box.lx, box.ly, pairs, missing, dup, g->nx, g->ny,
          g->hx, g->hy);
    CHECK(g->hx >= reach && g->hy >= reach, "bins at least reach wide");
    CHECK((double)g->nx * g->ny <= 2.0 * n + 9, "bin count O(N)");
    free(seen);
    free(x);
    free(y);
    epi_cell_grid_free(g);
  }
}

static void test_two_cells(void)
{
  const int m = 50;
  epi_params p;
  epi_params_set_defaults(&p);
  epi_substrate *s = epi_substrate_alloc(2, m);
  double *P = epi_substrate_rays_mut(s);
  for (int j = 0; j < 2 * m; j++) P[j] = p.A1;
  epi_substrate_traction(s, p.h0);
  for (int c = 0; c < 2; c++)
    CHECK(hypot(epi_substrate_traction_x(s)[c], epi_substrate_traction_y(s)[c]) <
              1e-15 * p.A1 * m,
          "uniform contour: zero traction (%.2e)",
          hypot(epi_substrate_traction_x(s)[c], epi_substrate_traction_y(s)[c]));
  /* overlapping at distance 1, along a direction off the ray grid */
  const double th = 0.3;
  double cx[2] = {0.2, 0.2 + cos(th)}, cy[2] = {0.1, 0.1 + sin(th)};
  epi_box box = {EPI_BOX_OPEN, 0, 0};
  CHECK_EQ_INT(epi_substrate_contact(s, &box, cx, cy), 0, "contact");
  CHECK(epi_substrate_retracted(s) > 0, "rays retracted (%zu)", epi_substrate_retracted(s));
  const double *Q = epi_substrate_rays(s);
  epi_cil *w = epi_cil_alloc(2, m);
  double Pun[50];
  for (int k = 0; k < m; k++) Pun[k] = p.A1;
  double x[50], y[50];
  double worst = 0;
  int nret = 0;
  for (int c = 0; c < 2; c++) {
    int o = 1 - c;
    tips(w, Pun, cx[o], cy[o], x, y);
    for (int j = 0; j < m; j++) {
      double tx = cx[c] + Q[c * m + j] * cos(2 * M_PI * j / m);
      double ty = cy[c] + Q[c * m + j] * sin(2 * M_PI * j / m);
      if (Q[c * m + j] < p.A1) {
        nret++;
        double d = poly_dist(x, y, m, tx, ty);
        if (d > worst) worst = d;
      } else {
        CHECK(!pip(x, y, m, cx[c] + p.A1 * cos(2 * M_PI * j / m),
                   cy[c] + p.A1 * sin(2 * M_PI * j / m)) ||
                  poly_dist(x, y, m, tx, ty) < 1e-12,
              "cell %d ray %d kept although its tip was inside", c, j);
      }
    }
  }
  CHECK(worst < 1e-12, "retracted tips lie on the other contour (%d rays, worst %.2e)", nret,
        worst);
  epi_substrate_traction(s, p.h0);
  const double *fx = epi_substrate_traction_x(s), *fy = epi_substrate_traction_y(s);
  double ex = cos(th), ey = sin(th); /* from cell 0 to cell 1 */
  double f0 = fx[0] * ex + fy[0] * ey, f1 = fx[1] * ex + fy[1] * ey;
  testlib_note("two cells: F0 = (%.4e, %.4e), F1 = (%.4e, %.4e)", fx[0], fy[0], fx[1], fy[1]);
  CHECK(f0 < 0 && f1 > 0, "tractions point away from each other (%.3e, %.3e)", f0, f1);
  double perp0 = -fx[0] * ey + fy[0] * ex;
  CHECK(fabs(perp0) < 0.2 * fabs(f0), "mostly along the line of centres (perp %.2e)", perp0);
  epi_cil_free(w);

  /* point-symmetric contour: zero traction; a cos(phi) mode: F = h0 eps pi exactly */
  double *R = epi_substrate_rays_mut(s);
  for (int j = 0; j < m / 2; j++) R[j] = R[j + m / 2] = 0.3 + 0.01 * j;
  double eps = 0.05;
  for (int j = 0; j < m; j++) R[m + j] = p.A1 + eps * cos(2 * M_PI * j / m);
  epi_substrate_traction(s, p.h0);
  CHECK(hypot(fx[0], fy[0]) < 1e-16 * m, "point-symmetric contour: zero traction (%.2e)",
        hypot(fx[0], fy[0]));
  CHECK_REL(fx[1], p.h0 * eps * M_PI, 1e-12, "cos mode: F_x = h0 eps pi");
  CHECK_CLOSE(fy[1], 0, 1e-16 * m, "cos mode: F_y = 0");
  epi_substrate_free(s);
}

/* The same pair across the periodic seam and unwrapped in an open box. */
static void test_wrap(void)
{
  const int m = 50;
  epi_cil *w = epi_cil_alloc(2, m);
  double P[100], Qa[100], Qb[100];
  for (int j = 0; j < 2 * m; j++) P[j] = 0.8 + 0.1 * sin(0.7 * j);
  epi_box per = {EPI_BOX_PERIODIC, 10, 10}, open = {EPI_BOX_OPEN, 0, 0};
  double cxa[2] = {0.2, 9.4}, cya[2] = {9.9, 0.3};
  double cxb[2] = {0.2, -0.6}, cyb[2] = {9.9, 10.3};
  epi_cil_apply(w, &per, 2, cxa, cya, P, Qa);
  size_t na = w->n_retracted;
  epi_cil_apply(w, &open, 2, cxb, cyb, P, Qb);
  int differ = 0;
  for (int j = 0; j < 2 * m; j++) differ += fabs(Qa[j] - Qb[j]) > 1e-12;
  CHECK(na > 0 && differ == 0, "periodic seam = unwrapped pair (%zu retracted, %d differ)",
        na, differ);
  epi_cil_free(w);
}

int main(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 2016);
  test_sector_contains(r);
  test_retract(r);
  test_grid(r);
  test_apply_vs_brute(r);
  test_permutation(r);
  test_two_cells();
  test_wrap();
  gsl_rng_free(r);
  return testlib_summary();
}
