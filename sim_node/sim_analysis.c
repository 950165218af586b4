/* sim_analysis.c - the in-process analysis of sim_node --with-analysis (sim_analysis.h). */
#include "sim_analysis.h"

#include <getopt.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis_embed.h"

struct sim_analysis {
  lcm_t *memq, *bus;
  analysis_embed emb;
  pthread_t thread;
  pthread_mutex_t mu;
  pthread_cond_t cv;
  int ready, done, rc; /* under mu */
  atomic_int stop_sig;
  atomic_long inflight;       /* STATE messages queued and not yet handled by the analysis */
  atomic_long inflight_bytes; /* ... and their sizes */
  long max_states, max_bytes;
  sim_analysis_queue_report rep; /* overflowed and the peaks, kept by the offering thread */
  /* the last STATE refused, kept until the next one is queued: if it was the run's last,
   * it is queued at the end all the same, or no subscriber could tell it was ever made */
  char *held_channel;
  void *held;
  size_t held_n, held_cap;
  char chan_state[160];
  int argc;
  char **argv; /* the analysis's command line: pointers into args and the fixed options */
};

/* Called after the analysis's own handler for each STATE (handlers run in the order they
 * were subscribed): that state has left the queue. */
static void on_state_done(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  sim_analysis *a = user;
  atomic_fetch_sub(&a->inflight_bytes, (long)rbuf->data_size);
  atomic_fetch_sub(&a->inflight, 1);
}

static void on_ready(void *ctx)
{
  sim_analysis *a = ctx;
  lcm_subscription_t *s = lcm_subscribe(a->memq, a->chan_state, on_state_done, a);
  if (s) lcm_subscription_set_queue_capacity(s, 1000000); /* bounded by `capacity` instead */
  pthread_mutex_lock(&a->mu);
  a->ready = s ? 1 : -1;
  pthread_cond_broadcast(&a->cv);
  pthread_mutex_unlock(&a->mu);
}

static int on_stop(void *ctx)
{
  sim_analysis *a = ctx;
  return atomic_load(&a->stop_sig);
}

static void *thread_main(void *arg)
{
  sim_analysis *a = arg;
  optind = 0; /* getopt_long afresh (glibc): sim_node's own parsing is over */
  int rc = analysis_node_run(a->argc, a->argv, &a->emb);
  pthread_mutex_lock(&a->mu);
  a->rc = rc;
  a->done = 1;
  pthread_cond_broadcast(&a->cv);
  pthread_mutex_unlock(&a->mu);
  return NULL;
}

/* The options sim_node sets itself, or that would end the process from the thread; also
 * as getopt_long's abbreviations ("--ou" is --out). */
static const char *refused_option(const char *arg)
{
  static const char *const fixed[] = {"--lcm-url", "--out", "--prefix", "--run-id",
                                      "--profile-url", "--help", "--version"};
  const size_t len = strcspn(arg, "=");
  if (!strncmp(arg, "-h", 2)) return "analysis_node --help is the program's";
  for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
    if (len > 2 && len <= strlen(fixed[i]) && !strncmp(arg, fixed[i], len))
      return i >= 5 ? "analysis_node --help and --version are the program's"
                    : "sim_node sets it (--with-analysis DIR is --out; the input is the run "
                      "itself, PROFILE goes to sim_node's --lcm-url)";
  return NULL;
}

static void release(sim_analysis *a)
{
  if (a->memq) lcm_destroy(a->memq);
  pthread_mutex_destroy(&a->mu);
  pthread_cond_destroy(&a->cv);
  free(a->argv);
  free(a->held);
  free(a);
}

