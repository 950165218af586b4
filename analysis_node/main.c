/* analysis_node - profiles and summaries of a tissue run from its STATE/PARAMS messages.
 *
 *   analysis_node [--lcm-url URL] [--out DIR] [--from-cycle N] [--to-cycle N] [--prefix P]
 *                 [--run-id ID] [--series PATH]
 *                 [--publish-every N] [--profile-url URL] [--status-every S]
 *
 * Subscribes to <prefix>STATE and <prefix>PARAMS on any LCM URL.  A file:// log opened for
 * reading (mode=r) is first checked event by event (logscan.h); the valid prefix is
 * analysed and the program stops at its end.  Live URLs run until SIGINT/SIGTERM.  At the
 * end (or on the signal) it writes DIR/profile.csv and DIR/summary.yaml and publishes
 * <prefix>PROFILE.  On SIGTERM it first analyses what LCM has queued (--drain-seconds), on
 * SIGINT it only counts it.  Exit status: 0 = fine (also after SIGINT/SIGTERM), 1 = outputs
 * could not be written or LCM failed, 2 = usage, 3 = the input had errors (damaged log,
 * undecodable or invalid messages); the outputs then hold what was valid; 4 = states were
 * lost or left unanalysed (stream_account.h).  See docs/analysis.md.
 *
 * The program's entry point is node_main.c; this file is analysis_node_run(), which
 * sim_node --with-analysis also runs, in a thread of its own, on an in-process memq://
 * (analysis_embed.h): one analysis, two ways to feed it.
 */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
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
#include "analysis_embed.h"
#include "cli.h"
#include "control_client.h"
#include "control_resend.h"
#include "epi_params_t.h"
#include "epi_profile_t.h"
#include "profile_pub.h"
#include "epi_state_t.h"
#include "instance.h"
#include "logscan.h"
#include "output.h"
#include "msg_decode.h"
#include "summary_extra.h"
#include "params_msg.h"
#include "provenance.h"
#include "version.h"
#include "rev_table.h"
#include "seq_track.h"
#include "state_msg.h"
#include "stream_account.h"
#include "state_check.h"

#define MAX_OTHER_INSTANCES 8
#define MAX_REPORTED 10 /* per-message problems printed in full; the rest are counted */

typedef struct {
  /* options */
  const char *url, *out, *prefix, *run_id_opt, *profile_url;
  const char *series; /* --series PATH: the headline estimates' per-state values */
  long from_cycle, to_cycle, publish_every; /* from_cycle < 0: the run's run.sample_from
                                               (PARAMS); to_cycle < 0: no end */
  double status_every; /* seconds between live status lines (live URLs only; 0: none) */
  /* channels */
  char ch_state[128], ch_params[128], ch_profile[128];
  lcm_t *lcm, *lcm_pub;
  /* the run followed */
  char run_id[256];
  int have_run;
  const char *instance_opt;
  char instance[64];
  int have_instance;
  int64_t other_instance;            /* messages of the run from other instances */
  char others[MAX_OTHER_INSTANCES][64]; /* their instance ids (the first few) */
  int n_others;
  seq_track seq;
  stream_account acct;   /* where each state of the stream went (stream_account.h) */
  int count_only;        /* draining after the drain time: count states, do not analyse */
  long drain_seconds;    /* --drain-seconds: analysing the queue after SIGTERM */
  long queue_capacity;   /* --queue-capacity: LCM's queue of STATE messages */
  int64_t next_loss_line; /* now_us() before which no new "LOST" line is printed */
  /* parameters by revision */
  rev_table revs;
  provenance prov;  /* version, options, the revisions' configurations (provenance.h) */
  long revision_opt; /* --revision (-1: all) */
  int split;         /* --split-revisions */
  int64_t other_revision; /* states of other revisions than --revision */
  struct split_part { int32_t rev; analysis *A; } *parts; /* --split-revisions */
  size_t nparts;
  /* counters */
  int64_t events, dropped, rejected, burn_in, other_run, out_of_order, no_params;
  int64_t after_window; /* states after --to-cycle */
  int64_t first_rejected_cycle; /* cycle of the first STATE refused (-1: none) */
  int64_t run_nc;               /* cells of the states analysed (constant in a run) */
  int64_t profiles_published;
  int reported;
  char input_error[600];
  char self_instance[EPI_INSTANCE_LEN]; /* this process, in the PROFILE it publishes */
  analysis *A;
  /* started late on a live bus: the parameters in force asked of sim_node (a control `get`,
   * as simctl sends) instead of waiting for its next PARAMS; the states that arrive
   * meanwhile wait, in order, for the reply (params_ask below) */
  int can_ask;             /* a live URL: there is a sim_node to ask */
  char ch_control[128], ch_reply[128], client[96];
  struct {
    int active;            /* a request is out */
    int64_t request_id, deadline_us;
    int32_t revision;      /* the revision the waiting states need */
    int32_t asked_for;     /* the last revision asked for (-1: none): asked once each */
  } ask;
  epi_control_outbox outbox; /* the `get` awaiting its reply, sent again every second */
  epi_state_t *waiting;    /* decoded states waiting for the reply (owned) */
  size_t nwaiting, waiting_bytes;
  int64_t params_from_get; /* PARAMS revisions taken from a reply */
} node;

/* States (and their bytes) that wait for the reply to a `get` at most; the wait ends
 * earlier on the reply, a PARAMS of the revision, or ASK_TIMEOUT_US. */
#define ASK_MAX_WAITING 256
#define ASK_MAX_WAITING_BYTES ((size_t)64 << 20)
#define ASK_TIMEOUT_US 3000000

