/* observables.h - what analysis_node measures: one table, one row per observable.
 *
 * A row says the observable's name, its unit, how it is computed and whether it has an
 * error column; profile.csv (its column line, values and units), summary.yaml (the
 * per-tissue numbers) and PROFILE (named columns and scalars, lcmtypes/profile_t.lcm) are
 * all written from these tables, so adding an observable is one file and one line here.
 *
 *   X(name, unit, per_state, at_end, flags)
 *
 * per_state is the accumulator hook, called once per analysed state with this state's
 * context (analysis_obs_state below): a per-row observable fills v[0 .. s->nr - 1] (one
 * number per row of this state; NaN for none), a per-tissue one v[0]; the numbers form
 * time series.  A per-tissue observable that is not a time series (a pooled fraction, a
 * fit, a pick of the profile) has per_state NULL.  at_end turns the series into the
 * reported numbers (analysis_obs_end): analysis_obs_end_mean (_tissue_mean) is the blocked mean and
 * standard error (model/blocking.h); an end hook may read the results of the rows above it.
 * flags: ANALYSIS_OBS_SEM writes an error column NAME_sem (its standard error), ..._TAU
 * NAME_tau_int (per-tissue: the integrated autocorrelation time, in states), ..._INT an
 * integer (counts), ..._BY_SIDES a map over polygon classes (summary.yaml only).
 *
 * The hooks of the shipped observables are in obs_rows.h and obs_tissue.h; a new one is a
 * header of its own (tests/examples/obs_area.h is the worked example of
 * docs/contributing.md) whose line goes into ANALYSIS_OBS_ROWS or ANALYSIS_OBS_TISSUE, with
 * its #include in the hooks' list at the end of this file: one file and one line here.
 * The order of the tables is the order of the columns and keys.  Only observables.c expands
 * the hooks (it defines ANALYSIS_OBS_HOOKS); everything else sees the names (AQ_name,
 * AT_name) and the tables of analysis_observables_row / _tissue.
 */
#ifndef EPI_ANALYSIS_OBSERVABLES_H
#define EPI_ANALYSIS_OBSERVABLES_H

#include <stddef.h>
#include <stdint.h>

#include "epi_state_t.h"
#include "mesh.h"
#include "params.h"
#include "polygon_stats.h"
#include "rows.h"
#include "tension.h"

#define ANALYSIS_OBS_SEM 1u
#define ANALYSIS_OBS_TAU 2u
#define ANALYSIS_OBS_INT 4u
#define ANALYSIS_OBS_BY_SIDES 8u
/* per-row: its error column is written after ANALYSIS_OBS_APPENDED_AFTER's column, not
 * beside it (the Fig. 4e errors were appended to profile.csv's columns of issue 4, which
 * scripts read by position) */
#define ANALYSIS_OBS_SEM_APPENDED (16u | ANALYSIS_OBS_SEM)
#define ANALYSIS_OBS_APPENDED_AFTER "n_junctions"


