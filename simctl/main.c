/* simctl - steer a running sim_node over LCM (docs/control.md).
 *
 *   simctl [--lcm-url URL] [--prefix P] [--run-id ID] [--timeout S] COMMAND [ARGS]
 *     set NAME VALUE | get [NAME] | pause | resume | step N | checkpoint FILE | stop
 *
 * Sends one epi.control_t on <prefix>CONTROL, waits for the epi.reply_t with its client
 * name and request id on <prefix>REPLY, prints it.  Without --run-id, a command that
 * changes something is only sent once exactly one run has answered a probe (a `get
 * run.id` addressed to any run): with two runs up it refuses rather than steer both.
 *
 * Exit status: 0 accepted, 1 refused (or several runs up and no --run-id), 2 usage,
 * 3 no reply within the timeout (or LCM could not be opened).
 */
#include <lcm/lcm.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "epi_control_t.h"
#include "epi_reply_t.h"
#include "instance.h"
#include "msg_decode.h"

#define MAX_RUNS 16
#define REPLY_QUEUE 1000 /* replies to other clients arrive too; they are skipped */

typedef struct {
  lcm_t *lcm;
  char chan_control[128], chan_reply[128];
  char client[96];
  int64_t want_id;     /* request id awaited */
  int have;            /* a matching reply arrived */
  epi_reply_t reply;   /* the first matching reply (decoded copy) */
  char runs[MAX_RUNS][256]; /* run ids that answered want_id */
  int nruns;
  long malformed;
} ctx;

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void on_reply(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  ctx *c = user;
  /* checked structurally; a v1 reply (an older sim_node) reads as v2 */
  epi_reply_t r;
  if (epi_msg_decode_reply(rbuf->data, rbuf->data_size, &r, NULL, NULL, 0)) {
    c->malformed++;
    return;
  }
  if (r.request_id != c->want_id || strcmp(r.client, c->client) != 0) {
    epi_reply_t_decode_cleanup(&r);
    return;
  }
  int known = 0;
  for (int i = 0; i < c->nruns; i++) known |= !strcmp(c->runs[i], r.run_id);
  if (!known && c->nruns < MAX_RUNS) snprintf(c->runs[c->nruns++], sizeof c->runs[0], "%s", r.run_id);
  if (!c->have) {
    c->reply = r; /* keep it: freed at the end */
    c->have = 1;
  } else {
    epi_reply_t_decode_cleanup(&r);
  }
}

static void usage(FILE *f)
{
  fprintf(f,
          "usage: simctl [--lcm-url URL] [--prefix P] [--run-id ID] [--timeout S] COMMAND\n"
          "commands:\n"
          "  set NAME VALUE    change a live parameter (params.K, run.publish_every, cells.17.K ...)\n"
          "  get [NAME]        print one value, or all of them\n"
          "  pause | resume    stop / continue stepping (the run stays up)\n"
          "  step N            run N cycles, then pause\n"
          "  checkpoint FILE   write a checkpoint (sim_node --resume FILE continues from it)\n"
          "  stop              end the run at the next cycle boundary\n"
          "options:\n"
          "  --lcm-url URL     LCM URL (default $LCM_DEFAULT_URL, else LCM's default)\n"
          "  --prefix P        channel prefix (default EPI_)\n"
          "  --run-id ID       address this run (default: the only run that is up)\n"
          "  --timeout S       seconds to wait for the reply (default 5)\n"
          "exit: 0 accepted, 1 refused, 2 usage, 3 no reply\n");
}

/* Publish one request and wait for replies to it until `deadline`; once one has arrived,
 * keep listening `linger` more seconds (to see whether several runs answer). */
static int ask(ctx *c, const epi_control_t *q, double timeout, double linger)
{
  c->want_id = q->request_id;
  c->have = 0;
  c->nruns = 0;
  if (epi_control_t_publish(c->lcm, c->chan_control, q) != 0) {
    fprintf(stderr, "simctl: cannot publish on %s\n", c->chan_control);
    return -1;
  }
  double t0 = now_s(), deadline = t0 + timeout, got_at = 0;
  for (;;) {
    double t = now_s();
    if (c->have && !got_at) {
      got_at = t;
      double d = got_at + (linger > 0 ? linger + 2 * (got_at - t0) : 0);
      if (d < deadline) deadline = d;
    }
    if (t >= deadline) break;
    int ms = (int)((deadline - t) * 1000) + 1;
    if (lcm_handle_timeout(c->lcm, ms > 100 ? 100 : ms) < 0) break;
  }
  return c->have;
}

