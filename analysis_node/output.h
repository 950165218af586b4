/* output.h - analysis results to files: DIR/profile.csv and DIR/summary.yaml. */
#ifndef EPI_ANALYSIS_OUTPUT_H
#define EPI_ANALYSIS_OUTPUT_H

#include <stddef.h>
#include <stdint.h>

#include "analysis.h"
#include "provenance.h"
#include "stream_account.h"
#include "window.h"

/* What the run was, beside the numbers. */
typedef struct {
  const char *scene;      /* scene type name */
  const char *run_id;
  int64_t dropped;        /* STATE messages lost (sequence gaps) */
  int64_t rejected;       /* states that could not be analysed */
  int64_t burn_in;        /* states before --from-cycle */
  int64_t other_run;      /* messages of other run ids (ignored) */
  int64_t from_cycle;
  const char *input_error; /* first problem with the input ("" or NULL: none) */
  const analysis_window *window; /* headline estimates' checks and warnings (NULL: none) */
  double k0_hexagon, k0_effective; /* Eq. 24 (model/theory.h) at the run's parameters */
  int64_t first_rejected_cycle; /* of the first rejected state (written when rejected > 0) */
  const char *instance;         /* the process followed ("" for v1 messages) */
  int64_t other_instance;       /* messages of the run from other processes (ignored) */
  const char (*others)[64];     /* their instance ids, n_others of them */
  int n_others;
  const provenance *prov;       /* version, options, revisions (NULL: none written) */
  long only_revision;           /* the revision this output is of (-1: all) */
  int64_t other_revision;       /* states of other revisions than --revision (skipped) */
  const stream_account *stream; /* where the states went (NULL: not written) */
} output_meta;

/* Write DIR/profile.csv (a commented header of "# " lines first: provenance.h, then the
 * columns' units; then the column line and one line per row; NaN as "nan") and
 * DIR/summary.yaml (libyaml emitter), both from the tables of observables.h: profile.csv's
 * columns are the per-row observables in their order (analysis_observables_columns),
 * summary.yaml has the per-tissue ones after `rows`.  Files are written to a temporary
 * name and renamed, so a reader never sees a half-written file.  Returns 0 or -1 with a
 * message. */
int output_write_profile_csv(const char *dir, const analysis_result *R, const output_meta *meta,
                             char *err, size_t errlen);
int output_write_summary(const char *dir, const analysis *A, const analysis_result *R,
                         const output_meta *meta, char *err, size_t errlen);

#endif
