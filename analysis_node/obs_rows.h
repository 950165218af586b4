/* obs_rows.h - the hooks of the shipped per-row observables (their table: observables.h).
 * Included through observables.h, by observables.c only. */
#ifndef EPI_ANALYSIS_OBS_ROWS_H
#define EPI_ANALYSIS_OBS_ROWS_H

#include <math.h>

#include "analysis.h"

/* ---- per state ---------------------------------------------------------------------- */

static inline void obs_n_cells(const analysis_obs_state *s, double *v)
{
  for (int r = 0; r < s->nr; r++) v[r] = 0.0;
  for (size_t c = 0; c < s->m->nc; c++)
    if (s->rows->row[c] >= 1 && s->rows->row[c] <= s->nr) v[s->rows->row[c] - 1] += 1.0;
}
/* the row means of one of the per-cell measures of analysis_obs_state */
#define OBS_CELL_MEAN(name, field)                                   \
  static inline void obs_##name(const analysis_obs_state *s, double *v) \
  {                                                                  \
    analysis_obs_cell_mean(s, s->field, v);                          \
  }
OBS_CELL_MEAN(traction, tr)
OBS_CELL_MEAN(offset, off)
OBS_CELL_MEAN(offset_normal, offn)
OBS_CELL_MEAN(offset_parallel, offp)
OBS_CELL_MEAN(cos2theta, cos2)
OBS_CELL_MEAN(abscos, absc)
OBS_CELL_MEAN(aspect, asp)
#undef OBS_CELL_MEAN
/* sigma(r) = sum of Tr from the edge (Eq. 26) for this state: the error bar's series */
static inline void obs_stress(const analysis_obs_state *s, double *v)
{
  analysis_obs_cell_mean(s, s->tr, v);
  epi_rows_cumsum(v, s->nr, v);
}
static inline void obs_tension(const analysis_obs_state *s, double *v)
{
  analysis_obs_junction_mean(s, s->T, v, NULL);
}
static inline void obs_n_junctions(const analysis_obs_state *s, double *v)
{
  analysis_obs_junction_mean(s, NULL, NULL, v);
}

/* ---- at the end --------------------------------------------------------------------- */

/* Cells per row: the mean over all states, the states without the row counted 0. */
static inline void obs_end_count_all(const analysis_obs_end *e, analysis_value *out)
{
  for (int r = 0; r < e->R->nrows; r++) {
    double sum = 0.0;
    for (size_t i = 0; i < e->series[r].n; i++) sum += e->series[r].v[i];
    out[r].v = (double)lround(sum / (double)e->A->states);
    out[r].sem = out[r].tau = NAN;
  }
}

/* The mean of the nonzero values (0 when there are none): the junctions of a row per state
 * over the states in which the row had junctions, i.e. over the states its tension averages.
 * A mean over all states made a row that existed in a few states only (the first states of
 * an island, before it rounds off its lattice corners) report n_junctions 0 beside a
 * tension, after rounding. */
static inline void obs_end_count_nonzero(const analysis_obs_end *e, analysis_value *out)
{
  for (int r = 0; r < e->R->nrows; r++) {
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < e->series[r].n; i++)
      if (e->series[r].v[i] != 0.0) {
        sum += e->series[r].v[i];
        n++;
      }
    out[r].v = (double)lround(n ? sum / (double)n : 0.0);
    out[r].sem = out[r].tau = NAN;
  }
}

/* Eq. 26 on the averaged profile, so that stress is exactly the cumulative sum of the
 * reported traction; its error bar comes from the per-state sigma series. */
static inline void obs_end_stress(const analysis_obs_end *e, analysis_value *out)
{
  analysis_obs_end_mean(e, out);
  double sum = 0.0;
  for (int r = 0; r < e->R->nrows; r++) {
    sum += e->R->row[AQ_traction][r].v;
    out[r].v = sum;
  }
}

#endif
