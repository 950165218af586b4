/* view_node - the live picture of a running tissue: the latest STATE drawn by the render
 * code (render/render.h) with the latest PROFILE of analysis_node beside it as small plots.
 *
 *   view_node [--lcm-url URL] [--run ID] [--prefix P] [--color MODE] [--size PIXELS]
 *             [--png-every N DIR]
 *
 * A window (GTK 3, window.c and controls.c) shows the newest state with the controls of
 * the live parameters; headless, every N-th STATE of the run is drawn to
 * DIR/frame-CYCLE.png (CYCLE zero-padded to 10 digits).  The view never holds sim_node up: UDP does not wait for subscribers, and
 * here the handlers only keep the newest message; drawing happens between them.  When
 * drawing is slower than the run, the states that came in meanwhile are not drawn, only
 * the newest: the frames so skipped are counted as dropped frames, shown in every frame
 * and in DIR/view.yaml at the end (SIGINT/SIGTERM, or the end of a file:// log).
 * States lost on the way are counted as analysis_node counts them (stream_account.h): the
 * gaps in the sequence numbers, and, from sim_node's end-of-run announcement
 * (io/end_of_run.h), those after the last one received, which leave no gap.
 * Exit status: 0 fine, 1 LCM or output failed, 2 usage. */
#include <errno.h>
#include <getopt.h>
#include <lcm/lcm.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "cli.h"
#include "config.h"
#include "control_request.h"
#include "control_resend.h"
#include "msg_decode.h"
#include "params_msg.h"
#include "safe_file.h"
#include "seq_track.h"
#include "stream_account.h"
#include "version.h"
#include "view.h"

typedef struct {
  const char *url, *run_opt, *prefix, *dir;
  long every;
  epi_render_opts opts;
  char ch_state[128], ch_params[128], ch_profile[128], ch_control[128], ch_reply[128];
  char run_id[256], instance[64];
  int have_run;
  seq_track seq;
  stream_account acct; /* received and lost STATEs, with sim_node's end-of-run count */
  epi_state_t *pending; /* newest state not drawn yet (epi_state_t_copy), or NULL */
  long since;           /* states since the last frame */
  epi_profile_t *profile;
  epi_params params; /* in force, from the run's latest PARAMS (defaults before one) */
  epi_config cfg;    /* scratch for PARAMS */
  epi_config live;   /* the whole configuration in force (latest PARAMS), for the controls */
  int have_live, live_revision;
  epi_view_counts n;
  int64_t other_run, other_instance, undecodable;
  int failed;
  char err[4400];
  /* live URLs: a thread of its own takes the messages in (lcm_recv below), so that LCM's
   * receive buffer never fills while a frame is drawn; `lock` guards everything the
   * handlers write */
  pthread_mutex_t lock;
  lcm_t *lcm;
  /* the window (NULL headless): the draw loop's newest tissue picture, kept to compose the
   * frame again when a PROFILE arrives while no state does (a paused run) */
  epi_view_window *win;
  cairo_surface_t *last_tissue;
  long long last_cycle;
  int profile_new;
  char client[96]; /* this view's name in CONTROL requests; replies echo it */
  int64_t ctl_seq;
  /* the window's requests awaiting their replies, sent again every second until then
   * (io/control_resend.h); under `lock`: the window sends, the receiving thread polls */
  epi_control_outbox outbox;
} view;

/* How long a request of the window is sent again without a reply. */
#define VIEW_REPLY_TIMEOUT_S 10.0

static volatile sig_atomic_t g_stop = 0;
static void on_signal(int sig) { g_stop = sig; }

/* The run followed: --run, else the first seen; and of it the first process (instance)
 * seen, as analysis_node does.  1 when the message is of it. */
