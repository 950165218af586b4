/* simctl - steer a running sim_node over LCM (docs/control.md).
 *
 *   simctl [--lcm-url URL] [--prefix P] [--run-id ID] [--timeout S] COMMAND [ARGS]
 *     set NAME VALUE | get [NAME] | pause | resume | step N | checkpoint NAME | stop
 *
 * Sends one epi.control_t on <prefix>CONTROL, waits for the epi.reply_t with its client
 * name and request id on <prefix>REPLY, prints it.  Without --run-id, a command that
 * changes something is only sent once exactly one run has answered a probe (a `get
 * run.id` addressed to any run): with two runs up it refuses rather than steer both.
 *
 * Exit status: 0 accepted, 1 refused (or several runs up and no --run-id), 2 usage,
 * 3 no reply within the timeout (or LCM could not be opened).
 */
#include <getopt.h>
#include <lcm/lcm.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "control_client.h" /* and control_request.h */
#include "control_resend.h"
#include "epi_control_t.h"
#include "epi_reply_t.h"
#include "instance.h"
#include "msg_decode.h"
#include "version.h"

#define MAX_RUNS 16
#define REPLY_QUEUE 1000 /* replies to other clients arrive too; they are skipped */

typedef struct {
  lcm_t *lcm;
  char chan_control[128], chan_reply[128];
  char client[96];
  int64_t want_id;     /* request id awaited */
  int have;            /* a matching reply arrived */
  epi_reply_t reply;   /* the first matching reply (decoded copy) */
  char runs[MAX_RUNS][256]; /* (run id, instance) pairs that answered want_id */
  char insts[MAX_RUNS][EPI_INSTANCE_LEN + 8];
  int nruns;
  long malformed;
  epi_control_outbox outbox; /* the request awaiting its reply, sent again until then */
} ctx;

static void on_reply(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
  ctx *c = user;
  /* checked structurally; a v1 reply (an older sim_node) reads as v2 */
  epi_reply_t r;
  if (epi_msg_decode_reply(rbuf->data, rbuf->data_size, &r, NULL, NULL, 0)) {
    c->malformed++;
    return;
  }
  if (!epi_control_reply_matches(&r, c->want_id, c->client)) {
    epi_reply_t_decode_cleanup(&r);
    return;
  }
  int known = 0;
  for (int i = 0; i < c->nruns; i++)
    known |= !strcmp(c->runs[i], r.run_id) && !strcmp(c->insts[i], r.instance);
  if (!known && c->nruns < MAX_RUNS) {
    snprintf(c->runs[c->nruns], sizeof c->runs[0], "%s", r.run_id);
    snprintf(c->insts[c->nruns++], sizeof c->insts[0], "%s", r.instance);
  }
  if (!c->have) {
    c->reply = r; /* keep it: freed at the end */
    c->have = 1;
  } else {
    epi_reply_t_decode_cleanup(&r);
  }
}

/* Distinct run ids among the answers. */
static int distinct_runs(const ctx *c)
{
  int n = 0;
  for (int i = 0; i < c->nruns; i++) {
    int seen = 0;
    for (int k = 0; k < i; k++) seen |= !strcmp(c->runs[k], c->runs[i]);
    n += !seen;
  }
  return n;
}

static void usage(FILE *f)
{
  fprintf(f,
          "usage: simctl [--lcm-url URL] [--prefix P] [--run-id ID] [--instance I] [--timeout S]\n"
          "              COMMAND\n"
          "commands:\n"
          "  set NAME VALUE    change a live parameter (params.K, run.publish_every, cells.17.K ...)\n"
          "  get [NAME]        print one value, or the whole configuration as YAML that\n"
          "                    sim_node takes (simctl get > p.yaml; sim_node p.yaml)\n"
          "  pause | resume    stop / continue stepping (the run stays up)\n"
          "  step N            run N cycles, then pause\n"
          "  checkpoint NAME   write a checkpoint as NAME (a file name, no '/') in the run's\n"
          "                    --checkpoint-dir (sim_node --resume DIR/NAME continues from it)\n"
          "  stop              end the run at the next cycle boundary\n"
          "options:\n"
          "  --lcm-url URL     LCM URL (default $LCM_DEFAULT_URL, else LCM's default)\n"
          "  --prefix P        channel prefix (default EPI_)\n"
          "  --run-id ID       address this run (default: the only run that is up)\n"
          "  --instance I      address this process of the run (default: the only one; two\n"
          "                    sim_nodes with one run id, e.g. two resumed from one\n"
          "                    checkpoint, are refused as ambiguous and listed)\n"
          "  --timeout S       seconds to wait for the reply (default 5)\n"
          "  --help, --version\n"
          "exit: 0 accepted, 1 refused, 2 usage, 3 no reply\n");
}