/* Per row from the free edge (profile.csv's columns, PROFILE's named columns). */
#define ANALYSIS_OBS_ROWS(X)                                                                  \
  X(n_cells, "cells of the row (count)", obs_n_cells, obs_end_count_all, ANALYSIS_OBS_INT)   \
  X(traction, "substrate traction on a cell (model force)", obs_traction,                    \
    analysis_obs_end_mean, ANALYSIS_OBS_SEM)                                                  \
  X(stress, "in-plane stress of the row's cells, Eq. 26 (model force per length)",           \
    obs_stress, obs_end_stress, ANALYSIS_OBS_SEM)                                             \
  X(offset, "apical-basal offset (model length)", obs_offset, analysis_obs_end_mean, 0)      \
  X(offset_normal, "apical-basal offset along the row normal (model length)",                \
    obs_offset_normal, analysis_obs_end_mean, 0)                                              \
  X(offset_parallel, "apical-basal offset along the row (model length)", obs_offset_parallel, \
    analysis_obs_end_mean, 0)                                                                 \
  X(cos2theta, "cell long axis against the row normal, <cos 2 theta> (dimensionless)",       \
    obs_cos2theta, analysis_obs_end_mean, ANALYSIS_OBS_SEM_APPENDED)                          \
  X(abscos, "cell long axis against the row normal, <|cos theta|> (dimensionless)",          \
    obs_abscos, analysis_obs_end_mean, ANALYSIS_OBS_SEM_APPENDED)                             \
  X(tension, "junction tension (model force)", obs_tension, analysis_obs_end_mean,           \
    ANALYSIS_OBS_SEM)                                                                         \
  X(n_junctions, "junctions of the row (count)", obs_n_junctions, obs_end_count_nonzero,     \
    ANALYSIS_OBS_INT)                                                                         \
  X(aspect, "cell aspect ratio, long over short axis (dimensionless)", obs_aspect,           \
    analysis_obs_end_mean, ANALYSIS_OBS_SEM)                                                  \
  ANALYSIS_OBS_EXTRA_ROWS(X)

/* Per tissue (summary.yaml's numbers after `rows`, PROFILE's named scalars). */
#define ANALYSIS_OBS_TISSUE(X)                                                                \
  X(mean_tension, "mean junction tension (model force)", obs_mean_tension,                   \
    analysis_obs_end_tissue_mean, ANALYSIS_OBS_SEM | ANALYSIS_OBS_TAU)                               \
  X(bulk_tension, "mean tension of the junctions of rows > 1 (model force)",                 \
    obs_bulk_tension, analysis_obs_end_tissue_mean, ANALYSIS_OBS_SEM)                                \
  X(tension_positive_fraction, "fraction of junctions with T > 0", obs_positive_fraction,    \
    analysis_obs_end_tissue_mean, ANALYSIS_OBS_SEM)                                                  \
  X(tension_fd_max_abs_diff, "largest |T analytic - T finite difference| (model force)",     \
    NULL, obs_end_fd_max, 0)                                                                  \
  X(tension_fd_mean_abs_diff, "mean |T analytic - T finite difference| (model force)", NULL, \
    obs_end_fd_mean, 0)                                                                       \
  X(tension_fd_junctions, "junctions checked by finite differences (count)", NULL,           \
    obs_end_fd_n, ANALYSIS_OBS_INT)                                                           \
  X(tension_fd_unconverged, "of them, refinements that did not converge (count)", NULL,      \
    obs_end_fd_unconverged, ANALYSIS_OBS_INT)                                                 \
  X(hexagon_fraction, "fraction of cells with 6 sides, pooled", obs_hexagon_fraction,        \
    obs_end_hexagon_fraction, 0)                                                              \
  X(polygon_fraction, "fraction of cells with n sides, pooled", NULL, obs_end_polygon_fraction, \
    ANALYSIS_OBS_BY_SIDES)                                                                    \
  X(area_ratio, "<a_n> / <a>: mean area of n-sided cells over the mean", NULL,              \
    obs_end_area_ratio, ANALYSIS_OBS_BY_SIDES)                                                \
  X(interior_cells, "cells away from the free edge per state", NULL, obs_end_interior_cells, 0) \
  X(interior_hexagon_fraction, "fraction of interior cells with 6 sides", NULL,              \
    obs_end_interior_hexagon_fraction, 0)                                                     \
  X(interior_polygon_fraction, "fraction of interior cells with n sides", NULL,              \
    obs_end_interior_polygon_fraction, ANALYSIS_OBS_BY_SIDES)                                 \
  X(junction_removals_per_cell_per_1000, "junction removals per cell per 1000 cycles", NULL,  \
    obs_end_removals, 0)                                                                      \
  X(t1_per_cell_per_1000, "T1 transitions per cell per 1000 cycles", NULL, obs_end_t1, 0)   \
  X(shape_index, "P / sqrt(A) over cells (dimensionless)", NULL, obs_end_shape_index, 0)     \
  X(shape_index_sd, "its spread over cells", NULL, obs_end_shape_index_sd, 0)                \
  X(lewis_slope, "Lewis's law <a_n>/<a> against n: slope", NULL, obs_end_lewis_slope, 0)     \
  X(lewis_slope_err, "its standard error", NULL, obs_end_lewis_slope_err, 0)                 \
  X(lewis_intercept, "the fit's intercept", NULL, obs_end_lewis_intercept, 0)                \
  X(lewis_classes, "polygon classes in the fit (count)", NULL, obs_end_lewis_classes,        \
    ANALYSIS_OBS_INT)                                                                         \
  X(edge_traction, "traction of row 1 (model force)", NULL, obs_end_edge_traction, 0)        \
  X(center_row, "the innermost row with cells", NULL, obs_end_center_row, ANALYSIS_OBS_INT)  \
  X(center_traction, "traction of the centre row (model force)", NULL,                       \
    obs_end_center_traction, ANALYSIS_OBS_SEM)                                                \
  X(center_stress, "stress of the centre row (model force per length)", NULL,                \
    obs_end_center_stress, ANALYSIS_OBS_SEM)                                                  \
  X(center_tension, "tension of the centre row (model force)", NULL, obs_end_center_tension, \
    ANALYSIS_OBS_SEM)                                                                         \
  X(edge_cos2theta, "<cos 2 theta> of row 1 (Fig. 4e)", NULL, obs_end_edge_cos2theta,        \
    ANALYSIS_OBS_SEM)                                                                         \
  X(edge_abscos, "<|cos theta|> of row 1 (Fig. 4e)", NULL, obs_end_edge_abscos,              \
    ANALYSIS_OBS_SEM)                                                                         \
  X(edge_aspect, "aspect ratio of row 1 (Fig. 4e)", NULL, obs_end_edge_aspect, ANALYSIS_OBS_SEM) \
  ANALYSIS_OBS_EXTRA_TISSUE(X)

