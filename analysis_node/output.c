#include "output.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <yaml.h>

#include "yaml_out.h"

/* %.12g keeps the files readable; identical inputs still give identical text. */
static void fmt_num(char *buf, size_t len, double v)
{
  if (isnan(v)) snprintf(buf, len, "nan");
  else snprintf(buf, len, "%.12g", v);
}

static FILE *open_tmp(const char *dir, const char *name, char *tmp, char *final, size_t len,
                      char *err, size_t errlen)
{
  snprintf(final, len, "%s/%s", dir, name);
  snprintf(tmp, len, "%s/.%s.tmp", dir, name);
  FILE *f = fopen(tmp, "w");
  if (!f) snprintf(err, errlen, "%s: cannot write: %s", tmp, strerror(errno));
  return f;
}

static int close_rename(FILE *f, const char *tmp, const char *final, char *err, size_t errlen)
{
  int bad = ferror(f);
  if (fclose(f) != 0 || bad) {
    snprintf(err, errlen, "%s: write error: %s", tmp, strerror(errno));
    return -1;
  }
  if (rename(tmp, final) != 0) {
    snprintf(err, errlen, "%s: cannot rename to %s: %s", tmp, final, strerror(errno));
    return -1;
  }
  return 0;
}

int output_write_profile_csv(const char *dir, const epi_profile_t *prof, char *err, size_t errlen)
{
  char tmp[4096], final[4096];
  FILE *f = open_tmp(dir, "profile.csv", tmp, final, sizeof tmp, err, errlen);
  if (!f) return -1;
  fprintf(f, "%s\n", OUTPUT_CSV_HEADER);
  for (int r = 0; r < prof->nrows; r++) {
    const double v[] = {prof->traction[r],        prof->traction_sem[r], prof->stress[r],
                        prof->stress_sem[r],      prof->offset[r],       prof->offset_normal[r],
                        prof->offset_parallel[r], prof->cos2theta[r],    prof->abscos[r],
                        prof->tension[r],         prof->tension_sem[r]};
    fprintf(f, "%d,%d", r + 1, prof->n_cells[r]);
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
      char b[40];
      fmt_num(b, sizeof b, v[i]);
      fprintf(f, ",%s", b);
    }
    fprintf(f, ",%d\n", prof->n_junctions[r]);
  }
  return close_rename(f, tmp, final, err, errlen);
}

/* ---- YAML through the libyaml emitter ------------------------------------------------- */

static int y_write(void *data, unsigned char *buffer, size_t size)
{
  return fwrite(buffer, 1, size, (FILE *)data) == size;
}

/* key: value pairs of summary.yaml: keys plain, strings double-quoted, numbers plain */
static void y_key(epi_yaml_out *w, const char *key)
{
  epi_yaml_out_scalar(w, key, YAML_PLAIN_SCALAR_STYLE);
}
static void y_str(epi_yaml_out *w, const char *key, const char *val)
{
  y_key(w, key);
  epi_yaml_out_scalar(w, val ? val : "", YAML_DOUBLE_QUOTED_SCALAR_STYLE);
}
static void y_num(epi_yaml_out *w, const char *key, double v)
{
  char b[40];
  if (isnan(v)) snprintf(b, sizeof b, ".nan");
  else if (isinf(v)) snprintf(b, sizeof b, v > 0 ? ".inf" : "-.inf");
  else snprintf(b, sizeof b, "%.12g", v);
  y_key(w, key);
  epi_yaml_out_scalar(w, b, YAML_PLAIN_SCALAR_STYLE);
}
static void y_int(epi_yaml_out *w, const char *key, long long v)
{
  char b[32];
  snprintf(b, sizeof b, "%lld", v);
  y_key(w, key);
  epi_yaml_out_scalar(w, b, YAML_PLAIN_SCALAR_STYLE);
}

/* key: {n: fraction of cells with n sides} over the classes present */
static void y_polygon_fractions(epi_yaml_out *w, const char *key, const epi_polygon_stats *ps)
{
  y_key(w, key);
  epi_yaml_out_map(w, 1, 0);
  for (int n = 0; n <= EPI_MAX_SIDES; n++)
    if (ps->count[n]) {
      char k[8];
      snprintf(k, sizeof k, "%d", n);
      y_num(w, k, epi_polygon_stats_fraction(ps, n));
    }
  epi_yaml_out_map(w, 0, 0);
}