static int follow(view *V, const char *run_id, const char *instance)
{
  if (!V->have_run) {
    if (V->run_opt && strcmp(V->run_opt, run_id) != 0) {
      V->other_run++;
      return 0;
    }
    snprintf(V->run_id, sizeof V->run_id, "%s", run_id);
    snprintf(V->instance, sizeof V->instance, "%s", instance);
    V->have_run = 1;
    fprintf(stderr, "view_node: following run %s (instance %s)\n", run_id, instance);
  }
  if (strcmp(V->run_id, run_id) != 0) {
    V->other_run++;
    return 0;
  }
  if (strcmp(V->instance, instance) != 0) {
    V->other_instance++;
    return 0;
  }
  return 1;
}

/* The lost count the frames show: the gaps, and already the tail that sim_node's end-of-run
 * count gives (the stream may still be draining; stream_account_close counts it at the end). */
static void show_lost(view *V) { V->n.lost = V->acct.lost + stream_account_tail(&V->acct, 0); }

static void on_state(const lcm_recv_buf_t *rbuf, const char *ch, void *u)
{
  view *V = u;
  epi_state_t msg;
  char why[300];
  if (epi_msg_decode_state(rbuf->data, rbuf->data_size, &msg, NULL, why, sizeof why)) {
    if (V->undecodable++ < 5) fprintf(stderr, "view_node: %s: %s (not drawn)\n", ch, why);
    return;
  }
  pthread_mutex_lock(&V->lock);
  if (follow(V, msg.run_id, msg.instance)) {
    int64_t lost = 0;
    if (seq_track_next(&V->seq, msg.seq, &lost) == SEQ_NEXT) {
      stream_account_received(&V->acct, msg.seq, lost);
      show_lost(V);
      V->n.states++;
      if (V->pending) epi_state_t_destroy(V->pending);
      V->pending = epi_state_t_copy(&msg);
      V->since++;
    }
  }
  pthread_mutex_unlock(&V->lock);
  epi_state_t_decode_cleanup(&msg);
}

static void on_params(const lcm_recv_buf_t *rbuf, const char *ch, void *u)
{
  view *V = u;
  epi_params_t msg;
  char why[600];
  if (epi_msg_decode_params(rbuf->data, rbuf->data_size, &msg, NULL, why, sizeof why)) return;
  pthread_mutex_lock(&V->lock);
  if (follow(V, msg.run_id, msg.instance)) {
    if (analysis_config_from_msg(&msg, &V->cfg, why, sizeof why) == 0) {
      V->params = V->cfg.params;
      V->live = V->cfg;
      V->have_live = 1;
      V->live_revision = msg.revision;
#ifdef EPI_HAVE_GTK
      if (V->win) epi_view_window_post_params(V->win);
#endif
    } else fprintf(stderr, "view_node: %s: %s (kept the previous parameters)\n", ch, why);
    /* the end-of-run count: the states after the last one received are lost (shown at
     * once; counted for good at the end, stream_account_close) */
    int64_t seq_last, published;
    int e = analysis_params_end(&msg, &seq_last, &published, why, sizeof why);
    if (e == 1) {
      stream_account_end(&V->acct, seq_last, published);
      show_lost(V);
    } else if (e < 0) {
      fprintf(stderr, "view_node: %s: %s (not counted: lost is a lower bound)\n", ch, why);
    }
  }
  pthread_mutex_unlock(&V->lock);
  epi_params_t_decode_cleanup(&msg);
}

static void on_profile(const lcm_recv_buf_t *rbuf, const char *ch, void *u)
{
  view *V = u;
  epi_profile_t msg;
  char why[300];
  if (epi_msg_decode_profile(rbuf->data, rbuf->data_size, &msg, NULL, why, sizeof why)) return;
  /* the profile's instance is analysis_node's own; the run is what matters */
  pthread_mutex_lock(&V->lock);
  if (V->have_run && epi_view_profile_of_run(&msg, V->run_id)) {
    if (V->profile) epi_profile_t_destroy(V->profile);
    V->profile = epi_profile_t_copy(&msg);
    V->profile_new = 1;
  }
  pthread_mutex_unlock(&V->lock);
  epi_profile_t_decode_cleanup(&msg);
}

#ifdef EPI_HAVE_GTK
/* A reply to one of this view's requests goes to the window (the others are simctl's and
 * other views'). */