typedef struct {
  double *v;
  size_t n, cap;
} analysis_series;

/* One state, as the accumulator hooks see it.  The per-cell and per-junction numbers are
 * measured once per state (analysis.c) for every hook that reads them. */
typedef struct {
  const epi_mesh *m;
  const epi_rows *rows;
  const epi_state_t *msg;
  const epi_params *p;
  int nr; /* this state's rows */
  /* per cell: traction Tr (NaN without a substrate layer), apical-basal offset and its
   * parts along the row normal and along the row, orientation and aspect ratio */
  const double *tr, *off, *offn, *offp, *cos2, *absc, *asp;
  /* per cell-cell junction i < nj: its analytic tension and its row (that of its inner
   * cell; 0: none) */
  const epi_junction *js;
  const double *T;
  const int *jrow;
  size_t nj;
  double *scratch; /* nc doubles a hook may use */
  int *count;      /* nr ints a hook may use */
} analysis_obs_state;

/* The reported numbers of a per-row observable (per row) or a per-tissue one. */
typedef struct {
  double v, sem, tau;
} analysis_value;
typedef struct {
  double v, sem, tau;
  int absent;                          /* not written (e.g. row 1's numbers without rows) */
  double by_sides[EPI_MAX_SIDES + 1];  /* ANALYSIS_OBS_BY_SIDES: NaN for an absent class */
} analysis_tissue_value;

struct analysis;       /* analysis.h */
struct analysis_result;

/* What an end hook sees: the analysis, its own series (per row: series[r - 1], nrows of
 * them; per tissue: series[0], or NULL without per_state hook) and the results so far. */
typedef struct {
  const struct analysis *A;
  const analysis_series *series;
  const struct analysis_result *R;
} analysis_obs_end;

