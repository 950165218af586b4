/* sim_node - run a scene and publish its state over LCM.
 *
 *   sim_node CONFIG [--set key=value]... [--cycles N] [--seed S] [--lcm-url URL] [--quiet]
 *
 * Exit status: 0 done, 2 usage or configuration error, 1 runtime failure (or interrupted).
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "cli.h"
#include "config.h"
#include "sim_progress.h"
#include "sim_run.h"

static volatile sig_atomic_t stop_requested;
static void on_signal(int sig) { stop_requested = sig; }

static void usage(FILE *f)
{
  fprintf(f,
          "usage: sim_node CONFIG [--set key=value]... [--cycles N] [--seed S]\n"
          "                [--lcm-url URL] [--quiet] [--print-config]\n"
          "       sim_node --help | --help-config\n"
          "\n"
          "Runs the scene of CONFIG (YAML) and publishes <prefix>STATE every run.publish_every\n"
          "cycles and <prefix>PARAMS at start and every run.params_every cycles.\n"
          "  --set key=value  override a configuration key (repeatable; later ones win),\n"
          "                   e.g. --set params.K=0.3 --set scene.radius=6\n"
          "  --cycles N       same as --set run.cycles=N\n"
          "  --seed S         same as --set run.seed=S\n"
          "  --lcm-url URL    LCM URL (default: lcm.url, else $LCM_DEFAULT_URL, else LCM's);\n"
          "                   'file://out.lcmlog?mode=w' writes a log without any network\n"
          "  --quiet          no progress lines on stderr\n"
          "  --print-config   print the effective configuration as YAML and exit\n"
          "  --help-config    list every configuration key with its range and default\n");
}

typedef struct {
  const char *config_path;
  epi_cli_sets sets;
  const char *cycles, *seed, *lcm_url;
  int quiet, print_config;
} options;

/* 0 ok, 2 usage error, -1 help printed (exit 0). */
static int parse_args(int argc, char **argv, options *o, char *err, size_t errlen)
{
  memset(o, 0, sizeof *o);
  epi_cli_sets_init(&o->sets);
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    int rc;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      usage(stdout);
      return -1;
    }
    if (!strcmp(a, "--help-config")) {
      epi_config_print_help(stdout);
      return -1;
    }
    if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
      o->quiet = 1;
      continue;
    }
    if (!strcmp(a, "--print-config")) {
      o->print_config = 1;
      continue;
    }
    if ((rc = epi_cli_option(argc, argv, &i, "--set", &v, err, errlen))) {
      if (rc < 0) return 2;
      if (epi_cli_sets_add(&o->sets, v)) return snprintf(err, errlen, "out of memory"), 2;
      continue;
    }
    if ((rc = epi_cli_option(argc, argv, &i, "--cycles", &o->cycles, err, errlen))) {
      if (rc < 0) return 2;
      continue;
    }
    if ((rc = epi_cli_option(argc, argv, &i, "--seed", &o->seed, err, errlen))) {
      if (rc < 0) return 2;
      continue;
    }
    if ((rc = epi_cli_option(argc, argv, &i, "--lcm-url", &o->lcm_url, err, errlen))) {
      if (rc < 0) return 2;
      continue;
    }
    if (a[0] == '-' && a[1]) return snprintf(err, errlen, "unknown option '%s'", a), 2;
    if (o->config_path)
      return snprintf(err, errlen, "more than one CONFIG ('%s' and '%s')", o->config_path, a), 2;
    o->config_path = a;
  }
  if (!o->config_path) return snprintf(err, errlen, "missing CONFIG (a YAML file)"), 2;
  return 0;
}

/* The file, then --set in order, then --cycles / --seed, then the cross-key checks. */
static int build_config(const options *o, epi_config *cfg, char *err, size_t errlen)
{
  epi_config_init(cfg);
  if (epi_config_load_file(cfg, o->config_path, err, errlen)) return 2;
  if (epi_cli_sets_apply(&o->sets, cfg, err, errlen)) return 2;
  const struct { const char *flag, *key, *value; } flags[] = {
      {"--cycles", "run.cycles", o->cycles}, {"--seed", "run.seed", o->seed}};
  for (int i = 0; i < 2; i++) {
    if (!flags[i].value) continue;
    char src[EPI_CONFIG_SRC_LEN], msg[768];
    snprintf(src, sizeof src, "%s %s", flags[i].flag, flags[i].value);
    if (epi_config_set_text(cfg, flags[i].key, flags[i].value, 0, src, msg, sizeof msg)) {
      snprintf(err, errlen, "%s: %s", src, msg);
      return 2;
    }
  }
  return epi_config_finalize(cfg, err, errlen) ? 2 : 0;
}

