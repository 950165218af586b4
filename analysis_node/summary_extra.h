/* summary_extra.h - what analysis_node adds to the averages before writing them: Eq. 24 at
 * the run's parameters against the measured packing, and the window checks of the headline estimates (window.h) with their warnings. */
#ifndef EPI_ANALYSIS_SUMMARY_EXTRA_H
#define EPI_ANALYSIS_SUMMARY_EXTRA_H

#include <stdio.h>

#include "analysis.h"
#include "output.h"
#include "params.h"
#include "window.h"

typedef struct {
  analysis_window window;
} summary_extra;

/* Fill ex from A and its summary; p and zeta are the parameters in force (p NULL: no PARAMS
 * seen, the Eq. 24 values are NaN).  Points meta's window at ex and sets its
 * k0_hexagon and k0_effective.  Returns 0, or -1 when out of memory. */
int summary_extra_compute(summary_extra *ex, const analysis *A, const analysis_result *R,
                          const epi_params *p, double zeta, output_meta *meta);
/* The warnings, one line each, "analysis_node: warning: ..." */
void summary_extra_print_warnings(const summary_extra *ex, FILE *f);

#endif