static int64_t fresh_id(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (((int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec) ^ ((int64_t)getpid() << 40)) &
         INT64_MAX;
}

/* Shortest %g that reads back to the same double. */
static void fmt_double(double v, char *buf, size_t len)
{
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;
  }
}

static void print_reply(const epi_reply_t *r)
{
  char num[40];
  printf("%s: run %s, cycle %lld, revision %d%s: %s\n", r->ok ? "ok" : "refused", r->run_id,
         (long long)r->cycle, r->revision, r->paused ? ", paused" : "", r->reason);
  for (int i = 0; i < r->n; i++) {
    fmt_double(r->value[i], num, sizeof num);
    printf("%s = %s\n", r->name[i], num);
  }
}

int main(int argc, char **argv)
{
  const char *url = NULL, *prefix = "EPI_", *run_id = "", *timeout_s = NULL;
  char err[512];
  /* options may come before or after the command; anything else is positional (so that
   * `set params.x -1` passes -1 as a value) */
  char **pos = calloc((size_t)argc + 1, sizeof *pos);
  int npos = 0;
  if (!pos) return fprintf(stderr, "simctl: out of memory\n"), 2;
  for (int i = 1; i < argc; i++) {
    const char *v;
    int r;
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      usage(stdout);
      return 0;
    }
#define OPT(name, dst)                                                                        \
  if ((r = epi_cli_option(argc, argv, &i, name, &v, err, sizeof err)) != 0) {                 \
    if (r < 0) goto bad;                                                                      \
    dst = v;                                                                                  \
    continue;                                                                                 \
  }
    OPT("--lcm-url", url);
    OPT("--prefix", prefix);
    OPT("--run-id", run_id);
    OPT("--timeout", timeout_s);
#undef OPT
    if (!strncmp(argv[i], "--", 2)) {
      snprintf(err, sizeof err, "unknown option '%s'", argv[i]);
      goto bad;
    }
    pos[npos++] = argv[i];
  }
  double timeout = 5;
  if (timeout_s) {
    char *end;
    timeout = strtod(timeout_s, &end);
    if (end == timeout_s || *end || !(timeout > 0 && timeout <= 3600)) {
      snprintf(err, sizeof err, "--timeout %s: allowed (0, 3600] seconds", timeout_s);
      goto bad;
    }
  }
  if (npos == 0) {
    snprintf(err, sizeof err, "missing COMMAND");
    goto bad;
  }
  epi_control_t q;
  memset(&q, 0, sizeof q);
  q.command = pos[0];
  q.name = q.value = q.path = "";
  const char *cmd = pos[0];
  int nargs = npos - 1;
  char **args = pos + 1;
  char abs_path[PATH_MAX + 2];
  if (!strcmp(cmd, "set")) {
    if (nargs != 2) {
      snprintf(err, sizeof err, "set needs NAME VALUE");
      goto bad;
    }
    q.name = args[0];
    q.value = args[1];
  } else if (!strcmp(cmd, "get")) {
    if (nargs > 1) {
      snprintf(err, sizeof err, "get takes at most one NAME");
      goto bad;
    }
    if (nargs == 1) q.name = args[0];
  } else if (!strcmp(cmd, "step")) {
    long n;
    if (nargs != 1) {
      snprintf(err, sizeof err, "step needs N (cycles)");
      goto bad;
    }
    if (epi_cli_parse_long("step", args[0], 1, LONG_MAX, &n, err, sizeof err)) goto bad;
    q.count = n;
  } else if (!strcmp(cmd, "checkpoint")) {
    if (nargs != 1 || !args[0][0]) {
      snprintf(err, sizeof err, "checkpoint needs FILE");
      goto bad;
    }
    /* sim_node writes it, in its own working directory: make the path absolute here */
    char cwd[PATH_MAX];
    if (args[0][0] != '/' && getcwd(cwd, sizeof cwd)) {
      if ((size_t)snprintf(abs_path, sizeof abs_path, "%s/%s", cwd, args[0]) >= sizeof abs_path) {
        snprintf(err, sizeof err, "checkpoint path too long");
        goto bad;
      }
      q.path = abs_path;
    } else {
      q.path = args[0];
    }
  } else if (!strcmp(cmd, "pause") || !strcmp(cmd, "resume") || !strcmp(cmd, "stop")) {
    if (nargs != 0) {
      snprintf(err, sizeof err, "%s takes no arguments", cmd);
      goto bad;
    }
  } else {
    snprintf(err, sizeof err, "unknown command '%s'", cmd);
    goto bad;
  }

  ctx c;
  memset(&c, 0, sizeof c);
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  snprintf(c.client, sizeof c.client, "simctl-%s-%ld", host, (long)getpid());
  snprintf(c.chan_control, sizeof c.chan_control, "%sCONTROL", prefix);
  snprintf(c.chan_reply, sizeof c.chan_reply, "%sREPLY", prefix);
  url = epi_cli_lcm_url(url);
  c.lcm = lcm_create(url);
  if (!c.lcm) {
    fprintf(stderr, "simctl: cannot open LCM URL %s\n", url ? url : "(LCM's default)");
    return 3;
  }
  lcm_subscription_t *s = lcm_subscribe(c.lcm, c.chan_reply, on_reply, &c);
  lcm_subscription_set_queue_capacity(s, REPLY_QUEUE);
  q.client = c.client;
  char instance[EPI_INSTANCE_LEN];
  if (epi_instance_new(instance, sizeof instance, err, sizeof err)) {
    fprintf(stderr, "simctl: %s\n", err);
    lcm_destroy(c.lcm);
    free(pos);
    return 3;
  }
  q.instance = instance;
  q.utime = (int64_t)time(NULL) * 1000000;

  int rc = 3;
  char target[256];
  snprintf(target, sizeof target, "%s", run_id);
  if (!target[0] && strcmp(cmd, "get") != 0) {
    /* who is up?  a harmless request to any run, then the real one to the only answer */
    epi_control_t probe = q;
    probe.command = "get";
    probe.name = "run.id";
    probe.value = probe.path = "";
    probe.request_id = fresh_id();
    probe.seq = 0;
    probe.run_id = "";
    int got = ask(&c, &probe, timeout, 0.3);
    if (got < 0) goto done;
    if (!got) {
      fprintf(stderr, "simctl: no run answered on %s within %g s (url %s)\n", c.chan_control,
              timeout, url ? url : "LCM's default");
      goto done;
    }
    if (c.nruns > 1) {
      fprintf(stderr, "simctl: %d runs are up; give --run-id, one of:", c.nruns);
      for (int k = 0; k < c.nruns; k++) fprintf(stderr, " %s", c.runs[k]);
      fprintf(stderr, "\n");
      rc = 1;
      goto done;
    }
    snprintf(target, sizeof target, "%s", c.reply.run_id);
    epi_reply_t_decode_cleanup(&c.reply);
    c.have = 0;
  }
  q.run_id = target;
  q.seq = 1;
  q.request_id = fresh_id();
  int got = ask(&c, &q, timeout, target[0] ? 0 : 0.3);
  if (got < 0) goto done;
  if (!got) {
    fprintf(stderr, "simctl: no reply to '%s' from %s within %g s on %s (url %s)\n", cmd,
            target[0] ? target : "any run", timeout, c.chan_reply, url ? url : "LCM's default");
    goto done;
  }
  if (c.nruns > 1)
    fprintf(stderr, "simctl: note: %d runs answered (give --run-id); the first was %s\n", c.nruns,
            c.reply.run_id);
  print_reply(&c.reply);
  rc = c.reply.ok ? 0 : 1;
done:
  if (c.have) epi_reply_t_decode_cleanup(&c.reply);
  if (c.malformed) fprintf(stderr, "simctl: %ld malformed replies ignored\n", c.malformed);
  lcm_destroy(c.lcm);
  free(pos);
  return rc;

bad:
  fprintf(stderr, "simctl: %s\n", err);
  usage(stderr);
  free(pos);
  return 2;
}
