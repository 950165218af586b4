/* epi_loginfo - what an LCM log of the project holds, in the manner of `ros2 bag info`.
 *
 *   epi_loginfo LOG [--run ID]          summary as YAML on stdout
 *   epi_loginfo LOG --config [--run ID] the configuration of revision 0, as YAML sim_node takes
 *
 * The summary: the channels with their message type (by fingerprint; the version when it is
 * not today's: 1 for the types of lcmtypes/legacy/X_v1_t.lcm, 2 for profile_t's), counts, rates (from the events' timestamps) and bytes; for
 * every run id, the first and last cycle of its states, the instances (the processes) that
 * published them, the gaps in their sequence numbers, and its parameter revisions with the cycle
 * each took effect and what changed from the previous one; and the configuration of
 * revision 0 (each PARAMS message carries the full effective configuration).
 *
 * A log is read with LCM's event-log reader, strictly (io/log_reader.h): bytes that are not
 * an event, or a truncated last event, end the reading with the offset on stderr and exit
 * status 1 (the summary of what came before is still printed).
 *
 * Exit status: 0, 1 damaged log (or no revision 0 for --config), 2 usage / unreadable file.
 */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "config.h"
#include "log_reader.h"
#include "instance.h"
#include "msg_decode.h"
#include "state_msg.h"
#include "version.h"

#define MAX_CHANNELS 64
#define MAX_RUNS 64
#define MAX_GAPS_SHOWN 20

typedef struct {
  char name[256];
  epi_msg_kind kind;
  int version; /* of the messages (epi_msg_kind_of's numbering), -1 mixed */
  int64_t messages, bytes, undecodable;
  int64_t first_ts, last_ts;
} channel;

typedef struct {
  int32_t revision;
  int64_t cycle;
  char *changes; /* YAML flow map of what changed, malloc'ed ("" for the first one) */
} revision;

#define MAX_INSTANCES 16

typedef struct {
  char id[EPI_INSTANCE_LEN + 8];
  int64_t states, first_cycle, last_cycle;
} instance;

typedef struct {
  char id[256];
  int64_t states, first_cycle, last_cycle;
  instance inst[MAX_INSTANCES]; /* the processes that published its states (types v2) */
  int ninst;
  int64_t state_seq;     /* last STATE seq seen, -1 before the first */
  int64_t missing;       /* states lost in gaps */
  int ngaps;
  char gaps[MAX_GAPS_SHOWN][160];
  int64_t seq_restarts;  /* a seq that went back (a resumed run, two runs with one id) */
  int nrev, caprev;
  revision *rev;
  epi_params_t last;     /* the PARAMS of the latest revision (decoded copy) */
  int have_last;
  char *config0;         /* config_yaml of revision 0 */
  /* the MC counters in the latest PARAMS that had them (-1: none), by name in its order:
   * any "mc." name, so a log of a build with more moves lists theirs too */
  int64_t counters_cycle;
  int ncounter, capcounter;
  char **counter_name;
  double *counter;
} run;

typedef struct {
  channel ch[MAX_CHANNELS];
  int nch;
  run runs[MAX_RUNS];
  int nruns;
  int64_t first_ts, last_ts, events;
  int64_t other_channels; /* events past MAX_CHANNELS */
} info;

static void usage(FILE *f)
{
  fprintf(f,
          "usage: epi_loginfo LOG [--config] [--run ID]\n"
          "  Summarise an LCM log written by sim_node (file:// URL) or lcm-logger: channels,\n"
          "  message counts and rates, run ids, first and last cycle, sequence gaps, the\n"
          "  parameter revisions with their cycles and changes, the configuration of revision 0.\n"
          "  --config     print only the configuration of revision 0, as YAML that\n"
          "               sim_node takes back (sim_node FILE reruns the run)\n"
          "  --run ID     only this run (when the log holds several)\n"
          "  --help, --version\n"
          "exit: 0 ok, 1 damaged log (offset on stderr) or no revision 0, 2 usage\n");
}

static channel *channel_get(info *in, const char *name, epi_msg_kind kind, int version)
{
  for (int i = 0; i < in->nch; i++)
    if (!strcmp(in->ch[i].name, name)) return &in->ch[i];
  if (in->nch == MAX_CHANNELS) return NULL;
  channel *c = &in->ch[in->nch++];
  memset(c, 0, sizeof *c);
  snprintf(c->name, sizeof c->name, "%s", name);
  c->kind = kind;
  c->version = version;
  return c;
}

