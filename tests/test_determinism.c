/* test_determinism.c - same seed and configuration: the same log, bit for bit, apart from
 * the wall-clock fields (utime) and the run id; another seed: another trajectory.
 *
 * Runs $EPI_BUILD_DIR/sim_node twice per scene into file:// logs (no network), reads both
 * with lcm_eventlog_*, decodes every STATE and PARAMS message, zeroes utime and clears
 * run_id, re-encodes and compares the bytes.  Also checks what a log must hold: sequence
 * numbers 0, 1, 2, ... per channel, one non-empty run id throughout, STATE at cycle 0, every
 * publish_every cycles and at the last cycle, PARAMS with the effective configuration
 * (which loads back) and the per-cell overrides.
 *
 * Usage as a tool: test_determinism A.lcmlog B.lcmlog compares two logs that way (exit 0 if
 * they match).
 */
#include <lcm/eventlog.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "config.h"
#include "end_of_run.h"
#include "epi_params_t.h"
#include "epi_state_t.h"
#include "testlib.h"

/* One normalized message of a log. */
typedef struct {
  char channel[64];
  int is_state;
  int64_t seq, cycle;
  char run_id[128];
  char instance[64];
  size_t len;
  unsigned char *bytes; /* re-encoded with utime = 0, run_id = "" and instance = "" */
  /* PARAMS only */
  char *config_yaml;
  int n_cells_K;    /* "cells.<id>.K" entries */
  double cell_K;    /* the value of the last one */
  double params_K;  /* "params.K" */
  int end;          /* the end-of-run PARAMS (io/end_of_run.h) */
  double end_published;
} logmsg;

typedef struct {
  logmsg *m;
  size_t n;
  int undecodable;
} logfile;

static void log_free(logfile *l)
{
  for (size_t i = 0; i < l->n; i++) {
    free(l->m[i].bytes);
    free(l->m[i].config_yaml);
  }
  free(l->m);
  memset(l, 0, sizeof *l);
}

static int ends_with(const char *s, const char *suffix)
{
  size_t a = strlen(s), b = strlen(suffix);
  return a >= b && !strcmp(s + a - b, suffix);
}

static int read_log(const char *path, logfile *out)
{
  memset(out, 0, sizeof *out);
  lcm_eventlog_t *log = lcm_eventlog_create(path, "r");
  if (!log) return -1;
  size_t cap = 0;
  lcm_eventlog_event_t *ev;
  while ((ev = lcm_eventlog_read_next_event(log))) {
    if (out->n == cap) {
      cap = cap ? 2 * cap : 64;
      out->m = realloc(out->m, cap * sizeof *out->m);
    }
    logmsg *m = &out->m[out->n];
    memset(m, 0, sizeof *m);
    snprintf(m->channel, sizeof m->channel, "%s", ev->channel);
    if (ends_with(ev->channel, "STATE")) {
      epi_state_t s;
      if (epi_state_t_decode(ev->data, 0, ev->datalen, &s) < 0) {
        out->undecodable++;
      } else {
        m->is_state = 1;
        m->seq = s.seq;
        m->cycle = s.cycle;
        snprintf(m->run_id, sizeof m->run_id, "%s", s.run_id);
        snprintf(m->instance, sizeof m->instance, "%s", s.instance);
        s.utime = 0;
        s.run_id[0] = 0; /* in place: decode_cleanup frees the buffer */
        s.instance[0] = 0;
        m->len = (size_t)epi_state_t_encoded_size(&s);
        m->bytes = malloc(m->len);
        epi_state_t_encode(m->bytes, 0, (int)m->len, &s);
        epi_state_t_decode_cleanup(&s);
        out->n++;
      }
    } else if (ends_with(ev->channel, "PARAMS")) {
      epi_params_t p;
      if (epi_params_t_decode(ev->data, 0, ev->datalen, &p) < 0) {
        out->undecodable++;
      } else {
        m->seq = p.seq;
        m->cycle = p.cycle;
        snprintf(m->run_id, sizeof m->run_id, "%s", p.run_id);
        snprintf(m->instance, sizeof m->instance, "%s", p.instance);
        m->config_yaml = strdup(p.config_yaml);
        for (int i = 0; i < p.n; i++) {
          if (!strncmp(p.name[i], "cells.", 6) && ends_with(p.name[i], ".K"))
            m->n_cells_K++, m->cell_K = p.value[i];
          if (!strcmp(p.name[i], "params.K")) m->params_K = p.value[i];
          if (!strcmp(p.name[i], EPI_END_STATES_PUBLISHED)) m->end = 1, m->end_published = p.value[i];
        }
        p.utime = 0;
        p.run_id[0] = 0;
        p.instance[0] = 0;
        m->len = (size_t)epi_params_t_encoded_size(&p);
        m->bytes = malloc(m->len);
        epi_params_t_encode(m->bytes, 0, (int)m->len, &p);
        epi_params_t_decode_cleanup(&p);
        out->n++;
      }
    } else {
      out->undecodable++;
    }
    lcm_eventlog_free_event(ev);
  }
  lcm_eventlog_destroy(log);
  return 0;
}

