/* collect.h - gather a sweep's results into tables (collect.c has the columns). */
#ifndef EPI_SWEEP_COLLECT_H
#define EPI_SWEEP_COLLECT_H

#include <stdio.h>

#include "spec.h"

/* Write OUT/runs.csv, OUT/points.csv and OUT/profiles.csv from the complete runs; report
 * each run that is not complete (with its index and log) on report.  Returns 0 when every
 * run was complete, 1 when some were not (the tables then hold the others), -1 on error. */
int epi_sweep_collect(const epi_sweep_spec *sp, FILE *report, char *err, size_t errlen);

#endif
