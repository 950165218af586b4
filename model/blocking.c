#include "blocking.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h" /* error codes */

/* One blocking level: variance (1/n) and lag-1 autocovariance (1/n) of y[0..n-1]. */
static void level_moments(const double *y, size_t n, double *var, double *gamma1)
{
  double mu = gsl_stats_mean(y, 1, n);
  double v = 0.0, g = 0.0;
  for (size_t i = 0; i < n; i++) {
    double d = y[i] - mu;
    v += d * d;
    if (i + 1 < n) g += d * (y[i + 1] - mu);
  }
  *var = v / (double)n;
  *gamma1 = g / (double)n;
}

/* Pair neighbouring blocks in place; the oldest block is dropped when n is odd so that the
 * newest data (usually the best equilibrated) are always kept.  Returns the new length. */
static size_t block_pairs(double *y, size_t n)
{
  size_t off = n & 1u, m = n / 2;
  for (size_t i = 0; i < m; i++) y[i] = 0.5 * (y[off + 2 * i] + y[off + 2 * i + 1]);
  return m;
}

/* Shared walk over the levels: var_k, gamma_k, n_k into the arrays (capacity cap). */
static int walk_levels(const double *x, size_t n, double *var, double *gam, size_t *nk, int cap)
{
  if (n < 2) return 0;
  double *y = malloc(n * sizeof *y);
  if (!y) return -1;
  memcpy(y, x, n * sizeof *y);
  int k = 0;
  size_t m = n;
  while (m >= 2 && k < cap) {
    level_moments(y, m, &var[k], &gam[k]);
    nk[k] = m;
    k++;
    m = block_pairs(y, m);
  }
  free(y);
  return k;
}

#define MAX_LEVELS 64

int epi_blocking_levels(const double *x, size_t n, double *sem, double *err, size_t *nblocks,
                        int cap)
{
  double var[MAX_LEVELS], gam[MAX_LEVELS];
  size_t nk[MAX_LEVELS];
  if (!x || cap <= 0) return 0;
  int d = walk_levels(x, n, var, gam, nk, cap < MAX_LEVELS ? cap : MAX_LEVELS);
  for (int k = 0; k < d; k++) {
    double s = sqrt(var[k] / (double)nk[k]);
    if (sem) sem[k] = s;
    if (err) err[k] = s / sqrt(2.0 * (double)(nk[k] - 1));
    if (nblocks) nblocks[k] = nk[k];
  }
  return d < 0 ? 0 : d;
}

double epi_autocorr_time(const double *x, size_t n, double c, int *window)
{
  if (window) *window = 0;
  if (!x || n < 2) return NAN;
  double mu = gsl_stats_mean(x, 1, n);
  double c0 = 0.0;
  for (size_t i = 0; i < n; i++) c0 += (x[i] - mu) * (x[i] - mu);
  if (c0 == 0.0) return 0.5; /* a constant series carries no correlation to measure */
  double tau = 0.5;
  size_t W = 0;
  for (size_t t = 1; t < n; t++) {
    double ct = 0.0;
    for (size_t i = 0; i + t < n; i++) ct += (x[i] - mu) * (x[i + t] - mu);
    tau += ct / c0;
    W = t;
    if ((double)t >= c * tau) break;
  }
  if (window) *window = (int)W;
  return tau;
}

int epi_blocking_analyse(const double *x, size_t n, epi_blocking_result *r)
{
  memset(r, 0, sizeof *r);
  r->n = n;
  r->mean = r->sem = r->sem_naive = r->tau_int = NAN;
  if (n == 0) return EPI_OK;
  if (!x) return EPI_EINVAL;
  r->mean = gsl_stats_mean(x, 1, n);
  if (n < 2) return EPI_OK;

  double var[MAX_LEVELS], gam[MAX_LEVELS];
  size_t nk[MAX_LEVELS];
  int d = walk_levels(x, n, var, gam, nk, MAX_LEVELS);
  if (d < 0) return EPI_ENOMEM;
  r->levels = d;
  r->sem_naive = sqrt(var[0] / (double)n);

  /* Jonsson's test statistic, accumulated from the coarsest level down. */
  double M[MAX_LEVELS];
  double acc = 0.0;
  for (int k = d - 1; k >= 0; k--) {
    double rho = (var[k] > 0.0) ? gam[k] / var[k] : 0.0;
    acc += (double)nk[k] * rho * rho;
    M[k] = acc;
  }
  int chosen = d - 1;
  for (int j = 0; j < d; j++) {
    if (M[j] < gsl_cdf_chisq_Pinv(0.99, (double)(d - j))) {
      chosen = j;
      break;
    }
  }
  r->level = chosen;
  r->converged = nk[chosen] >= 4;
  r->sem = sqrt(var[chosen] / (double)nk[chosen]);
  r->tau_int = epi_autocorr_time(x, n, EPI_BLOCKING_SOKAL_C, &r->window);
  return EPI_OK;
}
