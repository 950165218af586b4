/* test_mc_metropolis.c - the Metropolis verdict with exp only where its bounds leave it open
 * (epi_metropolis_rejects, mc_internal.h) against the test it replaces, u >= exp(-x): the
 * same verdict on every pair, bit for bit:
 *  - 4 x 10^6 random pairs (u from GSL's taus2, as the MC draws it; x uniform in [0, 3],
 *    exponential, and log-uniform over 1e-12 .. 1e3);
 *  - at the boundary: u = exp(-x) as computed and its neighbours up to 4 ulps either side,
 *    for x across the same ranges;
 *  - the ends: x = 0, tiny, 745 and 746 (where exp(-x) underflows), huge, inf and NaN;
 *    u = 0, 2^-32 and the largest uniform below 1.
 * It also counts how often exp is left to decide for x uniform in (0, 3] (8.8%: the window
 * grows with x, to 0.027 wide at x = 3), which must stay a minority: the bounds are there to
 * save that call. */
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_rng.h>

#include "mc_internal.h"
#include "testlib.h"

static long mismatches, pairs;

static void check_pair(double u, double x)
{
  pairs++;
  const int want = u >= exp(-x), got = epi_metropolis_rejects(u, x);
  if (want != got && mismatches++ < 5)
    printf("u = %.17g, x = %.17g: rejects %d, u >= exp(-x) says %d\n", u, x, got, want);
}

/* x of one of the three laws, by k */
static double draw_x(gsl_rng *r, int k)
{
  switch (k % 3) {
  case 0: return 3.0 * gsl_rng_uniform(r);
  case 1: return -log1p(-gsl_rng_uniform(r));
  default: return pow(10.0, -12.0 + 15.0 * gsl_rng_uniform(r));
  }
}

int main(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_taus2);
  gsl_rng_set(r, 13);
  for (int i = 0; i < 4000000; i++) check_pair(gsl_rng_uniform(r), draw_x(r, i));
  CHECK(mismatches == 0, "random pairs: %ld of %ld verdicts differ from u >= exp(-x)",
        mismatches, pairs);

  mismatches = pairs = 0;
  for (int i = 0; i < 300000; i++) {
    const double x = draw_x(r, i);
    double u = exp(-x);
    for (int s = 0; s < 4; s++) u = nextafter(u, 0.0);
    for (int s = 0; s < 9; s++, u = nextafter(u, 1.0)) check_pair(u, x);
  }
  CHECK(mismatches == 0, "at u = exp(-x) +- 4 ulps: %ld of %ld verdicts differ", mismatches,
        pairs);

  mismatches = pairs = 0;
  const double xs[] = {0.0, 5e-324, 1e-300, 1e-16, 1e-9, 0.5, 1.0, 1.5957, 2.0, 40.0,
                       745.0, 745.2, 746.0, 1e5, 1e103, 1e300, INFINITY, NAN};
  const double us[] = {0.0, 0x1p-32, 1e-300, 0.25, 0.5, 1.0 - 0x1p-32, 1.0 - 0x1p-53};
  for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
    for (size_t j = 0; j < sizeof us / sizeof us[0]; j++) check_pair(us[j], xs[i]);
  CHECK(mismatches == 0, "the ends: %ld of %ld verdicts differ", mismatches, pairs);

  /* how often exp decides: x uniform in (0, 3], u uniform (the calls the bounds save) */
  long open = 0, n = 1000000;
  for (long i = 0; i < n; i++) {
    const double u = gsl_rng_uniform(r), x = 3.0 * gsl_rng_uniform_pos(r);
    const double s = 1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6.0)));
    const double l = 1.0 - x * (1.0 - x * (0.5 - x * (1.0 / 6.0)));
    open += !(u * s >= 1.0 + 1e-9) && !(u < l - 1e-9);
  }
  printf("x uniform in (0, 3]: exp called for %.2f%% of the verdicts\n", 100.0 * open / n);
  CHECK(open < n * 15 / 100, "the bounds decide most verdicts (exp for %ld of %ld)", open, n);
  gsl_rng_free(r);
  return testlib_summary();
}
