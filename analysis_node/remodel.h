/* remodel.h - how far the sampled window's topology is relaxed and how fast it still
 * changes (issue 10; docs/model.md "Remodelled scenes"; docs/analysis.md):
 *   - the polygon distribution of the interior cells (no free edge), beside the all-cell
 *     one of analysis.h;
 *   - junction removals and T1s per cell per 1000 cycles over the window, from the
 *     cumulative MC counters the states carry (types v2: mc.accepted.collapse, mc.t1):
 *     (last - first) * 1000 / (cells x (last cycle - first cycle)) over the states added.
 *     A v1 state has no counters: the rates are then NaN.
 */
#ifndef EPI_ANALYSIS_REMODEL_H
#define EPI_ANALYSIS_REMODEL_H

#include <stdint.h>

#include "epi_state_t.h"
#include "mesh.h"
#include "polygon_stats.h"

enum { REMODEL_REMOVALS, REMODEL_T1, REMODEL_N };

typedef struct {
  epi_polygon_stats interior;
  int64_t states, with_counters; /* states added, and those that carried both counters */
  int64_t cycle[2];              /* first and last state with counters */
  int64_t count[2][REMODEL_N];   /* their counter values */
  int64_t ncells;
} analysis_remodel;

void analysis_remodel_init(analysis_remodel *R);
/* Add one state (its mesh m, already validated). */
void analysis_remodel_add(analysis_remodel *R, const epi_state_t *msg, const epi_mesh *m);
/* Rate of REMODEL_REMOVALS or REMODEL_T1 per cell per 1000 cycles over the states added;
 * NaN unless every state carried the counters and they span at least one cycle. */
double analysis_remodel_rate(const analysis_remodel *R, int which);

#endif
