/* bench_analysis - does analysis_node keep up with sim_node? (issue 15, item 2)
 *
 * Goal: at 10^4 cells, one state analysed in at most the time sim_node needs for 2 MC
 * cycles.  Both are measured in this one process, in alternation, on the same tissue:
 *
 *   sim      sim_node's cycle (sim_node/sim_run.c: sim_run_step, the MC cycle and the
 *            substrate step when the scene has one), twice;
 *   analysis what analysis_node does with the STATE published after them (its on_state):
 *            the checked decoding of the bytes (io/msg_decode.h), the message check
 *            (state_check_msg) and analysis_add_state.
 *
 * The scenes are the shipped config/confluent.yaml at --set scene.nx=N --set scene.ny=N and
 * config/island.yaml at the radius whose hexagon has about as many cells, without their
 * anneal (run.anneal_cycles=0), first run --warm cycles so that the tissue is off its
 * lattice.  Each round times 2 cycles, then the analysis of the state they give; the
 * figures are totals over the rounds of the thread's CPU time (this host's other tenants
 * change wall time per step by 2-10x within minutes; CPU time much less), wall time beside
 * it.  The ratio is analysis / (2 cycles): the goal is met when it is <= 1.
 *
 *   bench_analysis [--cells N] [--rounds R] [--warm W] [--config-dir DIR]
 *   (defaults: 10000 cells, 40 rounds, 50 warm-up cycles, the source tree's config/)
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "analysis.h"
#include "cli.h"
#include "config.h"
#include "msg_decode.h"
#include "sim_run.h"
#include "state_check.h"
#include "state_msg.h"
#include "tension.h"

#ifndef EPI_CONFIG_DIR
#define EPI_CONFIG_DIR "config"
#endif

static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double wall_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct {
  double cpu, wall;
} span;

/* The scene's configuration: the shipped file, its size set, its anneal off. */
static int scene_config(epi_config *cfg, const char *dir, const char *scene, long cells,
                        char *err, size_t errlen)
{
  char path[1024], a[64];
  snprintf(path, sizeof path, "%s/%s.yaml", dir, scene);
  epi_config_init(cfg);
  if (epi_config_load_file(cfg, path, err, errlen)) return -1;
  typedef struct {
    const char *key, *value;
  } kv;
  kv set[4];
  int n = 0;
  if (!strcmp(scene, "confluent")) {
    snprintf(a, sizeof a, "%ld", lround(sqrt((double)cells)));
    set[n++] = (kv){"scene.nx", a};
    set[n++] = (kv){"scene.ny", a};
  } else { /* about 3 r (r + 1) + 1 cells at radius r */
    snprintf(a, sizeof a, "%ld", lround((-3.0 + sqrt(9.0 + 12.0 * (double)(cells - 1))) / 6.0));
    set[n++] = (kv){"scene.radius", a};
  }
  set[n++] = (kv){"run.anneal_cycles", "0"};
  set[n++] = (kv){"run.sample_from", "0"};
  for (int i = 0; i < n; i++)
    if (epi_config_set_text(cfg, set[i].key, set[i].value, 0, "bench_analysis", err, errlen))
      return -1;
  return epi_config_finalize(cfg, err, errlen) ? -1 : 0;
}

/* What analysis_node's on_state does with one STATE's bytes (main.c), its bookkeeping
 * aside: decode them checked, check the message, analyse it. */
static int analyse_bytes(analysis *A, const void *buf, size_t len, const epi_params *p,
                         char *err, size_t errlen)
{
  epi_state_t msg;
  if (epi_msg_decode_state(buf, len, &msg, NULL, err, errlen)) return -1;
  int rc = state_check_msg(&msg, err, errlen) || analysis_add_state(A, &msg, p, err, errlen);
  epi_state_t_decode_cleanup(&msg);
  return rc ? -1 : 0;
}

/* The encoded STATE of the run's tissue now, as sim_node publishes it (sim_publish.c). */
static void *encode_state(const sim_run *r, int *n)
{
  epi_state_t msg;
  if (epi_state_msg_fill(&msg, r->mesh, r->sub, r->cfg.substrate.contours, r->run_id,
                         r->seq_state, r->cycle, r->revision, 0.0))
    return NULL;
  msg.instance = (char *)r->instance;
  void *b = NULL;
  if (epi_state_msg_set_counters(&msg, &r->stats, 0) == 0) {
    *n = epi_state_t_encoded_size(&msg);
    b = *n > 0 ? malloc((size_t)*n) : NULL;
    if (b && epi_state_t_encode(b, 0, *n, &msg) != *n) {
      free(b);
      b = NULL;
    }
  }
  epi_state_msg_release(&msg);
  return b;
}