static volatile sig_atomic_t g_stop = 0, g_signals = 0;
static void on_signal(int sig)
{
  g_stop = sig;
  g_signals++;
}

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

/* Follow one run: the --run-id, else the first one seen; and of it one process: the
 * --instance, else the first one seen with that run id.  Two sim_nodes given one run id,
 * or two runs resumed from one checkpoint, are two instances: the messages of the others
 * are counted and their instance ids listed at the end, never merged into the analysis. */
static int follow(node *N, const char *run_id, const char *instance)
{
  if (!N->have_run) {
    snprintf(N->run_id, sizeof N->run_id, "%s", N->run_id_opt ? N->run_id_opt : run_id);
    N->have_run = 1;
  }
  if (strcmp(N->run_id, run_id) != 0) {
    N->other_run++;
    return 0;
  }
  if (!N->have_instance) {
    snprintf(N->instance, sizeof N->instance, "%s", N->instance_opt ? N->instance_opt : instance);
    N->have_instance = 1;
  }
  if (strcmp(N->instance, instance) != 0) {
    N->other_instance++;
    int known = 0;
    for (int i = 0; i < N->n_others; i++) known |= !strcmp(N->others[i], instance);
    if (!known && N->n_others < MAX_OTHER_INSTANCES) {
      snprintf(N->others[N->n_others++], sizeof N->others[0], "%s", instance);
      fprintf(stderr, "analysis_node: run %s: messages of a second process (instance %s) "
              "ignored; following instance %s\n", run_id, instance[0] ? instance : "\"\"",
              N->instance[0] ? N->instance : "\"\"");
    }
    return 0;
  }
  return 1;
}

/* A STATE that is not analysed: counted, its cycle kept if it is the first, reported. */
static void reject_state(node *N, const char *at, const epi_state_t *msg, const char *why)
{
  input_problem(N, "%s: state seq %lld, cycle %lld rejected: %s", at, (long long)msg->seq,
                (long long)msg->cycle, why);
  if (N->first_rejected_cycle < 0) N->first_rejected_cycle = msg->cycle;
  N->rejected++;
}

/* A message that io/msg_decode.h refused (damaged, or not the type): reported and counted.
 * (Those decoders check the bytes against the type's layout before LCM's generated
 * decoder, which trusts the lengths it reads, and read version-1 logs too.) */
static void undecodable(node *N, const char *at, const char *why)
{
  input_problem(N, "%s: %s", at, why);
  N->rejected++;
}

static void ask_done(node *N, const char *why);
static void ask_start(node *N, const epi_state_t *msg);
static void wait_for_params(node *N, epi_state_t *msg, size_t bytes);

/* A PARAMS message of the run followed (from <prefix>PARAMS or a reply to a `get`): its
 * configuration into the revision table and the provenance. */
static void add_params(node *N, const epi_params_t *msg, const char *at)
{
  char err[700];
  epi_config *cfg = malloc(sizeof *cfg);
  if (!cfg) {
    input_problem(N, "%s: out of memory", at);
  } else if (analysis_config_from_msg(msg, cfg, err, sizeof err) != 0) {
    input_problem(N, "%s: %s", at, err);
    N->rejected++;
  } else {
    param_rev pr = {msg->revision, cfg->params, cfg->scene.kind, cfg->scene.zeta,
                    cfg->run.sample_from};
    if (rev_table_add(&N->revs, &pr) ||
        provenance_add_params(&N->prov, (size_t)(rev_table_find(&N->revs, msg->revision) - N->revs.v),
                              msg->revision, msg->config_yaml))
      input_problem(N, "%s: out of memory", at);
  }
  free(cfg);
  /* the states waiting for this revision can go on */
  if (N->ask.active && rev_table_find(&N->revs, N->ask.revision)) ask_done(N, NULL);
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
  if (follow(N, msg.run_id, msg.instance)) {
    add_params(N, &msg, at);
    int64_t seq_last, published;
    int e = analysis_params_end(&msg, &seq_last, &published, why, sizeof why);
    if (e < 0) {
      input_problem(N, "%s: %s", at, why);
      N->rejected++;
    } else if (e > 0 && N->acct.last_seq >= 0 && seq_last - N->acct.last_seq > SEQ_TRACK_MAX_JUMP) {
      /* as an implausible STATE seq (seq_track.h): not 2^50 lost states */
      input_problem(N, "%s: PARAMS %s = %lld is more than %lld past the last state received "
                    "(seq %lld): not this stream's end; ignored", at, "end.state_seq_last",
                    (long long)seq_last, (long long)SEQ_TRACK_MAX_JUMP, (long long)N->acct.last_seq);
      N->rejected++;
    } else if (e > 0) {
      stream_account_end(&N->acct, seq_last, published);
    }
  }
  epi_params_t_decode_cleanup(&msg);
}

