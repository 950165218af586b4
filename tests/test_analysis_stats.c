/* test_analysis_stats.c - blocking analysis, autocorrelation time and polygon statistics
 * (classes, area ratios, Lewis fit, shape index).
 *
 * Known answers:
 *  - AR(1) x_t = phi x_{t-1} + e_t (unit normal e): var x = 1/(1-phi^2), integrated
 *    autocorrelation time tau = (1+phi) / (2 (1-phi)), and the true standard error of the
 *    mean sqrt(2 tau var / n).  Blocking and tau_int must find them; the naive error must
 *    be too small by sqrt(2 tau), which is what makes blocking necessary.
 *  - i.i.d. data: tau = 1/2, sem = naive.
 *  - polygon statistics of a hand-made population with <a_n>/<a> exactly linear in n.
 */
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

#include "blocking.h"
#include "polygon_stats.h"
#include "testlib.h"
#include "tissue.h"

static void ar1(gsl_rng *rng, double phi, double *x, size_t n)
{
  double v = gsl_ran_gaussian(rng, 1.0) / sqrt(1.0 - phi * phi); /* start stationary */
  for (size_t i = 0; i < n; i++) {
    v = phi * v + gsl_ran_gaussian(rng, 1.0);
    x[i] = v;
  }
}

static void test_ar1(void)
{
  const size_t n = 1u << 17;
  double *x = malloc(n * sizeof *x);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 12345);
  const double phis[] = {0.0, 0.5, 0.9};
  for (size_t k = 0; k < 3; k++) {
    double phi = phis[k];
    ar1(rng, phi, x, n);
    double var = 1.0 / (1.0 - phi * phi), tau = (1.0 + phi) / (2.0 * (1.0 - phi));
    double sem_true = sqrt(2.0 * tau * var / (double)n);
    epi_blocking_result r;
    CHECK(epi_blocking_analyse(x, n, &r) == 0, "blocking runs");
    testlib_note("phi %.1f: sem %.4g (true %.4g, naive %.4g) level %d/%d tau %.3f (true %.3f) W %d",
                 phi, r.sem, sem_true, r.sem_naive, r.level, r.levels, r.tau_int, tau, r.window);
    CHECK(r.converged, "phi %.1f: blocking found a plateau", phi);
    CHECK_REL(r.sem, sem_true, 0.15, "phi %.1f: blocked sem %.4g vs true %.4g", phi, r.sem, sem_true);
    CHECK_REL(r.tau_int, tau, 0.10, "phi %.1f: tau_int %.3f vs %.3f", phi, r.tau_int, tau);
    CHECK(fabs(r.mean) < 5.0 * sem_true, "phi %.1f: mean %.3g within 5 sem of 0", phi, r.mean);
    if (phi >= 0.9)
      CHECK(r.sem > 3.0 * r.sem_naive, "phi %.1f: naive error is far too small (%.3g vs %.3g)",
            phi, r.sem_naive, r.sem);
    if (phi == 0.0) CHECK_EQ_INT(r.level, 0, "uncorrelated data need no blocking");
  }
  /* the level table: sem grows with the level for correlated data until it levels off */
  double sem[32], err[32];
  size_t nb[32];
  ar1(rng, 0.9, x, n);
  int L = epi_blocking_levels(x, n, sem, err, nb, 32);
  CHECK_EQ_INT(L, 17, "2^17 points: 17 levels (2 blocks at the last)");
  CHECK(nb[0] == n && nb[1] == n / 2 && nb[16] == 2, "blocks per level halve");
  CHECK(sem[6] > 3.0 * sem[0], "blocked sem at level 6 >> unblocked");
  /* odd lengths: the oldest block is dropped, the rest still works */
  epi_blocking_result r;
  epi_blocking_analyse(x, 1001, &r);
  CHECK(r.n == 1001 && isfinite(r.sem) && r.sem > 0, "odd length 1001 handled (sem %.3g)", r.sem);

  /* degenerate inputs */
  epi_blocking_analyse(x, 0, &r);
  CHECK(isnan(r.mean) && isnan(r.sem), "n = 0: NaN");
  epi_blocking_analyse(x, 1, &r);
  CHECK(r.mean == x[0] && isnan(r.sem), "n = 1: mean, no error");
  for (size_t i = 0; i < 100; i++) x[i] = 2.5;
  epi_blocking_analyse(x, 100, &r);
  CHECK(r.mean == 2.5 && r.sem == 0.0 && r.tau_int == 0.5, "constant series: sem 0, tau 1/2");
  gsl_rng_free(rng);
  free(x);
}

