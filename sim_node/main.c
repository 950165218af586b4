/* sim_node - run a scene and publish its state over LCM.
 *
 *   sim_node CONFIG [--set key=value]... [--cycles N] [--seed S] [--lcm-url URL] [--quiet]
 *            [--checkpoint-out FILE] [--checkpoint-dir DIR [--checkpoint-overwrite]]
 *            [--record FILE] [--no-control]
 *            [--with-analysis DIR [--analysis-arg OPT]... [--analysis-queue N]
 *             [--analysis-queue-mb M]]
 *   sim_node --resume FILE [--cycles N] [--set key=value]... [--lcm-url URL] ...
 *
 * Live control (docs/control.md): unless the URL is a file:// log or --no-control is given,
 * requests on <prefix>CONTROL are handled at every cycle boundary (sim_control.h).
 *
 * Exit status: 0 done (also after a `stop` request), 2 usage or configuration error (also a
 * scene larger than the machine's available memory, refused before allocating), 3 out of
 * memory (an allocation failed all the same), 1 other runtime failure (or a signal), 4 the
 * in-process analysis (--with-analysis) lost states or left some unanalysed.
 */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include "cli.h"
#include "config.h"
#include "log_writer.h"
#include "mem_estimate.h"
#include "sim_analysis.h"
#include "sim_checkpoint.h"
#include "sim_control.h"
#include "sim_progress.h"
#include "sim_run.h"
#include "udpm_buffer.h"
#include "version.h"

static volatile sig_atomic_t stop_requested;
static void on_signal(int sig) { stop_requested = sig; }

static void usage(FILE *f)
{
  fprintf(f,
          "usage: sim_node CONFIG [--set key=value]... [--cycles N] [--seed S]\n"
          "                [--lcm-url URL] [--quiet] [--print-config | --get KEY]\n"
          "                [--checkpoint-out FILE] [--checkpoint-dir DIR]\n"
          "                [--checkpoint-overwrite] [--record FILE] [--no-control] [--paused]\n"
          "                [--with-analysis DIR [--analysis-arg OPT]... [--analysis-queue N]\n"
          "                 [--analysis-queue-mb M]]\n"
          "       sim_node --resume FILE [--cycles N] [--set key=value]... [options]\n"
          "       sim_node --help | --help-config | --version\n"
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
          "  --checkpoint-out FILE  write a checkpoint when the run ends (also on stop/signal)\n"
          "  --checkpoint-dir DIR   `simctl checkpoint NAME` writes DIR/NAME (a bare file\n"
          "                   name); without this option such requests are refused\n"
          "  --checkpoint-overwrite  let `simctl checkpoint NAME` replace an existing DIR/NAME\n"
          "  --record FILE    also write every message published to the event log FILE\n"
          "                   (what was sent, whatever the network lost; writes checked)\n"
          "  --resume FILE    continue the run of a checkpoint (its configuration, state and\n"
          "                   generator); --cycles N is the new total; --set only for live\n"
          "                   keys and lcm.url, lcm.prefix, run.id\n"
          "  --no-control     do not listen on <prefix>CONTROL\n"
          "  --with-analysis DIR  run analysis_node's analysis in this process (a thread, fed\n"
          "                   through LCM's memq://): DIR/profile.csv and DIR/summary.yaml\n"
          "                   at the end, PROFILE on the bus; STATE then stays off the bus\n"
          "                   (for large tissues: docs/throughput.md); with --record FILE\n"
          "                   the states are kept in the log\n"
          "  --analysis-arg OPT  one more analysis_node option for it (repeatable), e.g.\n"
          "                   --analysis-arg=--from-cycle=100\n"
          "  --analysis-queue N  states that may wait for it (default 1000), and\n"
          "  --analysis-queue-mb M  megabytes of them (default 512, by the sizes of the states\n"
          "                   queued), but always 2; one more is not queued, counted as lost\n"
          "  --paused         start paused (after publishing the first state): nothing runs\n"
          "                   until `simctl resume` or `simctl step N`\n"
          "  --print-config   print the effective configuration as YAML and exit\n"
          "  --get KEY        print the effective value of one key (scene.type, lcm.prefix,\n"
          "                   params.K ...) as the YAML output writes it, and exit\n"
          "  --help-config    list every configuration key with its range and default\n");
}