static void publish_profile(node *N)
{
  lcm_t *out = N->lcm_pub;
  if (!out) return;
  epi_profile_t prof;
  analysis_result R;
  if (analysis_finish(N->A, &R) != 0) return;
  int rc = analysis_profile_fill(&R, &prof);
  analysis_result_release(&R);
  if (rc != 0) return;
  prof.utime = now_us();
  prof.run_id = N->run_id;
  prof.instance = N->self_instance;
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

/* --split-revisions: N->A becomes the analysis of `rev` (made at its first state).  0, or -1
 * when out of memory. */
static int split_select(node *N, int32_t rev)
{
  for (size_t i = 0; i < N->nparts; i++)
    if (N->parts[i].rev == rev) return (N->A = N->parts[i].A) ? 0 : -1;
  struct split_part *v = realloc(N->parts, (N->nparts + 1) * sizeof *v);
  if (!v) return -1;
  N->parts = v;
  analysis *A = N->nparts == 0 && N->A->states == 0 ? N->A : analysis_alloc();
  if (!A) return -1;
  N->parts[N->nparts++] = (struct split_part){rev, A};
  N->A = A;
  return 0;
}

/* A state of the stream, counted (on_state), into the window and the analysis, or counted
 * where it goes instead. */
static void analyse_state(node *N, const epi_state_t *msg, const char *at)
{
  char err[512];
  if (N->to_cycle >= 0 && msg->cycle > N->to_cycle) {
    N->after_window++;
    return;
  }
  const param_rev *pr = rev_table_find(&N->revs, msg->param_revision);
  if (!pr) {
    if (N->no_params++ == 0)
      fprintf(stderr, "analysis_node: %s: no PARAMS revision %d seen yet; skipping such states\n",
              at, msg->param_revision);
    return;
  }
  if (msg->cycle < from_cycle(N, pr)) {
    N->burn_in++;
    return;
  }
  if (N->revision_opt >= 0 && msg->param_revision != N->revision_opt) {
    N->other_revision++;
    return;
  }
  if (N->split && split_select(N, msg->param_revision)) {
    input_problem(N, "%s: out of memory", at);
    return;
  }
  if (state_check_run(msg, pr->kind, N->A->states ? N->run_nc : 0, err, sizeof err)) {
    reject_state(N, at, msg, err);
    return;
  }
  if (analysis_add_state(N->A, msg, &pr->params, err, sizeof err) != 0) {
    reject_state(N, at, msg, err);
    return;
  }
  N->run_nc = msg->nc;
  provenance_note_state(&N->prov, (size_t)(pr - N->revs.v), msg->cycle);
  if (N->publish_every > 0 && N->A->states % N->publish_every == 0) publish_profile(N);
}

/* ---- started late: the parameters in force from sim_node ------------------------------
 * A STATE names its PARAMS revision; sim_node publishes PARAMS at its start, on a change and
 * every run.params_every cycles, so an analysis started (or restarted) during a run would
 * skip every state until the next one.  It asks instead, as `simctl get` does (a control
 * `get` of everything, addressed to the run and the process of the state: io/control_client.h),
 * and the reply carries the revision in force with its configuration, as PARAMS does. */

static void ask_start(node *N, const epi_state_t *msg)
{
  epi_control_t q;
  epi_control_request(&q, "get", "", msg->run_id, msg->instance, N->client);
  N->ask.asked_for = msg->param_revision; /* once per revision, answered or not */
  char err[200];
  if (epi_control_outbox_send(&N->outbox, N->lcm, &q, epi_control_clock_s(),
                              ASK_TIMEOUT_US / 1e6, err, sizeof err)) {
    fprintf(stderr, "analysis_node: could not ask for the parameters: %s\n", err);
    return;
  }
  N->ask.active = 1;
  N->ask.request_id = q.request_id;
  N->ask.revision = msg->param_revision;
  N->ask.deadline_us = now_us() + ASK_TIMEOUT_US;
  fprintf(stderr, "analysis_node: state seq %lld needs PARAMS revision %d of run %s, not "
          "received yet: asking sim_node (a control get on %s)\n", (long long)msg->seq,
          msg->param_revision, msg->run_id, N->ch_control);
}

/* msg (decoded from `bytes` bytes; now owned here) waits for the reply; too many waiting
 * end the wait. */
static void wait_for_params(node *N, epi_state_t *msg, size_t bytes)
{
  epi_state_t *w = realloc(N->waiting, (N->nwaiting + 1) * sizeof *w);
  if (!w) {
    input_problem(N, "state seq %lld: out of memory", (long long)msg->seq);
    epi_state_t_decode_cleanup(msg);
    return;
  }
  N->waiting = w;
  N->waiting[N->nwaiting++] = *msg;
  N->waiting_bytes += bytes;
  if (N->nwaiting >= ASK_MAX_WAITING || N->waiting_bytes >= ASK_MAX_WAITING_BYTES)
    ask_done(N, "too many states waiting for it");
}

/* The wait is over (why: NULL when the revision arrived): the waiting states, in order. */
static void ask_done(node *N, const char *why)
{
  if (!N->ask.active) return;
  N->ask.active = 0;
  epi_control_outbox_answered(&N->outbox, N->ask.request_id); /* not sent again */
  if (why)
    fprintf(stderr, "analysis_node: no PARAMS revision %d from a control get: %s; %zu waiting "
            "states go on without it\n", N->ask.revision, why, N->nwaiting);
  for (size_t i = 0; i < N->nwaiting; i++) {
    char at[200];
    snprintf(at, sizeof at, "state seq %lld (waited for PARAMS)", (long long)N->waiting[i].seq);
    if (N->count_only)
      N->acct.unanalysed++;
    else
      analyse_state(N, &N->waiting[i], at);
    epi_state_t_decode_cleanup(&N->waiting[i]);
  }
  free(N->waiting);
  N->waiting = NULL;
  N->nwaiting = N->waiting_bytes = 0;
}

static void on_reply(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  node *N = user;
  (void)channel;
  epi_reply_t r;
  if (!N->ask.active ||
      epi_msg_decode_reply(rbuf->data, rbuf->data_size, &r, NULL, NULL, 0)) /* not ours */
    return;
  if (!epi_control_reply_matches(&r, N->ask.request_id, N->client)) {
    epi_reply_t_decode_cleanup(&r);
    return;
  }
  epi_params_t p;
  char why[300];
  if (epi_control_reply_as_params(&r, &p)) {
    snprintf(why, sizeof why, "sim_node refused: %.200s", r.reason);
    ask_done(N, why);
  } else {
    fprintf(stderr, "analysis_node: PARAMS revision %d of run %s from a control get (sim_node "
            "at cycle %lld)\n", p.revision, p.run_id, (long long)p.cycle);
    N->params_from_get++;
    add_params(N, &p, "the reply to a control get");
    snprintf(why, sizeof why, "run %s is at revision %d now", r.run_id, r.revision);
    ask_done(N, why); /* (does nothing when add_params ended the wait) */
  }
  epi_reply_t_decode_cleanup(&r);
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
  if (!follow(N, msg.run_id, msg.instance)) goto done;
  char err[512];
  /* nothing of a state is trusted, its sequence number included, before it is checked */
  if (state_check_msg(&msg, err, sizeof err)) {
    /* its seq is not trusted: it fills a place of the next gap (a state that passes this
     * check and is refused later was already counted by seq_track_next) */
    seq_track_received(&N->seq);
    N->acct.received++;
    reject_state(N, at, &msg, err);
    goto done;
  }
  /* where this process's numbering starts: the states before the first one received from
   * there on are lost (a v1 message, without the counter, starts at 0) */
  int64_t first;
  if (!N->seq.have && epi_state_msg_counter(&msg, EPI_STATE_COUNTER_SEQ_FIRST, &first) == 0 &&
      first >= 0 && first <= msg.seq)
    N->seq.start = first;
  /* sequence gaps = lost messages; repeats and reordering are skipped */
  int64_t lost;
  int sq = seq_track_next(&N->seq, msg.seq, &lost);
  if (sq == SEQ_OLD) {
    N->out_of_order++;
    goto done;
  }
  if (sq == SEQ_STRAY) {
    snprintf(err, sizeof err, "sequence number %lld does not follow %lld (more than %lld "
             "apart, or negative)", (long long)msg.seq, (long long)N->seq.last,
             (long long)SEQ_TRACK_MAX_JUMP);
    input_problem(N, "%s: state seq %lld, cycle %lld rejected: %s", at, (long long)msg.seq,
                  (long long)msg.cycle, err);
    if (N->first_rejected_cycle < 0) N->first_rejected_cycle = msg.cycle;
    N->rejected++;
    goto done;
  }
  N->dropped += lost;
  stream_account_received(&N->acct, msg.seq, lost);
  if (N->count_only) {
    N->acct.unanalysed++;
    goto done;
  }
  /* a revision not received yet: ask sim_node for it, and keep the states until it comes */
  if (!N->ask.active && N->can_ask && !rev_table_find(&N->revs, msg.param_revision) &&
      msg.param_revision != N->ask.asked_for)
    ask_start(N, &msg);
  if (N->ask.active) {
    wait_for_params(N, &msg, rbuf->data_size); /* msg is the waiting list's now */
    return;
  }
  analyse_state(N, &msg, at);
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
          "usage: analysis_node [--lcm-url URL] [--out DIR] [--from-cycle N] [--to-cycle N]\n"
          "                     [--prefix P] [--run-id ID] [--instance I] [--publish-every N]\n"
          "                     [--profile-url URL] [--status-every S] [--series PATH]\n"
          "                     [--revision R | --split-revisions] [--drain-seconds S]\n"
          "                     [--queue-capacity N] [--help] [--version]\n"
          "  --lcm-url URL       where STATE/PARAMS come from (udpm://, memq://, or a log\n"
          "                      file://PATH?mode=r&speed=0, analysed up to its end)\n"
          "  --out DIR           output directory for profile.csv and summary.yaml (default .)\n"
          "  --from-cycle N      average only states with cycle >= N (default: the run's\n"
          "                      run.sample_from, from PARAMS: the end of its anneal and\n"
          "                      burn-in; 0 when the configuration sets none)\n"
          "  --to-cycle N        ... and cycle <= N (default: no end)\n"
          "  --revision R        analyse only the states of PARAMS revision R (the others are\n"
          "                      counted as other_revision_states)\n"
          "  --split-revisions   one analysis per PARAMS revision, in DIR/rev-R/ (profile.csv,\n"
          "                      summary.yaml each)\n"
          "  --series PATH       also write the headline estimates per state to PATH (CSV)\n"
          "  --prefix P          channel prefix (default EPI_)\n"
          "  --run-id ID         follow this run (default: the first run id seen)\n"
          "  --instance I        follow this process of the run (default: the first seen; the\n"
          "                      messages of other processes with the same run id are counted\n"
          "                      and their instances listed, not analysed)\n"
          "  --publish-every N   publish <prefix>PROFILE every N analysed states (default 10;\n"
          "                      0: only at the end); always once at the end\n"
          "  --profile-url URL   publish PROFILE on this LCM URL instead of --lcm-url (needed\n"
          "                      to publish at all when reading a log file)\n"
          "  --status-every S    on a live URL, print a status line every S seconds: cycle,\n"
          "                      edge traction, centre stress, mean tension, lost (default 2;\n"
          "                      0: none); a loss is also said on its own line when it happens\n"
          "  --drain-seconds S   on SIGTERM, go on analysing the queued states for at most S\n"
          "                      seconds (default 30), then only count the rest as unanalysed;\n"
          "                      SIGINT or a second signal: count at once\n"
          "  --queue-capacity N  STATE messages LCM may queue for the analysis (default 10000);\n"
          "                      beyond it they are dropped and counted as lost\n"
          "exit: 0 ok, 1 output/LCM failure, 2 usage, 3 input errors (outputs hold the valid part),\n"
          "      4 states lost or left unanalysed (summary.yaml states_lost, states_unanalysed)\n");
}