static run *run_get(info *in, const char *id)
{
  for (int i = 0; i < in->nruns; i++)
    if (!strcmp(in->runs[i].id, id)) return &in->runs[i];
  if (in->nruns == MAX_RUNS) return NULL;
  run *r = &in->runs[in->nruns++];
  memset(r, 0, sizeof *r);
  snprintf(r->id, sizeof r->id, "%s", id);
  r->state_seq = -1;
  r->counters_cycle = -1;
  return r;
}

static void on_state(run *r, const epi_state_t *s)
{
  if (!r->states || s->cycle < r->first_cycle) r->first_cycle = s->cycle;
  if (!r->states || s->cycle > r->last_cycle) r->last_cycle = s->cycle;
  if (r->state_seq >= 0 && s->seq > r->state_seq + 1) {
    int64_t lost = s->seq - r->state_seq - 1;
    r->missing += lost;
    if (r->ngaps < MAX_GAPS_SHOWN)
      snprintf(r->gaps[r->ngaps], sizeof r->gaps[0],
               "seq %lld..%lld (%lld states) before cycle %lld", (long long)(r->state_seq + 1),
               (long long)(s->seq - 1), (long long)lost, (long long)s->cycle);
    r->ngaps++;
  } else if (r->state_seq >= 0 && s->seq <= r->state_seq) {
    r->seq_restarts++;
  }
  r->state_seq = s->seq;
  r->states++;
  if (!s->instance[0]) return; /* version-1 messages have none */
  int k = 0;
  while (k < r->ninst && strcmp(r->inst[k].id, s->instance)) k++;
  if (k == r->ninst) {
    if (k == MAX_INSTANCES) return;
    instance *n = &r->inst[r->ninst++];
    snprintf(n->id, sizeof n->id, "%s", s->instance);
    n->states = 0;
  }
  instance *n = &r->inst[k];
  if (!n->states || s->cycle < n->first_cycle) n->first_cycle = s->cycle;
  if (!n->states || s->cycle > n->last_cycle) n->last_cycle = s->cycle;
  n->states++;
}

/* Append "name: [old, new]" (or a value that appeared / went away) to a growing string. */
static int append(char **s, size_t *len, const char *text)
{
  size_t n = strlen(text);
  char *t = realloc(*s, *len + n + 1);
  if (!t) return -1;
  memcpy(t + *len, text, n + 1);
  *s = t;
  *len += n;
  return 0;
}

static int value_of(const epi_params_t *p, const char *name, double *v)
{
  for (int i = 0; i < p->n; i++)
    if (!strcmp(p->name[i], name)) return *v = p->value[i], 1;
  return 0;
}

/* What changed from a to b, as a YAML flow map {key: [old, new], ...}; a missing side
 * (a per-cell value that appeared or went back to the default) is written as ~. */
static char *diff_params(const epi_params_t *a, const epi_params_t *b)
{
  char *s = NULL, item[600], x[40], y[40];
  size_t len = 0;
  int n = 0;
  if (append(&s, &len, "{")) return NULL;
  for (int i = 0; i < b->n; i++) {
    double old;
    if (epi_mc_counter_name(b->name[i])) continue; /* counters, not parameters */
    int had = value_of(a, b->name[i], &old);
    if (had && old == b->value[i]) continue;
    epi_config_format_double(b->value[i], y, sizeof y);
    if (had) epi_config_format_double(old, x, sizeof x);
    snprintf(item, sizeof item, "%s%s: [%s, %s]", n++ ? ", " : "", b->name[i], had ? x : "~", y);
    if (append(&s, &len, item)) return free(s), NULL;
  }
  for (int i = 0; i < a->n; i++) {
    double v;
    if (epi_mc_counter_name(a->name[i]) || value_of(b, a->name[i], &v)) continue;
    epi_config_format_double(a->value[i], x, sizeof x);
    snprintf(item, sizeof item, "%s%s: [%s, ~]", n++ ? ", " : "", a->name[i], x);
    if (append(&s, &len, item)) return free(s), NULL;
  }
  if (append(&s, &len, "}")) return free(s), NULL;
  return s;
}

/* A PARAMS message: a new revision (or the first one the log has) is recorded with what
 * changed; a republished one only refreshes nothing. */
