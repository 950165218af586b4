/* analysis_node - profiles and summaries of a tissue run from its STATE/PARAMS messages.
 *
 *   analysis_node [--lcm-url URL] [--out DIR] [--from-cycle N] [--prefix P] [--run-id ID]
 *                 [--publish-every N] [--profile-url URL] [--status-every S]
 *
 * Subscribes to <prefix>STATE and <prefix>PARAMS on any LCM URL.  A file:// log opened for
 * reading (mode=r) is first checked event by event (logscan.h); the valid prefix is
 * analysed and the program stops at its end.  Live URLs run until SIGINT/SIGTERM.  At the
 * end (or on the signal) it writes DIR/profile.csv and DIR/summary.yaml and publishes
 * <prefix>PROFILE.  Exit status: 0 = fine (also after SIGINT/SIGTERM), 1 = outputs could not
 * be written or LCM failed, 2 = usage, 3 = the input had errors (damaged log, undecodable
 * or invalid messages); the outputs then hold what was valid.  See docs/analysis.md.
 */
#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <lcm/lcm.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/time.h>

#include "analysis.h"
#include "cli.h"
#include "epi_params_t.h"
#include "epi_profile_t.h"
#include "epi_state_t.h"
#include "logscan.h"
#include "output.h"
#include "msg_decode.h"
#include "params_msg.h"

#define MAX_REPORTED 10 /* per-message problems printed in full; the rest are counted */

typedef struct {
  int32_t revision;
  epi_params params;
  epi_scene_kind kind;
  long sample_from; /* run.sample_from: the default start of the window */
} param_rev;

typedef struct {
  /* options */
  const char *url, *out, *prefix, *run_id_opt, *profile_url;
  long from_cycle, publish_every; /* from_cycle < 0: the run's run.sample_from (PARAMS) */
  double status_every; /* seconds between live status lines (live URLs only; 0: none) */
  /* channels */
  char ch_state[128], ch_params[128], ch_profile[128];
  lcm_t *lcm, *lcm_pub;
  /* the run followed */
  char run_id[256];
  int have_run;
  int64_t last_seq;
  int have_seq;
  /* parameters by revision */
  param_rev *revs;
  int nrevs;
  /* counters */
  int64_t events, dropped, rejected, burn_in, other_run, out_of_order, no_params;
  int64_t profiles_published;
  int reported;
  char input_error[600];
  analysis *A;
} node;

static volatile sig_atomic_t g_stop = 0;
static void on_signal(int sig) { g_stop = sig; }

static int64_t now_us(void)
{
  struct timeval tv;
  gettimeofday(&tv, NULL);
  return (int64_t)tv.tv_sec * 1000000 + tv.tv_usec;
}

/* A problem with the input: the first is kept for summary.yaml and the exit status; the
 * first MAX_REPORTED are printed. */