/* Number of messages that differ (after normalization); -1 if the sequences of channels
 * differ in length or order. */
static long compare_logs(const logfile *a, const logfile *b, int states_only, int verbose)
{
  if (a->n != b->n) {
    if (verbose) fprintf(stderr, "logs hold %zu and %zu messages\n", a->n, b->n);
    return -1;
  }
  long diff = 0;
  for (size_t i = 0; i < a->n; i++) {
    const logmsg *x = &a->m[i], *y = &b->m[i];
    if (strcmp(x->channel, y->channel)) {
      if (verbose) fprintf(stderr, "message %zu: channel %s vs %s\n", i, x->channel, y->channel);
      return -1;
    }
    if (states_only && !x->is_state) continue;
    if (x->len != y->len || memcmp(x->bytes, y->bytes, x->len)) {
      if (verbose && diff < 5)
        fprintf(stderr, "message %zu (%s seq %lld cycle %lld) differs\n", i, x->channel,
                (long long)x->seq, (long long)x->cycle);
      diff++;
    }
  }
  return diff;
}

/* Run sim_node with args (NULL-terminated, without argv[0]); returns its exit status. */
static int run_sim(const char *sim, const char *const *args)
{
  const char *argv[32];
  int n = 0;
  argv[n++] = sim;
  for (int i = 0; args[i] && n < 31; i++) argv[n++] = args[i];
  argv[n] = NULL;
  pid_t pid = fork();
  if (pid == 0) {
    execv(sim, (char *const *)argv);
    perror(sim);
    _exit(127);
  }
  int st;
  if (pid < 0 || waitpid(pid, &st, 0) < 0) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

typedef struct {
  const char *name;     /* config/<name>.yaml */
  const char *sets[6];  /* extra --set arguments */
  int cycles, publish_every, params_every;
  int cells_K;          /* expected cells.<id>.K entries in PARAMS */
} scenario;

static void check_one_log(const scenario *s, const logfile *l, const char *what)
{
  int64_t seq_state = 0, seq_params = 0;
  int states = 0, params = 0, ends = 0;
  const char *id = l->n ? l->m[0].run_id : "";
  CHECK(l->undecodable == 0, "%s: %d undecodable events", what, l->undecodable);
  CHECK(id[0] != 0, "%s: run id is set", what);
  for (size_t i = 0; i < l->n; i++) {
    const logmsg *m = &l->m[i];
    CHECK(!strcmp(m->run_id, id), "%s: message %zu run id '%s' vs '%s'", what, i, m->run_id, id);
    if (m->is_state) {
      CHECK_EQ_INT(m->seq, seq_state, "%s: STATE seq", what);
      seq_state++;
      /* cycle 0, every publish_every, and the last */
      int64_t want = (int64_t)states * s->publish_every;
      if (want > s->cycles) want = s->cycles;
      CHECK_EQ_INT(m->cycle, want, "%s: STATE %d at cycle", what, states);
      states++;
    } else {
      CHECK_EQ_INT(m->seq, seq_params, "%s: PARAMS seq", what);
      seq_params++;
      if (m->end) { /* the end-of-run count: last, at the last cycle, every STATE */
        CHECK(i + 1 == l->n, "%s: the end-of-run PARAMS is the last message", what);
        CHECK_EQ_INT(m->cycle, s->cycles, "%s: end-of-run PARAMS cycle", what);
        CHECK_EQ_INT((long)m->end_published, states, "%s: end.states_published", what);
        ends++;
      } else {
        CHECK_EQ_INT(m->cycle, (int64_t)params * s->params_every, "%s: PARAMS %d cycle", what,
                     params);
        params++;
      }
      CHECK_EQ_INT(m->n_cells_K, s->cells_K, "%s: cells.<id>.K entries", what);
      if (s->cells_K) CHECK_REL(m->cell_K, 1.2 * m->params_K, 1e-15, "%s: cell K = 1.2 K", what);
      /* the effective configuration loads back */
      epi_config c;
      char err[1024];
      epi_config_init(&c);
      int ok = CHECK(m->config_yaml && epi_config_load_string(&c, m->config_yaml, "config_yaml",
                                                              err, sizeof err) == 0,
                     "%s: config_yaml loads: %s", what, err);
      if (ok) CHECK_EQ_INT(c.run.cycles, s->cycles, "%s: config_yaml run.cycles", what);
    }
  }
  int want_states = (s->cycles + s->publish_every - 1) / s->publish_every + 1;
  int want_params = (s->cycles - 1) / s->params_every + 1;
  CHECK_EQ_INT(states, want_states, "%s: number of STATE messages", what);
  CHECK_EQ_INT(params, want_params, "%s: number of PARAMS messages (but the end's)", what);
  CHECK_EQ_INT(ends, 1, "%s: one end-of-run PARAMS", what);
  CHECK(l->n > 0 && !l->m[0].is_state, "%s: PARAMS comes first", what);
}

static void run_scenario(const char *sim, const char *src, const char *dir, const scenario *s)
{
  char cfg[1024], logs[3][512], url[600], cyc[32], pe[64], qe[64], seed2[32];
  snprintf(cfg, sizeof cfg, "%s/config/%s.yaml", src, s->name);
  snprintf(cyc, sizeof cyc, "%d", s->cycles);
  snprintf(pe, sizeof pe, "run.publish_every=%d", s->publish_every);
  snprintf(qe, sizeof qe, "run.params_every=%d", s->params_every);
  snprintf(seed2, sizeof seed2, "%d", 12345);
  logfile l[3];
  for (int k = 0; k < 3; k++) {
    snprintf(logs[k], sizeof logs[k], "%s/%s-%d.lcmlog", dir, s->name, k);
    int w = snprintf(url, sizeof url, "file://%s?mode=w", logs[k]);
    if (!CHECK(w > 0 && (size_t)w < sizeof url, "url fits")) return;
    const char *args[24];
    int n = 0;
    args[n++] = cfg;
    args[n++] = "--quiet";
    args[n++] = "--cycles";
    args[n++] = cyc;
    args[n++] = "--seed";
    args[n++] = k < 2 ? "7" : seed2;
    args[n++] = "--set";
    args[n++] = pe;
    args[n++] = "--set";
    args[n++] = qe;
    for (int i = 0; s->sets[i]; i++) args[n++] = "--set", args[n++] = s->sets[i];
    args[n++] = "--lcm-url";
    args[n++] = url;
    args[n] = NULL;
    int rc = run_sim(sim, args);
    CHECK_EQ_INT(rc, 0, "%s run %d: sim_node exit status", s->name, k);
    CHECK(read_log(logs[k], &l[k]) == 0, "%s run %d: log %s readable", s->name, k, logs[k]);
  }
  char what[96];
  for (int k = 0; k < 3; k++) {
    snprintf(what, sizeof what, "%s run %d", s->name, k);
    check_one_log(s, &l[k], what);
  }
  /* different processes: different derived run ids, yet identical normalized logs */
  CHECK(l[0].n && l[1].n && strcmp(l[0].m[0].run_id, l[1].m[0].run_id) != 0,
        "%s: the two runs have their own run ids", s->name);
  /* types v2: every message of a process carries its instance, 16 hex digits of its own */
  int inst_ok = l[0].n && l[1].n && strlen(l[0].m[0].instance) == 16 &&
                strspn(l[0].m[0].instance, "0123456789abcdef") == 16 &&
                strcmp(l[0].m[0].instance, l[1].m[0].instance) != 0;
  for (int k = 0; k < 2; k++)
    for (size_t i = 0; i < l[k].n; i++) inst_ok &= !strcmp(l[k].m[i].instance, l[k].m[0].instance);
  CHECK(inst_ok, "%s: each process has its own instance id (%s, %s), in all its messages",
        s->name, l[0].n ? l[0].m[0].instance : "-", l[1].n ? l[1].m[0].instance : "-");
  CHECK_EQ_INT(compare_logs(&l[0], &l[1], 0, 1), 0, "%s: same seed, same log", s->name);
  /* another seed: the same cycle-0 state (the lattice), different states afterwards */
  long d = compare_logs(&l[0], &l[2], 1, 0);
  int states = 0;
  for (size_t i = 0; i < l[0].n; i++) states += l[0].m[i].is_state;
  CHECK_EQ_INT(d, states - 1, "%s: another seed changes every state after cycle 0", s->name);
  for (int k = 0; k < 3; k++) {
    log_free(&l[k]);
    unlink(logs[k]);
  }
}

static int compare_mode(const char *a, const char *b)
{
  logfile la, lb;
  if (read_log(a, &la) || read_log(b, &lb)) {
    fprintf(stderr, "cannot read %s or %s\n", a, b);
    return 2;
  }
  long d = compare_logs(&la, &lb, 0, 1);
  printf("%s: %zu messages, %s: %zu messages: %s\n", a, la.n, b, lb.n,
         d == 0 ? "identical apart from utime, run_id and instance" : "DIFFERENT");
  log_free(&la);
  log_free(&lb);
  return d == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
  if (argc == 3) return compare_mode(argv[1], argv[2]);
  const char *src = getenv("EPI_SOURCE_DIR"), *build = getenv("EPI_BUILD_DIR");
  if (!CHECK(src && build, "EPI_SOURCE_DIR and EPI_BUILD_DIR set (ctest sets them)"))
    return testlib_summary();
  char sim[1024], dir[] = "/tmp/epi_determinism_XXXXXX";
  snprintf(sim, sizeof sim, "%s/sim_node", build);
  if (!CHECK(access(sim, X_OK) == 0, "sim_node built at %s", sim)) return testlib_summary();
  if (!CHECK(mkdtemp(dir) != NULL, "mkdtemp")) return testlib_summary();

  /* small and short: substrate on and off, open and periodic boxes, overrides */
  const scenario sc[] = {
      {"island", {"scene.radius=4", NULL}, 30, 7, 10, 0},
      {"island_hypercontractile", {"scene.radius=4", "substrate.contours=true", NULL}, 12, 5, 4,
       4},
      {"confluent", {"scene.nx=6", "scene.ny=6", NULL}, 25, 10, 25, 0},
      /* the other generator (run.rng) is as reproducible */
      {"confluent", {"scene.nx=6", "scene.ny=6", "run.rng=mt19937", NULL}, 25, 10, 25, 0},
      {"stripe", {"scene.nx=8", "scene.width=4", "substrate.integrator=euler", NULL}, 20, 4, 100,
       0},
      {"expanding_island", {"scene.nx=5", "scene.release_cycle=10", NULL}, 20, 5, 100, 0},
      /* the blocked order of attempts (run.mc_order) is as reproducible */
      {"confluent", {"scene.nx=8", "scene.ny=8", "run.mc_order=blocked", "run.mc_block=32", NULL},
       25, 10, 25, 0},
  };
  for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++) run_scenario(sim, src, dir, &sc[i]);
  rmdir(dir);
  return testlib_summary();
}
