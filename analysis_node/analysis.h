/* analysis.h - per-state observables and their averages over a run (docs/analysis.md).
 *
 * Each accepted state is turned into a mesh (epi_state_msg_to_mesh) and reduced to one
 * number per row and quantity (the mean over the row's cells or junctions in that state)
 * plus tissue-wide numbers (the observables of the tables of observables.h); those form
 * time series, one entry per state, whose means and blocked standard errors
 * (model/blocking.h) make the profile.  Everything depends only on
 * the sequence of states given, so a log read from a file and the same log replayed live
 * give the same numbers.
 */
#ifndef EPI_ANALYSIS_H
#define EPI_ANALYSIS_H

#include <stddef.h>
#include <stdint.h>

#include "epi_state_t.h"
#include "observables.h"
#include "params.h"
#include "polygon_stats.h"
#include "remodel.h"
#include "rows.h"
#include "tension.h"

typedef struct analysis {
  int nrows;                       /* rows with series so far */
  analysis_series *row[AQ_N];      /* per-row observables (observables.h): row[q][r-1] */
  analysis_series tissue[AT_N];    /* per-tissue ones with a per-state hook */
  analysis_series cycle;           /* per state: its cycle */
  epi_polygon_stats poly;
  analysis_remodel remodel;        /* interior polygons, remodelling rates (remodel.h) */
  /* analytic vs refined finite-difference tension */
  double fd_max_diff, fd_sum_diff;
  uint64_t fd_n, fd_unconverged;
  int64_t states, first_cycle, last_cycle;
  int boundary;                    /* of the last state (0 periodic, 1 stripe, 2 open) */
  int has_traction;                /* some state carried a substrate layer */
  epi_rows *rows;                  /* scratch */
  double *scratch;                 /* analysis_add_state's per-cell arrays, kept from state */
  size_t scratch_cap;              /* to state (elements) */
  epi_junction *junctions;         /* the state's junctions (scratch as well) */
  size_t junctions_cap;
} analysis;

analysis *analysis_alloc(void);
void analysis_free(analysis *A);

/* Reduce one state (parameters p in force).  Returns 0, or nonzero with a message in err
 * when the state is not a valid tissue (nothing is recorded then). */
int analysis_add_state(analysis *A, const epi_state_t *msg, const epi_params *p, char *err,
                       size_t errlen);

/* The averages: every observable of the tables of observables.h, row[q][r - 1] for the
 * per-row ones and tissue[t] for the per-tissue ones. */
typedef struct analysis_result {
  int nrows;
  int64_t states, cycle; /* states averaged, the last cycle included */
  int center_row;        /* the innermost row that had cells (0: none) */
  analysis_value *row[AQ_N];
  analysis_tissue_value tissue[AT_N];
} analysis_result;

/* The averages so far into R (arrays malloc'ed; release with analysis_result_release).
 * Returns 0, or -1 when out of memory (nothing to release then). */
int analysis_finish(const analysis *A, analysis_result *R);
void analysis_result_release(analysis_result *R);

/* Mean, blocked standard error and tau_int (in states) of the non-NaN entries of a series;
 * any output may be NULL. */
void analysis_series_stats(const analysis_series *s, double *mean, double *sem, double *tau);

/* Junctions per state whose analytic tension the refined finite difference checks
 * (analysis.c, fd_check; summary.yaml's tension_fd_*). */
#define ANALYSIS_FD_SAMPLE 128

/* Polygon classes with at least this many cells (pooled) enter the Lewis fit. */
#define ANALYSIS_LEWIS_MIN_COUNT 10

#endif
