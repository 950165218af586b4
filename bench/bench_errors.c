/* bench_errors - error against run time of the Monte Carlo estimates (issue 10 item 5;
 * docs/numerics.md).  scripts/bench_errors runs a configuration at several seeds, analyses
 * each run once with `analysis_node --series`, and hands the per-state series to this
 * program, which answers "how long must I run?":
 *
 *  1. burn-in, detected: MSER-5 (model/equilibration.h) on each seed's whole series of each
 *     estimate; a cut counts when what it drops differs from the rest (|z| > 4, as
 *     analysis_node's warning).  --start latest (the default): the burn-in is the latest
 *     such cut over seeds and estimates, one start for all; --start each: each estimate's
 *     windows start at its own latest cut over the seeds (an estimate that drifts for long,
 *     such as an island's hexagon fraction while it keeps ordering, then does not cut the
 *     others' windows short); --start CYCLE: every window starts there (e.g. the shipped
 *     run.sample_from, to measure the protocol as it is; the cuts are still reported).
 *  2. windows [burn, burn + L] for L = Lmax, Lmax/2, ... (at least --min-states states;
 *     Lmax = the rest of the series, or --longest L, e.g. the shipped window's length);
 *     per window and seed: mean, blocked standard error and tau_int (model/blocking.h);
 *     over the seeds: the mean of those, and the spread (standard deviation) of the seed
 *     means, which is the true error of one run of that length.
 *  3. cost: CPU seconds = (burn + L) x the simulation's CPU per cycle (burn counted from
 *     cycle 0, so an anneal before the series starts is paid for) + the states of the window
 *     x the analysis's CPU per state (both measured by the script, passed in).
 * The series should start where the protocol has stopped changing the dynamics (the end of
 * an anneal: scripts/bench_errors --from-cycle): MSER only searches the first half of the
 * series, and a change of protocol is known, not something to detect.
 *  4. cycles for 5% and 1% relative error, extrapolated from the longest window as
 *     L (e / target)^2 (e = relative spread over seeds; also from the blocked error).  That
 *     extrapolation assumes e ~ L^-1/2.  The slope of log(spread) against log(L) over the
 *     windows tests it: where it is flatter than -1/4 the runs do not converge to one
 *     answer (each seed keeps its own frozen state), running longer does not help, and the
 *     table gives the number of independent runs (seeds) of the shortest window instead,
 *     (e_shortest / target)^2, whose mean has that error.
 *
 * usage: bench_errors [--label NAME] [--sim-cpu S] [--analysis-cpu S] [--min-states N]
 *                     [--start latest|each|CYCLE] [--longest CYCLES] [--csv PATH] SERIES.csv ...
 * Prints the burn-in and a markdown table; --csv appends one line per estimate and window:
 *   label,estimate,cycles,cpu_s,mean,sem,tau_cycles,spread,rel_sem,rel_spread,seeds,from,
 *   drift,drift_z
 * (drift: the mean over seeds of the window's second half minus its first; drift_z: that over
 * its standard error from the seeds, which are independent: a test of stationarity that,
 * unlike the within-run checks of analysis_node, needs no autocorrelation time).
 */
#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blocking.h"
#include "equilibration.h"

#define MAX_SEEDS 64
#define MAX_EST 16
#define BURN_Z 4.0 /* = analysis_node's ANALYSIS_WINDOW_Z */
#define MSER_BATCH 5

typedef struct {
  size_t n;
  double *cycle;
  double *v[MAX_EST];
} series;

static int nest;
static char est_name[MAX_EST][64];

