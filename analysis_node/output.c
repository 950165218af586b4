#include "output.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <yaml.h>

#include "safe_file.h"

#include "yaml_out.h"

/* %.12g keeps the files readable; identical inputs still give identical text. */
static void fmt_num(char *buf, size_t len, double v)
{
  if (isnan(v)) snprintf(buf, len, "nan");
  else snprintf(buf, len, "%.12g", v);
}

/* DIR/name through a fresh temporary file (io/safe_file.h): a full disk or any failed write
 * is an error naming the file, and an earlier DIR/name is only replaced by a complete one. */
static FILE *open_out(const char *dir, const char *name, epi_safe_file *f, char *err,
                      size_t errlen)
{
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return epi_safe_file_open_path(f, path, err, errlen) ? NULL : f->fp;
}

static int close_out(epi_safe_file *f, int ok, char *err, size_t errlen)
{
  if (ok) return epi_safe_file_commit(f, EPI_SAFE_REPLACE, err, errlen);
  epi_safe_file_abort(f);
  return -1;
}

int output_write_profile_csv(const char *dir, const analysis_result *R, const output_meta *meta,
                             char *err, size_t errlen)
{
  epi_safe_file sf;
  FILE *f = open_out(dir, "profile.csv", &sf, err, errlen);
  if (!f) return -1;
  if (meta->prov)
    provenance_write_csv_header(meta->prov, meta->only_revision, meta->run_id, meta->instance, f);
  /* the units, one line per observable (the model is dimensionless, MODEL.md: lengths,
   * forces and stresses are in the model's units, set by a0, J, lambda and K) */
  fprintf(f, "# units: row = cell rows from the free edge (1 = the edge cells); nan = no value\n");
  for (int q = 0; q < AQ_N; q++) {
    const analysis_row_observable *o = &analysis_observables_row[q];
    if (o->flags & ANALYSIS_OBS_SEM) fprintf(f, "# units: %s, %s_sem = %s\n", o->name, o->name, o->unit);
    else fprintf(f, "# units: %s = %s\n", o->name, o->unit);
  }
  analysis_column cols[2 * AQ_N];
  const int nc = analysis_observables_columns(cols);
  fprintf(f, "row");
  for (int k = 0; k < nc; k++) {
    char name[96];
    analysis_column_name(&cols[k], name, sizeof name);
    fprintf(f, ",%s", name);
  }
  fputc('\n', f);
  for (int r = 0; r < R->nrows; r++) {
    fprintf(f, "%d", r + 1);
    for (int k = 0; k < nc; k++) {
      const analysis_value *v = &R->row[cols[k].q][r];
      char b[40];
      if (analysis_observables_row[cols[k].q].flags & ANALYSIS_OBS_INT) snprintf(b, sizeof b, "%d", (int)v->v);
      else fmt_num(b, sizeof b, cols[k].sem ? v->sem : v->v);
      fprintf(f, ",%s", b);
    }
    fputc('\n', f);
  }
  return close_out(&sf, 1, err, errlen);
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
/* Text that came from the bus (run ids, instances, problems quoting them) may be any bytes,
 * cut anywhere: YAML takes only UTF-8, so bytes outside printable ASCII are written as
 * \xNN (the text stays readable and the file valid). */
static void y_text(epi_yaml_out *w, const char *val)
{
  char buf[4 * 700 + 1];
  size_t k = 0;
  for (const unsigned char *p = (const unsigned char *)(val ? val : ""); *p && k + 5 < sizeof buf; p++) {
    if (*p >= 0x20 && *p < 0x7f) buf[k++] = (char)*p;
    else k += (size_t)snprintf(buf + k, sizeof buf - k, "\\x%02x", *p);
  }
  buf[k] = 0;
  epi_yaml_out_scalar(w, buf, YAML_DOUBLE_QUOTED_SCALAR_STYLE);
}

static void y_str(epi_yaml_out *w, const char *key, const char *val)
{
  y_key(w, key);
  y_text(w, val);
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

/* Eq. 24 against the packing, the headline estimates' window checks, warnings. */
static void write_summary_extra(epi_yaml_out *w, const output_meta *meta)
{
  y_num(w, "k0_hexagon", meta->k0_hexagon);
  y_num(w, "k0_effective", meta->k0_effective);
  const analysis_window *win = meta->window;
  if (!win) return;
  y_num(w, "cycles_per_state", win->cycles_per_state);
  for (int i = 0; i < AH_N; i++) {
    const analysis_headline *h = &win->h[i];
    if (h->n == 0) continue;
    char k[96];
#define KEY(suffix) (snprintf(k, sizeof k, "%s_%s", h->name, suffix), k)
    /* the other estimates have their _sem among the profile's numbers */
    if (i == AH_HEXAGON_FRACTION || i == AH_EDGE_TRACTION) y_num(w, KEY("sem"), h->sem);
    y_num(w, KEY("tau_int_states"), h->tau_int);
    y_num(w, KEY("tau_int_cycles"), h->tau_cycles);
    y_int(w, KEY("burn_in_states"), (long long)h->burn_in_states);
    y_int(w, KEY("burn_in_cycle"), (long long)h->burn_in_cycle);
    y_num(w, KEY("burn_in_z"), h->burn_in_z);
    y_num(w, KEY("stationarity_z"), h->stationarity_z);
#undef KEY
  }
  y_int(w, "suggested_from_cycle", (long long)win->suggested_from_cycle);
  y_key(w, "warnings");
  epi_yaml_out_seq(w, 1, 0);
  for (int i = 0; i < win->nwarnings; i++)
    epi_yaml_out_scalar(w, win->warnings[i], YAML_DOUBLE_QUOTED_SCALAR_STYLE);
  epi_yaml_out_seq(w, 0, 0);
}

/* One per-tissue observable (observables.h): NAME: value, then NAME_sem and NAME_tau_int
 * when it has them; a map {n: value} over the polygon classes present for a BY_SIDES one. */
static void y_tissue(epi_yaml_out *w, const analysis_tissue_observable *o,
                     const analysis_tissue_value *v)
{
  if (v->absent) return;
  char k[96];
  if (o->flags & ANALYSIS_OBS_BY_SIDES) {
    y_key(w, o->name);
    epi_yaml_out_map(w, 1, 0);
    for (int n = 0; n <= EPI_MAX_SIDES; n++)
      if (!isnan(v->by_sides[n])) {
        snprintf(k, sizeof k, "%d", n);
        y_num(w, k, v->by_sides[n]);
      }
    epi_yaml_out_map(w, 0, 0);
    return;
  }
  if (o->flags & ANALYSIS_OBS_INT) y_int(w, o->name, (long long)v->v);
  else y_num(w, o->name, v->v);
  if (o->flags & ANALYSIS_OBS_SEM) y_num(w, (snprintf(k, sizeof k, "%s_sem", o->name), k), v->sem);
  if (o->flags & ANALYSIS_OBS_TAU) y_num(w, (snprintf(k, sizeof k, "%s_tau_int", o->name), k), v->tau);
}

int output_write_summary(const char *dir, const analysis *A, const analysis_result *R,
                         const output_meta *meta, char *err, size_t errlen)
{
  epi_safe_file sf;
  FILE *f = open_out(dir, "summary.yaml", &sf, err, errlen);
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
  if (meta->instance && meta->instance[0]) y_str(&w, "instance", meta->instance);
  y_int(&w, "cycles_analyzed", A->states);
  y_int(&w, "first_cycle", A->first_cycle);
  y_int(&w, "last_cycle", A->last_cycle);
  y_int(&w, "from_cycle", meta->from_cycle);
  y_int(&w, "burn_in_states", meta->burn_in);
  y_int(&w, "dropped", meta->dropped);
  if (meta->stream) { /* issue 15: every state accounted for */
    y_int(&w, "states_published", stream_account_published(meta->stream));
    y_int(&w, "states_received", meta->stream->received);
    y_int(&w, "states_analysed", meta->stream->analysed);
    y_int(&w, "states_lost", meta->stream->lost);
    y_int(&w, "states_unanalysed", meta->stream->unanalysed);
    /* false: no end-of-run count from sim_node (io/end_of_run.h), states_lost a lower bound */
    y_key(&w, "end_of_run_seen");
    epi_yaml_out_scalar(&w, meta->stream->end_seen ? "true" : "false", YAML_PLAIN_SCALAR_STYLE);
    if (!meta->stream->counted_all) y_str(&w, "states_counted", "incomplete: the queue was not counted to its end");
  }
  y_int(&w, "rejected", meta->rejected);
  if (meta->rejected > 0) y_int(&w, "first_rejected_cycle", meta->first_rejected_cycle);
  y_int(&w, "other_run_messages", meta->other_run);
  if (meta->other_instance > 0) {
    y_int(&w, "other_instance_messages", meta->other_instance);
    y_key(&w, "other_instances");
    epi_yaml_out_seq(&w, 1, 1);
    for (int i = 0; i < meta->n_others; i++)
      y_text(&w, meta->others[i]);
    epi_yaml_out_seq(&w, 0, 1);
  }
  if (meta->input_error && meta->input_error[0]) y_str(&w, "input_error", meta->input_error);
  y_int(&w, "rows", R->nrows);
  for (int t = 0; t < AT_N; t++) y_tissue(&w, &analysis_observables_tissue[t], &R->tissue[t]);
  write_summary_extra(&w, meta);
  if (meta->other_revision > 0) y_int(&w, "other_revision_states", (long long)meta->other_revision);
  if (meta->prov) provenance_write_yaml(meta->prov, meta->only_revision, &w);
  epi_yaml_out_map(&w, 0, 0);
  epi_yaml_out_doc(&w, 0);
  int ok = w.ok;
  if (!ok)
    snprintf(err, errlen, "%s/summary.yaml: %s", dir,
             ferror(f) ? strerror(errno) : em.problem ? em.problem : "YAML emitter error");
  yaml_emitter_delete(&em);
  return close_out(&sf, ok, err, errlen);
}