static int parse_args(node *N, int argc, char **argv)
{
  enum { O_LCM_URL = 256, O_OUT, O_PREFIX, O_RUN_ID, O_INSTANCE, O_PROFILE_URL, O_SERIES,
         O_FROM, O_TO, O_PUBLISH, O_STATUS, O_REVISION, O_SPLIT, O_VERSION, O_DRAIN, O_QUEUE };
  static const struct option opts[] = {
      {"help", no_argument, NULL, 'h'},           {"version", no_argument, NULL, O_VERSION},
      {"lcm-url", required_argument, NULL, O_LCM_URL}, {"out", required_argument, NULL, O_OUT},
      {"prefix", required_argument, NULL, O_PREFIX}, {"run-id", required_argument, NULL, O_RUN_ID},
      {"instance", required_argument, NULL, O_INSTANCE},
      {"profile-url", required_argument, NULL, O_PROFILE_URL},
      {"series", required_argument, NULL, O_SERIES},
      {"from-cycle", required_argument, NULL, O_FROM}, {"to-cycle", required_argument, NULL, O_TO},
      {"publish-every", required_argument, NULL, O_PUBLISH},
      {"status-every", required_argument, NULL, O_STATUS},
      {"revision", required_argument, NULL, O_REVISION},
      {"split-revisions", no_argument, NULL, O_SPLIT},
      {"drain-seconds", required_argument, NULL, O_DRAIN},
      {"queue-capacity", required_argument, NULL, O_QUEUE},
      {NULL, 0, NULL, 0}};
  char err[256] = "";
  long sec;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
    switch (c) {
    case 'h': usage(stdout); exit(0);
    case O_VERSION: epi_version_print(stdout, "analysis_node"); exit(0);
    case O_LCM_URL: N->url = optarg; break;
    case O_OUT: N->out = optarg; break;
    case O_PREFIX: N->prefix = optarg; break;
    case O_RUN_ID: N->run_id_opt = optarg; break;
    case O_INSTANCE: N->instance_opt = optarg; break;
    case O_PROFILE_URL: N->profile_url = optarg; break;
    case O_SERIES: N->series = optarg; break;
    case O_FROM:
      if (epi_cli_parse_long("--from-cycle", optarg, 0, LONG_MAX, &N->from_cycle, err, sizeof err)) goto bad;
      break;
    case O_TO:
      if (epi_cli_parse_long("--to-cycle", optarg, 0, LONG_MAX, &N->to_cycle, err, sizeof err)) goto bad;
      break;
    case O_PUBLISH:
      if (epi_cli_parse_long("--publish-every", optarg, 0, 1000000000L, &N->publish_every, err, sizeof err))
        goto bad;
      break;
    case O_STATUS:
      if (epi_cli_parse_long("--status-every", optarg, 0, 3600, &sec, err, sizeof err)) goto bad;
      N->status_every = (double)sec;
      break;
    case O_DRAIN:
      if (epi_cli_parse_long("--drain-seconds", optarg, 0, 86400, &N->drain_seconds, err, sizeof err))
        goto bad;
      break;
    case O_QUEUE:
      if (epi_cli_parse_long("--queue-capacity", optarg, 1, 10000000, &N->queue_capacity, err,
                             sizeof err))
        goto bad;
      break;
    case O_REVISION:
      if (epi_cli_parse_long("--revision", optarg, 0, INT32_MAX, &N->revision_opt, err, sizeof err)) goto bad;
      break;
    case O_SPLIT: N->split = 1; break;
    default: epi_cli_getopt_error(c, opts, argv, err, sizeof err); goto bad;
    }
  }
  if (optind < argc) {
    snprintf(err, sizeof err, "unexpected argument '%s' (the input is --lcm-url URL)", argv[optind]);
    goto bad;
  }
  if (N->split && N->revision_opt >= 0) {
    snprintf(err, sizeof err, "--split-revisions and --revision %ld exclude each other", N->revision_opt);
    goto bad;
  }
  return 0;