static void on_reply(const lcm_recv_buf_t *rbuf, const char *ch, void *u)
{
  view *V = u;
  epi_reply_t r;
  if (epi_msg_decode_reply(rbuf->data, rbuf->data_size, &r, NULL, NULL, 0)) return;
  if (strcmp(r.client, V->client) == 0) {
    pthread_mutex_lock(&V->lock);
    epi_control_outbox_answered(&V->outbox, r.request_id);
    pthread_mutex_unlock(&V->lock);
    if (V->win) epi_view_window_post_reply(V->win, &r);
  }
  epi_reply_t_decode_cleanup(&r);
}

/* The window's bus: the request built as simctl builds it (io/control_request.h),
 * addressed to the run and the process followed. */
static int bus_send(void *u, const char *cmd, int nargs, char *const *args, int64_t *id,
                    char *err, size_t errlen)
{
  view *V = u;
  epi_control_t q;
  if (epi_control_request_fill(&q, cmd, nargs, args, err, errlen)) return -1;
  char run[256], inst[64];
  pthread_mutex_lock(&V->lock);
  int have = V->have_run;
  snprintf(run, sizeof run, "%s", V->run_id);
  snprintf(inst, sizeof inst, "%s", V->instance);
  q.seq = ++V->ctl_seq;
  pthread_mutex_unlock(&V->lock);
  if (!have) return snprintf(err, errlen, "no run seen yet: nothing to send %s to", cmd), -1;
  q.run_id = run;
  q.instance = inst;
  q.client = V->client;
  q.request_id = *id = epi_control_request_id();
  q.utime = (int64_t)time(NULL) * 1000000;
  pthread_mutex_lock(&V->lock);
  int rc = epi_control_outbox_send(&V->outbox, V->lcm, &q, epi_control_clock_s(),
                                   VIEW_REPLY_TIMEOUT_S, err, errlen);
  pthread_mutex_unlock(&V->lock);
  return rc;
}

static int bus_params(void *u, epi_config *cfg, int *revision)
{
  view *V = u;
  pthread_mutex_lock(&V->lock);
  int have = V->have_live;
  if (have) {
    *cfg = V->live;
    *revision = V->live_revision;
  }
  pthread_mutex_unlock(&V->lock);
  return have;
}

/* Window: a PROFILE arrived and no state is waiting (a paused run): the newest tissue
 * picture with the new plots.  Not a frame of a state: the counts stay. */
static void recompose(view *V)
{
  pthread_mutex_lock(&V->lock);
  if (!V->profile_new || !V->last_tissue || (V->pending && V->since >= V->every)) {
    pthread_mutex_unlock(&V->lock);
    return;
  }
  V->profile_new = 0;
  epi_view_counts n = V->n;
  epi_profile_t *prof = V->profile ? epi_profile_t_copy(V->profile) : NULL;
  char run[256];
  snprintf(run, sizeof run, "%s", V->run_id);
  pthread_mutex_unlock(&V->lock);
  cairo_surface_t *s = epi_view_compose(V->last_tissue, prof, &n);
  if (s) epi_view_window_post_frame(V->win, s, V->last_cycle, run);
  if (prof) epi_profile_t_destroy(prof);
}
#endif

/* Draw the pending state when a frame is due; the due frames it stands for beyond one were
 * dropped.  What the drawing needs is taken out under the lock, and drawn without it. */
