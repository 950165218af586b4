#include "window.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blocking.h"
#include "equilibration.h"

static void warn(analysis_window *w, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void warn(analysis_window *w, const char *fmt, ...)
{
  if (w->nwarnings >= ANALYSIS_WINDOW_MAX_WARNINGS) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(w->warnings[w->nwarnings++], sizeof w->warnings[0], fmt, ap);
  va_end(ap);
}

/* One estimate: its series (NaN entries, states that lacked the row, left out) and checks. */
static int check_one(analysis_window *w, analysis_headline *h, const analysis_series *s,
                     const analysis_series *cycle)
{
  h->mean = h->sem = h->tau_int = h->tau_cycles = h->burn_in_z = h->stationarity_z = NAN;
  h->burn_in_cycle = -1;
  if (!s) return 0;
  double *x = malloc((s->n ? s->n : 1) * sizeof *x);
  double *c = malloc((s->n ? s->n : 1) * sizeof *c);
  if (!x || !c) {
    free(x);
    free(c);
    return -1;
  }
  size_t n = 0;
  for (size_t i = 0; i < s->n && i < cycle->n; i++)
    if (!isnan(s->v[i])) x[n] = s->v[i], c[n++] = cycle->v[i];
  h->n = n;
  if (n == 0) goto done;
  epi_blocking_result b;
  epi_blocking_analyse(x, n, &b);
  h->mean = b.mean;
  h->sem = b.sem;
  h->tau_int = b.tau_int;
  h->tau_cycles = b.tau_int * w->cycles_per_state;
  /* A short window underestimates its own tau_int; blocking without a plateau says so too. */
  if (!(n >= ANALYSIS_WINDOW_MIN_TAU * b.tau_int) || !b.converged)
    warn(w, "%s: window of %zu states is shorter than %g autocorrelation times (tau_int %.3g "
         "states = %.3g cycles%s)", h->name, n, ANALYSIS_WINDOW_MIN_TAU, b.tau_int, h->tau_cycles,
         b.converged ? "" : "; blocking finds no plateau");
  epi_mser_result m;
  if (epi_mser(x, n, ANALYSIS_WINDOW_MSER_BATCH, &m) != 0) {
    warn(w, "%s: %zu states are too few to check the burn-in (MSER-%d needs %d)", h->name, n,
         ANALYSIS_WINDOW_MSER_BATCH, 4 * ANALYSIS_WINDOW_MSER_BATCH);
    goto done;
  }
  h->burn_in_states = m.truncate;
  h->burn_in_cycle = (int64_t)c[m.truncate < n ? m.truncate : n - 1];
  h->burn_in_z = m.z;
  h->burn_in_at_limit = m.at_limit;
  h->stationarity_z = epi_stationarity_z(x, n, 0.1, 0.5);
  /* MSER's minimum falls at the end of its search now and then on short stationary
   * windows too; only a cut whose head differs significantly counts. */
  if (fabs(m.z) > ANALYSIS_WINDOW_Z) {
    if (m.at_limit) {
      warn(w, "%s: no stationary part: MSER-5 would drop half the window (%zu states, to cycle "
           "%lld; z = %.1f); run longer", h->name, m.truncate, (long long)h->burn_in_cycle, m.z);
    } else {
      warn(w, "%s: window starts before the detected burn-in: MSER-5 drops the first %zu "
           "states (to cycle %lld; head %.4g vs rest %.4g, z = %.1f)", h->name, m.truncate,
           (long long)h->burn_in_cycle, m.mean_head, m.mean_tail, m.z);
    }
    if (h->burn_in_cycle > w->suggested_from_cycle) w->suggested_from_cycle = h->burn_in_cycle;
  }
  if (fabs(h->stationarity_z) > ANALYSIS_WINDOW_Z)
    warn(w, "%s: not stationary: the first 10%% of the window differs from the last 50%% "
         "(z = %.1f)", h->name, h->stationarity_z);
done:
  free(x);
  free(c);
  return 0;
}

/* The series behind each headline estimate (NULL where it does not apply). */
static void headline_series(const analysis *A, int center_row, const analysis_series *s[AH_N])
{
  const int nr = A->nrows, cr = center_row, traction = A->has_traction;
  s[AH_MEAN_TENSION] = &A->tissue[AT_mean_tension];
  s[AH_EDGE_TRACTION] = nr && traction ? &A->row[AQ_traction][0] : NULL;
  s[AH_CENTER_STRESS] = cr && traction ? &A->row[AQ_stress][cr - 1] : NULL;
  s[AH_CENTER_TENSION] = cr ? &A->row[AQ_tension][cr - 1] : NULL;
  s[AH_HEXAGON_FRACTION] = &A->tissue[AT_hexagon_fraction];
  s[AH_EDGE_ABSCOS] = nr ? &A->row[AQ_abscos][0] : NULL;
}

const char *const analysis_headline_names[AH_N] = {
    [AH_MEAN_TENSION] = "mean_tension",         [AH_EDGE_TRACTION] = "edge_traction",
    [AH_CENTER_STRESS] = "center_stress",       [AH_CENTER_TENSION] = "center_tension",
    [AH_HEXAGON_FRACTION] = "hexagon_fraction", [AH_EDGE_ABSCOS] = "edge_abscos",
};

int analysis_window_check(const analysis *A, int center_row, analysis_window *w)
{
  memset(w, 0, sizeof *w);
  w->suggested_from_cycle = -1;
  w->cycles_per_state = A->states > 1 ? (double)(A->last_cycle - A->first_cycle) /
                                            (double)(A->states - 1)
                                      : NAN;
  const analysis_series *s[AH_N];
  headline_series(A, center_row, s);
  for (int i = 0; i < AH_N; i++) {
    w->h[i].name = analysis_headline_names[i];
    if (check_one(w, &w->h[i], s[i], &A->cycle)) return -1;
  }
  return 0;
}

int analysis_window_write_series(const analysis *A, int center_row, const char *path, char *err,
                                 size_t errlen)
{
  FILE *f = fopen(path, "w");
  if (!f) {
    snprintf(err, errlen, "--series %s: cannot write: %s", path, strerror(errno));
    return -1;
  }
  const analysis_series *s[AH_N];
  headline_series(A, center_row, s);
  fprintf(f, "cycle");
  for (int i = 0; i < AH_N; i++) fprintf(f, ",%s", analysis_headline_names[i]);
  fputc('\n', f);
  for (size_t k = 0; k < A->cycle.n; k++) {
    fprintf(f, "%.0f", A->cycle.v[k]);
    for (int i = 0; i < AH_N; i++) {
      double v = s[i] && k < s[i]->n ? s[i]->v[k] : NAN;
      if (isnan(v)) fprintf(f, ",nan");
      else fprintf(f, ",%.12g", v);
    }
    fputc('\n', f);
  }
  int bad = ferror(f);
  if (fclose(f) != 0 || bad) {
    snprintf(err, errlen, "--series %s: write error: %s", path, strerror(errno));
    return -1;
  }
  return 0;
}