typedef struct {
  const char *config_path;
  epi_cli_sets sets;
  const char *cycles, *seed, *lcm_url, *resume, *checkpoint_out, *checkpoint_dir, *record, *get;
  const char *with_analysis;   /* --with-analysis DIR */
  epi_cli_sets analysis_args;  /* --analysis-arg OPT... */
  long analysis_queue;         /* --analysis-queue N (0: the default) */
  long analysis_queue_mb;      /* --analysis-queue-mb M (0: the default) */
  int quiet, print_config, no_control, paused, checkpoint_overwrite;
} options;

/* 0 ok, 2 usage error, -1 help or version printed (exit 0). */
static int parse_args(int argc, char **argv, options *o, char *err, size_t errlen)
{
  enum { O_HELP_CONFIG = 256, O_VERSION, O_PAUSED, O_NO_CONTROL, O_RESUME, O_CHECKPOINT_OUT,
         O_PRINT_CONFIG, O_GET, O_SET, O_CYCLES, O_SEED, O_LCM_URL, O_CHECKPOINT_DIR,
         O_CHECKPOINT_OVERWRITE, O_RECORD, O_WITH_ANALYSIS, O_ANALYSIS_ARG, O_ANALYSIS_QUEUE,
         O_ANALYSIS_QUEUE_MB };
  static const struct option opts[] = {
      {"help", no_argument, NULL, 'h'},
      {"help-config", no_argument, NULL, O_HELP_CONFIG},
      {"version", no_argument, NULL, O_VERSION},
      {"quiet", no_argument, NULL, 'q'},
      {"paused", no_argument, NULL, O_PAUSED},
      {"no-control", no_argument, NULL, O_NO_CONTROL},
      {"resume", required_argument, NULL, O_RESUME},
      {"checkpoint-out", required_argument, NULL, O_CHECKPOINT_OUT},
      {"print-config", no_argument, NULL, O_PRINT_CONFIG},
      {"get", required_argument, NULL, O_GET},
      {"set", required_argument, NULL, O_SET},
      {"cycles", required_argument, NULL, O_CYCLES},
      {"seed", required_argument, NULL, O_SEED},
      {"lcm-url", required_argument, NULL, O_LCM_URL},
      {"checkpoint-dir", required_argument, NULL, O_CHECKPOINT_DIR},
      {"checkpoint-overwrite", no_argument, NULL, O_CHECKPOINT_OVERWRITE},
      {"record", required_argument, NULL, O_RECORD},
      {"with-analysis", required_argument, NULL, O_WITH_ANALYSIS},
      {"analysis-arg", required_argument, NULL, O_ANALYSIS_ARG},
      {"analysis-queue", required_argument, NULL, O_ANALYSIS_QUEUE},
      {"analysis-queue-mb", required_argument, NULL, O_ANALYSIS_QUEUE_MB},
      {NULL, 0, NULL, 0}};
  memset(o, 0, sizeof *o);
  epi_cli_sets_init(&o->sets);
  epi_cli_sets_init(&o->analysis_args);
  opterr = 0;
  int c;
  while ((c = getopt_long(argc, argv, ":hq", opts, NULL)) != -1) {
    switch (c) {
    case 'h': usage(stdout); return -1;
    case O_HELP_CONFIG: epi_config_print_help(stdout); return -1;
    case O_VERSION: epi_version_print(stdout, "sim_node"); return -1;
    case 'q': o->quiet = 1; break;
    case O_PAUSED: o->paused = 1; break;
    case O_NO_CONTROL: o->no_control = 1; break;
    case O_RESUME: o->resume = optarg; break;
    case O_CHECKPOINT_OUT: o->checkpoint_out = optarg; break;
    case O_PRINT_CONFIG: o->print_config = 1; break;
    case O_GET: o->get = optarg; break;
    case O_SET:
      if (epi_cli_sets_add(&o->sets, optarg)) return snprintf(err, errlen, "out of memory"), 2;
      break;
    case O_CYCLES: o->cycles = optarg; break;
    case O_SEED: o->seed = optarg; break;
    case O_LCM_URL: o->lcm_url = optarg; break;
    case O_CHECKPOINT_DIR: o->checkpoint_dir = optarg; break;
    case O_CHECKPOINT_OVERWRITE: o->checkpoint_overwrite = 1; break;
    case O_RECORD: o->record = optarg; break;
    case O_WITH_ANALYSIS: o->with_analysis = optarg; break;
    case O_ANALYSIS_ARG:
      if (epi_cli_sets_add(&o->analysis_args, optarg)) return snprintf(err, errlen, "out of memory"), 2;
      break;
    case O_ANALYSIS_QUEUE:
      if (epi_cli_parse_long("--analysis-queue", optarg, 1, 1000000, &o->analysis_queue, err, errlen))
        return 2;
      break;
    case O_ANALYSIS_QUEUE_MB:
      if (epi_cli_parse_long("--analysis-queue-mb", optarg, 1, 1000000, &o->analysis_queue_mb,
                             err, errlen))
        return 2;
      break;
    default: epi_cli_getopt_error(c, opts, argv, err, errlen); return 2;
    }
  }
  for (int i = optind; i < argc; i++) {
    if (o->config_path)
      return snprintf(err, errlen, "more than one CONFIG ('%s' and '%s')", o->config_path,
                      argv[i]), 2;
    o->config_path = argv[i];
  }
  if (o->resume && o->config_path)
    return snprintf(err, errlen, "give CONFIG or --resume FILE, not both"), 2;
  if (o->resume && o->seed)
    return snprintf(err, errlen, "--seed with --resume: the generator state comes from the "
                    "checkpoint"), 2;
  if (!o->config_path && !o->resume)
    return snprintf(err, errlen, "missing CONFIG (a YAML file) or --resume FILE"), 2;
  if (o->checkpoint_overwrite && !o->checkpoint_dir)
    return snprintf(err, errlen, "--checkpoint-overwrite needs --checkpoint-dir DIR"), 2;
  if (!o->with_analysis && (o->analysis_args.n || o->analysis_queue || o->analysis_queue_mb))
    return snprintf(err, errlen, "%s needs --with-analysis DIR",
                    o->analysis_args.n ? "--analysis-arg"
                    : o->analysis_queue ? "--analysis-queue" : "--analysis-queue-mb"), 2;
  if (o->with_analysis && !*o->with_analysis)
    return snprintf(err, errlen, "--with-analysis needs a directory (got an empty name)"), 2;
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

/* --get KEY: the value as the YAML output writes it (strings unquoted), one line. */
static int print_key(const epi_config *cfg, const char *key, char *err, size_t errlen)
{
  const epi_config_key *k = epi_config_key_find(key);
  if (!k) {
    snprintf(err, errlen, "--get %s: unknown key (sim_node --help-config lists them)", key);
    return 1;
  }
  char text[EPI_CONFIG_URL_LEN + 8];
  epi_config_key_text(cfg, k, text, sizeof text);
  printf("%s\n", text);
  return 0;
}

static int publish_every_due(const sim_run *r, long every)
{
  return every > 0 && r->cycle % every == 0;
}

/* The run proper.  At every cycle boundary the control requests that have arrived are
 * handled first (blocking there while paused), then one cycle runs.  A resumed run does
 * not publish its first state again: the run it continues published that cycle. */
/* Exit status of a failed publication: 3 when memory ran out, else 1. */
static int oom_or_1(int rc) { return rc == EPI_ENOMEM ? 3 : 1; }

static int run_loop(sim_run *r, sim_control *ctl, int resumed, sim_progress *prog, char *err,
                    size_t errlen)
{
  int prc;
  if ((prc = sim_run_publish_params(r, err, errlen))) return oom_or_1(prc);
  if (!resumed && (prc = sim_run_publish_state(r, err, errlen))) return oom_or_1(prc);
  int64_t last_state = r->cycle;
  while (!stop_requested) {
    double t0 = sim_now();
    int stop = ctl && sim_control_boundary(ctl, &stop_requested);
    prog->seconds_control += sim_now() - t0;
    if (stop) break;
    if (stop_requested || r->cycle >= r->cfg.run.cycles) break;
    if (sim_run_step(r, err, errlen)) return 1;
    t0 = sim_now();
    if (ctl) sim_control_cycle_done(ctl);
    double t1 = sim_now();
    prog->seconds_control += t1 - t0;
    if (publish_every_due(r, r->cfg.run.publish_every) || r->cycle == r->cfg.run.cycles) {
      if ((prc = sim_run_publish_state(r, err, errlen))) return oom_or_1(prc);
      last_state = r->cycle;
    }
    if (publish_every_due(r, r->cfg.run.params_every) && r->cycle < r->cfg.run.cycles)
      if ((prc = sim_run_publish_params(r, err, errlen))) return oom_or_1(prc);
    prog->seconds_publish += sim_now() - t1;
    sim_progress_tick(prog, r);
  }
  /* leave the last state in the log / on the bus before going (stop, signal, or a
   * run.cycles lowered below the current cycle) */
  if (last_state != r->cycle && (prc = sim_run_publish_state(r, err, errlen))) return oom_or_1(prc);
  /* then how many STATEs there were: a subscriber counts the ones lost after its last */
  if ((prc = sim_run_publish_end(r, err, errlen))) return oom_or_1(prc);
  if (stop_requested) {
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
    epi_cli_sets_free(&o.analysis_args);
    return 0;
  }
  if (rc) {
    fprintf(stderr, "sim_node: %s\n", err);
    usage(stderr);
    epi_cli_sets_free(&o.sets);
    epi_cli_sets_free(&o.analysis_args);
    return 2;
  }
  /* the one directory the bus may write checkpoints into, fixed now: renaming or replacing
   * the path later does not move where they go */
  int ckpt_dirfd = -1;
  if (o.checkpoint_dir) {
    ckpt_dirfd = open(o.checkpoint_dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (ckpt_dirfd < 0) {
      fprintf(stderr, "sim_node: --checkpoint-dir %s: %s\n", o.checkpoint_dir,
              errno == ENOTDIR ? "not a directory" : strerror(errno));
      epi_cli_sets_free(&o.sets);
      epi_cli_sets_free(&o.analysis_args);
      return 2;
    }
  }
  epi_config *cfg = malloc(sizeof *cfg);
  if (!cfg) return fprintf(stderr, "sim_node: out of memory\n"), 1;
  epi_checkpoint ck;
  epi_cli_sets live;
  memset(&ck, 0, sizeof ck);
  epi_cli_sets_init(&live);
  if (o.resume)
    rc = sim_resume_load(o.resume, &o.sets, o.cycles, &ck, cfg, &live, err, sizeof err);
  else
    rc = build_config(&o, cfg, err, sizeof err);
  /* and before anything is allocated, a size the machine cannot hold is refused */
  if (rc || (!o.print_config && !o.get && epi_mem_check(cfg, err, sizeof err))) {
    fprintf(stderr, "sim_node: %s\n", err);
    epi_checkpoint_release(&ck);
    epi_cli_sets_free(&live);
    epi_cli_sets_free(&o.sets);
    epi_cli_sets_free(&o.analysis_args);
    free(cfg);
    return 2;
  }
  if (o.print_config || o.get) {
    rc = o.get ? print_key(cfg, o.get, err, sizeof err)
               : epi_config_write_yaml(cfg, stdout, err, sizeof err);
    epi_checkpoint_release(&ck);
    epi_cli_sets_free(&live);
    epi_cli_sets_free(&o.sets);
    epi_cli_sets_free(&o.analysis_args);
    free(cfg);
    if (rc) fprintf(stderr, "sim_node: %s\n", err);
    return rc ? (o.get ? 2 : 1) : 0;
  }

  /* --lcm-url is a transport choice of this process, so it is not written into the
   * effective configuration (a replayed config_yaml must not overwrite the same log). */
  const char *url = epi_cli_lcm_url(o.lcm_url && *o.lcm_url ? o.lcm_url : cfg->lcm.url);
  /* A log to write: LCM's file:// provider would drop write errors (a full disk ended the
   * log silently with exit 0), so the events go through the checked writer instead. */
  char *log_path = epi_log_writer_url_path(url);
  epi_log_writer *logw = NULL;
  lcm_t *lcm = NULL;
  int open_failed = 0;
  if (log_path && o.record) {
    fprintf(stderr, "sim_node: --record with a file:// URL: the URL is the log already\n");
    open_failed = 1;
  } else if (log_path || o.record) {
    logw = epi_log_writer_open(log_path ? log_path : o.record, err, sizeof err);
    if (!logw) fprintf(stderr, "sim_node: %s\n", err), open_failed = 1;
  }
  if (!log_path && !open_failed) {
    lcm = lcm_create(url);
    if (!lcm) fprintf(stderr, "sim_node: cannot open LCM URL '%s'\n", url ? url : "(LCM's default)"),
        open_failed = 1;
  }
  free(log_path);
  if (open_failed) {
    if (lcm) lcm_destroy(lcm);
    epi_log_writer_close(logw, err, sizeof err);
    epi_checkpoint_release(&ck);
    epi_cli_sets_free(&live);
    epi_cli_sets_free(&o.sets);
    epi_cli_sets_free(&o.analysis_args);
    free(cfg);
    return 1;
  }
  int config_error = 1;
  sim_run *r = o.resume ? sim_run_from_checkpoint(&ck, cfg, lcm, err, sizeof err)
                        : sim_run_alloc(cfg, lcm, err, sizeof err, &config_error);
  epi_checkpoint_release(&ck);
  free(cfg);
  if (r && o.resume && sim_resume_apply_live(r, &live, err, sizeof err)) {
    sim_run_free(r);
    r = NULL;
  }
  epi_cli_sets_free(&live);
  epi_cli_sets_free(&o.sets);
  if (!r) {
    if (config_error == SIM_RUN_OUT_OF_MEMORY)
      fprintf(stderr, "sim_node: out of memory: %s (the configuration passed its checks; the "
              "machine could not give the memory: free some, or make the scene smaller)\n", err);
    else
      fprintf(stderr, "sim_node: %s\n", err);
    if (lcm) lcm_destroy(lcm);
    epi_log_writer_close(logw, err, sizeof err);
    return config_error == SIM_RUN_OUT_OF_MEMORY ? 3 : config_error ? 2 : 1;
  }
  r->log = logw;
  /* cfg is freed: a URL taken from its lcm.url is the run's copy from here on (url pointed
   * into cfg, and was read after the free) */
  if (!(o.lcm_url && *o.lcm_url)) url = epi_cli_lcm_url(r->cfg.lcm.url);
  const long state_bytes = sim_run_state_size(r);
  if (lcm && !o.with_analysis) {
    /* a STATE larger than a subscriber's buffer is lost whole: said before the run (also
     * when resumed, whose first STATE comes later), and again if a later one grows past it */
    epi_udpm_watch_init(&r->udpm, url);
    sim_run_check_state_size(r, state_bytes);
  }

  /* LCM's receive thread must not take our signals: block them while it starts. */
  sigset_t sigs, old;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &sigs, &old);
  sim_control *ctl = NULL;
  if (!o.no_control && !(url && !strncmp(url, "file://", 7))) {
    ctl = sim_control_alloc(r, lcm, err, sizeof err);
    if (!ctl) fprintf(stderr, "sim_node: %s; running without live control\n", err);
    else if (o.paused) sim_control_set_paused(ctl, 1);
    if (ctl && ckpt_dirfd >= 0)
      sim_control_set_checkpoint_dir(ctl, ckpt_dirfd, o.checkpoint_dir, o.checkpoint_overwrite);
  }
  sim_analysis *inproc = NULL;
  if (o.with_analysis) { /* with the signals blocked: they stay this thread's */
    const long cap = o.analysis_queue ? o.analysis_queue : SIM_ANALYSIS_QUEUE_STATES;
    const long mb = o.analysis_queue_mb ? o.analysis_queue_mb : SIM_ANALYSIS_QUEUE_MB;
    int usage_error = 0;
    inproc = sim_analysis_start(o.with_analysis, r->cfg.lcm.prefix, r->run_id, &o.analysis_args,
                                lcm, cap, mb << 20, &usage_error, err, sizeof err);
    if (!inproc) {
      fprintf(stderr, "sim_node: --with-analysis: %s\n", err);
      pthread_sigmask(SIG_SETMASK, &old, NULL);
      if (ctl) sim_control_free(ctl);
      sim_run_free(r);
      if (lcm) lcm_destroy(lcm);
      epi_log_writer_close(logw, err, sizeof err);
      epi_cli_sets_free(&o.analysis_args);
      if (ckpt_dirfd >= 0) close(ckpt_dirfd);
      return usage_error ? 2 : 1;
    }
    r->inproc = inproc;
    if (!o.quiet)
      fprintf(stderr, "sim_node: analysis in this process (outputs in %s), STATE off the bus; up "
              "to %ld states and %ld MB of them (the first is %.3g MB) may wait for it\n",
              o.with_analysis, cap, mb, (state_bytes > 0 ? state_bytes : 0) / 1048576.0);
  }
  pthread_sigmask(SIG_SETMASK, &old, NULL);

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
  if (!o.quiet && o.resume)
    fprintf(stderr, "sim_node: resumed from %s at cycle %lld (revision %d)\n", o.resume,
            (long long)r->cycle, r->revision);
  rc = run_loop(r, ctl, o.resume != NULL, &prog, err, sizeof err);
  epi_cli_sets_free(&o.analysis_args);
  if (!o.quiet) sim_progress_final(&prog, r);
  if (!o.quiet)
    fprintf(stderr, "sim_node: cached cell measures resynced every %d cycles, largest drift "
            "corrected %.3g (relative)\n", EPI_MESH_RESYNC_EVERY, r->cache_drift);
  if (rc) fprintf(stderr, "sim_node: %s%s\n", rc == 3 ? "out of memory: " : "", err);
  if (inproc) { /* the run has published its last state: the analysis finishes */
    sim_analysis_queue_report q;
    r->inproc = NULL;
    int arc = sim_analysis_finish(inproc, stop_requested, &q);
    if (q.overflowed)
      fprintf(stderr, "sim_node: %lld states were not given to the in-process analysis: its "
              "queue was full (--analysis-queue, --analysis-queue-mb; counted as lost in its "
              "summary.yaml)\n", (long long)q.overflowed);
    if (!o.quiet || q.overflowed)
      fprintf(stderr, "sim_node: the in-process analysis's queue held at most %ld states and "
              "%ld bytes at once\n", q.peak_states, q.peak_bytes);
    if (arc)
      fprintf(stderr, "sim_node: the in-process analysis ended with status %d (%s)\n", arc,
              arc == 4 ? "states lost or left unanalysed" : "see its messages above");
    if (!rc && arc) rc = arc == 4 ? 4 : 1; /* after the run's own error, printed above */
  }
  if (o.checkpoint_out) {
    char cerr[1024];
    size_t bytes = 0;
    if (sim_run_checkpoint(r, o.checkpoint_out, &bytes, cerr, sizeof cerr)) {
      fprintf(stderr, "sim_node: %s\n", cerr);
      if (!rc) rc = 1;
    } else if (!o.quiet) {
      fprintf(stderr, "sim_node: checkpoint of cycle %lld written to %s (%zu bytes)\n",
              (long long)r->cycle, o.checkpoint_out, bytes);
    }
  }
  if (ctl) {
    if (!o.quiet) sim_control_print_counts(ctl, stderr);
    sim_control_free(ctl);
  }
  sim_run_free(r);
  if (lcm) lcm_destroy(lcm);
  if (epi_log_writer_close(logw, err, sizeof err)) {
    fprintf(stderr, "sim_node: %s\n", err);
    if (!rc) rc = 1;
  }
  if (ckpt_dirfd >= 0) close(ckpt_dirfd);
  return rc;
}