sim_analysis *sim_analysis_start(const char *dir, const char *prefix, const char *run_id,
                                 const epi_cli_sets *args, lcm_t *bus, long max_states,
                                 long max_bytes, int *usage, char *err, size_t errlen)
{
  *usage = 0;
  for (int i = 0; i < args->n; i++) {
    const char *why = refused_option(args->arg[i]);
    if (why) {
      snprintf(err, errlen, "--analysis-arg '%s': %s", args->arg[i], why);
      *usage = 1;
      return NULL;
    }
  }
  sim_analysis *a = calloc(1, sizeof *a);
  if (!a) return snprintf(err, errlen, "out of memory"), NULL;
  pthread_mutex_init(&a->mu, NULL);
  pthread_cond_init(&a->cv, NULL);
  a->bus = bus;
  a->max_states = max_states;
  a->max_bytes = max_bytes;
  snprintf(a->chan_state, sizeof a->chan_state, "%sSTATE", prefix);
  a->argv = calloc((size_t)args->n + 10, sizeof *a->argv);
  a->memq = lcm_create("memq://");
  if (!a->argv || !a->memq) {
    snprintf(err, errlen, a->argv ? "cannot create the in-process LCM memq://" : "out of memory");
    release(a);
    return NULL;
  }
  /* the fixed options last: getopt keeps the last value, so nothing given before changes them */
  char **v = a->argv;
  int k = 0;
  v[k++] = "analysis_node";
  for (int i = 0; i < args->n; i++) v[k++] = (char *)args->arg[i];
  v[k++] = "--lcm-url", v[k++] = "memq://", v[k++] = "--out", v[k++] = (char *)dir;
  v[k++] = "--prefix", v[k++] = (char *)prefix, v[k++] = "--run-id", v[k++] = (char *)run_id;
  a->argc = k;
  a->emb = (analysis_embed){a->memq, bus, a, on_ready, on_stop};
  if (pthread_create(&a->thread, NULL, thread_main, a) != 0) {
    snprintf(err, errlen, "cannot start the analysis thread");
    release(a);
    return NULL;
  }
  pthread_mutex_lock(&a->mu);
  while (!a->ready && !a->done) pthread_cond_wait(&a->cv, &a->mu);
  int ready = a->ready, rc = a->rc;
  pthread_mutex_unlock(&a->mu);
  if (ready != 1) {
    if (ready == -1) atomic_store(&a->stop_sig, SIGINT);
    pthread_join(a->thread, NULL);
    *usage = ready == 0 && rc == 2;
    snprintf(err, errlen, ready == -1 ? "the in-process analysis could not subscribe"
                                      : "the in-process analysis did not start (exit status %d: "
                                        "see its message above)", rc);
    release(a);
    return NULL;
  }
  return a;
}

int sim_analysis_offer(sim_analysis *a, const char *channel, const void *data, size_t n,
                       int is_state)
{
  if (is_state) {
    /* the analysis only takes states out, so what is read here is an upper bound */
    const long k = atomic_load(&a->inflight), bytes = atomic_load(&a->inflight_bytes);
    if (k >= a->max_states || (k >= 2 && bytes + (long)n > a->max_bytes)) {
      a->rep.overflowed++;
      if (n > a->held_cap) {
        void *p = realloc(a->held, n);
        if (!p) return 1; /* not kept: a refused last state is then not known */
        a->held = p;
        a->held_cap = n;
      }
      memcpy(a->held, data, n);
      a->held_n = n;
      a->held_channel = (char *)channel;
      return 1;
    }
    a->held_n = 0; /* a later state was queued: its seq shows the gap */
    const long b = atomic_fetch_add(&a->inflight_bytes, (long)n) + (long)n;
    const long q = atomic_fetch_add(&a->inflight, 1) + 1;
    if (q > a->rep.peak_states) a->rep.peak_states = q;
    if (b > a->rep.peak_bytes) a->rep.peak_bytes = b;
  }
  if (lcm_publish(a->memq, channel, data, (unsigned)n) != 0) {
    if (is_state) {
      atomic_fetch_sub(&a->inflight_bytes, (long)n);
      atomic_fetch_sub(&a->inflight, 1);
    }
    return -1;
  }
  return 0;
}

int sim_analysis_finish(sim_analysis *a, int sig, sim_analysis_queue_report *rep)
{
  /* the run's last state, refused by a full queue: one over the bounds, now that no other
   * follows (not in the peaks, which are the bounds') */
  if (a->held_n && lcm_publish(a->memq, a->held_channel, a->held, (unsigned)a->held_n) == 0)
    a->rep.overflowed--;
  atomic_store(&a->stop_sig, sig == SIGINT ? SIGINT : SIGTERM);
  pthread_join(a->thread, NULL);
  int rc = a->rc;
  *rep = a->rep;
  release(a);
  return rc;
}