static int bench_scene(const char *dir, const char *scene, long cells, int rounds, int warm)
{
  char err[1024];
  epi_config *cfg = malloc(sizeof *cfg);
  if (!cfg || scene_config(cfg, dir, scene, cells, err, sizeof err)) {
    fprintf(stderr, "bench_analysis: %s: %s\n", scene, cfg ? err : "out of memory");
    free(cfg);
    return -1;
  }
  int cerr;
  sim_run *r = sim_run_alloc(cfg, NULL, err, sizeof err, &cerr);
  analysis *A = analysis_alloc();
  if (!r || !A) {
    fprintf(stderr, "bench_analysis: %s: %s\n", scene, r ? "out of memory" : err);
    sim_run_free(r);
    analysis_free(A);
    free(cfg);
    return -1;
  }
  for (int k = 0; k < warm; k++)
    if (sim_run_step(r, err, sizeof err)) goto fail;
  span sim = {0, 0}, ana = {0, 0};
  double best = INFINITY, worst = 0;
  for (int i = 0; i < rounds; i++) {
    double c0 = cpu_now(), w0 = wall_now();
    for (int k = 0; k < 2; k++)
      if (sim_run_step(r, err, sizeof err)) goto fail;
    double c1 = cpu_now(), w1 = wall_now();
    int n = 0;
    void *bytes = encode_state(r, &n);
    if (!bytes) {
      snprintf(err, sizeof err, "cannot encode the state");
      goto fail;
    }
    double c2 = cpu_now(), w2 = wall_now();
    int rc = analyse_bytes(A, bytes, (size_t)n, &r->cfg.params, err, sizeof err);
    double c3 = cpu_now(), w3 = wall_now();
    free(bytes);
    if (rc) goto fail;
    sim.cpu += c1 - c0;
    sim.wall += w1 - w0;
    ana.cpu += c3 - c2;
    ana.wall += w3 - w2;
    double q = (c3 - c2) / (c1 - c0);
    if (q < best) best = q;
    if (q > worst) worst = q;
  }
  const double ratio = ana.cpu / sim.cpu;
  printf("%-9s %6zu cells %6zu junctions: 2 MC cycles %7.2f ms cpu (%7.2f wall), one state "
         "analysed %7.2f ms cpu (%7.2f wall); ratio %.2f (rounds %.2f..%.2f; wall %.2f), goal "
         "<= 1: %s\n",
         scene, r->mesh->nc, epi_mesh_junctions(r->mesh, NULL, 0), 1e3 * sim.cpu / rounds,
         1e3 * sim.wall / rounds, 1e3 * ana.cpu / rounds, 1e3 * ana.wall / rounds, ratio, best,
         worst, ana.wall / sim.wall, ratio <= 1.0 ? "met" : "not met");
  sim_run_free(r);
  analysis_free(A);
  free(cfg);
  return ratio <= 1.0 ? 0 : 1;
fail:
  fprintf(stderr, "bench_analysis: %s: %s\n", scene, err);
  sim_run_free(r);
  analysis_free(A);
  free(cfg);
  return -1;
}

int main(int argc, char **argv)
{
  long cells = 10000, rounds = 40, warm = 50;
  const char *dir = EPI_CONFIG_DIR;
  static const struct option opts[] = {{"cells", required_argument, 0, 'c'},
                                       {"rounds", required_argument, 0, 'r'},
                                       {"warm", required_argument, 0, 'w'},
                                       {"config-dir", required_argument, 0, 'd'},
                                       {"help", no_argument, 0, 'h'},
                                       {0, 0, 0, 0}};
  char err[256];
  int c;
  while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
    switch (c) {
    case 'c':
      if (epi_cli_parse_long("--cells", optarg, 7, 10000000, &cells, err, sizeof err)) goto bad;
      break;
    case 'r':
      if (epi_cli_parse_long("--rounds", optarg, 1, 100000, &rounds, err, sizeof err)) goto bad;
      break;
    case 'w':
      if (epi_cli_parse_long("--warm", optarg, 0, 1000000, &warm, err, sizeof err)) goto bad;
      break;
    case 'd': dir = optarg; break;
    case 'h':
      printf("usage: bench_analysis [--cells N] [--rounds R] [--warm W] [--config-dir DIR]\n");
      return 0;
    default: snprintf(err, sizeof err, "unknown option (see --help)"); goto bad;
    }
  }
  if (optind < argc) {
    snprintf(err, sizeof err, "unexpected argument '%s'", argv[optind]);
    goto bad;
  }
  printf("bench_analysis: one state analysed against 2 sim_node cycles, %ld rounds in "
         "alternation after %ld warm-up cycles (CPU time of this thread; the ratio decides)\n",
         rounds, warm);
  int worst = 0;
  const char *scenes[] = {"confluent", "island"};
  for (size_t i = 0; i < 2; i++) {
    int rc = bench_scene(dir, scenes[i], cells, (int)rounds, (int)warm);
    if (rc < 0) return 1;
    if (rc > worst) worst = rc;
  }
  printf("bench_analysis: goal (analysis <= 2 MC cycles at every scene): %s\n",
         worst ? "not met" : "met");
  return 0;
bad:
  fprintf(stderr, "bench_analysis: %s\n", err);
  return 2;
}
