/* test_substrate_relax.c - stage 1 of the substrate step: the protrusion integrators.
 *
 * - rho = 0, a lone contour from P = 0: exact follows A1 (1 - e^{-gamma t}) to round-off;
 *   euler follows its own closed form A1 (1 - (1 - gamma dt)^n), so its error against the
 *   continuous solution is exactly A1 |(1 - gamma dt)^n - e^{-gamma n dt}|, and the largest
 *   error over a fixed time window halves with dt (first order).
 * - with noise, the stationary variance: exact rho^2 / (2 gamma), euler the biased
 *   rho^2 / (gamma (2 - gamma dt)); tolerances from the sampling error of the variance.
 * - clamp: P never goes below 0.
 */
#include <float.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "params.h"
#include "substrate.h"
#include "testlib.h"

static epi_params base_params(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.gamma = 0.1;
  p.rho = 0;
  p.dt = 1;
  return p;
}

/* Largest |P - A1 (1 - e^{-gamma t})| over t in [0, T] for the given integrator and dt;
 * also checks every step against the integrator's own closed form. */
static double lone_cell_error(epi_integrator integ, double dt, double T, gsl_rng *rng)
{
  epi_params p = base_params();
  p.dt = dt;
  const int m = p.m;
  epi_substrate *s = epi_substrate_alloc(1, m);
  int n = (int)lround(T / dt);
  double worst = 0, worst_own = 0;
  double a = integ == EPI_INTEGRATOR_EXACT ? exp(-p.gamma * dt) : 1 - p.gamma * dt;
  for (int i = 1; i <= n; i++) {
    epi_substrate_relax(s, &p, integ, rng);
    const double *P = epi_substrate_rays(s);
    double cont = p.A1 * (1 - exp(-p.gamma * i * dt));
    double own = p.A1 * (1 - pow(a, i));
    for (int j = 0; j < m; j++) {
      double e = fabs(P[j] - cont);
      if (e > worst) worst = e;
      double eo = fabs(P[j] - own);
      if (eo > worst_own) worst_own = eo;
    }
    if (integ == EPI_INTEGRATOR_EULER) {
      /* error against the continuous solution is the predicted one (to round-off) */
      double pred = p.A1 * fabs(pow(a, i) - exp(-p.gamma * i * dt));
      CHECK_CLOSE(fabs(P[0] - cont), pred, 64 * i * DBL_EPSILON,
                  "euler dt=%g step %d: error %.3e, predicted %.3e", dt, i, fabs(P[0] - cont),
                  pred);
    }
  }
  CHECK(worst_own <= 16.0 * n * DBL_EPSILON, "%s dt=%g: deviation from own closed form %.3e",
        epi_integrator_name(integ), dt, worst_own);
  epi_substrate_free(s);
  return worst;
}

static void test_lone_cell(gsl_rng *rng)
{
  double T = 60;
  double e_exact = lone_cell_error(EPI_INTEGRATOR_EXACT, 1.0, T, rng);
  CHECK(e_exact <= 16.0 * T * DBL_EPSILON, "exact: |P - A1(1-e^{-gt})| = %.3e (round-off)",
        e_exact);
  double e1 = lone_cell_error(EPI_INTEGRATOR_EULER, 1.0, T, rng);
  double e2 = lone_cell_error(EPI_INTEGRATOR_EULER, 0.5, T, rng);
  double e4 = lone_cell_error(EPI_INTEGRATOR_EULER, 0.25, T, rng);
  testlib_note("euler max error over [0,%g]: dt=1 %.4e, dt=0.5 %.4e, dt=0.25 %.4e", T, e1, e2,
               e4);
  /* the error of a first-order scheme is of order A1 gamma^2 dt t e^{-gamma t} / 2: check
   * its size at dt = 1 (max over t of that at t = 1/gamma) and the halving */
  double lead = 0.8 * 0.1 * 0.1 * 1.0 * (1 / 0.1) * exp(-1.0) / 2;
  CHECK(e1 > 0.5 * lead && e1 < 1.5 * lead, "euler dt=1 error %.4e vs leading order %.4e", e1,
        lead);
  CHECK(e2 < e1 && e4 < e2, "euler error shrinks with dt");
  CHECK(e1 / e2 > 1.8 && e1 / e2 < 2.2, "first order: e(1)/e(0.5) = %.3f", e1 / e2);
  CHECK(e2 / e4 > 1.8 && e2 / e4 < 2.2, "first order: e(0.5)/e(0.25) = %.3f", e2 / e4);
}

/* Stationary variance of the rays: nc * m independent OU processes, sampled every `every`
 * steps after a burn-in. */