/* Publish one request and wait for replies to it until `deadline`; once one has arrived,
 * keep listening `linger` more seconds (to see whether several runs answer). */
static int ask(ctx *c, const epi_control_t *q, double timeout, double linger)
{
  c->want_id = q->request_id;
  c->have = 0;
  c->nruns = 0;
  /* A request or its reply can be lost (a full queue, a kernel drop under load): until a
   * reply arrives, the same bytes go out again every second (io/control_resend.h) */
  char err[200];
  double t0 = epi_control_clock_s(), deadline = t0 + timeout, got_at = 0;
  if (epi_control_outbox_send(&c->outbox, c->lcm, q, t0, timeout, err, sizeof err)) {
    fprintf(stderr, "simctl: %s\n", err);
    return -1;
  }
  for (;;) {
    double t = epi_control_clock_s();
    if (c->have && !got_at) {
      got_at = t;
      epi_control_outbox_answered(&c->outbox, q->request_id);
      double d = got_at + (linger > 0 ? linger + 2 * (got_at - t0) : 0);
      if (d < deadline) deadline = d;
    }
    if (epi_control_outbox_poll(&c->outbox, c->lcm, t) < 0) {
      fprintf(stderr, "simctl: cannot publish on %s\n", c->chan_control);
      return -1;
    }
    if (t >= deadline) break;
    int ms = (int)((deadline - t) * 1000) + 1;
    if (lcm_handle_timeout(c->lcm, ms > 100 ? 100 : ms) < 0) break;
  }
  epi_control_outbox_answered(&c->outbox, q->request_id);
  return c->have;
}

/* A whole number (int or floating point), e.g. a negative value for `set`. */
static int is_number(const char *s)
{
  char *end;
  if (!*s) return 0;
  strtod(s, &end);
  return *end == 0;
}

/* Shortest %g that reads back to the same double. */
static void fmt_double(double v, char *buf, size_t len)
{
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;
  }
}

static void print_reply(const epi_reply_t *r, int all)
{
  char num[40];
  if (all && r->ok) {
    /* a get of everything: the reason is the effective configuration as YAML; the status
     * line becomes a YAML comment so that the output is a configuration sim_node takes */
    printf("# run %s (instance %s), cycle %lld, revision %d%s: its effective configuration "
           "(%d numeric values)\n%s", r->run_id, r->instance[0] ? r->instance : "-",
           (long long)r->cycle, r->revision, r->paused ? ", paused" : "", r->n, r->reason);
    return;
  }
  printf("%s: run %s (instance %s), cycle %lld, revision %d%s: %s\n", r->ok ? "ok" : "refused",
         r->run_id, r->instance[0] ? r->instance : "-", (long long)r->cycle, r->revision,
         r->paused ? ", paused" : "", r->reason);
  for (int i = 0; i < r->n; i++) {
    fmt_double(r->value[i], num, sizeof num);
    printf("%s = %s\n", r->name[i], num);
  }
}