static void test_polygons(void)
{
  epi_polygon_stats s;
  epi_polygon_stats_init(&s);
  /* 10 squares, 30 pentagons, 40 hexagons, 20 heptagons, 1 octagon; area 0.25 n - 0.5 */
  const int cnt[] = {0, 0, 0, 0, 10, 30, 40, 20, 1};
  for (int n = 4; n <= 8; n++)
    for (int i = 0; i < cnt[n]; i++) epi_polygon_stats_add(&s, n, 0.25 * n - 0.5);
  CHECK(epi_polygon_stats_add(&s, EPI_MAX_SIDES + 1, 1.0) != 0, "too many sides refused");
  CHECK_EQ_INT(s.total, 101, "cells counted");
  CHECK_CLOSE(epi_polygon_stats_fraction(&s, 6), 40.0 / 101, 1e-15, "hexagon fraction");
  double mean_a = 0.0;
  for (int n = 4; n <= 8; n++) mean_a += cnt[n] * (0.25 * n - 0.5);
  mean_a /= 101;
  CHECK_CLOSE(epi_polygon_stats_area_ratio(&s, 5), 0.75 / mean_a, 1e-12, "<a_5>/<a>");
  CHECK(isnan(epi_polygon_stats_area_ratio(&s, 3)), "no triangles: NaN");
  epi_lewis_fit f;
  CHECK(epi_polygon_stats_lewis(&s, 10, &f) == 0, "Lewis fit");
  CHECK_EQ_INT(f.npoints, 4, "the single octagon is below min_count");
  CHECK_CLOSE(f.slope, 0.25 / mean_a, 1e-12, "slope = 0.25 / <a>");
  CHECK_CLOSE(f.intercept, -0.5 / mean_a, 1e-12, "intercept");
  CHECK(f.slope_err < 1e-12, "exact line: no slope error (%.3g)", f.slope_err);
  epi_polygon_stats_init(&s);
  epi_polygon_stats_add(&s, 6, 1.0);
  CHECK(epi_polygon_stats_lewis(&s, 1, &f) != 0 && isnan(f.slope), "one class: no fit");

  /* shape index P / sqrt(A) of the regular mesh a scene's square lattice is, then of
   * regular hexagons and squares of any size, mixed */
  double mu, sd;
  epi_polygon_stats_init(&s);
  epi_polygon_stats_shape(&s, &mu, &sd);
  CHECK(isnan(mu) && isnan(sd), "no cells: NaN shape index");
  const double hex = 2.0 * sqrt(2.0 * sqrt(3.0)); /* 6 l / sqrt(3 sqrt(3) l^2 / 2) = 3.722 */
  for (int i = 0; i < 30; i++) {
    double a = 0.5 + 0.1 * i; /* the index does not depend on the size */
    epi_polygon_stats_add_shape(&s, a, hex * sqrt(a));
    epi_polygon_stats_add_shape(&s, a, 4.0 * sqrt(a));
  }
  CHECK(epi_polygon_stats_add_shape(&s, 0.0, 1.0) != 0, "zero area refused");
  epi_polygon_stats_shape(&s, &mu, &sd);
  CHECK_CLOSE(mu, 0.5 * (hex + 4.0), 1e-12, "mean of hexagons (%.4f) and squares: %.6f", hex, mu);
  CHECK_CLOSE(sd, 0.5 * (4.0 - hex), 1e-9, "spread of the two values: %.6f", sd);
  epi_params p;
  epi_params_set_defaults(&p);
  epi_mesh *m = test_tissue(EPI_SCENE_CONFLUENT, 4, &p);
  epi_polygon_stats_init(&s);
  epi_polygon_stats_add_mesh(&s, m);
  epi_polygon_stats_shape(&s, &mu, &sd);
  CHECK_CLOSE(mu, 4.0, 1e-12, "the square lattice: index 4 (%.12f)", mu);
  CHECK(sd < 1e-6, "and no spread (%.3g)", sd);
  epi_mesh_free(m);
}

int main(void)
{
  test_ar1();
  test_polygons();
  return testlib_summary();
}