/* the interior cells' topology and the remodelling rates of the window (remodel.h) */
static void y_remodel(epi_yaml_out *w, const analysis_remodel *R)
{
  y_num(w, "interior_cells", R->states ? (double)R->interior.total / (double)R->states : NAN);
  y_num(w, "interior_hexagon_fraction", epi_polygon_stats_fraction(&R->interior, 6));
  y_polygon_fractions(w, "interior_polygon_fraction", &R->interior);
  y_num(w, "junction_removals_per_cell_per_1000", analysis_remodel_rate(R, REMODEL_REMOVALS));
  y_num(w, "t1_per_cell_per_1000", analysis_remodel_rate(R, REMODEL_T1));
}

int output_write_summary(const char *dir, const analysis *A, const epi_profile_t *prof,
                         const analysis_summary *s, const output_meta *meta, char *err,
                         size_t errlen)
{
  char tmp[4096], final[4096];
  FILE *f = open_tmp(dir, "summary.yaml", tmp, final, sizeof tmp, err, errlen);
  if (!f) return -1;
  yaml_emitter_t em;
  epi_yaml_out w = {&em, yaml_emitter_initialize(&em)};
  if (w.ok) {
    yaml_emitter_set_output(&em, y_write, f);
    yaml_emitter_set_width(&em, 100);
  }
  epi_yaml_out_doc(&w, 1);
  epi_yaml_out_map(&w, 1, 0);
  y_str(&w, "scene", meta->scene);
  y_str(&w, "run_id", meta->run_id);
  y_int(&w, "cycles_analyzed", A->states);
  y_int(&w, "first_cycle", A->first_cycle);
  y_int(&w, "last_cycle", A->last_cycle);
  y_int(&w, "from_cycle", meta->from_cycle);
  y_int(&w, "burn_in_states", meta->burn_in);
  y_int(&w, "dropped", meta->dropped);
  y_int(&w, "rejected", meta->rejected);
  y_int(&w, "other_run_messages", meta->other_run);
  if (meta->input_error && meta->input_error[0]) y_str(&w, "input_error", meta->input_error);
  y_int(&w, "rows", prof->nrows);
  y_num(&w, "mean_tension", s->mean_tension);
  y_num(&w, "mean_tension_sem", s->mean_tension_sem);
  y_num(&w, "mean_tension_tau_int", s->mean_tension_tau);
  y_num(&w, "bulk_tension", s->bulk_tension);
  y_num(&w, "bulk_tension_sem", s->bulk_tension_sem);
  y_num(&w, "tension_positive_fraction", s->positive_fraction);
  y_num(&w, "tension_positive_fraction_sem", s->positive_fraction_sem);
  y_num(&w, "tension_fd_max_abs_diff", s->fd_max_diff);
  y_num(&w, "tension_fd_mean_abs_diff", s->fd_mean_diff);
  y_int(&w, "tension_fd_junctions", (long long)s->fd_n);
  y_int(&w, "tension_fd_unconverged", (long long)s->fd_unconverged);
  y_num(&w, "hexagon_fraction", s->hexagon_fraction);
  y_polygon_fractions(&w, "polygon_fraction", &A->poly);
  y_key(&w, "area_ratio");
  epi_yaml_out_map(&w, 1, 0);
  for (int n = 0; n <= EPI_MAX_SIDES; n++)
    if (A->poly.count[n]) {
      char k[8];
      snprintf(k, sizeof k, "%d", n);
      y_num(&w, k, epi_polygon_stats_area_ratio(&A->poly, n));
    }
  epi_yaml_out_map(&w, 0, 0);
  y_remodel(&w, &A->remodel);
  y_num(&w, "shape_index", s->shape_index);
  y_num(&w, "shape_index_sd", s->shape_index_sd);
  y_num(&w, "lewis_slope", s->lewis.slope);
  y_num(&w, "lewis_slope_err", s->lewis.slope_err);
  y_num(&w, "lewis_intercept", s->lewis.intercept);
  y_int(&w, "lewis_classes", (long long)s->lewis.npoints);
  y_num(&w, "edge_traction", s->edge_traction);
  y_int(&w, "center_row", s->center_row);
  y_num(&w, "center_traction", s->center_traction);
  y_num(&w, "center_traction_sem", s->center_traction_sem);
  y_num(&w, "center_stress", s->center_stress);
  y_num(&w, "center_stress_sem", s->center_stress_sem);
  y_num(&w, "center_tension", s->center_tension);
  y_num(&w, "center_tension_sem", s->center_tension_sem);
  epi_yaml_out_map(&w, 0, 0);
  epi_yaml_out_doc(&w, 0);
  int ok = w.ok;
  if (!ok) snprintf(err, errlen, "%s: YAML emitter: %s", tmp, em.problem ? em.problem : "error");
  yaml_emitter_delete(&em);
  if (!ok) {
    fclose(f);
    return -1;
  }
  return close_rename(f, tmp, final, err, errlen);
}
