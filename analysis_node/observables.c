/* observables.c - the tables of observables.h, with their hooks (the headers listed at the
 * end of observables.h: obs_rows.h, obs_tissue.h). */
#define ANALYSIS_OBS_HOOKS
#include "observables.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis.h"

#define ROW(name, unit, per_state, at_end, flags) {#name, unit, per_state, at_end, flags},
const analysis_row_observable analysis_observables_row[AQ_N] = {ANALYSIS_OBS_ROWS(ROW)};
const analysis_tissue_observable analysis_observables_tissue[AT_N] = {ANALYSIS_OBS_TISSUE(ROW)};
#undef ROW

void analysis_obs_end_mean(const analysis_obs_end *e, analysis_value *out)
{
  for (int r = 0; r < e->R->nrows; r++)
    analysis_series_stats(&e->series[r], &out[r].v, &out[r].sem, &out[r].tau);
}

void analysis_obs_end_tissue_mean(const analysis_obs_end *e, analysis_tissue_value *out)
{
  analysis_series_stats(&e->series[0], &out->v, &out->sem, &out->tau);
}

void analysis_obs_cell_mean(const analysis_obs_state *s, const double *per_cell, double *v)
{
  epi_rows_mean(s->rows, per_cell, v, s->count);
}

void analysis_obs_junction_mean(const analysis_obs_state *s, const double *per_junction,
                                double *v, double *count)
{
  double *n = count ? count : s->scratch; /* nr <= nc */
  for (int r = 0; r < s->nr; r++) {
    n[r] = 0.0;
    if (v) v[r] = 0.0;
  }
  for (size_t i = 0; i < s->nj; i++) {
    int jr = s->jrow[i];
    if (jr < 1) continue;
    if (v) v[jr - 1] += per_junction[i];
    n[jr - 1] += 1.0;
  }
  if (v)
    for (int r = 0; r < s->nr; r++) v[r] = n[r] > 0 ? v[r] / n[r] : NAN;
}

int analysis_observables_columns(analysis_column *cols)
{
  int k = 0;
  for (int q = 0; q < AQ_N; q++) {
    const analysis_row_observable *o = &analysis_observables_row[q];
    cols[k++] = (analysis_column){q, 0};
    if ((o->flags & ANALYSIS_OBS_SEM_APPENDED) == ANALYSIS_OBS_SEM) cols[k++] = (analysis_column){q, 1};
    if (strcmp(o->name, ANALYSIS_OBS_APPENDED_AFTER) == 0)
      for (int a = 0; a < AQ_N; a++)
        if ((analysis_observables_row[a].flags & ANALYSIS_OBS_SEM_APPENDED) ==
            ANALYSIS_OBS_SEM_APPENDED)
          cols[k++] = (analysis_column){a, 1};
  }
  return k;
}

void analysis_column_name(const analysis_column *c, char *buf, size_t len)
{
  snprintf(buf, len, "%s%s", analysis_observables_row[c->q].name, c->sem ? "_sem" : "");
}