static int read_series(const char *path, series *s)
{
  FILE *f = fopen(path, "r");
  if (!f) {
    fprintf(stderr, "bench_errors: %s: cannot read\n", path);
    return -1;
  }
  char line[8192];
  if (!fgets(line, sizeof line, f) || strncmp(line, "cycle,", 6) != 0) {
    fprintf(stderr, "bench_errors: %s:1: expected a header 'cycle,...'\n", path);
    fclose(f);
    return -1;
  }
  int k = 0;
  for (char *t = strtok(line + 6, ",\n"); t && k < MAX_EST; t = strtok(NULL, ",\n")) {
    if (nest && strcmp(est_name[k], t) != 0) {
      fprintf(stderr, "bench_errors: %s:1: column %d is '%s', the first file has '%s'\n", path,
              k + 2, t, est_name[k]);
      fclose(f);
      return -1;
    }
    snprintf(est_name[k++], sizeof est_name[0], "%s", t);
  }
  nest = k;
  size_t cap = 1024;
  memset(s, 0, sizeof *s);
  s->cycle = malloc(cap * sizeof(double));
  for (int i = 0; i < nest; i++) s->v[i] = malloc(cap * sizeof(double));
  int lineno = 1;
  while (fgets(line, sizeof line, f)) {
    lineno++;
    if (s->n == cap) {
      cap *= 2;
      s->cycle = realloc(s->cycle, cap * sizeof(double));
      for (int i = 0; i < nest; i++) s->v[i] = realloc(s->v[i], cap * sizeof(double));
    }
    char *p = line, *end;
    s->cycle[s->n] = strtod(p, &end);
    for (int i = 0; i < nest; i++) {
      if (*end != ',') {
        fprintf(stderr, "bench_errors: %s:%d: expected %d columns\n", path, lineno, nest + 1);
        fclose(f);
        return -1;
      }
      p = end + 1;
      s->v[i][s->n] = strtod(p, &end); /* "nan" parses as NaN */
    }
    s->n++;
  }
  fclose(f);
  return 0;
}

/* x[0..n) := the non-NaN values of s's estimate e with lo <= cycle <= hi; their cycles in c. */
static size_t take(const series *s, int e, double lo, double hi, double *x, double *c)
{
  size_t n = 0;
  for (size_t i = 0; i < s->n; i++)
    if (s->cycle[i] >= lo && s->cycle[i] <= hi && !isnan(s->v[e][i])) {
      if (c) c[n] = s->cycle[i];
      x[n++] = s->v[e][i];
    }
  return n;
}