static void draw_due(view *V)
{
  pthread_mutex_lock(&V->lock);
  if (!V->pending || V->since < V->every || V->failed) {
    pthread_mutex_unlock(&V->lock);
    return;
  }
  V->n.dropped_frames += V->since / V->every - 1;
  V->since %= V->every; /* a part-way count carries over: frames + dropped = states / N */
  epi_state_t *st = V->pending;
  V->pending = NULL;
  V->n.frames++; /* this frame included in the count it shows */
  epi_view_counts n = V->n;
  epi_profile_t *prof = V->profile ? epi_profile_t_copy(V->profile) : NULL;
  V->profile_new = 0;
  epi_params params = V->params;
  char run[256];
  snprintf(run, sizeof run, "%s", V->run_id);
  pthread_mutex_unlock(&V->lock);

  epi_render_frame f;
  char e[512], werr[4400] = "";
  int failed = 0;
  if (epi_render_frame_init(&f, st, &params, V->opts.color == EPI_RENDER_TENSION, e, sizeof e)) {
    fprintf(stderr, "view_node: cycle %lld: %s (not drawn)\n", (long long)st->cycle, e);
    pthread_mutex_lock(&V->lock);
    V->n.frames--;
    pthread_mutex_unlock(&V->lock);
  } else {
    cairo_surface_t *tissue = epi_view_tissue(&f, &V->opts);
    cairo_surface_t *s = tissue ? epi_view_compose(tissue, prof, &n) : NULL;
#ifdef EPI_HAVE_GTK
    if (V->win) {
      if (s) {
        epi_view_window_post_frame(V->win, s, (long long)st->cycle, run);
        if (V->last_tissue) cairo_surface_destroy(V->last_tissue);
        V->last_tissue = cairo_surface_reference(tissue);
        V->last_cycle = (long long)st->cycle;
      } else {
        fprintf(stderr, "view_node: cycle %lld: cannot draw\n", (long long)st->cycle);
      }
    } else
#endif
    {
      char path[4096];
      snprintf(path, sizeof path, "%s/frame-%010lld.png", V->dir, (long long)st->cycle);
      if (!s) {
        snprintf(werr, sizeof werr, "%.4096s: cannot draw", path);
        failed = 1;
      } else if (epi_render_write_png(s, path, werr, sizeof werr)) {
        failed = 1;
      }
      if (s) cairo_surface_destroy(s);
    }
    if (tissue) cairo_surface_destroy(tissue);
    epi_render_frame_free(&f);
  }
  if (failed) {
    pthread_mutex_lock(&V->lock);
    snprintf(V->err, sizeof V->err, "%s", werr);
    V->failed = 1;
    pthread_mutex_unlock(&V->lock);
  }
  if (prof) epi_profile_t_destroy(prof);
  epi_state_t_destroy(st);
}

/* The receiving thread of a live URL: only takes messages in (the handlers are cheap). */
static volatile sig_atomic_t g_recv_stop = 0, g_recv_failed = 0;
static void *lcm_recv(void *u)
{
  view *V = u;
  while (!g_recv_stop) {
    if (lcm_handle_timeout(V->lcm, 100) < 0 && !g_recv_stop) {
      g_recv_failed = 1;
      break;
    }
    pthread_mutex_lock(&V->lock); /* the window's requests still without a reply */
    const int64_t expired = V->outbox.expired;
    if (epi_control_outbox_poll(&V->outbox, V->lcm, epi_control_clock_s()) < 0)
      fprintf(stderr, "view_node: cannot publish on %s\n", V->ch_control);
    if (V->outbox.expired > expired)
      fprintf(stderr, "view_node: no reply within %.0f s to a request on %s (sent %.0f times): "
              "is the run still up?\n", VIEW_REPLY_TIMEOUT_S, V->ch_control,
              VIEW_REPLY_TIMEOUT_S / EPI_CONTROL_RESEND_S);
    pthread_mutex_unlock(&V->lock);
  }
  return NULL;
}

#ifdef EPI_HAVE_GTK
/* The window's drawing thread (headless, the main thread runs the same loop). */
static volatile sig_atomic_t g_draw_stop = 0;
static void *draw_loop(void *u)
{
  view *V = u;
  while (!g_draw_stop && !g_recv_failed) {
    draw_due(V);
    recompose(V);
    struct timespec ts = {0, 20 * 1000 * 1000}; /* a new due state is drawn within 20 ms */
    nanosleep(&ts, NULL);
  }
  if (g_recv_failed) epi_view_window_post_quit(V->win); /* main() then says why */
  return NULL;
}
#endif

