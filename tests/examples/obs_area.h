/* obs_area.h - the worked example of docs/contributing.md, "Add an observable": the mean
 * apical cell area per row from the free edge, with its error column, and the mean cell
 * area of the tissue, a per-tissue observable, with its standard error.  Not part of
 * analysis_node: CI builds analysis_node a second time with this observable registered
 * (CMakeLists.txt, "worked examples") and tests/examples/test_obs_area.sh checks its column
 * in profile.csv and PROFILE against the cells' areas that the Python reader computes.
 *
 * In the tree this file would be analysis_node/obs_area.h, registered by one line
 *   X(area, "apical cell area (model area)", obs_area, analysis_obs_end_mean, ANALYSIS_OBS_SEM)
 * in ANALYSIS_OBS_ROWS (analysis_node/observables.h), one in ANALYSIS_OBS_TISSUE for
 * mean_area, and its #include in the hooks' list at the end of observables.h; the example
 * build does the same through ANALYSIS_OBS_EXTRA_ROWS and _TISSUE (the last lines below). */
#ifndef EPI_ANALYSIS_OBS_AREA_H
#define EPI_ANALYSIS_OBS_AREA_H

#include <math.h>

/* Per state: the row means of the cells' areas (the mesh keeps them, model/mesh.h); the
 * default end hook averages the states and gives the blocked standard error. */
static inline void obs_area(const analysis_obs_state *s, double *v)
{
  for (size_t c = 0; c < s->m->nc; c++) s->scratch[c] = s->m->cell[c].area;
  analysis_obs_cell_mean(s, s->scratch, v);
}

/* Per state, for the tissue: the mean area over all its cells. */
static inline void obs_mean_area(const analysis_obs_state *s, double *v)
{
  double sum = 0.0;
  for (size_t c = 0; c < s->m->nc; c++) sum += s->m->cell[c].area;
  v[0] = s->m->nc ? sum / (double)s->m->nc : NAN;
}

#define ANALYSIS_OBS_EXTRA_ROWS(X) \
  X(area, "apical cell area (model area)", obs_area, analysis_obs_end_mean, ANALYSIS_OBS_SEM)
#define ANALYSIS_OBS_EXTRA_TISSUE(X)                                                   \
  X(mean_area, "mean apical cell area (model area)", obs_mean_area,                    \
    analysis_obs_end_tissue_mean, ANALYSIS_OBS_SEM)

#endif
