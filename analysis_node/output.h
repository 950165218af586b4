/* output.h - analysis results to files: DIR/profile.csv and DIR/summary.yaml. */
#ifndef EPI_ANALYSIS_OUTPUT_H
#define EPI_ANALYSIS_OUTPUT_H

#include <stddef.h>
#include <stdint.h>

#include "analysis.h"
#include "epi_profile_t.h"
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

/* The header line of profile.csv (the column order of issue 4). */
#define OUTPUT_CSV_HEADER                                                                     \
  "row,n_cells,traction,traction_sem,stress,stress_sem,offset,offset_normal,offset_parallel," \
  "cos2theta,abscos,tension,tension_sem,n_junctions,cos2theta_sem,abscos_sem,aspect,aspect_sem"

/* Write DIR/profile.csv (a commented header of "# " lines first: provenance.h, with the
 * columns' units; then the column line and one line per row; NaN as "nan"; the Fig. 4e errors and aspect
 * ratio appended after the columns of issue 4) and DIR/summary.yaml (libyaml
 * emitter).  Files are written to a temporary name and renamed, so a reader never sees a
 * half-written file.  Returns 0 or -1 with a message. */
int output_write_profile_csv(const char *dir, const epi_profile_t *prof, const output_meta *meta,
                             char *err, size_t errlen);
int output_write_summary(const char *dir, const analysis *A, const epi_profile_t *prof,
                         const analysis_summary *sum, const output_meta *meta, char *err,
                         size_t errlen);

#endif