int main(int argc, char **argv)
{
  const char *label = "run", *csv = NULL;
  double sim_cpu = 0.0, an_cpu = 0.0;
  long min_states = 20;
  const char *start = "latest";
  double longest = INFINITY;
  series S[MAX_SEEDS];
  int ns = 0;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--label") && i + 1 < argc) label = argv[++i];
    else if (!strcmp(argv[i], "--csv") && i + 1 < argc) csv = argv[++i];
    else if (!strcmp(argv[i], "--sim-cpu") && i + 1 < argc) sim_cpu = atof(argv[++i]);
    else if (!strcmp(argv[i], "--analysis-cpu") && i + 1 < argc) an_cpu = atof(argv[++i]);
    else if (!strcmp(argv[i], "--min-states") && i + 1 < argc) min_states = atol(argv[++i]);
    else if (!strcmp(argv[i], "--start") && i + 1 < argc) start = argv[++i];
    else if (!strcmp(argv[i], "--longest") && i + 1 < argc) {
      char *end;
      longest = strtod(argv[++i], &end);
      if (*end || !(longest > 0)) {
        fprintf(stderr, "bench_errors: --longest '%s': give a number of cycles > 0\n", argv[i]);
        return 2;
      }
    }
    else if (argv[i][0] == '-') {
      fprintf(stderr, "bench_errors: unknown option '%s' (see the comment at the top of "
                      "bench/bench_errors.c)\n", argv[i]);
      return 2;
    } else if (ns == MAX_SEEDS) {
      fprintf(stderr, "bench_errors: at most %d series\n", MAX_SEEDS);
      return 2;
    } else if (read_series(argv[i], &S[ns++])) {
      return 1;
    }
  }
  if (ns < 2) {
    fprintf(stderr, "bench_errors: give the series of at least 2 seeds\n");
    return 2;
  }
  double start_cycle = NAN;
  if (strcmp(start, "latest") && strcmp(start, "each")) {
    char *end;
    start_cycle = strtod(start, &end);
    if (*end || end == start || !(start_cycle >= 0)) {
      fprintf(stderr, "bench_errors: --start '%s': allowed are latest, each or a cycle >= 0\n",
              start);
      return 2;
    }
  }
  size_t nmax = 0;
  for (int k = 0; k < ns; k++) nmax = S[k].n > nmax ? S[k].n : nmax;
  double *x = malloc((nmax + 1) * sizeof *x), *c = malloc((nmax + 1) * sizeof *c);
  double first = S[0].cycle[0], last = S[0].cycle[S[0].n - 1];
  for (int k = 1; k < ns; k++) last = fmin(last, S[k].cycle[S[k].n - 1]);
  const double interval = (S[0].cycle[S[0].n - 1] - first) / (double)(S[0].n - 1);
  if (!isnan(start_cycle) && !(start_cycle >= first && start_cycle < last)) {
    fprintf(stderr, "bench_errors: --start %s is outside the series' cycles %.0f..%.0f\n", start,
            first, last);
    return 2;
  }

  /* 1. burn-in */
  printf("## %s: %d seeds, cycles %.0f..%.0f, a state every %.0f cycles\n\n", label, ns, first,
         last, interval);
  printf("Burn-in (MSER-5 on each whole run; a cut counts when |z| > %.0f; a significant cut at "
         "half the run means the run has no stationary part):\n\n", BURN_Z);
  printf("| estimate | significant cuts | no stationary part | latest cut (cycle) | largest |z| |\n"
         "|---|---|---|---|---|\n");
  double burn = first, cut[MAX_EST];
  int usable[MAX_EST];
  for (int e = 0; e < nest; e++) {
    int nsig = 0, nseen = 0, nlimit = 0;
    double latest = first, zmax = 0.0;
    for (int k = 0; k < ns; k++) {
      size_t n = take(&S[k], e, first, last, x, c);
      epi_mser_result m;
      if (epi_mser(x, n, MSER_BATCH, &m) != 0) continue;
      nseen++;
      if (fabs(m.z) > zmax) zmax = fabs(m.z);
      if (fabs(m.z) > BURN_Z && m.at_limit) nlimit++;
      if (fabs(m.z) > BURN_Z && !m.at_limit) {
        nsig++;
        latest = fmax(latest, c[m.truncate]);
      }
    }
    usable[e] = nseen == ns;
    cut[e] = latest;
    if (!usable[e]) {
      printf("| %s | (no values) | | | |\n", est_name[e]);
      continue;
    }
    printf("| %s | %d of %d | %d of %d | %.0f | %.1f |\n", est_name[e], nsig, ns, nlimit, ns, latest,
           zmax);
    burn = fmax(burn, latest);
  }
  double from[MAX_EST];
  for (int e = 0; e < nest; e++)
    from[e] = !isnan(start_cycle) ? start_cycle : !strcmp(start, "each") ? cut[e] : burn;
  if (!isnan(start_cycle)) {
    printf("\nLatest cut over the estimates: %.0f cycles. Windows start at cycle %.0f "
           "(--start).\n\n", burn, start_cycle);
  } else if (!strcmp(start, "each")) {
    printf("\nLatest cut over the estimates: %.0f cycles. Each estimate's windows start at its "
           "own latest cut (--start each).\n\n", burn);
  } else {
    printf("\nBurn-in used: %.0f cycles.\n\n", burn);
  }
  FILE *out = csv ? fopen(csv, "a") : NULL;
  if (csv && !out) {
    fprintf(stderr, "bench_errors: %s: cannot append\n", csv);
    return 1;
  }
  printf("| estimate | from cycle | cycles | CPU s | mean | blocked sem | spread over seeds | tau_int (cycles) |"
         " rel. error (spread) | drift (2nd - 1st half) | its z over seeds |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n");
  double need5[MAX_EST], need1[MAX_EST], need5b[MAX_EST], need1b[MAX_EST], slope[MAX_EST];
  double seeds5[MAX_EST], seeds1[MAX_EST], cost_short[MAX_EST];
  for (int e = 0; e < nest; e++) {
    double logl[32], logs[32];
    int nfit = 0;
    cost_short[e] = NAN;
    need5[e] = need1[e] = need5b[e] = need1b[e] = slope[e] = seeds5[e] = seeds1[e] = NAN;
    if (!usable[e]) continue;
    /* windows [from, from + L], L halving from the longest (at least min_states states) */
    int nwin = 0;
    double L[32];
    for (double l = fmin(last - from[e], longest); l / interval + 1 >= (double)min_states && nwin < 32; l /= 2)
      L[nwin++] = floor(l / interval) * interval;
    for (int w = nwin - 1; w >= 0; w--) {
      double means[MAX_SEEDS], sems[MAX_SEEDS], taus[MAX_SEEDS], drifts[MAX_SEEDS];
      size_t nst = 0;
      for (int k = 0; k < ns; k++) {
        size_t n = take(&S[k], e, from[e], from[e] + L[w], x, NULL);
        epi_blocking_result b;
        epi_blocking_analyse(x, n, &b);
        means[k] = b.mean;
        sems[k] = b.sem;
        taus[k] = b.tau_int * interval;
        nst = n;
        /* the window's second half minus its first, per seed */
        size_t h = n / 2;
        drifts[k] = h ? gsl_stats_mean(x + (n - h), 1, h) - gsl_stats_mean(x, 1, h) : NAN;
      }
      /* drift over the seeds: the seeds are independent, so its z needs no tau_int, unlike
       * analysis_node's within-run checks; it tests those checks on this protocol */
      double dmu = gsl_stats_mean(drifts, 1, ns), dsd = gsl_stats_sd(drifts, 1, ns);
      double dz = dsd > 0.0 ? dmu / (dsd / sqrt((double)ns)) : dmu == 0.0 ? 0.0 : NAN;
      double mu = gsl_stats_mean(means, 1, ns), spread = gsl_stats_sd(means, 1, ns);
      double sem = gsl_stats_mean(sems, 1, ns), tau = gsl_stats_mean(taus, 1, ns);
      /* the run starts at cycle 0: an anneal before the series' first cycle costs too */
      double cpu = (from[e] + L[w]) * sim_cpu + (double)nst * an_cpu;
      double rs = spread / fabs(mu), rb = sem / fabs(mu);
      printf("| %s | %.0f | %.0f | %.1f | %.5g | %.2g | %.2g | %.3g | %.2g%% | %+.2g%% | %.1f |\n",
             est_name[e], from[e], L[w], cpu, mu, sem, spread, tau, 100 * rs, 100 * dmu / fabs(mu),
             dz);
      if (out)
        fprintf(out, "%s,%s,%.0f,%.4g,%.8g,%.4g,%.4g,%.4g,%.4g,%.4g,%d,%.0f,%.4g,%.3g\n", label,
                est_name[e], L[w], cpu, mu, sem, tau, spread, rb, rs, ns, from[e], dmu, dz);
      if (spread > 0.0) logl[nfit] = log(L[w]), logs[nfit++] = log(spread);
      if (w == nwin - 1) {
        seeds5[e] = ceil(pow(rs / 0.05, 2)), seeds1[e] = ceil(pow(rs / 0.01, 2));
        cost_short[e] = cpu;
      }
      if (w == 0) {
        need5[e] = L[w] * pow(rs / 0.05, 2), need1[e] = L[w] * pow(rs / 0.01, 2);
        need5b[e] = L[w] * pow(rb / 0.05, 2), need1b[e] = L[w] * pow(rb / 0.01, 2);
      }
    }
    if (nfit >= 3) {
      double c0, c1, cov00, cov01, cov11, sumsq;
      gsl_fit_linear(logl, 1, logs, 1, (size_t)nfit, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
      slope[e] = c1;
    }
  }
  printf("\nCycles (after the window's start) for a relative error of 5%% and 1%%, extrapolated "
         "from the longest window as L (e / target)^2, where the spread over seeds falls with L "
         "(slope of log spread against log L below -1/4); otherwise independent runs (seeds) of "
         "the shortest window (its CPU s each, last column):\n\n| estimate | from cycle | slope | "
         "5%% (seed spread) | 1%% (seed spread) | 5%% (blocked sem) | 1%% (blocked sem) | CPU s of "
         "the shortest window |\n|---|---|---|---|---|---|---|---|\n");
  for (int e = 0; e < nest; e++) {
    if (!usable[e]) continue;
    if (slope[e] < -0.25)
      printf("| %s | %.0f | %.2f | %.3g cycles | %.3g cycles | %.3g | %.3g | %.1f |\n", est_name[e],
             from[e], slope[e], need5[e], need1[e], need5b[e], need1b[e], cost_short[e]);
    else
      printf("| %s | %.0f | %.2f | %.0f runs | %.0f runs | (%.3g) | (%.3g) | %.1f |\n", est_name[e],
             from[e], slope[e], seeds5[e], seeds1[e], need5b[e], need1b[e], cost_short[e]);
  }
  printf("\n");
  if (out) fclose(out);
  free(x);
  free(c);
  return 0;
}
