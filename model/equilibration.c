#include "equilibration.h"

#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>

#include "blocking.h"
#include "mesh.h" /* error codes */

/* Variance of the mean of m consecutive points of a stationary series of variance var and
 * integrated autocorrelation time tau: var 2 tau / m once m >> tau, and never more than var
 * (a short head is one correlated stretch). */
static double mean_variance(double var, double tau, size_t m)
{
  double f = 2.0 * tau / (double)m;
  return var * (f < 1.0 ? f : 1.0);
}

/* z of the mean of head[0..nh) against the stationary process seen in tail[0..nt). */
static double head_tail_z(const double *head, size_t nh, const double *tail, size_t nt)
{
  if (nh < 1 || nt < 2) return NAN;
  double mh = gsl_stats_mean(head, 1, nh), mt = gsl_stats_mean(tail, 1, nt);
  double var = gsl_stats_variance_m(tail, 1, nt, mt);
  double tau = epi_autocorr_time(tail, nt, EPI_BLOCKING_SOKAL_C, NULL);
  double se2 = mean_variance(var, tau, nh) + mean_variance(var, tau, nt);
  if (se2 == 0.0) return mh == mt ? 0.0 : copysign(INFINITY, mh - mt);
  return (mh - mt) / sqrt(se2);
}

int epi_mser(const double *x, size_t n, size_t batch, epi_mser_result *r)
{
  r->truncate = 0;
  r->batch = batch;
  r->batches = batch ? n / batch : 0;
  r->at_limit = 0;
  r->mean_head = r->mean_tail = r->z = NAN;
  if (!x || batch == 0 || r->batches < 4) return EPI_EINVAL;
  const size_t k = r->batches;
  double *z = malloc(k * sizeof *z);
  if (!z) return EPI_ENOMEM;
  for (size_t j = 0; j < k; j++) z[j] = gsl_stats_mean(x + j * batch, 1, batch);
  /* suffix sums, so every MSER(d) costs O(1) */
  double s = 0.0, s2 = 0.0, best = INFINITY;
  size_t dbest = 0;
  double *stat = malloc((k / 2 + 1) * sizeof *stat);
  if (!stat) {
    free(z);
    return EPI_ENOMEM;
  }
  for (size_t j = k; j-- > 0;) {
    s += z[j];
    s2 += z[j] * z[j];
    if (j <= k / 2) {
      double m = (double)(k - j), ss = s2 - s * s / m;
      stat[j] = (ss > 0.0 ? ss : 0.0) / (m * m);
    }
  }
  for (size_t d = 0; d <= k / 2; d++)
    if (stat[d] < best) best = stat[d], dbest = d;
  free(stat);
  free(z);
  r->at_limit = dbest == k / 2;
  r->truncate = dbest * batch;
  size_t nt = n - r->truncate;
  r->mean_tail = gsl_stats_mean(x + r->truncate, 1, nt);
  if (r->truncate == 0) {
    r->z = 0.0;
  } else {
    r->mean_head = gsl_stats_mean(x, 1, r->truncate);
    r->z = head_tail_z(x, r->truncate, x + r->truncate, nt);
  }
  return EPI_OK;
}

double epi_stationarity_z(const double *x, size_t n, double f1, double f2)
{
  if (!x || !(f1 > 0.0 && f2 > 0.0 && f1 + f2 <= 1.0 + 1e-12)) return NAN;
  size_t n1 = (size_t)floor(f1 * (double)n), n2 = (size_t)floor(f2 * (double)n);
  if (n1 < 2 || n2 < 2) return NAN;
  return head_tail_z(x, n1, x + (n - n2), n2);
}
