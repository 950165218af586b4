/* bench_parts - what each optional part of a run costs, on and off (issue 13, item 4).
 *
 * For every shipped configuration, sim_node runs the same cycles with the optional parts
 * switched on one at a time over a minimal run (substrate off, states published only at
 * the start and the end, to a log file, no live control, no checkpoint):
 *   minimal      --set substrate.enabled=false, run.publish_every=0, run.params_every=0
 *   +substrate   substrate.enabled=true
 *   +publish     the configuration's own publish_every / params_every, to file://
 *   +sub+pub     both
 *   +contours    both, and substrate.contours=true (contours ride in the STATE messages)
 *   memq         as minimal, on memq:// with --no-control (the reference of +control)
 *   +control     memq:// with live control: <prefix>CONTROL polled at every cycle
 *   +checkpoint  minimal with --checkpoint-out (written when the run ends)
 * Each run is a child process; its CPU time (user + system, from wait4, so the other
 * tenants of a shared host weigh less than on a wall clock) and its peak resident memory
 * are taken from the kernel.  The runs of one configuration alternate over the repeats and
 * the median is printed, per cell and cycle, with the memory above the minimal run's in
 * bytes per cell, and sim_node's own split of its wall time (apical MC, substrate,
 * publish, control, other).  A part left off costs nothing when "minimal" spends ~100% in
 * the apical MC and its memory is the mesh's: the parts' rows show what they add.
 * Tension in the analysis is analysis_node's, which has no switch for it: see
 * docs/performance.md ("Where the time goes").
 *
 * usage: bench_parts [--cycles N] [--repeats R] [--sim PATH] [--set K=V]... [CONFIG.yaml ...]
 *   (defaults: 2000 cycles, 3 repeats, sim_node next to this program, config/ *.yaml; --set
 *   is passed to every run, e.g. --set scene.radius=30 for a larger island: at the shipped
 *   sizes, ~200 cells, the process's own few MB hide any per-cell memory)
 */
#include <fcntl.h>
#include <glob.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAXREP 15
#define MAXARG 40
#define MAXSET 8

static const char *extra_set[MAXSET]; /* --set K=V given to bench_parts, for every run */
static int n_extra;

enum { V_MIN, V_SUB, V_PUB, V_SUBPUB, V_CONT, V_MEMQ, V_CTL, V_CKPT, NV };
static const char *vname[NV] = {"minimal",  "+substrate", "+publish", "+sub+pub",
                                "+contours", "memq",       "+control", "+checkpoint"};

typedef struct {
  double cpu;      /* s */
  long rss_kb;     /* peak resident set */
  long cells;
  double share[5]; /* % of wall time: apical MC, substrate, publish, control, other */
} result;

/* Run sim_node with argv; fills r from its rusage and its last lines on stderr. */
static int run(char *const *argv, result *r)
{
  int fd[2];
  if (pipe(fd)) return -1;
  pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    dup2(fd[1], 2);
    close(fd[0]);
    close(fd[1]);
    int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, 1);
    execv(argv[0], argv);
    fprintf(stderr, "bench_parts: cannot run %s\n", argv[0]);
    _exit(127);
  }
  close(fd[1]);
  FILE *f = fdopen(fd[0], "r");
  char line[1024];
  memset(r, 0, sizeof *r);
  int got_time = 0;
  while (f && fgets(line, sizeof line, f)) {
    const char *c = strstr(line, " cells, ");
    if (strstr(line, "sim_node: run ") && c) {
      const char *p = c;
      while (p > line && p[-1] != ' ') p--;
      r->cells = atol(p);
    }
    if (!strncmp(line, "sim_node: time ", 15) &&
        sscanf(line, "sim_node: time %*f s: apical MC %lf%% substrate %lf%% publish %lf%% "
               "control %lf%% other %lf%%", &r->share[0], &r->share[1], &r->share[2],
               &r->share[3], &r->share[4]) == 5)
      got_time = 1;
    if (strstr(line, "cannot") || strstr(line, "error")) fputs(line, stderr);
  }
  if (f) fclose(f);
  int status;
  struct rusage ru;
  if (wait4(pid, &status, 0, &ru) != pid) return -1;
  r->cpu = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec +
           1e-6 * ru.ru_stime.tv_usec;
  r->rss_kb = ru.ru_maxrss;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !got_time || r->cells <= 0) {
    if (WIFEXITED(status))
      fprintf(stderr, "bench_parts: %s %s failed (exit status %d%s)\n", argv[0], argv[1],
              WEXITSTATUS(status), got_time ? "" : ", no 'sim_node: time' line");
    else
      fprintf(stderr, "bench_parts: %s %s killed by signal %d\n", argv[0], argv[1],
              WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    return -1;
  }
  return 0;
}

static double median(double *v, int n)
{
  gsl_sort(v, 1, (size_t)n);
  return gsl_stats_median_from_sorted_data(v, 1, (size_t)n);
}

