/* equilibration.h - where a Monte Carlo time series becomes stationary, detected rather than
 * guessed, for choosing (or checking) the burn-in of a sampled window.
 *
 * MSER-m (White 1997; White, Cobb & Spratt 2000): average the series in batches of m
 * (MSER-5: m = 5), Z_1..Z_k, and drop the first d batches where
 *   MSER(d) = sum_{j > d} (Z_j - mean_{j > d} Z)^2 / (k - d)^2
 * is smallest, searching d = 0 .. k/2: dropping a transient removes more squared deviation
 * than it costs in sample size.  On a stationary series the minimum falls at small d, but
 * not always at 0, so the result carries a test of what it dropped: z = (mean of the dropped
 * head - mean of the kept tail) / its standard error if the head came from the tail's
 * stationary process (the tail's variance and integrated autocorrelation time, blocking.h).
 *
 * The stationarity check (Geweke 1992, with the same standard errors): z of the mean of the
 * first fraction f1 of the window against the mean of the last fraction f2.
 */
#ifndef EPI_EQUILIBRATION_H
#define EPI_EQUILIBRATION_H

#include <stddef.h>

typedef struct {
  size_t truncate;  /* points to drop from the start (a multiple of the batch size) */
  size_t batch;     /* m */
  size_t batches;   /* k */
  int at_limit;     /* 1: the minimum is at the end of the search (d = k/2): the series may
                       never have become stationary, use a longer run */
  double mean_head; /* mean of the dropped points (NaN when none are dropped) */
  double mean_tail; /* mean of the kept points */
  double z;         /* (mean_head - mean_tail) / standard error under stationarity (0 if none
                       are dropped) */
} epi_mser_result;

/* MSER-batch on x[0..n-1] (batch >= 1; trailing points that do not fill a batch are left out
 * of the search).  Returns 0; EPI_EINVAL for x == NULL, batch == 0 or fewer than 4 batches
 * (then truncate = 0 and the rest is NaN). */
int epi_mser(const double *x, size_t n, size_t batch, epi_mser_result *r);

/* Geweke's z: first fraction f1 against last fraction f2 of x[0..n-1] (0 < f1, f2; f1 + f2
 * <= 1; typically 0.1 and 0.5).  Standard errors from the last part's variance and tau_int.
 * NaN when either part has fewer than 2 points; 0 for a constant series. */
double epi_stationarity_z(const double *x, size_t n, double f1, double f2);

#endif
