/* obs_tissue.h - the hooks of the shipped per-tissue observables (their table:
 * observables.h).  Included through observables.h, by observables.c only. */
#ifndef EPI_ANALYSIS_OBS_TISSUE_H
#define EPI_ANALYSIS_OBS_TISSUE_H

#include <math.h>
#include <string.h>

#include "analysis.h"

/* ---- per state ---------------------------------------------------------------------- */

static inline void obs_mean_tension(const analysis_obs_state *s, double *v)
{
  double all = 0.0;
  for (size_t i = 0; i < s->nj; i++) all += s->T[i];
  v[0] = s->nj ? all / (double)s->nj : NAN;
}
static inline void obs_bulk_tension(const analysis_obs_state *s, double *v)
{
  double bulk = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < s->nj; i++)
    if (s->jrow[i] > 1) {
      bulk += s->T[i];
      n++;
    }
  v[0] = n ? bulk / (double)n : NAN;
}
static inline void obs_positive_fraction(const analysis_obs_state *s, double *v)
{
  size_t npos = 0;
  for (size_t i = 0; i < s->nj; i++) npos += s->T[i] > 0.0;
  v[0] = s->nj ? (double)npos / (double)s->nj : NAN;
}
/* this state's fraction (the window checks its series; the reported one is pooled) */
static inline void obs_hexagon_fraction(const analysis_obs_state *s, double *v)
{
  epi_polygon_stats ps;
  epi_polygon_stats_init(&ps);
  epi_polygon_stats_add_mesh(&ps, s->m);
  v[0] = ps.total ? (double)ps.count[6] / (double)ps.total : NAN;
}

/* ---- at the end --------------------------------------------------------------------- */

static inline void obs_end_fd_max(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = e->A->fd_n ? e->A->fd_max_diff : NAN;
}
static inline void obs_end_fd_mean(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = e->A->fd_n ? e->A->fd_sum_diff / (double)e->A->fd_n : NAN;
}
static inline void obs_end_fd_n(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = (double)e->A->fd_n;
}
static inline void obs_end_fd_unconverged(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = (double)e->A->fd_unconverged;
}
static inline void obs_end_hexagon_fraction(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = epi_polygon_stats_fraction(&e->A->poly, 6);
}
/* the classes present, NaN for the others */
static inline void obs_by_sides(const epi_polygon_stats *ps, int ratio, analysis_tissue_value *o)
{
  for (int n = 0; n <= EPI_MAX_SIDES; n++)
    if (ps->count[n])
      o->by_sides[n] = ratio ? epi_polygon_stats_area_ratio(ps, n) : epi_polygon_stats_fraction(ps, n);
}
static inline void obs_end_polygon_fraction(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_by_sides(&e->A->poly, 0, o);
}
static inline void obs_end_area_ratio(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_by_sides(&e->A->poly, 1, o);
}
static inline void obs_end_interior_cells(const analysis_obs_end *e, analysis_tissue_value *o)
{
  const analysis_remodel *R = &e->A->remodel;
  o->v = R->states ? (double)R->interior.total / (double)R->states : NAN;
}
static inline void obs_end_interior_hexagon_fraction(const analysis_obs_end *e,
                                                     analysis_tissue_value *o)
{
  o->v = epi_polygon_stats_fraction(&e->A->remodel.interior, 6);
}
static inline void obs_end_interior_polygon_fraction(const analysis_obs_end *e,
                                                     analysis_tissue_value *o)
{
  obs_by_sides(&e->A->remodel.interior, 0, o);
}
static inline void obs_end_removals(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = analysis_remodel_rate(&e->A->remodel, REMODEL_REMOVALS);
}
static inline void obs_end_t1(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = analysis_remodel_rate(&e->A->remodel, REMODEL_T1);
}
static inline void obs_end_shape_index(const analysis_obs_end *e, analysis_tissue_value *o)
{
  double sd;
  epi_polygon_stats_shape(&e->A->poly, &o->v, &sd);
}
static inline void obs_end_shape_index_sd(const analysis_obs_end *e, analysis_tissue_value *o)
{
  double mean;
  epi_polygon_stats_shape(&e->A->poly, &mean, &o->v);
}
static inline epi_lewis_fit obs_lewis(const analysis_obs_end *e)
{
  epi_lewis_fit f;
  memset(&f, 0, sizeof f);
  epi_polygon_stats_lewis(&e->A->poly, ANALYSIS_LEWIS_MIN_COUNT, &f);
  return f;
}
static inline void obs_end_lewis_slope(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = obs_lewis(e).slope;
}
static inline void obs_end_lewis_slope_err(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = obs_lewis(e).slope_err;
}
static inline void obs_end_lewis_intercept(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = obs_lewis(e).intercept;
}
static inline void obs_end_lewis_classes(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = (double)obs_lewis(e).npoints;
}
/* row r (1-based) of a per-row observable, NaN without that row */
static inline void obs_pick(const analysis_obs_end *e, int q, int r, analysis_tissue_value *o)
{
  o->v = r >= 1 && r <= e->R->nrows ? e->R->row[q][r - 1].v : NAN;
  o->sem = r >= 1 && r <= e->R->nrows ? e->R->row[q][r - 1].sem : NAN;
}
static inline void obs_end_edge_traction(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_pick(e, AQ_traction, 1, o);
}
static inline void obs_end_center_row(const analysis_obs_end *e, analysis_tissue_value *o)
{
  o->v = e->R->center_row;
}
static inline void obs_end_center_traction(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_pick(e, AQ_traction, e->R->center_row, o);
}
static inline void obs_end_center_stress(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_pick(e, AQ_stress, e->R->center_row, o);
}
static inline void obs_end_center_tension(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_pick(e, AQ_tension, e->R->center_row, o);
}
/* Fig. 4e, row 1: only when there are rows */
static inline void obs_end_edge_cos2theta(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_pick(e, AQ_cos2theta, 1, o);
  o->absent = e->R->nrows == 0;
}
static inline void obs_end_edge_abscos(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_pick(e, AQ_abscos, 1, o);
  o->absent = e->R->nrows == 0;
}
static inline void obs_end_edge_aspect(const analysis_obs_end *e, analysis_tissue_value *o)
{
  obs_pick(e, AQ_aspect, 1, o);
  o->absent = e->R->nrows == 0;
}

#endif