/* The argument list of variant v of config cfg. */
static void variant_args(int v, const char *sim, const char *cfg, const char *dir,
                         const char *cycles, char **a, char *url, char *ckpt)
{
  int n = 0;
  a[n++] = (char *)sim;
  a[n++] = (char *)cfg;
  a[n++] = "--cycles";
  a[n++] = (char *)cycles;
  a[n++] = "--set";
  a[n++] = "run.progress_every=0";
  for (int k = 0; k < n_extra; k++) {
    a[n++] = "--set";
    a[n++] = (char *)extra_set[k];
  }
  const int sub = v == V_SUB || v == V_SUBPUB || v == V_CONT;
  const int pub = v == V_PUB || v == V_SUBPUB || v == V_CONT;
  a[n++] = "--set";
  a[n++] = sub ? "substrate.enabled=true" : "substrate.enabled=false";
  if (!pub) {
    a[n++] = "--set";
    a[n++] = "run.publish_every=0";
    a[n++] = "--set";
    a[n++] = "run.params_every=0";
  }
  if (v == V_CONT) {
    a[n++] = "--set";
    a[n++] = "substrate.contours=true";
  }
  if (v == V_MEMQ || v == V_CTL) {
    strcpy(url, "memq://");
  } else {
    snprintf(url, 512, "file://%s/run.lcmlog?mode=w", dir);
  }
  a[n++] = "--lcm-url";
  a[n++] = url;
  if (v == V_MEMQ) a[n++] = "--no-control";
  if (v == V_CKPT) {
    snprintf(ckpt, 512, "%s/run.ckpt", dir);
    a[n++] = "--checkpoint-out";
    a[n++] = ckpt;
  }
  a[n] = NULL;
}

static void bench_config(const char *sim, const char *cfg, const char *cycles, int repeats)
{
  char dir[] = "/tmp/bench_parts.XXXXXX";
  if (!mkdtemp(dir)) {
    perror("bench_parts: mkdtemp");
    exit(1);
  }
  static result res[NV][MAXREP];
  for (int rep = 0; rep < repeats; rep++) /* alternate: every variant once per repeat */
    for (int v = 0; v < NV; v++) {
      char *a[MAXARG], url[512], ckpt[512];
      variant_args(v, sim, cfg, dir, cycles, a, url, ckpt);
      if (run(a, &res[v][rep])) exit(1);
    }
  const double ncyc = atof(cycles);
  const long cells = res[V_MIN][0].cells;
  double rss_min;
  {
    double r[MAXREP];
    for (int k = 0; k < repeats; k++) r[k] = (double)res[V_MIN][k].rss_kb;
    rss_min = median(r, repeats);
  }
  char *base = basename((char *)cfg);
  printf("%s: %ld cells, %s cycles, median of %d runs\n", base, cells, cycles, repeats);
  for (int v = 0; v < NV; v++) {
    double cpu[MAXREP], rss[MAXREP], sh[5][MAXREP];
    for (int k = 0; k < repeats; k++) {
      cpu[k] = res[v][k].cpu;
      rss[k] = (double)res[v][k].rss_kb;
      for (int q = 0; q < 5; q++) sh[q][k] = res[v][k].share[q];
    }
    double c = median(cpu, repeats), m = median(rss, repeats);
    printf("  %-12s %8.3f us/cell/cycle (CPU)  peak RSS %7.1f MB, %+7.0f B/cell over minimal"
           "  | wall: MC %5.1f%%  substrate %5.1f%%  publish %5.1f%%  control %5.1f%%  other "
           "%5.1f%%\n",
           vname[v], 1e6 * c / (ncyc * (double)cells), m / 1024.0,
           (m - rss_min) * 1024.0 / (double)cells, median(sh[0], repeats),
           median(sh[1], repeats), median(sh[2], repeats), median(sh[3], repeats),
           median(sh[4], repeats));
  }
  fflush(stdout);
  char path[600];
  snprintf(path, sizeof path, "%s/run.lcmlog", dir);
  unlink(path);
  snprintf(path, sizeof path, "%s/run.ckpt", dir);
  unlink(path);
  rmdir(dir);
}

int main(int argc, char **argv)
{
  const char *cycles = "2000";
  int repeats = 3;
  char sim[4096];
  snprintf(sim, sizeof sim, "%s/sim_node", dirname(strdup(argv[0])));
  int first_cfg = argc;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--cycles") && i + 1 < argc) {
      cycles = argv[++i];
      if (atol(cycles) < 1) {
        fprintf(stderr, "bench_parts: --cycles %s: must be an integer >= 1\n", cycles);
        return 2;
      }
    } else if (!strcmp(argv[i], "--repeats") && i + 1 < argc) {
      repeats = atoi(argv[++i]);
      if (repeats < 1 || repeats > MAXREP) {
        fprintf(stderr, "bench_parts: --repeats %s: must be in [1, %d]\n", argv[i], MAXREP);
        return 2;
      }
    } else if (!strcmp(argv[i], "--set") && i + 1 < argc) {
      if (n_extra == MAXSET || !strchr(argv[i + 1], '=')) {
        fprintf(stderr, "bench_parts: --set %s: want KEY=VALUE, at most %d of them\n",
                argv[i + 1], MAXSET);
        return 2;
      }
      extra_set[n_extra++] = argv[++i];
    } else if (!strcmp(argv[i], "--sim") && i + 1 < argc) {
      snprintf(sim, sizeof sim, "%s", argv[++i]);
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "usage: bench_parts [--cycles N] [--repeats R] [--sim PATH] "
                      "[--set K=V]... [CONFIG.yaml ...]\n");
      return 2;
    } else {
      first_cfg = i;
      break;
    }
  }
  if (access(sim, X_OK)) {
    fprintf(stderr, "bench_parts: no sim_node at %s (use --sim PATH)\n", sim);
    return 2;
  }
  printf("bench_parts: %s\n", sim);
  if (first_cfg < argc) {
    for (int i = first_cfg; i < argc; i++) bench_config(sim, argv[i], cycles, repeats);
    return 0;
  }
  glob_t g;
  if (glob("config/*.yaml", 0, NULL, &g) || g.gl_pathc == 0) {
    fprintf(stderr, "bench_parts: no config/*.yaml here (run from the source tree, or name "
                    "the configurations)\n");
    return 2;
  }
  for (size_t i = 0; i < g.gl_pathc; i++) bench_config(sim, g.gl_pathv[i], cycles, repeats);
  globfree(&g);
  return 0;
}
