/* collect.c - the sweep's tables, from every complete run's summary.yaml and profile.csv.
 *
 *   runs.csv      index, point, seed, the varied keys, complete, then every summary key
 *                 (as analysis_node wrote it, its _sem columns included); one row per run.
 *   points.csv    point, the varied keys, n_seeds, then for every summary key K that is not
 *                 itself a _sem: K = the mean over the point's complete runs and K_sem = the
 *                 standard error of that mean over seeds (sd / sqrt(n)).  With one seed,
 *                 K_sem is that run's own K_sem where the summary has one (else nan).
 *   profiles.csv  point, the varied keys, row, n_seeds, then for every profile column C
 *                 the same mean and C_sem over the seeds that have that row.
 *
 * The keys are whatever the summaries hold (results.h), in first-seen order; a run without
 * a key has nan there.  Output depends only on the runs' files, so collecting twice, or
 * after an executor other than the first, gives the same bytes.
 */
#include "collect.h"

#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "files.h"
#include "results.h"
#include "run_one.h"

typedef struct {
  int complete;
  epi_sweep_values summary;
  epi_sweep_values *prof;
  size_t nprof;
} run_result;

/* A growing text buffer. */
typedef struct {
  char *s;
  size_t n, cap;
  int bad;
} text;

static void put(text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(text *t, const char *fmt, ...)
{
  va_list ap;
  for (;;) {
    va_start(ap, fmt);
    int k = vsnprintf(t->s ? t->s + t->n : NULL, t->s ? t->cap - t->n : 0, fmt, ap);
    va_end(ap);
    if (k < 0) {
      t->bad = 1;
      return;
    }
    if (t->s && t->n + (size_t)k < t->cap) {
      t->n += (size_t)k;
      return;
    }
    size_t cap = (t->cap ? 2 * t->cap : 65536) + (size_t)k;
    char *s = realloc(t->s, cap);
    if (!s) {
      t->bad = 1;
      return;
    }
    t->s = s, t->cap = cap;
  }
}

static void put_num(text *t, double v)
{
  if (isnan(v)) put(t, ",nan");
  else put(t, ",%.10g", v);
}

static double lookup(const epi_sweep_values *v, long key)
{
  for (size_t i = 0; i < v->n; i++)
    if (v->key[i] == key) return v->value[i];
  return NAN;
}

static int is_sem(const char *name)
{
  size_t n = strlen(name);
  return n > 4 && !strcmp(name + n - 4, "_sem");
}

/* The columns varied, then values of a point. */
static void put_axes_header(text *t, const epi_sweep_spec *sp)
{
  for (size_t a = 0; a < sp->naxes; a++) put(t, ",%s", sp->axis[a].key);
}
static void put_axes(text *t, const epi_sweep_spec *sp, size_t point)
{
  size_t idx[EPI_SWEEP_MAX_AXES];
  epi_sweep_spec_point(sp, point, idx);
  for (size_t a = 0; a < sp->naxes; a++) put(t, ",%s", sp->axis[a].value[idx[a]]);
}

/* Mean and sem over seeds of key in vals[0..n-1] (nan skipped); sem_key the per-run _sem
 * used when only one value is there. */
static void put_mean_sem(text *t, const epi_sweep_values *const *vals, size_t n, long key,
                         long sem_key)
{
  double x[EPI_SWEEP_MAX_SEEDS];
  size_t m = 0;
  const epi_sweep_values *only = NULL;
  for (size_t i = 0; i < n; i++) {
    double v = lookup(vals[i], key);
    if (!isnan(v)) x[m++] = v, only = vals[i];
  }
  if (m == 0) {
    put(t, ",nan,nan");
  } else if (m == 1) {
    put_num(t, x[0]);
    put_num(t, sem_key >= 0 ? lookup(only, sem_key) : NAN);
  } else {
    put_num(t, gsl_stats_mean(x, 1, m));
    put_num(t, gsl_stats_sd(x, 1, m) / sqrt((double)m));
  }
}

/* Header and the key pairs (K, K_sem) of the mean columns. */
static size_t mean_columns(text *t, const epi_sweep_keys *keys, long skip, long *base, long *sem)
{
  size_t n = 0;
  for (size_t k = 0; k < keys->n; k++) {
    if ((long)k == skip) continue;
    const char *name = keys->name[k];
    char s[300];
    snprintf(s, sizeof s, "%s_sem", name);
    if (is_sem(name)) { /* a _sem without its value: a column of its own */
      char b[300];
      snprintf(b, sizeof b, "%.*s", (int)strlen(name) - 4, name);
      if (epi_sweep_keys_find(keys, b) >= 0) continue;
    }
    base[n] = (long)k;
    sem[n++] = epi_sweep_keys_find(keys, s);
    put(t, ",%s,%s_sem", name, name);
  }
  put(t, "\n");
  return n;
}

/* The header of a table of means: point, the varied keys, extra, then (K, K_sem) for the
 * keys (skip left out); base[], sem[] (malloc'ed) the key pairs of its nb mean columns. */
static int table_start(text *t, const epi_sweep_spec *sp, const char *extra,
                       const epi_sweep_keys *keys, long skip, long **base, long **sem, size_t *nb,
                       char *err, size_t errlen)
{
  *base = malloc((keys->n + 1) * sizeof **base);
  *sem = malloc((keys->n + 1) * sizeof **sem);
  if (!*base || !*sem) {
    free(*base), free(*sem);
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  put(t, "point");
  put_axes_header(t, sp);
  put(t, "%s", extra);
  *nb = mean_columns(t, keys, skip, *base, *sem);
  return 0;
}

static int write_table(const epi_sweep_spec *sp, const char *name, text *t, char *err,
                       size_t errlen)
{
  char path[EPI_SWEEP_PATH_LEN + 32];
  snprintf(path, sizeof path, "%s/%s", sp->out, name);
  if (t->bad) {
    snprintf(err, errlen, "%s: out of memory", path);
    return -1;
  }
  int rc = epi_sweep_write_file(path, t->s ? t->s : "", err, errlen);
  free(t->s);
  *t = (text){0};
  return rc;
}

static int write_runs(const epi_sweep_spec *sp, const run_result *R, const epi_sweep_keys *keys,
                      char *err, size_t errlen)
{
  text t = {0};
  put(&t, "index,point,seed");
  put_axes_header(&t, sp);
  put(&t, ",complete");
  for (size_t k = 0; k < keys->n; k++) put(&t, ",%s", keys->name[k]);
  put(&t, "\n");
  for (size_t r = 0; r < sp->nruns; r++) {
    put(&t, "%zu,%zu,%ld", r, r / sp->nseeds, sp->seed[r % sp->nseeds]);
    put_axes(&t, sp, r / sp->nseeds);
    put(&t, ",%d", R[r].complete);
    for (size_t k = 0; k < keys->n; k++) put_num(&t, lookup(&R[r].summary, (long)k));
    put(&t, "\n");
  }
  return write_table(sp, "runs.csv", &t, err, errlen);
}

static int write_points(const epi_sweep_spec *sp, const run_result *R, const epi_sweep_keys *keys,
                        char *err, size_t errlen)
{
  text t = {0};
  long *base, *sem;
  size_t nb;
  if (table_start(&t, sp, ",n_seeds", keys, -1, &base, &sem, &nb, err, errlen)) return -1;
  const epi_sweep_values *vals[EPI_SWEEP_MAX_SEEDS];
  for (size_t p = 0; p < sp->npoints; p++) {
    size_t n = 0;
    for (size_t s = 0; s < sp->nseeds; s++)
      if (R[p * sp->nseeds + s].complete) vals[n++] = &R[p * sp->nseeds + s].summary;
    put(&t, "%zu", p);
    put_axes(&t, sp, p);
    put(&t, ",%zu", n);
    for (size_t b = 0; b < nb; b++) put_mean_sem(&t, vals, n, base[b], sem[b]);
    put(&t, "\n");
  }
  free(base), free(sem);
  return write_table(sp, "points.csv", &t, err, errlen);
}

static int write_profiles(const epi_sweep_spec *sp, const run_result *R,
                          const epi_sweep_keys *cols, char *err, size_t errlen)
{
  text t = {0};
  long row_key = epi_sweep_keys_find(cols, "row");
  long *base, *sem;
  size_t nb;
  if (table_start(&t, sp, ",row,n_seeds", cols, row_key, &base, &sem, &nb, err, errlen))
    return -1;
  const epi_sweep_values *vals[EPI_SWEEP_MAX_SEEDS];
  for (size_t p = 0; p < sp->npoints && row_key >= 0; p++) {
    for (size_t line = 0;; line++) { /* line i of every seed's profile is row i + 1 */
      size_t n = 0;
      double row = NAN;
      for (size_t s = 0; s < sp->nseeds; s++) {
        const run_result *r = &R[p * sp->nseeds + s];
        if (r->complete && line < r->nprof) {
          vals[n++] = &r->prof[line];
          row = lookup(&r->prof[line], row_key);
        }
      }
      if (!n) break;
      put(&t, "%zu", p);
      put_axes(&t, sp, p);
      put(&t, ",%.10g,%zu", row, n);
      for (size_t b = 0; b < nb; b++) put_mean_sem(&t, vals, n, base[b], sem[b]);
      put(&t, "\n");
    }
  }
  free(base), free(sem);
  return write_table(sp, "profiles.csv", &t, err, errlen);
}

int epi_sweep_collect(const epi_sweep_spec *sp, FILE *report, char *err, size_t errlen)
{
  run_result *R = calloc(sp->nruns, sizeof *R);
  epi_sweep_keys keys = {0}, cols = {0};
  if (!R) {
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  int rc = 0;
  size_t ncomplete = 0;
  char dir[EPI_SWEEP_PATH_LEN + 32], path[EPI_SWEEP_PATH_LEN + 64], msg[1024];
  for (size_t r = 0; r < sp->nruns && rc >= 0; r++) {
    epi_sweep_spec_run_dir(sp, r, dir, sizeof dir);
    int done = epi_sweep_run_is_complete(sp, r, err, errlen);
    if (done < 0) rc = -1;
    if (done <= 0) {
      snprintf(path, sizeof path, "%s/failed", dir);
      char *why = epi_sweep_read_file(path, NULL);
      if (why) why[strcspn(why, "\n")] = 0;
      if (done == 0)
        fprintf(report, "collect: run %zu %s%s\n", r, why ? "failed: " : "is not complete: ",
                why ? why : dir);
      free(why);
      if (rc >= 0) rc = 1;
      continue;
    }
    snprintf(path, sizeof path, "%s/summary.yaml", dir);
    if (epi_sweep_summary_read(path, &keys, &R[r].summary, msg, sizeof msg)) {
      fprintf(report, "collect: run %zu: %s\n", r, msg);
      rc = 1;
      continue;
    }
    snprintf(path, sizeof path, "%s/profile.csv", dir);
    if (epi_sweep_csv_read(path, &cols, &R[r].prof, &R[r].nprof, msg, sizeof msg)) {
      fprintf(report, "collect: run %zu: %s\n", r, msg);
      rc = 1;
      continue;
    }
    R[r].complete = 1;
    ncomplete++;
  }
  if (rc >= 0 && epi_sweep_mkdirs(sp->out, err, errlen)) rc = -1;
  if (rc >= 0 && (write_runs(sp, R, &keys, err, errlen) || write_points(sp, R, &keys, err, errlen) ||
                  write_profiles(sp, R, &cols, err, errlen)))
    rc = -1;
  if (rc >= 0)
    fprintf(report, "collect: %zu of %zu runs complete; %s/runs.csv, points.csv, profiles.csv\n",
            ncomplete, sp->nruns, sp->out);
  for (size_t r = 0; r < sp->nruns; r++) {
    epi_sweep_values_free(&R[r].summary);
    for (size_t i = 0; i < R[r].nprof; i++) epi_sweep_values_free(&R[r].prof[i]);
    free(R[r].prof);
  }
  free(R);
  epi_sweep_keys_free(&keys);
  epi_sweep_keys_free(&cols);
  return rc;
}