static int on_params(run *r, epi_params_t *p)
{
  /* the MC counters by name, from every PARAMS (they grow between revisions) */
  for (int i = 0; i < p->n; i++) {
    if (!epi_mc_counter_name(p->name[i])) continue;
    if (r->counters_cycle != p->cycle) {
      for (int c = 0; c < r->ncounter; c++) free(r->counter_name[c]);
      r->ncounter = 0;
      r->counters_cycle = p->cycle;
    }
    int have = -1; /* the same cycle's PARAMS again (a resumed run announces it): its value */
    for (int c = 0; c < r->ncounter && have < 0; c++)
      if (!strcmp(r->counter_name[c], p->name[i])) have = c;
    if (have >= 0) {
      r->counter[have] = p->value[i];
      continue;
    }
    if (r->ncounter == r->capcounter) {
      const int cap = r->capcounter ? 2 * r->capcounter : 32;
      char **nn = realloc(r->counter_name, (size_t)cap * sizeof *nn);
      if (nn) r->counter_name = nn;
      double *nv = nn ? realloc(r->counter, (size_t)cap * sizeof *nv) : NULL;
      if (!nv) return -1;
      r->counter = nv;
      r->capcounter = cap;
    }
    if (!(r->counter_name[r->ncounter] = strdup(p->name[i]))) return -1;
    r->counter[r->ncounter++] = p->value[i];
  }
  if (r->have_last && r->last.revision == p->revision) return 0;
  if (r->nrev == r->caprev) {
    int cap = r->caprev ? 2 * r->caprev : 8;
    revision *nr = realloc(r->rev, (size_t)cap * sizeof *nr);
    if (!nr) return -1;
    r->rev = nr;
    r->caprev = cap;
  }
  revision *v = &r->rev[r->nrev++];
  v->revision = p->revision;
  v->cycle = p->cycle;
  v->changes = r->have_last ? diff_params(&r->last, p) : strdup("");
  if (!v->changes) return -1;
  if (p->revision == 0 && !r->config0 && !(r->config0 = strdup(p->config_yaml))) return -1;
  if (r->have_last) epi_params_t_decode_cleanup(&r->last);
  r->last = *p; /* keep it: the next revision is compared with it */
  r->have_last = 1;
  return 1;
}

static void iso_time(int64_t utime, char *buf, size_t len)
{
  time_t t = (time_t)(utime / 1000000);
  struct tm tm;
  gmtime_r(&t, &tm);
  size_t n = strftime(buf, len, "%Y-%m-%dT%H:%M:%S", &tm);
  snprintf(buf + n, len - n, ".%06lldZ", (long long)(utime % 1000000));
}

/* YAML-quoted: the run ids and channel names are printable ASCII (the log reader and the
 * configuration check that), so only quotes and backslashes need escaping. */