int main(int argc, char **argv)
{
  const char *url = NULL, *prefix = "EPI_", *run_id = "", *timeout_s = NULL, *inst_opt = "";
  char err[512];
  /* options may come before or after the command (getopt_long in order, "+": it stops at
   * each positional argument, which is taken here); an argument that is a number is
   * positional even when it starts with '-' (so that `set params.x -1` passes -1 as a
   * value), as is everything after "--" */
  static const struct option opts[] = {{"lcm-url", required_argument, NULL, 'u'},
                                       {"prefix", required_argument, NULL, 'p'},
                                       {"run-id", required_argument, NULL, 'r'},
                                       {"instance", required_argument, NULL, 'i'},
                                       {"timeout", required_argument, NULL, 't'},
                                       {"help", no_argument, NULL, 'h'},
                                       {"version", no_argument, NULL, 'V'},
                                       {NULL, 0, NULL, 0}};
  char **pos = calloc((size_t)argc + 1, sizeof *pos);
  int npos = 0;
  if (!pos) return fprintf(stderr, "simctl: out of memory\n"), 2;
  opterr = 0;
  for (;;) {
    if (optind < argc && is_number(argv[optind])) {
      pos[npos++] = argv[optind++];
      continue;
    }
    int o = getopt_long(argc, argv, "+:h", opts, NULL);
    if (o == -1) {
      if (optind >= argc) break;
      if (!strcmp(argv[optind - 1], "--")) {
        while (optind < argc) pos[npos++] = argv[optind++];
        break;
      }
      pos[npos++] = argv[optind++];
      continue;
    }
    switch (o) {
    case 'u': url = optarg; break;
    case 'p': prefix = optarg; break;
    case 'r': run_id = optarg; break;
    case 'i': inst_opt = optarg; break;
    case 't': timeout_s = optarg; break;
    case 'h': usage(stdout); free(pos); return 0;
    case 'V': epi_version_print(stdout, "simctl"); free(pos); return 0;
    default: epi_cli_getopt_error(o, opts, argv, err, sizeof err); goto bad;
    }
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
  const char *cmd = pos[0];
  if (epi_control_request_fill(&q, cmd, npos - 1, pos + 1, err, sizeof err)) goto bad;

  ctx c;
  memset(&c, 0, sizeof c);
  epi_control_client_name("simctl", c.client, sizeof c.client);
  snprintf(c.chan_control, sizeof c.chan_control, "%sCONTROL", prefix);
  snprintf(c.chan_reply, sizeof c.chan_reply, "%sREPLY", prefix);
  epi_control_outbox_init(&c.outbox, c.chan_control);
  url = epi_cli_lcm_url(url);
  c.lcm = lcm_create(url);
  if (!c.lcm) {
    fprintf(stderr, "simctl: cannot open LCM URL %s\n", url ? url : "(LCM's default)");
    return 3;
  }
  lcm_subscription_t *s = lcm_subscribe(c.lcm, c.chan_reply, on_reply, &c);
  lcm_subscription_set_queue_capacity(s, REPLY_QUEUE);
  q.client = c.client;
  q.instance = (char *)inst_opt;
  q.utime = (int64_t)time(NULL) * 1000000;

  int rc = 3;
  char target[256], target_inst[EPI_INSTANCE_LEN + 8];
  snprintf(target, sizeof target, "%s", run_id);
  snprintf(target_inst, sizeof target_inst, "%s", inst_opt);
  if (!target_inst[0]) {
    /* who is up?  A harmless `get run.id` to the run named (or to none: sim_node refuses a
     * request without a run id, but its refusal names the run and the instance); the real
     * request then goes to the one process that answered */
    epi_control_t probe = q;
    probe.command = "get";
    probe.name = "run.id";
    probe.value = probe.path = "";
    probe.request_id = epi_control_request_id();
    probe.seq = 0;
    probe.run_id = target;
    probe.instance = "";
    int got = ask(&c, &probe, timeout, 0.3);
    if (got < 0) goto done;
    if (!got) {
      fprintf(stderr, "simctl: no %s%s answered on %s within %g s (url %s)\n",
              target[0] ? "process of run " : "run", target, c.chan_control, timeout,
              url ? url : "LCM's default");
      goto done;
    }
    if (distinct_runs(&c) > 1) {
      fprintf(stderr, "simctl: %d runs are up; give --run-id, one of:", distinct_runs(&c));
      for (int k = 0; k < c.nruns; k++) fprintf(stderr, " %s", c.runs[k]);
      fprintf(stderr, "\n");
      rc = 1;
      goto done;
    }
    if (c.nruns > 1) {
      fprintf(stderr, "simctl: run %s is ambiguous: %d processes answer to it; give --instance, "
              "one of:", c.runs[0], c.nruns);
      for (int k = 0; k < c.nruns; k++) fprintf(stderr, " %s", c.insts[k]);
      fprintf(stderr, "\n");
      rc = 1;
      goto done;
    }
    snprintf(target, sizeof target, "%s", c.reply.run_id);
    snprintf(target_inst, sizeof target_inst, "%s", c.reply.instance);
    epi_reply_t_decode_cleanup(&c.reply);
    c.have = 0;
  }
  q.instance = target_inst;
  q.run_id = target;
  q.seq = 1;
  q.request_id = epi_control_request_id();
  int got = ask(&c, &q, timeout, 0);
  if (got < 0) goto done;
  if (!got) {
    fprintf(stderr, "simctl: no reply to '%s' from %s within %g s on %s (url %s)\n", cmd,
            target[0] ? target : "any run", timeout, c.chan_reply, url ? url : "LCM's default");
    goto done;
  }
  if (c.nruns > 1) /* --instance given: only an older sim_node, which ignores it, can do this */
    fprintf(stderr, "simctl: note: %d processes answered; the first was run %s instance %s\n",
            c.nruns, c.reply.run_id, c.reply.instance);
  print_reply(&c.reply, !strcmp(cmd, "get") && !q.name[0]);
  rc = c.reply.ok ? 0 : 1;
done:
  if (c.have) epi_reply_t_decode_cleanup(&c.reply);
  if (c.malformed) fprintf(stderr, "simctl: %ld malformed replies ignored\n", c.malformed);
  epi_control_outbox_clear(&c.outbox);
  lcm_destroy(c.lcm);
  free(pos);
  return rc;

bad:
  fprintf(stderr, "simctl: %s\n", err);
  usage(stderr);
  free(pos);
  return 2;
}
