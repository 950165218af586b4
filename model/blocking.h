/* blocking.h - averages of correlated time series with honest standard errors.
 *
 * Successive Monte Carlo states are correlated, so sigma/sqrt(n) underestimates the error of
 * a mean.  Blocking (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989)) averages
 * neighbouring pairs level after level; once the blocks are longer than the correlation
 * time their variance of the mean stops growing (a plateau).  The plateau level is chosen
 * automatically with Jonsson's test (Phys. Rev. E 98, 043304 (2018)): the first level j at
 * which M_j = sum_{k>=j} n_k rho1_k^2 (rho1_k = lag-1 autocorrelation of level k) is below
 * the 99% quantile of chi^2 with (levels - j) degrees of freedom, i.e. no level from j on
 * is measurably correlated.
 *
 * The integrated autocorrelation time is estimated independently from the normalised
 * autocorrelation function with Sokal's automatic window (smallest W with W >= c tau(W)):
 *   tau_int = 1/2 + sum_{t=1}^{W} rho(t),   so that  sem^2 ~= 2 tau_int var / n.
 */
#ifndef EPI_BLOCKING_H
#define EPI_BLOCKING_H

#include <stddef.h>

typedef struct {
  size_t n;          /* data points used */
  double mean;       /* mean of all n points (NaN when n == 0) */
  double sem;        /* standard error of the mean at the chosen blocking level (NaN if n < 2) */
  double sem_naive;  /* sqrt(var / n), the uncorrelated estimate */
  int level;         /* chosen level (0 = unblocked) */
  int levels;        /* levels examined (blocks of 2^k, while at least 2 blocks remain) */
  int converged;     /* 1 if the test accepted a level with >= 4 blocks; 0: "use more data" */
  double tau_int;    /* integrated autocorrelation time in units of the sampling interval */
  int window;        /* Sokal window W used for tau_int */
} epi_blocking_result;

/* Sokal's window constant used by epi_blocking_analyse(). */
#define EPI_BLOCKING_SOKAL_C 5.0

/* Mean, blocked standard error and tau_int of x[0..n-1].  Returns 0, or EPI-style 2
 * (EPI_EINVAL) for x == NULL with n > 0 or on allocation failure (1).  n = 0 or 1 are
 * accepted: the undefined fields are NaN. */
int epi_blocking_analyse(const double *x, size_t n, epi_blocking_result *r);

/* The per-level estimates behind the choice, for plots and tests: for k = 0..cap-1 while at
 * least 2 blocks remain, sem[k] = sqrt(var_k / n_k) (var_k with 1/n_k), err[k] = its own
 * standard error sem[k] / sqrt(2 (n_k - 1)), nblocks[k] = n_k.  Any output may be NULL.
 * When n_k is odd the oldest block is dropped before pairing.  Returns the number of
 * levels written. */
int epi_blocking_levels(const double *x, size_t n, double *sem, double *err, size_t *nblocks,
                        int cap);

/* Integrated autocorrelation time with Sokal's window constant c (typically 4..10); window
 * (may be NULL) receives W.  Returns 0.5 for a constant series, NaN for n < 2. */
double epi_autocorr_time(const double *x, size_t n, double c, int *window);

#endif