/* The default end hooks: the blocked mean, standard error and tau_int of each row's series,
 * or of the per-tissue series. */
void analysis_obs_end_mean(const analysis_obs_end *e, analysis_value *out);
void analysis_obs_end_tissue_mean(const analysis_obs_end *e, analysis_tissue_value *out);

/* Helpers of the hooks: the row means of a per-cell array (NaN entries skipped) into v;
 * the row means of a per-junction array into v and the junctions per row into count (either
 * may be NULL). */
void analysis_obs_cell_mean(const analysis_obs_state *s, const double *per_cell, double *v);
void analysis_obs_junction_mean(const analysis_obs_state *s, const double *per_junction,
                                double *v, double *count);

/* A build may register observables from outside the tree: ANALYSIS_OBS_EXTRA_HEADER names
 * its file, which defines their hooks (static inline) and ANALYSIS_OBS_EXTRA_ROWS(X) and
 * ANALYSIS_OBS_EXTRA_TISSUE(X) as their registry lines (the worked example of
 * docs/contributing.md, built and tested in CI: tests/examples/obs_area.h).  The shipped
 * analysis_node has none. */
#ifdef ANALYSIS_OBS_EXTRA_HEADER
#include ANALYSIS_OBS_EXTRA_HEADER
#endif
#ifndef ANALYSIS_OBS_EXTRA_ROWS
#define ANALYSIS_OBS_EXTRA_ROWS(X)
#endif
#ifndef ANALYSIS_OBS_EXTRA_TISSUE
#define ANALYSIS_OBS_EXTRA_TISSUE(X)
#endif

#define ANALYSIS_OBS_ENUM(name, unit, per_state, at_end, flags) AQ_##name,
enum { ANALYSIS_OBS_ROWS(ANALYSIS_OBS_ENUM) AQ_N };
#undef ANALYSIS_OBS_ENUM
#define ANALYSIS_OBS_ENUM(name, unit, per_state, at_end, flags) AT_##name,
enum { ANALYSIS_OBS_TISSUE(ANALYSIS_OBS_ENUM) AT_N };
#undef ANALYSIS_OBS_ENUM

typedef void (*analysis_obs_state_fn)(const analysis_obs_state *s, double *v);
/* per row: out[0 .. R->nrows - 1]; per tissue: out[0] */
typedef void (*analysis_obs_row_end_fn)(const analysis_obs_end *e, analysis_value *out);
typedef void (*analysis_obs_tissue_end_fn)(const analysis_obs_end *e, analysis_tissue_value *out);

typedef struct {
  const char *name, *unit;
  analysis_obs_state_fn per_state;
  analysis_obs_row_end_fn at_end;
  unsigned flags;
} analysis_row_observable;
typedef struct {
  const char *name, *unit;
  analysis_obs_state_fn per_state; /* NULL: no time series */
  analysis_obs_tissue_end_fn at_end;
  unsigned flags;
} analysis_tissue_observable;

/* The tables, AQ_N and AT_N rows. */
extern const analysis_row_observable analysis_observables_row[AQ_N];
extern const analysis_tissue_observable analysis_observables_tissue[AT_N];

/* The columns of profile.csv after `row` (and PROFILE's), in order: the observable and
 * whether it is its error column.  Returns their number (at most 2 * AQ_N). */
typedef struct {
  int q;
  int sem;
} analysis_column;
int analysis_observables_columns(analysis_column *cols);
/* "traction" or "traction_sem" */
void analysis_column_name(const analysis_column *c, char *buf, size_t len);

/* The hooks' headers, one per file of observables, for observables.c alone (it defines
 * ANALYSIS_OBS_HOOKS): here, after the types they use, so that registering an observable
 * is its line in a table above and its #include below, in this one file. */
#ifdef ANALYSIS_OBS_HOOKS
#include "obs_rows.h"
#include "obs_tissue.h"
#endif

#endif
