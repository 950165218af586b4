/* test_equilibration.c - burn-in detection (model/equilibration.h) on series with known
 * answers:
 *  - a step: the first 1000 of 20000 points of an AR(1) series (phi = 0.9, tau_int = 9.5)
 *    shifted by 5 standard deviations.  MSER-5 must drop 1000 points to within 2 tau and
 *    call the dropped head significant (|z| > 10).
 *  - an exponential transient 10 e^{-t/500} on the same series (4.4 standard deviations at
 *    t = 0): the cut lies where the transient has fallen to the noise of the rest, between
 *    1 and 5 decay times, and is significant.
 *  - stationary AR(1) at 20 seeds: the cut is short (< 5% of the series) and never
 *    significant (|z| < 4); the stationarity check stays below 4 too.
 *  - a linear drift over the whole series: the stationarity check sees it (|z| > 10).
 *  - bad input.
 */
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

#include "equilibration.h"
#include "testlib.h"

static void ar1(gsl_rng *rng, double phi, double *x, size_t n)
{
  double v = gsl_ran_gaussian(rng, 1.0) / sqrt(1.0 - phi * phi); /* start stationary */
  for (size_t i = 0; i < n; i++) {
    v = phi * v + gsl_ran_gaussian(rng, 1.0);
    x[i] = v;
  }
}

int main(void)
{
  const size_t n = 20000;
  const double phi = 0.9, sd = 1.0 / sqrt(1.0 - phi * phi), tau = (1 + phi) / (2 * (1 - phi));
  double *x = malloc(n * sizeof *x);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 2024);
  epi_mser_result r;

  ar1(rng, phi, x, n);
  for (size_t i = 0; i < 1000; i++) x[i] += 5.0 * sd;
  CHECK(epi_mser(x, n, 5, &r) == 0, "MSER-5 runs");
  testlib_note("step at 1000: cut %zu, z %.1f", r.truncate, r.z);
  CHECK(fabs((double)r.truncate - 1000.0) <= 2.0 * tau, "step: cut %zu, expected 1000 +- %.0f",
        r.truncate, 2 * tau);
  CHECK(r.z > 10.0 && !r.at_limit, "step: the head is significant (z %.1f)", r.z);
  CHECK(fabs(r.mean_head - 5.0 * sd) < 0.5 * sd && fabs(r.mean_tail) < 0.2 * sd,
        "step: head mean %.2f (5 sd = %.2f), tail mean %.3f", r.mean_head, 5 * sd, r.mean_tail);

  ar1(rng, phi, x, n);
  for (size_t i = 0; i < n; i++) x[i] += 10.0 * exp(-(double)i / 500.0);
  epi_mser(x, n, 5, &r);
  testlib_note("exponential transient (T = 500): cut %zu, z %.1f", r.truncate, r.z);
  CHECK(r.truncate >= 500 && r.truncate <= 2500, "transient: cut %zu within 1..5 decay times",
        r.truncate);
  CHECK(r.z > 4.0, "transient: significant (z %.1f)", r.z);

  double worst_frac = 0.0, worst_z = 0.0, worst_g = 0.0;
  for (int s = 0; s < 20; s++) {
    gsl_rng_set(rng, 100 + s);
    ar1(rng, phi, x, n);
    epi_mser(x, n, 5, &r);
    double g = epi_stationarity_z(x, n, 0.1, 0.5);
    if ((double)r.truncate / n > worst_frac) worst_frac = (double)r.truncate / n;
    if (fabs(r.z) > worst_z) worst_z = fabs(r.z);
    if (fabs(g) > worst_g) worst_g = fabs(g);
  }
  testlib_note("stationary, 20 seeds: largest cut %.3f of the series, largest |z| %.2f, "
               "largest |stationarity z| %.2f", worst_frac, worst_z, worst_g);
  CHECK(worst_frac < 0.05, "stationary: cuts stay short (largest %.3f)", worst_frac);
  CHECK(worst_z < 4.0, "stationary: no cut is significant (largest |z| %.2f)", worst_z);
  CHECK(worst_g < 4.0, "stationary: the first-vs-last check passes (largest |z| %.2f)", worst_g);

  gsl_rng_set(rng, 7);
  ar1(rng, phi, x, n);
  for (size_t i = 0; i < n; i++) x[i] += 3.0 * sd * (1.0 - (double)i / n);
  double g = epi_stationarity_z(x, n, 0.1, 0.5);
  testlib_note("linear drift of 3 sd: stationarity z %.1f", g);
  CHECK(g > 10.0, "drift: first part differs from the last (z %.1f)", g);

  for (size_t i = 0; i < 100; i++) x[i] = 1.5;
  CHECK(epi_mser(x, 100, 5, &r) == 0 && r.truncate == 0 && r.z == 0.0 && r.mean_tail == 1.5,
        "constant: nothing dropped");
  CHECK(epi_stationarity_z(x, 100, 0.1, 0.5) == 0.0, "constant: stationary");
  CHECK(epi_mser(x, 19, 5, &r) != 0 && r.truncate == 0, "fewer than 4 batches refused");
  CHECK(epi_mser(NULL, 100, 5, &r) != 0 && epi_mser(x, 100, 0, &r) != 0, "NULL / batch 0 refused");
  CHECK(isnan(epi_stationarity_z(x, 10, 0.1, 0.5)) && isnan(epi_stationarity_z(x, 100, 0.6, 0.5)),
        "too short / overlapping parts: NaN");
  gsl_rng_free(rng);
  free(x);
  return testlib_summary();
}