bad:
  fprintf(stderr, "analysis_node: %s\n", err);
  usage(stderr);
  return -1;
}

/* States analysed in all: with --split-revisions, over every revision's analysis (N->A is
 * only the one of the last state's revision). */
static int64_t analysed_total(const node *N)
{
  if (!N->split || N->nparts == 0) return N->A->states;
  int64_t n = 0;
  for (size_t i = 0; i < N->nparts; i++) n += N->parts[i].A->states;
  return n;
}

/* The output of N->A in dir: of revision `only` (-1: all).  other_revision: states of the
 * other revisions, not in this output (--revision skipped them; --split-revisions analysed
 * them into their own). */
static int write_outputs(node *N, const char *scene, const char *dir, long only,
                         int64_t other_revision)
{
  analysis_result R;
  char err[600];
  if (analysis_finish(N->A, &R) != 0) {
    fprintf(stderr, "analysis_node: out of memory\n");
    return -1;
  }
  /* the parameters of this output's revision (--revision R, --split-revisions), else of
   * the last PARAMS: a revision's K0 must not be computed from another's J */
  const param_rev *pr = only >= 0 ? rev_table_find(&N->revs, (int32_t)only) : NULL;
  if (!pr) pr = rev_table_last(&N->revs);
  /* the window's start as applied: --from-cycle, else that revision's run.sample_from */
  long from = N->from_cycle >= 0 ? N->from_cycle : pr ? from_cycle(N, pr) : 0;
  N->prov.from_cycle = from; /* the window's start as applied, not the option's -1 */
  /* the stream's account with this output's own count of states analysed (a copy: with
   * --split-revisions each revision's output has its own, the run's stays the total) */
  stream_account acct = N->acct;
  acct.analysed = N->A->states;
  output_meta meta = {scene,       N->run_id,      N->dropped,    N->rejected,
                      N->burn_in,  N->other_run,   from,          N->input_error,
                      NULL,        NAN,            NAN,
                      N->first_rejected_cycle, N->instance, N->other_instance,
                      (const char(*)[64])N->others, N->n_others, &N->prov, only,
                      other_revision, &acct};
  summary_extra ex;
  if (summary_extra_compute(&ex, N->A, &R, pr ? &pr->params : NULL, pr ? pr->zeta : NAN,
                            &meta) != 0) {
    fprintf(stderr, "analysis_node: out of memory\n");
    analysis_result_release(&R);
    return -1;
  }
  char span[240];
  if (provenance_span_warning(&N->prov, only, span, sizeof span) &&
      ex.window.nwarnings < ANALYSIS_WINDOW_MAX_WARNINGS)
    snprintf(ex.window.warnings[ex.window.nwarnings++], sizeof ex.window.warnings[0], "%s", span);
  summary_extra_print_warnings(&ex, stderr);
  int rc = 0;
  if (N->series && analysis_window_write_series(N->A, R.center_row, N->series, err, sizeof err)) {
    fprintf(stderr, "analysis_node: %s\n", err);
    rc = -1;
  }
  if (output_write_profile_csv(dir, &R, &meta, err, sizeof err) ||
      output_write_summary(dir, N->A, &R, &meta, err, sizeof err)) {
    fprintf(stderr, "analysis_node: %s\n", err);
    rc = -1;
  }
  analysis_result_release(&R);
  return rc;
}