static int publish_every_due(const sim_run *r, long every)
{
  return every > 0 && r->cycle % every == 0;
}

/* The run proper.  Live control (issue 5) goes at the top of the loop body: handle
 * <prefix>CONTROL with lcm_handle_timeout(lcm, 0) (or block while paused), then step. */
static int run_loop(sim_run *r, sim_progress *prog, char *err, size_t errlen)
{
  if (sim_run_publish_params(r, err, errlen) || sim_run_publish_state(r, err, errlen)) return 1;
  int64_t last_state = r->cycle;
  while (r->cycle < r->cfg.run.cycles && !stop_requested) {
    if (sim_run_step(r, err, errlen)) return 1;
    if (publish_every_due(r, r->cfg.run.publish_every) || r->cycle == r->cfg.run.cycles) {
      if (sim_run_publish_state(r, err, errlen)) return 1;
      last_state = r->cycle;
    }
    if (publish_every_due(r, r->cfg.run.params_every) && r->cycle < r->cfg.run.cycles)
      if (sim_run_publish_params(r, err, errlen)) return 1;
    sim_progress_tick(prog, r);
  }
  if (stop_requested) {
    /* leave the last state in the log / on the bus before going */
    if (last_state != r->cycle && sim_run_publish_state(r, err, errlen)) return 1;
    snprintf(err, errlen, "interrupted by signal %d at cycle %lld of %ld (state published)",
             (int)stop_requested, (long long)r->cycle, r->cfg.run.cycles);
    return 1;
  }
  return 0;
}

int main(int argc, char **argv)
{
  char err[2048] = "";
  options o;
  int rc = parse_args(argc, argv, &o, err, sizeof err);
  if (rc == -1) {
    epi_cli_sets_free(&o.sets);
    return 0;
  }
  if (rc) {
    fprintf(stderr, "sim_node: %s\n", err);
    usage(stderr);
    epi_cli_sets_free(&o.sets);
    return 2;
  }
  epi_config *cfg = malloc(sizeof *cfg);
  if (!cfg) return fprintf(stderr, "sim_node: out of memory\n"), 1;
  rc = build_config(&o, cfg, err, sizeof err);
  epi_cli_sets_free(&o.sets);
  if (rc) {
    fprintf(stderr, "sim_node: %s\n", err);
    free(cfg);
    return 2;
  }
  if (o.print_config) {
    rc = epi_config_write_yaml(cfg, stdout, err, sizeof err);
    free(cfg);
    if (rc) fprintf(stderr, "sim_node: %s\n", err);
    return rc ? 1 : 0;
  }

  /* --lcm-url is a transport choice of this process, so it is not written into the
   * effective configuration (a replayed config_yaml must not overwrite the same log). */
  const char *url = epi_cli_lcm_url(o.lcm_url && *o.lcm_url ? o.lcm_url : cfg->lcm.url);
  lcm_t *lcm = lcm_create(url);
  if (!lcm) {
    fprintf(stderr, "sim_node: cannot open LCM URL '%s'\n", url ? url : "(LCM's default)");
    free(cfg);
    return 1;
  }
  int config_error = 0;
  sim_run *r = sim_run_alloc(cfg, lcm, err, sizeof err, &config_error);
  free(cfg);
  if (!r) {
    fprintf(stderr, "sim_node: %s\n", err);
    lcm_destroy(lcm);
    return config_error ? 2 : 1;
  }

  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);

  sim_progress prog;
  sim_progress_init(&prog, r, o.quiet ? 0.0 : r->cfg.run.progress_every);
  if (!o.quiet)
    fprintf(stderr, "sim_node: run %s: %s scene, %zu cells, %zu vertices, substrate %s, "
            "%ld cycles, seed %ld, url %s\n", r->run_id, epi_scene_kind_name(r->cfg.scene.kind),
            r->mesh->nc, r->mesh->nv, r->sub ? "on" : "off", r->cfg.run.cycles, r->cfg.run.seed,
            url ? url : "(LCM's default)");
  rc = run_loop(r, &prog, err, sizeof err);
  if (!o.quiet) sim_progress_final(&prog, r);
  if (rc) fprintf(stderr, "sim_node: %s\n", err);
  sim_run_free(r);
  lcm_destroy(lcm);
  return rc;
}
