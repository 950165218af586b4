/* window.h - is the sampled window long enough, and does it start after the burn-in?
 *
 * For each headline estimate (mean tension, edge traction, centre stress, centre tension,
 * hexagon fraction, row-1 <|cos theta|>) the per-state series of the window gives the
 * integrated autocorrelation time (Sokal, model/blocking.h), the burn-in that MSER-5 detects
 * with the significance of what it would drop, and the first-10%-against-last-50%
 * stationarity check (model/equilibration.h).  Warnings, one line each:
 *  - the window holds fewer than ANALYSIS_WINDOW_MIN_TAU autocorrelation times (or blocking
 *    finds no plateau);
 *  - MSER-5 finds a transient at the start (what it drops differs by |z| >
 *    ANALYSIS_WINDOW_Z), or would drop half the window (no stationary part);
 *  - the first and last parts differ (|z| > ANALYSIS_WINDOW_Z).
 * docs/numerics.md has the measurements behind the thresholds.
 */
#ifndef EPI_ANALYSIS_WINDOW_H
#define EPI_ANALYSIS_WINDOW_H

#include <stddef.h>
#include <stdint.h>

#include "analysis.h"

#define ANALYSIS_WINDOW_MIN_TAU 20.0
#define ANALYSIS_WINDOW_Z 4.0
#define ANALYSIS_WINDOW_MSER_BATCH 5

enum {
  AH_MEAN_TENSION,
  AH_EDGE_TRACTION,
  AH_CENTER_STRESS,
  AH_CENTER_TENSION,
  AH_HEXAGON_FRACTION,
  AH_EDGE_ABSCOS,
  AH_N
};

typedef struct {
  const char *name;       /* summary.yaml key prefix, e.g. "edge_traction" */
  size_t n;               /* states with a value (0: the estimate does not apply) */
  double mean, sem;       /* blocked */
  double tau_int;         /* in states */
  double tau_cycles;      /* tau_int times the mean cycles between states */
  size_t burn_in_states;  /* MSER-5 cut */
  int64_t burn_in_cycle;  /* cycle of the first state kept after the cut (-1: no check) */
  double burn_in_z;       /* significance of the cut (model/equilibration.h) */
  int burn_in_at_limit;
  double stationarity_z;  /* first 10% against last 50% */
} analysis_headline;

#define ANALYSIS_WINDOW_MAX_WARNINGS (3 * AH_N + 1)

typedef struct {
  analysis_headline h[AH_N];
  double cycles_per_state;
  int64_t suggested_from_cycle; /* the latest significant cut over the estimates (-1: none) */
  int nwarnings;
  char warnings[ANALYSIS_WINDOW_MAX_WARNINGS][240];
} analysis_window;

/* The estimates' names, as in summary.yaml and the --series file. */
extern const char *const analysis_headline_names[AH_N];

/* Check the window of A; center_row as analysis_finish found it (0: none).  Returns 0, or -1
 * when out of memory. */
int analysis_window_check(const analysis *A, int center_row, analysis_window *w);

/* The per-state series of the headline estimates, as CSV (cycle, then one column per
 * estimate in enum order; nan where a state lacks the value), for bench/bench_errors.c.
 * Returns 0, or -1 with a message. */
int analysis_window_write_series(const analysis *A, int center_row, const char *path, char *err,
                                 size_t errlen);

#endif
