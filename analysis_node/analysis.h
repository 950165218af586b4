/* analysis.h - per-state observables and their averages over a run (docs/analysis.md).
 *
 * Each accepted state is turned into a mesh (epi_state_msg_to_mesh) and reduced to one
 * number per row and quantity (the mean over the row's cells or junctions in that state)
 * plus tissue-wide numbers; those form time series, one entry per state, whose means and
 * blocked standard errors (model/blocking.h) make the profile.  Everything depends only on
 * the sequence of states given, so a log read from a file and the same log replayed live
 * give the same numbers.
 */
#ifndef EPI_ANALYSIS_H
#define EPI_ANALYSIS_H

#include <stddef.h>
#include <stdint.h>

#include "epi_profile_t.h"
#include "epi_state_t.h"
#include "params.h"
#include "polygon_stats.h"
#include "remodel.h"
#include "rows.h"
#include "tension.h"

/* per-row quantities, one time series each */
enum {
  AQ_TRACTION,
  AQ_STRESS,
  AQ_OFFSET,
  AQ_OFFSET_NORMAL,
  AQ_OFFSET_PARALLEL,
  AQ_COS2,
  AQ_ABSCOS,
  AQ_ASPECT,
  AQ_TENSION,
  AQ_NCELLS,
  AQ_NJUNCTIONS,
  AQ_N
};

typedef struct {
  double *v;
  size_t n, cap;
} analysis_series;

typedef struct {
  int nrows;                       /* rows with series so far */
  analysis_series *row[AQ_N];      /* row[q][r-1] */
  analysis_series mean_tension;    /* per state: mean over all cell-cell junctions */
  analysis_series bulk_tension;    /* per state: junctions of rows > 1 */
  analysis_series positive;        /* per state: fraction of junctions with T > 0 */
  analysis_series hexagons;        /* per state: fraction of cells with 6 sides */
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

typedef struct {
  double mean_tension, mean_tension_sem, mean_tension_tau;
  double bulk_tension, bulk_tension_sem;
  double positive_fraction, positive_fraction_sem;
  double hexagon_fraction;
  double shape_index, shape_index_sd; /* P / sqrt(A) over cells: mean and spread */
  epi_lewis_fit lewis;
  double edge_traction, center_traction, center_traction_sem;
  double center_stress, center_stress_sem, center_tension, center_tension_sem;
  int center_row;
  double fd_max_diff, fd_mean_diff;
  uint64_t fd_n, fd_unconverged;
} analysis_summary;

/* Averages so far: the per-row profile into prof (arrays malloc'ed; release with
 * analysis_profile_release) and the tissue-wide numbers into sum. */
int analysis_finish(const analysis *A, epi_profile_t *prof, analysis_summary *sum);
void analysis_profile_release(epi_profile_t *prof);

/* Mean, blocked standard error and tau_int (in states) of the non-NaN entries of a series;
 * any output may be NULL. */
void analysis_series_stats(const analysis_series *s, double *mean, double *sem, double *tau);

/* Junctions per state whose analytic tension the refined finite difference checks
 * (analysis.c, fd_check; summary.yaml's tension_fd_*). */
#define ANALYSIS_FD_SAMPLE 128

/* Polygon classes with at least this many cells (pooled) enter the Lewis fit. */
#define ANALYSIS_LEWIS_MIN_COUNT 10

#endif