/* The live line a user watches while steering a run: where it is and what it measures. */
static void print_status(node *N)
{
  if (N->A->states == 0) {
    fprintf(stderr, "analysis_node: waiting for states (%lld events, %lld lost)\n",
            (long long)N->events, (long long)N->acct.lost);
    return;
  }
  analysis_result R;
  if (analysis_finish(N->A, &R) != 0) return;
  fprintf(stderr,
          "analysis_node: cycle %lld  states %lld  edge traction %.4g  centre stress %.4g  "
          "mean tension %.4g  lost %lld%s  received %lld\n",
          (long long)N->A->last_cycle, (long long)N->A->states, R.tissue[AT_edge_traction].v,
          R.tissue[AT_center_stress].v, R.tissue[AT_mean_tension].v, (long long)N->acct.lost,
          N->acct.lost ? " (LOSS)" : "", (long long)N->acct.received);
  analysis_result_release(&R);
}

/* The `get` sent again while it awaits its reply (a request or a reply lost on UDP:
 * io/control_resend.h); no reply in time (no sim_node, e.g. a log played into the bus, or
 * an older one) ends the wait. */
static void ask_check_timeout(node *N)
{
  if (N->ask.active && epi_control_outbox_poll(&N->outbox, N->lcm, epi_control_clock_s()) < 0)
    fprintf(stderr, "analysis_node: could not ask again on %s\n", N->ch_control);
  if (N->ask.active && now_us() >= N->ask.deadline_us) {
    char why[64];
    snprintf(why, sizeof why, "no reply within %.0f s", ASK_TIMEOUT_US / 1e6);
    ask_done(N, why);
  }
}

/* After SIGTERM on a live URL: analyse what LCM has queued for at most --drain-seconds, then
 * (or at once after SIGINT or a second signal) only count the rest as received but not
 * analysed, for at most DRAIN_COUNT_US more.  The queue is empty when nothing has come for
 * 100 ms. */
#define DRAIN_COUNT_US 1000000
static void drain(node *N)
{
  int64_t t0 = now_us(), count_end = 0, analysed0 = analysed_total(N);
  int64_t next_status = t0 + (int64_t)(N->status_every * 1e6);
  int64_t deadline = g_stop == SIGINT ? t0 : t0 + (int64_t)N->drain_seconds * 1000000;
  for (;;) {
    int64_t t = now_us();
    if (!N->count_only && (t >= deadline || g_signals > 1)) {
      N->count_only = 1;
      count_end = t + DRAIN_COUNT_US;
    }
    if (N->count_only && t >= count_end) {
      N->acct.counted_all = 0; /* more may have been queued: not known, so not complete */
      break;
    }
    if (N->status_every > 0 && t >= next_status) { /* a long drain still says where it is */
      print_status(N);
      next_status = t + (int64_t)(N->status_every * 1e6);
    }
    int r = lcm_handle_timeout(N->lcm, 100);
    ask_check_timeout(N);
    if (r == 0) break;
    if (r < 0) {
      if (errno == EINTR) continue; /* a further signal: counting now */
      break;
    }
    N->events++;
  }
  if (N->count_only || analysed_total(N) > analysed0)
    fprintf(stderr, "analysis_node: drained the queue in %.1f s: %lld states analysed, %lld "
            "counted but not analysed\n", (now_us() - t0) / 1e6,
            (long long)(analysed_total(N) - analysed0), (long long)N->acct.unanalysed);
}

/* Everything main allocated (also on the early error paths: nothing leaks). */
static void node_release(node *N, char *path)
{
  epi_control_outbox_clear(&N->outbox);
  if (N->lcm_pub && N->lcm_pub != N->lcm) lcm_destroy(N->lcm_pub);
  if (N->lcm) lcm_destroy(N->lcm);
  N->lcm = N->lcm_pub = NULL;
  for (size_t i = 0; i < N->nparts; i++)
    if (N->parts[i].A != N->A) analysis_free(N->parts[i].A);
  free(N->parts);
  N->parts = NULL;
  N->nparts = 0;
  analysis_free(N->A);
  N->A = NULL;
  rev_table_free(&N->revs);
  provenance_free(&N->prov);
  free(path);
}