static void stationary(epi_integrator integ, double gamma, double rho, double dt,
                       double expect, double other, gsl_rng *rng)
{
  epi_params p = base_params();
  p.gamma = gamma;
  p.rho = rho;
  p.dt = dt;
  const size_t nc = 200;
  const int m = p.m, nsamp = 20, every = 12, burn = 60;
  epi_substrate *s = epi_substrate_alloc(nc, m);
  size_t nr = nc * (size_t)m, N = nr * (size_t)nsamp;
  double *x = malloc(N * sizeof *x);
  for (int i = 0; i < burn; i++) epi_substrate_relax(s, &p, integ, rng);
  double pmin = INFINITY;
  for (int k = 0; k < nsamp; k++) {
    for (int i = 0; i < every; i++) epi_substrate_relax(s, &p, integ, rng);
    const double *P = epi_substrate_rays(s);
    for (size_t i = 0; i < nr; i++) {
      x[k * nr + i] = P[i];
      if (P[i] < pmin) pmin = P[i];
    }
  }
  double mean = gsl_stats_mean(x, 1, N);
  double var = gsl_stats_variance_m(x, 1, N, mean);
  /* Gaussian samples: sd(sample variance) = var sqrt(2 / (N - 1)); samples `every` steps
   * apart are correlated by a^every (< 1e-2 here), negligible for the tolerance of 5 sd. */
  double sd_var = expect * sqrt(2.0 / (N - 1));
  double sd_mean = sqrt(expect / N);
  testlib_note("%s gamma=%g rho=%g dt=%g: mean %.5f var %.6f expected %.6f (sd %.1e)",
               epi_integrator_name(integ), gamma, rho, dt, mean, var, expect, sd_var);
  CHECK(pmin > 0, "no clamping expected here (min P %.3f)", pmin);
  CHECK_CLOSE(mean, p.A1, 5 * sd_mean, "%s stationary mean", epi_integrator_name(integ));
  CHECK_CLOSE(var, expect, 5 * sd_var, "%s stationary variance", epi_integrator_name(integ));
  CHECK(fabs(var - other) > 10 * sd_var, "%s variance %.6f distinguishable from %.6f",
        epi_integrator_name(integ), var, other);
  free(x);
  epi_substrate_free(s);
}

static void test_clamp(gsl_rng *rng)
{
  epi_params p = base_params();
  p.gamma = 0.5;
  p.rho = 0.5; /* sd 0.5 around A1 = 0.8: many draws below 0 */
  epi_substrate *s = epi_substrate_alloc(10, p.m);
  size_t zeros = 0, neg = 0;
  for (int i = 0; i < 50; i++) {
    epi_substrate_relax(s, &p, EPI_INTEGRATOR_EXACT, rng);
    const double *P = epi_substrate_rays(s);
    for (int j = 0; j < 10 * p.m; j++) {
      zeros += P[j] == 0;
      neg += P[j] < 0;
    }
  }
  CHECK_EQ_INT(neg, 0, "P >= 0 (clamp)");
  CHECK(zeros > 0, "the clamp was exercised (%zu zeros)", zeros);
  epi_substrate_free(s);
}

static void test_params(void)
{
  epi_params p = base_params();
  char msg[256];
  CHECK_EQ_INT(epi_substrate_check_params(&p, EPI_INTEGRATOR_EULER, msg, sizeof msg), 0,
               "defaults valid");
  p.gamma = 2.5;
  CHECK(epi_substrate_check_params(&p, EPI_INTEGRATOR_EULER, msg, sizeof msg) != 0,
        "euler with gamma dt >= 2 refused");
  CHECK_STR(msg, "params.gamma = 2.5", "message names the field and value");
  CHECK_EQ_INT(epi_substrate_check_params(&p, EPI_INTEGRATOR_EXACT, msg, sizeof msg), 0,
               "exact is stable for any gamma dt");
  p = base_params();
  p.rho = -1;
  CHECK(epi_substrate_check_params(&p, EPI_INTEGRATOR_EXACT, msg, sizeof msg) != 0,
        "negative rho refused");
  CHECK_STR(msg, "params.rho = -1", "message names rho");
  epi_integrator k;
  CHECK(epi_integrator_parse("exact", &k) == 0 && k == EPI_INTEGRATOR_EXACT, "parse exact");
  CHECK(epi_integrator_parse("euler", &k) == 0 && k == EPI_INTEGRATOR_EULER, "parse euler");
  CHECK(epi_integrator_parse("rk4", &k) != 0, "parse rejects rk4");
  CHECK(epi_substrate_alloc(4, 2) == NULL, "m < 3 refused");
}

int main(void)
{
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 12345);
  test_lone_cell(rng);
  double g = 0.5, rho = 0.1, dt = 1.0;
  double v_exact = rho * rho / (2 * g), v_euler = rho * rho / (g * (2 - g * dt));
  stationary(EPI_INTEGRATOR_EXACT, g, rho, dt, v_exact, v_euler, rng);
  stationary(EPI_INTEGRATOR_EULER, g, rho, dt, v_euler, v_exact, rng);
  test_clamp(rng);
  test_params();
  gsl_rng_free(rng);
  return testlib_summary();
}
