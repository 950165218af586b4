/* run_one.h - run one run of a sweep (run_one.c has how completion is recorded). */
#ifndef EPI_SWEEP_RUN_ONE_H
#define EPI_SWEEP_RUN_ONE_H

#include "spec.h"

/* 1 when DIR/complete matches the run's configuration now, 0 when not, -1 on error. */
int epi_sweep_run_is_complete(const epi_sweep_spec *sp, size_t run, char *err, size_t errlen);

/* The first half of a run, where the spec is: unless `run` is complete (*skipped = 1), write
 * DIR/config.yaml (the run's whole configuration) and DIR/pending (the marker to be, with the
 * analysis window), so that DIR alone is enough to run it, on another host too.  0, or -1. */
int epi_sweep_run_prepare(const epi_sweep_spec *sp, size_t run, int *skipped, char *err,
                          size_t errlen);

/* The second half: sim_node on DIR/config.yaml into DIR/run.lcmlog, analysis_node over the
 * window of DIR/pending, then DIR/pending renamed to DIR/complete.  dir may be relative.
 * Returns 0, 1 when a program failed (err names it and its log; DIR/failed holds the same),
 * -1 when it could not be started (no DIR/pending, disk). */
int epi_sweep_run_dir(const char *dir, const char *bindir, char *err, size_t errlen);

/* Run `run` with sim_node and analysis_node from bindir, unless it is complete (*skipped = 1).
 * (prepare, then run_dir.)  Returns 0 (done or skipped), 1 when the run failed (err names the program and its log,
 * DIR/failed holds the same), -1 when it could not be started (bad index, disk). */
int epi_sweep_run_one(const epi_sweep_spec *sp, size_t run, const char *bindir, int *skipped,
                      char *err, size_t errlen);

#endif