static const char *scene_name(const node *N)
{
  const param_rev *last = rev_table_last(&N->revs);
  if (last) return epi_scene_kind_name(last->kind);
  if (N->A->states == 0) return "unknown";
  switch (N->A->boundary) { /* no PARAMS config: what the box says */
  case 0: return "confluent";
  case 1: return "stripe";
  default: return "island";
  }
}

int analysis_node_run(int argc, char **argv, const analysis_embed *emb)
{
  node N;
  memset(&N, 0, sizeof N);
  N.out = ".";
  N.prefix = "EPI_";
  N.publish_every = 10;
  N.to_cycle = -1;
  N.status_every = 2.0;
  N.first_rejected_cycle = -1;
  N.revision_opt = -1;
  N.drain_seconds = 30;
  N.queue_capacity = 10000;
  stream_account_init(&N.acct);
  rev_table_init(&N.revs);
  N.from_cycle = -1;
  provenance_init(&N.prov);
  if (parse_args(&N, argc, argv)) return 2;
  N.prov.from_cycle = N.from_cycle;
  N.prov.to_cycle = N.to_cycle;
  N.prov.revision = N.revision_opt;
  N.prov.split_revisions = N.split;

  if (N.to_cycle >= 0 && N.to_cycle < N.from_cycle) {
    fprintf(stderr, "analysis_node: --to-cycle %ld is before --from-cycle %ld: the window would be empty\n",
            N.to_cycle, N.from_cycle);
    return 2;
  }
  N.url = epi_cli_lcm_url(N.url);
  if (provenance_set_input(&N.prov, N.url, N.prefix)) return 1;
  snprintf(N.ch_state, sizeof N.ch_state, "%sSTATE", N.prefix);
  snprintf(N.ch_params, sizeof N.ch_params, "%sPARAMS", N.prefix);
  snprintf(N.ch_profile, sizeof N.ch_profile, "%sPROFILE", N.prefix);
  snprintf(N.ch_control, sizeof N.ch_control, "%sCONTROL", N.prefix);
  epi_control_outbox_init(&N.outbox, N.ch_control);
  snprintf(N.ch_reply, sizeof N.ch_reply, "%sREPLY", N.prefix);
  epi_control_client_name("analysis_node", N.client, sizeof N.client);
  N.ask.asked_for = -1;
  struct stat st;
  if (stat(N.out, &st) != 0 || !S_ISDIR(st.st_mode)) {
    if (mkdir(N.out, 0777) != 0) {
      fprintf(stderr, "analysis_node: --out %s: not a directory and cannot be created: %s\n",
              N.out, strerror(errno));
      return 2;
    }
  }
  char ierr[200];
  if (epi_instance_new(N.self_instance, sizeof N.self_instance, ierr, sizeof ierr) != 0) {
    fprintf(stderr, "analysis_node: %s\n", ierr);
    return 1;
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
    node_release(&N, path);
    return 2;
  }
  int64_t valid_events = -1;
  if (path) {
    epi_logscan scan;
    if (epi_logscan_file(path, &scan) != 0) {
      fprintf(stderr, "analysis_node: %s: %s\n", path, scan.reason);
      node_release(&N, path);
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
  if (valid_events != 0 && !emb) {
    N.lcm = lcm_create(N.url);
    if (!N.lcm) {
      fprintf(stderr, "analysis_node: cannot open LCM URL %s\n", N.url ? N.url : "(default)");
      node_release(&N, path);
      return 1;
    }
  }
  if (N.profile_url) {
    N.lcm_pub = lcm_create(N.profile_url);
    if (!N.lcm_pub) {
      fprintf(stderr, "analysis_node: cannot open --profile-url %s\n", N.profile_url);
      node_release(&N, path);
      return 1;
    }
  } else if (emb) { /* the embedder's: STATE/PARAMS in, PROFILE out */
    N.lcm = emb->lcm;
    N.lcm_pub = emb->pub;
  } else if (!path) {
    N.lcm_pub = N.lcm; /* a log being read cannot be published to */
  }
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0; /* no SA_RESTART: a blocking read in lcm_handle returns on the signal */
  if (!emb) { /* embedded, the signals are the embedder's: it says stop (emb->stop) */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
  }

  if (N.lcm) {
    lcm_subscription_t *s1 = lcm_subscribe(N.lcm, N.ch_state, on_state, &N);
    lcm_subscription_t *s2 = lcm_subscribe(N.lcm, N.ch_params, on_params, &N);
    /* a burst of states (replay, fast sim) waits here; beyond the capacity LCM drops them,
     * and the sequence gap counts them as lost.  Bounded: each is a whole state in memory */
    lcm_subscription_set_queue_capacity(s1, (int)N.queue_capacity);
    lcm_subscription_set_queue_capacity(s2, 100000);
    if (!path) { /* live: a sim_node to ask for the parameters in force (ask_start) */
      lcm_subscription_t *s3 = lcm_subscribe(N.lcm, N.ch_reply, on_reply, &N);
      if (s3) lcm_subscription_set_queue_capacity(s3, 1000); /* replies to others too */
      N.can_ask = s3 != NULL;
    }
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
      if (emb && emb->ready) emb->ready(emb->ctx);
      int64_t next_status = now_us() + (int64_t)(N.status_every * 1e6);
      while (!g_stop) {
        int r = lcm_handle_timeout(N.lcm, 100);
        if (r < 0) {
          if (g_stop) break;
          fprintf(stderr, "analysis_node: lcm_handle failed on %s\n", N.url ? N.url : "(default)");
          break;
        }
        if (r > 0) N.events++;
        if (emb && (g_stop = emb->stop(emb->ctx)) != 0) break;
        ask_check_timeout(&N);
        if (N.acct.lost > N.acct.lost_warned && now_us() >= N.next_loss_line) {
          stream_account_warn_new_loss(&N.acct, stderr);
          N.next_loss_line = now_us() + 1000000;
        }
        if (N.status_every > 0 && now_us() >= next_status) {
          print_status(&N);
          next_status = now_us() + (int64_t)(N.status_every * 1e6);
        }
      }
      drain(&N);
    }
  }

  ask_done(&N, "the analysis ended first"); /* states still waiting: on without it */
  if (N.no_params)
    input_problem(&N, "%lld states skipped: their PARAMS revision was never received",
                  (long long)N.no_params);
  if (N.reported > MAX_REPORTED)
    fprintf(stderr, "analysis_node: %d problems in all (first %d shown)\n", N.reported, MAX_REPORTED);
  /* the states lost after the last one received (io/end_of_run.h) */
  N.dropped += stream_account_close(&N.acct, N.seq.received);
  if (N.have_run && !N.acct.end_seen)
    fprintf(stderr, "analysis_node: run %s: the stream ended without sim_node's end-of-run count "
            "(sim_node killed, the message lost, or a log older than it): states lost after "
            "the last one received (seq %lld) are not counted, so %lld lost is a lower bound\n",
            N.run_id, (long long)N.acct.last_seq, (long long)N.acct.lost);
  else if (N.acct.tail_lost > 0)
    fprintf(stderr, "analysis_node: run %s: LOST %lld states after the last one received (seq "
            "%lld of %lld, sim_node's end-of-run count)\n", N.run_id,
            (long long)N.acct.tail_lost, (long long)N.acct.last_seq, (long long)N.acct.end_seq_last);
  int rc = 0;
  N.acct.analysed = analysed_total(&N); /* the run's: every revision's states */
  int64_t first = N.A->first_cycle, last = N.A->last_cycle;
  if (!N.split) {
    rc = write_outputs(&N, scene_name(&N), N.out, N.revision_opt, N.other_revision) ? 1 : 0;
  } else {
    /* one output per revision, DIR/rev-R/, each with only its revision's provenance */
    for (size_t i = 0; i < N.nparts; i++) {
      char dir[4096];
      snprintf(dir, sizeof dir, "%s/rev-%d", N.out, N.parts[i].rev);
      if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "analysis_node: cannot create %s: %s\n", dir, strerror(errno));
        rc = 1;
        continue;
      }
      N.A = N.parts[i].A;
      /* before its warnings, which follow */
      fprintf(stderr, "analysis_node: revision %d: %lld states analysed (cycles %lld..%lld), "
              "in %s\n", N.parts[i].rev, (long long)N.A->states, (long long)N.A->first_cycle,
              (long long)N.A->last_cycle, dir);
      if (write_outputs(&N, scene_name(&N), dir, N.parts[i].rev, N.acct.analysed - N.A->states))
        rc = 1;
      if (i == 0 || N.A->first_cycle < first) first = N.A->first_cycle;
      if (i == 0 || N.A->last_cycle > last) last = N.A->last_cycle;
    }
    if (N.nparts == 0) fprintf(stderr, "analysis_node: --split-revisions: no state analysed, nothing written\n");
  }
  publish_profile(&N);
  char first_rej[64] = "", others[64 * (MAX_OTHER_INSTANCES + 1) + 100] = "";
  if (N.other_instance) {
    int k = snprintf(others, sizeof others, ", %lld of other instances of the run (",
                     (long long)N.other_instance);
    for (int i = 0; i < N.n_others && k < (int)sizeof others; i++)
      k += snprintf(others + k, sizeof others - (size_t)k, "%s%s", i ? " " : "", N.others[i]);
    if (k < (int)sizeof others) snprintf(others + k, sizeof others - (size_t)k, ")");
  }
  if (N.rejected > 0 && N.first_rejected_cycle >= 0)
    snprintf(first_rej, sizeof first_rej, " (first rejected state: cycle %lld)",
             (long long)N.first_rejected_cycle);
  fprintf(stderr,
          "analysis_node: run %s: %lld states analysed (cycles %lld..%lld), %lld dropped, "
          "%lld rejected, %lld before --from-cycle, %lld of other runs%s%s; wrote %s/%s\n"
          "analysis_node: states: %lld published, %lld received, %lld analysed, %lld lost, "
          "%lld received but not analysed%s\n",
          N.have_run ? N.run_id : "(none)", (long long)N.acct.analysed, (long long)first,
          (long long)last, (long long)N.dropped, (long long)N.rejected,
          (long long)N.burn_in, (long long)N.other_run, first_rej, others, N.out,
          N.split ? "rev-R/profile.csv for each revision R" : "profile.csv",
          (long long)stream_account_published(&N.acct), (long long)N.acct.received,
          (long long)N.acct.analysed, (long long)N.acct.lost, (long long)N.acct.unanalysed,
          N.acct.counted_all ? "" : " (the queue was not counted to its end)");
  int incomplete = stream_account_incomplete(&N.acct);
  if (emb) N.lcm = N.lcm_pub = NULL; /* the embedder's to destroy */
  node_release(&N, path);
  if (rc) return 1;
  if (N.input_error[0] && !g_stop) return 3;
  return incomplete ? 4 : 0;
}
