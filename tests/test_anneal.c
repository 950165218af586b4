/* test_anneal - the noise schedule of run.anneal_cycles / run.anneal_chi
 * (epi_params_anneal_chi): chi_start at cycle 0, geometric in between (the midpoint is the
 * geometric mean, equal ratios per cycle), chi_end from `cycles` on, and chi_end
 * throughout when annealing is off. */
#include <math.h>

#include "params.h"
#include "testlib.h"

int main(void)
{
  const double a = 0.07, b = 0.03;
  const long n = 1000;
  CHECK_CLOSE(epi_params_anneal_chi(a, b, n, 0), a, 1e-15, "cycle 0 runs at chi_start");
  CHECK_CLOSE(epi_params_anneal_chi(a, b, n, n / 2), sqrt(a * b), 1e-15,
              "half way: the geometric mean");
  CHECK_CLOSE(epi_params_anneal_chi(a, b, n, n), b, 1e-15, "cycle `cycles` runs at chi_end");
  CHECK_CLOSE(epi_params_anneal_chi(a, b, n, 10 * n), b, 1e-15, "and stays there");
  CHECK_CLOSE(epi_params_anneal_chi(a, b, 0, 0), b, 1e-15, "cycles = 0: no annealing");
  double prev = INFINITY, ratio0 = epi_params_anneal_chi(a, b, n, 1) / a;
  int monotone = 1, equal_ratios = 1;
  for (long c = 0; c <= n; c++) {
    double x = epi_params_anneal_chi(a, b, n, c);
    if (!(x < prev)) monotone = 0;
    if (c > 0 && fabs(x / prev - ratio0) > 1e-12) equal_ratios = 0;
    prev = x;
  }
  CHECK(monotone, "chi falls every cycle from chi_start to chi_end");
  CHECK(equal_ratios, "by the same ratio every cycle (%.15g)", ratio0);
  CHECK_CLOSE(epi_params_anneal_chi(b, a, n, n / 2), sqrt(a * b), 1e-15,
              "a rising schedule (heating) works the same way");
  return testlib_summary();
}