static void quoted(FILE *f, const char *s)
{
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') fputc('\\', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

static void print_summary(FILE *f, const char *path, const info *in, int64_t bytes,
                          const char *only_run, const char *damage)
{
  char t0[40], t1[40];
  fprintf(f, "log: ");
  quoted(f, path);
  fprintf(f, "\nbytes: %lld\nevents: %lld\n", (long long)bytes, (long long)in->events);
  if (damage) {
    fprintf(f, "damaged: ");
    quoted(f, damage);
    fputc('\n', f);
  }
  if (in->events) {
    iso_time(in->first_ts, t0, sizeof t0);
    iso_time(in->last_ts, t1, sizeof t1);
    fprintf(f, "start: %s\nend: %s\nduration_s: %.6f\n", t0, t1,
            1e-6 * (double)(in->last_ts - in->first_ts));
  }
  fprintf(f, "channels:%s\n", in->nch ? "" : " {}");
  for (int i = 0; i < in->nch; i++) {
    const channel *c = &in->ch[i];
    double span = 1e-6 * (double)(c->last_ts - c->first_ts);
    fprintf(f, "  ");
    quoted(f, c->name);
    fprintf(f, ": {type: %s, messages: %lld, bytes: %lld", epi_msg_kind_name(c->kind),
            (long long)c->messages, (long long)c->bytes);
    if (c->messages > 1 && span > 0) fprintf(f, ", rate_hz: %.4g", (double)(c->messages - 1) / span);
    if (c->kind != EPI_MSG_UNKNOWN && c->version != epi_msg_kind_version(c->kind)) {
      if (c->version > 0) fprintf(f, ", version: %d", c->version);
      else fprintf(f, ", version: mixed");
    }
    if (c->undecodable) fprintf(f, ", undecodable: %lld", (long long)c->undecodable);
    fprintf(f, "}\n");
  }
  if (in->other_channels)
    fprintf(f, "other_channel_events: %lld  # more than %d channels\n",
            (long long)in->other_channels, MAX_CHANNELS);
  fprintf(f, "runs:%s\n", in->nruns ? "" : " {}");
  const run *first_config = NULL;
  for (int i = 0; i < in->nruns; i++) {
    const run *r = &in->runs[i];
    if (only_run && strcmp(only_run, r->id)) continue;
    fprintf(f, "  ");
    quoted(f, r->id);
    fprintf(f, ":\n    states: %lld\n", (long long)r->states);
    if (r->states)
      fprintf(f, "    first_cycle: %lld\n    last_cycle: %lld\n", (long long)r->first_cycle,
              (long long)r->last_cycle);
    fprintf(f, "    instances:%s\n", r->ninst ? "" : " []");
    for (int k = 0; k < r->ninst; k++)
      fprintf(f, "      - {instance: \"%s\", states: %lld, first_cycle: %lld, last_cycle: %lld}\n",
              r->inst[k].id, (long long)r->inst[k].states, (long long)r->inst[k].first_cycle,
              (long long)r->inst[k].last_cycle);
    fprintf(f, "    missing_states: %lld\n    gaps:%s\n", (long long)r->missing,
            r->ngaps ? "" : " []");
    for (int g = 0; g < r->ngaps && g < MAX_GAPS_SHOWN; g++) fprintf(f, "      - %s\n", r->gaps[g]);
    if (r->ngaps > MAX_GAPS_SHOWN)
      fprintf(f, "      - and %d more gaps\n", r->ngaps - MAX_GAPS_SHOWN);
    if (r->seq_restarts)
      fprintf(f, "    seq_restarts: %lld  # the state sequence went back (a resumed run?)\n",
              (long long)r->seq_restarts);
    fprintf(f, "    revisions:%s\n", r->nrev ? "" : " []");
    for (int k = 0; k < r->nrev; k++) {
      const revision *v = &r->rev[k];
      fprintf(f, "      - {revision: %d, cycle: %lld", v->revision, (long long)v->cycle);
      if (k > 0) fprintf(f, ", changed: %s", v->changes);
      fprintf(f, "}\n");
    }
    if (r->counters_cycle >= 0) {
      fprintf(f, "    mc_counters:  # cumulative, in the last PARAMS (cycle %lld)\n",
              (long long)r->counters_cycle);
      /* this program's counters in the registry's order, then any others (a build with
       * more moves) in the message's */
      for (int q = 0; q < EPI_MC_NCOUNTERS; q++)
        for (int c = 0; c < r->ncounter; c++)
          if (!strcmp(r->counter_name[c], epi_mc_stats_counter_name(q)))
            fprintf(f, "      %s: %.17g\n", r->counter_name[c], r->counter[c]);
      for (int c = 0; c < r->ncounter; c++)
        if (epi_mc_counter_index(r->counter_name[c]) < 0)
          fprintf(f, "      %s: %.17g\n", r->counter_name[c], r->counter[c]);
    }
    if (r->config0 && !first_config) first_config = r;
  }
  if (first_config) {
    fprintf(f, "config_run: ");
    quoted(f, first_config->id);
    fprintf(f, "\nconfig: |  # revision 0; epi_loginfo --config writes it as a file\n");
    const char *p = first_config->config0;
    while (*p) {
      const char *nl = strchr(p, '\n');
      size_t n = nl ? (size_t)(nl - p) : strlen(p);
      if (n && !(n == 3 && !strncmp(p, "---", 3))) fprintf(f, "  %.*s\n", (int)n, p);
      p += n + (nl != NULL);
    }
  }
}

static void info_free(info *in)
{
  for (int i = 0; i < in->nruns; i++) {
    run *r = &in->runs[i];
    for (int k = 0; k < r->nrev; k++) free(r->rev[k].changes);
    free(r->rev);
    free(r->config0);
    for (int c = 0; c < r->ncounter; c++) free(r->counter_name[c]);
    free(r->counter_name);
    free(r->counter);
    if (r->have_last) epi_params_t_decode_cleanup(&r->last);
  }
}

/* Read the whole log into `in`.  0 clean, 1 damaged (message in damage), -1 out of memory. */
static int scan(epi_log_reader *lr, info *in, char *damage, size_t dlen)
{
  const lcm_eventlog_event_t *ev;
  int rc;
  char why[512];
  while ((rc = epi_log_reader_next(lr, &ev, damage, dlen)) == 1) {
    if (!in->events || ev->timestamp < in->first_ts) in->first_ts = ev->timestamp;
    if (!in->events || ev->timestamp > in->last_ts) in->last_ts = ev->timestamp;
    in->events++;
    int version;
    epi_msg_kind kind = epi_msg_kind_of(ev->data, (size_t)ev->datalen, &version);
    channel *c = channel_get(in, ev->channel, kind, version);
    if (!c) {
      in->other_channels++;
      continue;
    }
    if (!c->messages) c->first_ts = ev->timestamp;
    c->last_ts = ev->timestamp;
    c->messages++;
    c->bytes += ev->datalen;
    if (kind != c->kind) c->kind = EPI_MSG_UNKNOWN; /* mixed types on one channel */
    if (version != c->version) c->version = -1;
    if (kind == EPI_MSG_STATE) {
      epi_state_t s;
      if (epi_msg_decode_state(ev->data, (size_t)ev->datalen, &s, NULL, why, sizeof why)) {
        c->undecodable++;
        continue;
      }
      run *r = run_get(in, s.run_id);
      if (r) on_state(r, &s);
      epi_state_t_decode_cleanup(&s);
    } else if (kind == EPI_MSG_PARAMS) {
      epi_params_t p;
      if (epi_msg_decode_params(ev->data, (size_t)ev->datalen, &p, NULL, why, sizeof why)) {
        c->undecodable++;
        continue;
      }
      run *r = run_get(in, p.run_id);
      int kept = r ? on_params(r, &p) : 0;
      if (kept < 0) return epi_params_t_decode_cleanup(&p), -1;
      if (!kept) epi_params_t_decode_cleanup(&p);
    }
  }
  return rc < 0 ? 1 : 0;
}

int main(int argc, char **argv)
{
  static const struct option opts[] = {{"config", no_argument, NULL, 'c'},
                                       {"run", required_argument, NULL, 'r'},
                                       {"help", no_argument, NULL, 'h'},
                                       {"version", no_argument, NULL, 'V'},
                                       {NULL, 0, NULL, 0}};
  int want_config = 0, o;
  const char *only_run = NULL;
  opterr = 0;
  while ((o = getopt_long(argc, argv, ":hr:", opts, NULL)) != -1) {
    switch (o) {
    case 'c': want_config = 1; break;
    case 'r': only_run = optarg; break;
    case 'h': usage(stdout); return 0;
    case 'V': epi_version_print(stdout, "epi_loginfo"); return 0;
    default: epi_cli_getopt_report("epi_loginfo", o, opts, argv); usage(stderr); return 2;
    }
  }
  if (optind != argc - 1) {
    fprintf(stderr, "epi_loginfo: %s\n", optind == argc ? "missing LOG" : "more than one LOG");
    usage(stderr);
    return 2;
  }
  const char *path = argv[optind];
  char err[1024], damage[1024] = "";
  epi_log_reader *lr = epi_log_reader_open(path, err, sizeof err);
  if (!lr) {
    fprintf(stderr, "epi_loginfo: %s\n", err);
    return 2;
  }
  info *in = calloc(1, sizeof *in);
  if (!in) return fprintf(stderr, "epi_loginfo: out of memory\n"), 1;
  int rc = scan(lr, in, damage, sizeof damage);
  int64_t bytes = epi_log_reader_size(lr);
  epi_log_reader_close(lr);
  if (rc < 0) {
    fprintf(stderr, "epi_loginfo: out of memory\n");
    info_free(in);
    free(in);
    return 1;
  }
  if (rc) fprintf(stderr, "epi_loginfo: %s: damaged log at %s\n", path, damage);
  int status = rc ? 1 : 0;
  if (only_run) {
    int found = 0;
    for (int i = 0; i < in->nruns; i++) found |= !strcmp(in->runs[i].id, only_run);
    if (!found) {
      fprintf(stderr, "epi_loginfo: %s: no run '%s' in the log (it has %d run%s)\n", path,
              only_run, in->nruns, in->nruns == 1 ? "" : "s");
      status = 1;
      want_config = 0;
      only_run = NULL;
    }
  }
  if (want_config) {
    const run *r = NULL;
    for (int i = 0; i < in->nruns && !r; i++)
      if (in->runs[i].config0 && (!only_run || !strcmp(only_run, in->runs[i].id)))
        r = &in->runs[i];
    if (!r) {
      fprintf(stderr, "epi_loginfo: %s: no PARAMS message of revision 0%s%s\n", path,
              only_run ? " for run " : "", only_run ? only_run : "");
      status = 1;
    } else if (!rc) {
      fputs(r->config0, stdout);
    }
  } else if (status == 0 || rc) {
    print_summary(stdout, path, in, bytes, only_run, rc ? damage : NULL);
  }
  info_free(in);
  free(in);
  return status;
}