static int write_summary(const view *V, char *err, size_t errlen)
{
  char path[4096];
  snprintf(path, sizeof path, "%s/view.yaml", V->dir);
  epi_safe_file sf;
  if (epi_safe_file_open_path(&sf, path, err, errlen)) return -1;
  fprintf(sf.fp,
          "# view_node: what the view received and drew\n"
          "run_id: \"%s\"\ninstance: \"%s\"\npng_every: %ld\nstates: %lld\nframes: %lld\n"
          "dropped_frames: %lld\nlost: %lld\nlost_after_last: %lld\nend_of_run_seen: %s\n"
          "other_run: %lld\nother_instance: %lld\nundecodable: %lld\n",
          V->run_id, V->instance, V->every, (long long)V->n.states, (long long)V->n.frames,
          (long long)V->n.dropped_frames, (long long)V->n.lost, (long long)V->acct.tail_lost,
          V->acct.end_seen ? "true" : "false", (long long)V->other_run,
          (long long)V->other_instance, (long long)V->undecodable);
  return epi_safe_file_commit(&sf, EPI_SAFE_REPLACE, err, errlen);
}

static void usage(FILE *f)
{
  fputs("usage: view_node [--lcm-url URL] [--run ID] [--prefix P] [--color MODE]\n"
        "                 [--size PIXELS] [--png-every N DIR]\n"
        "       view_node --help | --version\n"
        "Draws the latest STATE of a run (render code of epi_render) with the latest PROFILE\n"
        "of analysis_node beside it: traction, stress, tension and orientation per row with\n"
        "their standard errors.  Without --png-every: a window (GTK 3) with a control for\n"
        "every live parameter (sent as simctl sends it, the reply shown beside it), pause,\n"
        "resume, step N and checkpoint NAME; Ctrl+F finds a parameter by name.\n"
        "  --lcm-url URL    where to listen (default: LCM's default); a file:// log is read\n"
        "                   to its end (headless only)\n"
        "  --run ID         the run to show (default: the first seen)\n"
        "  --prefix P       channel prefix (default EPI_)\n"
        "  --color MODE     row (default), aspect, sides or tension\n"
        "  --size PIXELS    largest side of the tissue picture (default 700)\n"
        "  --png-every N DIR  headless: every N-th state to DIR/frame-CYCLE.png; a view slower\n"
        "                   than the run draws the newest state and counts the frames it\n"
        "                   dropped (shown in each frame, and in DIR/view.yaml at the end)\n",
        f);
}

/* LCM's threads must not take our signals: they are blocked while a thread starts. */
static int start_thread(pthread_t *th, void *(*fn)(void *), void *arg)
{
  sigset_t sigs, old;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &sigs, &old);
  int terr = pthread_create(th, NULL, fn, arg);
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  if (terr) fprintf(stderr, "view_node: cannot start a thread: %s\n", strerror(terr));
  return terr;
}