static void input_problem(node *N, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void input_problem(node *N, const char *fmt, ...)
{
  char msg[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (!N->input_error[0]) snprintf(N->input_error, sizeof N->input_error, "%s", msg);
  if (N->reported++ < MAX_REPORTED) fprintf(stderr, "analysis_node: %s\n", msg);
}

/* Where a message came from, for messages: the event index in a log, else the channel. */
static void where(const node *N, const char *channel, char *buf, size_t len)
{
  snprintf(buf, len, "event %lld (channel %s)", (long long)N->events, channel);
}

/* Follow one run: the --run-id, else the first one seen. */
static int follow(node *N, const char *run_id)
{
  if (!N->have_run) {
    snprintf(N->run_id, sizeof N->run_id, "%s", N->run_id_opt ? N->run_id_opt : run_id);
    N->have_run = 1;
  }
  if (strcmp(N->run_id, run_id) != 0) {
    N->other_run++;
    return 0;
  }
  return 1;
}

static const param_rev *find_rev(const node *N, int32_t rev)
{
  for (int i = N->nrevs - 1; i >= 0; i--)
    if (N->revs[i].revision == rev) return &N->revs[i];
  return NULL;
}

/* A message that io/msg_decode.h refused (damaged, or not the type): reported and counted.
 * (Those decoders check the bytes against the type's layout before LCM's generated
 * decoder, which trusts the lengths it reads, and read version-1 logs too.) */
static void undecodable(node *N, const char *at, const char *why)
{
  input_problem(N, "%s: %s", at, why);
  N->rejected++;
}

static void on_params(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  node *N = user;
  char at[200];
  where(N, channel, at, sizeof at);
  epi_params_t msg;
  char why[300];
  if (epi_msg_decode_params(rbuf->data, rbuf->data_size, &msg, NULL, why, sizeof why)) {
    undecodable(N, at, why);
    return;
  }
  if (follow(N, msg.run_id)) {
    char err[700];
    epi_config *cfg = malloc(sizeof *cfg);
    if (!cfg) {
      input_problem(N, "%s: out of memory", at);
    } else if (analysis_config_from_msg(&msg, cfg, err, sizeof err) != 0) {
      input_problem(N, "%s: %s", at, err);
      N->rejected++;
    } else if (!find_rev(N, msg.revision)) {
      param_rev *nr = realloc(N->revs, (size_t)(N->nrevs + 1) * sizeof *nr);
      if (nr) {
        N->revs = nr;
        nr[N->nrevs].revision = msg.revision;
        nr[N->nrevs].params = cfg->params;
        nr[N->nrevs].kind = cfg->scene.kind;
        nr[N->nrevs].sample_from = cfg->run.sample_from;
        N->nrevs++;
      }
    }
    free(cfg);
  }
  epi_params_t_decode_cleanup(&msg);
}

static void publish_profile(node *N)
{
  lcm_t *out = N->lcm_pub;
  if (!out) return;
  epi_profile_t prof;
  analysis_summary sum;
  if (analysis_finish(N->A, &prof, &sum) != 0) return;
  prof.utime = now_us();
  prof.run_id = N->run_id;
  prof.seq = N->profiles_published++;
  prof.dropped = N->dropped;
  if (epi_profile_t_publish(out, N->ch_profile, &prof) != 0)
    fprintf(stderr, "analysis_node: could not publish %s\n", N->ch_profile);
  analysis_profile_release(&prof);
}

/* The start of the window: --from-cycle, else the run's run.sample_from (the scene's
 * protocol: docs/model.md, "Remodelled scenes"), as the state's PARAMS revision has it. */
static long from_cycle(node *N, const param_rev *pr)
{
  return N->from_cycle >= 0 ? N->from_cycle : pr->sample_from;
}

static void on_state(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  node *N = user;
  char at[200];
  where(N, channel, at, sizeof at);
  epi_state_t msg;
  char why[300];
  if (epi_msg_decode_state(rbuf->data, rbuf->data_size, &msg, NULL, why, sizeof why)) {
    undecodable(N, at, why);
    return;
  }
  if (!follow(N, msg.run_id)) goto done;
  /* sequence gaps = lost messages; repeats and reordering are skipped */
  if (N->have_seq && msg.seq <= N->last_seq) {
    N->out_of_order++;
    goto done;
  }
  if (N->have_seq && msg.seq > N->last_seq + 1) N->dropped += msg.seq - N->last_seq - 1;
  N->last_seq = msg.seq;
  N->have_seq = 1;
  const param_rev *pr = find_rev(N, msg.param_revision);
  if (!pr) {
    if (N->no_params++ == 0)
      fprintf(stderr, "analysis_node: %s: no PARAMS revision %d seen yet; skipping such states\n",
              at, msg.param_revision);
    goto done;
  }
  if (msg.cycle < from_cycle(N, pr)) {
    N->burn_in++;
    goto done;
  }
  char err[512];
  if (analysis_add_state(N->A, &msg, &pr->params, err, sizeof err) != 0) {
    input_problem(N, "%s: %s", at, err);
    N->rejected++;
    goto done;
  }
  if (N->publish_every > 0 && N->A->states % N->publish_every == 0) publish_profile(N);
done:
  epi_state_t_decode_cleanup(&msg);
}

/* file://PATH?query with mode r (the default): the path, else NULL. */
static char *file_read_path(const char *url, int *write_mode)
{
  *write_mode = 0;
  if (!url || strncmp(url, "file://", 7) != 0) return NULL;
  const char *p = url + 7, *q = strchr(p, '?');
  if (q && (strstr(q, "mode=w") || strstr(q, "mode=a"))) {
    *write_mode = 1;
    return NULL;
  }
  size_t n = q ? (size_t)(q - p) : strlen(p);
  char *path = malloc(n + 1);
  if (path) {
    memcpy(path, p, n);
    path[n] = 0;
  }
  return path;
}

static void usage(FILE *f)
{
  fprintf(f,
          "usage: analysis_node [--lcm-url URL] [--out DIR] [--from-cycle N] [--prefix P]\n"
          "                     [--run-id ID] [--publish-every N] [--profile-url URL]\n"
          "                     [--status-every S]\n"
          "  --lcm-url URL       where STATE/PARAMS come from (udpm://, memq://, or a log\n"
          "                      file://PATH?mode=r&speed=0, analysed up to its end)\n"
          "  --out DIR           output directory for profile.csv and summary.yaml (default .)\n"
          "  --from-cycle N      average only states with cycle >= N (default: the run's\n"
          "                      run.sample_from, from PARAMS: the end of its anneal and\n"
          "                      burn-in; 0 when the configuration sets none)\n"
          "  --prefix P          channel prefix (default EPI_)\n"
          "  --run-id ID         follow this run (default: the first run id seen)\n"
          "  --publish-every N   publish <prefix>PROFILE every N analysed states (default 10;\n"
          "                      0: only at the end); always once at the end\n"
          "  --profile-url URL   publish PROFILE on this LCM URL instead of --lcm-url (needed\n"
          "                      to publish at all when reading a log file)\n"
          "  --status-every S    on a live URL, print a status line every S seconds: cycle,\n"
          "                      edge traction, centre stress, mean tension, dropped (default 2;\n"
          "                      0: none)\n"
          "exit: 0 ok, 1 output/LCM failure, 2 usage, 3 input errors (outputs hold the valid part)\n");
}

static int parse_args(node *N, int argc, char **argv)
{
  char err[256];
  for (int i = 1; i < argc; i++) {
    const char *v = NULL;
    int r;
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      usage(stdout);
      exit(0);
    }
#define OPT(name, dst)                                                                        \
  if ((r = epi_cli_option(argc, argv, &i, name, &v, err, sizeof err)) != 0) {                 \
    if (r < 0) goto bad;                                                                      \
    dst = v;                                                                                  \
    continue;                                                                                 \
  }
    OPT("--lcm-url", N->url);
    OPT("--out", N->out);
    OPT("--prefix", N->prefix);
    OPT("--run-id", N->run_id_opt);
    OPT("--profile-url", N->profile_url);
#undef OPT
    if ((r = epi_cli_option(argc, argv, &i, "--from-cycle", &v, err, sizeof err)) != 0) {
      if (r < 0 || epi_cli_parse_long("--from-cycle", v, 0, LONG_MAX,
                                      &N->from_cycle, err, sizeof err))
        goto bad;
      continue;
    }
    if ((r = epi_cli_option(argc, argv, &i, "--publish-every", &v, err, sizeof err)) != 0) {
      if (r < 0 ||
          epi_cli_parse_long("--publish-every", v, 0, 1000000000L, &N->publish_every, err, sizeof err))
        goto bad;
      continue;
    }
    if ((r = epi_cli_option(argc, argv, &i, "--status-every", &v, err, sizeof err)) != 0) {
      long sec;
      if (r < 0 || epi_cli_parse_long("--status-every", v, 0, 3600, &sec, err, sizeof err)) goto bad;
      N->status_every = (double)sec;
      continue;
    }
    snprintf(err, sizeof err, "unknown argument '%s'", argv[i]);
  bad:
    fprintf(stderr, "analysis_node: %s\n", err);
    usage(stderr);
    return -1;
  }
  return 0;
}

static int write_outputs(node *N, const char *scene)
{
  epi_profile_t prof;
  analysis_summary sum;
  char err[600];
  if (analysis_finish(N->A, &prof, &sum) != 0) {
    fprintf(stderr, "analysis_node: out of memory\n");
    return -1;
  }
  /* the window's start as applied: --from-cycle, else the last PARAMS' run.sample_from */
  long from = N->from_cycle >= 0 ? N->from_cycle
               : N->nrevs        ? from_cycle(N, &N->revs[N->nrevs - 1])
                                 : 0;
  output_meta meta = {scene,      N->run_id,    N->dropped, N->rejected,
                      N->burn_in, N->other_run, from,       N->input_error};
  int rc = 0;
  if (output_write_profile_csv(N->out, &prof, err, sizeof err) ||
      output_write_summary(N->out, N->A, &prof, &sum, &meta, err, sizeof err)) {
    fprintf(stderr, "analysis_node: %s\n", err);
    rc = -1;
  }
  analysis_profile_release(&prof);
  return rc;
}

/* The live line a user watches while steering a run: where it is and what it measures. */
static void print_status(node *N)
{
  if (N->A->states == 0) {
    fprintf(stderr, "analysis_node: waiting for states (%lld events, %lld dropped)\n",
            (long long)N->events, (long long)N->dropped);
    return;
  }
  epi_profile_t prof;
  analysis_summary sum;
  if (analysis_finish(N->A, &prof, &sum) != 0) return;
  fprintf(stderr,
          "analysis_node: cycle %lld  states %lld  edge traction %.4g  centre stress %.4g  "
          "mean tension %.4g  dropped %lld\n",
          (long long)N->A->last_cycle, (long long)N->A->states, sum.edge_traction,
          sum.center_stress, sum.mean_tension, (long long)N->dropped);
  analysis_profile_release(&prof);
}

static const char *scene_name(const node *N)
{
  if (N->nrevs > 0) return epi_scene_kind_name(N->revs[N->nrevs - 1].kind);
  if (N->A->states == 0) return "unknown";
  switch (N->A->boundary) { /* no PARAMS config: what the box says */
  case 0: return "confluent";
  case 1: return "stripe";
  default: return "island";
  }
}

int main(int argc, char **argv)
{
  node N;
  memset(&N, 0, sizeof N);
  N.out = ".";
  N.prefix = "EPI_";
  N.publish_every = 10;
  N.status_every = 2.0;
  N.from_cycle = -1;
  if (parse_args(&N, argc, argv)) return 2;
  N.url = epi_cli_lcm_url(N.url);
  snprintf(N.ch_state, sizeof N.ch_state, "%sSTATE", N.prefix);
  snprintf(N.ch_params, sizeof N.ch_params, "%sPARAMS", N.prefix);
  snprintf(N.ch_profile, sizeof N.ch_profile, "%sPROFILE", N.prefix);
  struct stat st;
  if (stat(N.out, &st) != 0 || !S_ISDIR(st.st_mode)) {
    if (mkdir(N.out, 0777) != 0) {
      fprintf(stderr, "analysis_node: --out %s: not a directory and cannot be created: %s\n",
              N.out, strerror(errno));
      return 2;
    }
  }
  N.A = analysis_alloc();
  if (!N.A) return 1;

  /* A log for reading: check it first, so damage is reported and only the valid prefix is
   * replayed (LCM's reader would silently skip to the next sync word). */
  int write_mode = 0;
  char *path = file_read_path(N.url, &write_mode);
  if (write_mode) {
    fprintf(stderr, "analysis_node: --lcm-url %s opens a log for writing; use mode=r to analyse a log\n",
            N.url);
    return 2;
  }
  int64_t valid_events = -1;
  if (path) {
    epi_logscan scan;
    if (epi_logscan_file(path, &scan) != 0) {
      fprintf(stderr, "analysis_node: %s: %s\n", path, scan.reason);
      return 1;
    }
    valid_events = scan.events;
    if (!scan.ok)
      input_problem(&N, "%s: event %lld at byte offset %lld: %s; analysing the %lld complete events before it",
                    path, (long long)scan.bad_event, (long long)scan.bad_offset, scan.reason,
                    (long long)scan.events);
  }

  /* LCM's threads must not take our signals: block them while LCM starts its threads. */
  sigset_t sigs, old;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &sigs, &old);
  if (valid_events != 0) {
    N.lcm = lcm_create(N.url);
    if (!N.lcm) {
      fprintf(stderr, "analysis_node: cannot open LCM URL %s\n", N.url ? N.url : "(default)");
      return 1;
    }
  }
  if (N.profile_url) {
    N.lcm_pub = lcm_create(N.profile_url);
    if (!N.lcm_pub) {
      fprintf(stderr, "analysis_node: cannot open --profile-url %s\n", N.profile_url);
      return 1;
    }
  } else if (!path) {
    N.lcm_pub = N.lcm; /* a log being read cannot be published to */
  }
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0; /* no SA_RESTART: a blocking read in lcm_handle returns on the signal */
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);

  if (N.lcm) {
    lcm_subscription_t *s1 = lcm_subscribe(N.lcm, N.ch_state, on_state, &N);
    lcm_subscription_t *s2 = lcm_subscribe(N.lcm, N.ch_params, on_params, &N);
    /* generous queues: a burst of states (replay, fast sim) must not be dropped by LCM */
    lcm_subscription_set_queue_capacity(s1, 100000);
    lcm_subscription_set_queue_capacity(s2, 100000);
    if (path) {
      /* one event per lcm_handle; -1 at the end of the log */
      while (!g_stop && N.events < valid_events) {
        if (lcm_handle(N.lcm) != 0) break;
        N.events++;
      }
    } else {
      /* scripts wait for this line before they start publishing */
      fprintf(stderr, "analysis_node: listening on %s for %s and %s\n", N.url ? N.url : "(default)",
              N.ch_state, N.ch_params);
      int64_t next_status = now_us() + (int64_t)(N.status_every * 1e6);
      while (!g_stop) {
        int r = lcm_handle_timeout(N.lcm, 100);
        if (r < 0) {
          if (g_stop) break;
          fprintf(stderr, "analysis_node: lcm_handle failed on %s\n", N.url ? N.url : "(default)");
          break;
        }
        if (r > 0) N.events++;
        if (N.status_every > 0 && now_us() >= next_status) {
          print_status(&N);
          next_status = now_us() + (int64_t)(N.status_every * 1e6);
        }
      }
    }
  }

  if (N.no_params)
    input_problem(&N, "%lld states skipped: their PARAMS revision was never received",
                  (long long)N.no_params);
  if (N.reported > MAX_REPORTED)
    fprintf(stderr, "analysis_node: %d problems in all (first %d shown)\n", N.reported, MAX_REPORTED);
  int rc = write_outputs(&N, scene_name(&N)) ? 1 : 0;
  publish_profile(&N);
  fprintf(stderr,
          "analysis_node: run %s: %lld states analysed (cycles %lld..%lld), %lld dropped, "
          "%lld rejected, %lld before --from-cycle, %lld of other runs; wrote %s/profile.csv\n",
          N.have_run ? N.run_id : "(none)", (long long)N.A->states, (long long)N.A->first_cycle,
          (long long)N.A->last_cycle, (long long)N.dropped, (long long)N.rejected,
          (long long)N.burn_in, (long long)N.other_run, N.out);
  if (N.lcm_pub && N.lcm_pub != N.lcm) lcm_destroy(N.lcm_pub);
  if (N.lcm) lcm_destroy(N.lcm);
  analysis_free(N.A);
  free(N.revs);
  free(path);
  if (rc) return 1;
  if (g_stop) return 0;
  return N.input_error[0] ? 3 : 0;
}