int main(int argc, char **argv)
{
  static view V; /* large (the configuration scratch) */
  pthread_mutex_init(&V.lock, NULL);
  V.prefix = "EPI_";
  V.opts = (epi_render_opts){EPI_RENDER_ROW, 700, 0, -1};
  epi_params_set_defaults(&V.params);
  stream_account_init(&V.acct);
  enum { O_URL = 256, O_RUN, O_PREFIX, O_COLOR, O_SIZE, O_PNG, O_VERSION };
  static const struct option opts[] = {
      {"lcm-url", required_argument, NULL, O_URL},   {"run", required_argument, NULL, O_RUN},
      {"prefix", required_argument, NULL, O_PREFIX}, {"color", required_argument, NULL, O_COLOR},
      {"size", required_argument, NULL, O_SIZE},     {"png-every", required_argument, NULL, O_PNG},
      {"help", no_argument, NULL, 'h'},              {"version", no_argument, NULL, O_VERSION},
      {NULL, 0, NULL, 0}};
  char err[1200];
  int ch;
  opterr = 0;
  while ((ch = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
    switch (ch) {
    case O_URL: V.url = optarg; break;
    case O_RUN: V.run_opt = optarg; break;
    case O_PREFIX: V.prefix = optarg; break;
    case O_COLOR: {
      int m = epi_render_color_parse(optarg);
      if (m < 0) {
        snprintf(err, sizeof err, "--color: '%s' is not one of row, aspect, sides, tension", optarg);
        goto bad;
      }
      V.opts.color = (epi_render_color)m;
      break;
    }
    case O_SIZE:
      if (epi_cli_parse_long("--size", optarg, 64, 8192, &V.opts.size, err, sizeof err)) goto bad;
      break;
    case O_PNG:
      if (epi_cli_parse_long("--png-every", optarg, 1, 1L << 30, &V.every, err, sizeof err))
        goto bad;
      break;
    case 'h': usage(stdout); return 0;
    case O_VERSION: epi_version_print(stdout, "view_node"); return 0;
    case ':':
      snprintf(err, sizeof err, "%s: missing value", argv[optind - 1]);
      goto bad;
    default:
      snprintf(err, sizeof err, "unknown option '%s'", argv[optind - 1]);
      goto bad;
    }
  }
  int from_file = V.url && strncmp(V.url, "file://", 7) == 0;
  int windowed = !V.every;
  if (windowed) {
#ifndef EPI_HAVE_GTK
    snprintf(err, sizeof err, "this view_node was built without GTK 3 (libgtk-3-dev): only "
             "headless frames, --png-every N DIR");
    goto bad;
#endif
    if (argc - optind != 0) {
      snprintf(err, sizeof err, "'%s': DIR goes with --png-every N (the window writes no files)",
               argv[optind]);
      goto bad;
    }
    if (from_file) {
      snprintf(err, sizeof err, "--lcm-url %s: a log is drawn with --png-every N DIR; the "
               "window steers a live run", V.url);
      goto bad;
    }
    V.every = 1; /* every state is due; those the window had no time for are dropped */
  } else {
    if (argc - optind != 1) {
      snprintf(err, sizeof err, "expected DIR after the options, got %d arguments", argc - optind);
      goto bad;
    }
    V.dir = argv[optind];
    if (mkdir(V.dir, 0777) != 0 && errno != EEXIST) {
      fprintf(stderr, "view_node: %s: %s\n", V.dir, strerror(errno));
      return 1;
    }
  }
  snprintf(V.ch_state, sizeof V.ch_state, "%sSTATE", V.prefix);
  snprintf(V.ch_params, sizeof V.ch_params, "%sPARAMS", V.prefix);
  snprintf(V.ch_profile, sizeof V.ch_profile, "%sPROFILE", V.prefix);
  snprintf(V.ch_control, sizeof V.ch_control, "%sCONTROL", V.prefix);
  epi_control_outbox_init(&V.outbox, V.ch_control);
  snprintf(V.ch_reply, sizeof V.ch_reply, "%sREPLY", V.prefix);
  epi_control_client_name("view_node", V.client, sizeof V.client);

#ifdef EPI_HAVE_GTK
  if (windowed) {
    epi_view_bus bus = {&V, bus_send, bus_params};
    V.win = epi_view_window_alloc(&argc, &argv, &bus, V.opts.size, err, sizeof err);
    if (!V.win) {
      fprintf(stderr, "view_node: %s\n", err);
      return 1;
    }
  }
#endif

  sigset_t sigs, old;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &sigs, &old);
  lcm_t *lcm = lcm_create(V.url);
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  if (!lcm) {
    fprintf(stderr, "view_node: cannot open LCM URL %s\n", V.url ? V.url : "(default)");
    return 1;
  }
  if (!windowed) { /* the window takes its signals through GLib's main loop */
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
  }
  lcm_subscription_t *ss = lcm_subscribe(lcm, V.ch_state, on_state, &V);
  lcm_subscription_t *sp = lcm_subscribe(lcm, V.ch_params, on_params, &V);
  lcm_subscription_t *sf = lcm_subscribe(lcm, V.ch_profile, on_profile, &V);
  lcm_subscription_t *sr = NULL;
#ifdef EPI_HAVE_GTK
  if (windowed) sr = lcm_subscribe(lcm, V.ch_reply, on_reply, &V);
#endif
  /* queues long enough that LCM itself drops nothing while a frame is drawn: the handlers
   * are cheap, and what is not drawn is counted here as a dropped frame */
  lcm_subscription_set_queue_capacity(ss, 10000);
  lcm_subscription_set_queue_capacity(sp, 10000);
  lcm_subscription_set_queue_capacity(sf, 10000);
  if (sr) lcm_subscription_set_queue_capacity(sr, 1000);
  fprintf(stderr, "view_node: listening on %s for %s, %s and %s%s%s\n",
          V.url ? V.url : "(default)", V.ch_state, V.ch_params, V.ch_profile,
          windowed ? "; a window, steering on " : "", windowed ? V.ch_control : "");
  int rc = 0;
  V.lcm = lcm;
  if (from_file) {
    /* a log drives itself: one event per lcm_handle, drawn as due (nothing is dropped) */
    while (!g_stop && !V.failed && lcm_handle(lcm) == 0) draw_due(&V);
  } else {
    pthread_t th;
    if (start_thread(&th, lcm_recv, &V)) {
      rc = 1;
    } else {
      if (windowed) {
#ifdef EPI_HAVE_GTK
        pthread_t dth;
        if (start_thread(&dth, draw_loop, &V)) {
          rc = 1;
        } else {
          epi_view_window_run(V.win);
          g_draw_stop = 1;
          pthread_join(dth, NULL);
        }
#endif
      } else {
        while (!g_stop && !V.failed && !g_recv_failed) {
          draw_due(&V);
          struct timespec ts = {0, 20 * 1000 * 1000}; /* a new due state is drawn within 20 ms */
          nanosleep(&ts, NULL);
        }
      }
      g_recv_stop = 1;
      pthread_join(th, NULL);
      if (g_recv_failed) {
        fprintf(stderr, "view_node: lcm_handle failed on %s\n", V.url ? V.url : "(default)");
        rc = 1;
      }
      /* at the stop: what is still queued is taken in and the newest due state drawn, so
       * the counts cover every state that arrived and the last frame is the latest one */
      if (rc == 0 && !windowed) {
        while (lcm_handle_timeout(lcm, 0) > 0) {
        }
        draw_due(&V);
      }
    }
  }
  if (V.failed) {
    fprintf(stderr, "view_node: %s\n", V.err);
    rc = 1;
  }
  lcm_unsubscribe(lcm, ss);
  lcm_unsubscribe(lcm, sp);
  lcm_unsubscribe(lcm, sf);
  if (sr) lcm_unsubscribe(lcm, sr);
  epi_control_outbox_clear(&V.outbox);
  lcm_destroy(lcm);
#ifdef EPI_HAVE_GTK
  if (V.win) epi_view_window_free(V.win);
#endif
  /* the threads are done: the tail the end-of-run count gives is lost for good */
  stream_account_close(&V.acct, 0);
  V.n.lost = V.acct.lost;
  if (V.dir && write_summary(&V, err, sizeof err)) {
    fprintf(stderr, "view_node: %s\n", err);
    rc = 1;
  }
  fprintf(stderr,
          "view_node: run %s: %lld states, %lld frames %s%s, %lld dropped frames (view busy), "
          "%lld lost (%lld after the last one received%s)\n",
          V.have_run ? V.run_id : "(none)", (long long)V.n.states, (long long)V.n.frames,
          V.dir ? "in " : "in the window", V.dir ? V.dir : "", (long long)V.n.dropped_frames,
          (long long)V.n.lost, (long long)V.acct.tail_lost,
          V.acct.end_seen ? "" : "; no end-of-run count from sim_node: a lower bound");
  if (V.pending) epi_state_t_destroy(V.pending);
  if (V.profile) epi_profile_t_destroy(V.profile);
  if (V.last_tissue) cairo_surface_destroy(V.last_tissue);
  return rc;
bad:
  fprintf(stderr, "view_node: %s\n", err);
  usage(stderr);
  return 2;
}
