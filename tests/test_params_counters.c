/* test_params_counters.c - issue 14, item 2: the Monte Carlo counters are published by name
 * in PARAMS, as STATE has them and checkpoints save them, so that adding a move is not a
 * format break.
 *
 * A run to a file:// log (no network), PARAMS at cycles 0 and 100, STATE every 50 cycles:
 *   - every PARAMS has mc.attempted / mc.invalid / mc.accepted.<move> for every registered
 *     move (the default table, epi_mc_opts_set_defaults) and mc.t1, mc.restored, none of
 *     them a configuration key;
 *   - each equals the STATE of the same cycle's counter of that name (0 at cycle 0; at
 *     cycle 100 displacements were attempted);
 *   - epi_loginfo LOG lists them under the run's mc_counters, with the last PARAMS's values;
 *     on a log of two revisions whose counters differ too, only the parameter is a change,
 *     and counters announced again at one cycle, one of a move this build lacks, are listed
 *     once each with their last values.
 * CI runs it also on the build with the example move of docs/contributing.md registered
 * (test_params_counters_rest: sim_node_rest, and "rest" among the moves; the shipped
 * epi_loginfo lists its counters).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "epi_params_t.h"
#include "epi_state_t.h"
#include "log_writer.h"
#include "mc.h"
#include "netns_util.h"
#include "state_msg.h"
#include "testlib.h"

#define MAXMSG 16

typedef struct {
  int n;
  int64_t cycle[MAXMSG];
  char *name[MAXMSG][256];
  double value[MAXMSG][256];
  int nnames[MAXMSG];
} params_seen;

typedef struct {
  int n;
  int64_t cycle[MAXMSG];
  int64_t counter[MAXMSG][EPI_MC_NCOUNTERS];
  int have[MAXMSG][EPI_MC_NCOUNTERS];
} states_seen;

static void on_params(const lcm_eventlog_event_t *ev, void *user)
{
  params_seen *s = user;
  epi_params_t m;
  if (s->n >= MAXMSG || epi_params_t_decode(ev->data, 0, ev->datalen, &m) < 0) return;
  const int i = s->n++;
  s->cycle[i] = m.cycle;
  for (int k = 0; k < m.n && s->nnames[i] < 256; k++) {
    s->name[i][s->nnames[i]] = strdup(m.name[k]);
    s->value[i][s->nnames[i]++] = m.value[k];
  }
  epi_params_t_decode_cleanup(&m);
}

static void on_state(const lcm_eventlog_event_t *ev, void *user)
{
  states_seen *s = user;
  epi_state_t m;
  if (s->n >= MAXMSG || epi_state_t_decode(ev->data, 0, ev->datalen, &m) < 0) return;
  const int i = s->n++;
  s->cycle[i] = m.cycle;
  for (int c = 0; c < EPI_MC_NCOUNTERS; c++)
    s->have[i][c] = epi_state_msg_counter(&m, epi_mc_stats_counter_name(c), &s->counter[i][c]) == 0;
  epi_state_t_decode_cleanup(&m);
}

static int find(const params_seen *p, int i, const char *name, double *v)
{
  for (int k = 0; k < p->nnames[i]; k++)
    if (!strcmp(p->name[i][k], name)) return *v = p->value[i][k], 1;
  return 0;
}

int main(void)
{
  const char *B = getenv("EPI_BUILD_DIR"), *S = getenv("EPI_SOURCE_DIR");
  if (!B || !S) return fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n"), 1;
  char T[] = "/tmp/test_params_counters.XXXXXX";
  if (!mkdtemp(T)) return 1;
  char cmd[2400], log[300], out[300];
  snprintf(log, sizeof log, "%s/run.lcmlog", T);
  snprintf(out, sizeof out, "%s/info.yaml", T);
  snprintf(cmd, sizeof cmd,
           "'%s/" TESTLIB_SIM_NODE "' '%s/config/island.yaml' --set scene.radius=3 "
           "--set run.anneal_cycles=0 --set run.sample_from=0 --set run.publish_every=50 "
           "--set run.params_every=100 --cycles 200 --seed 3 --quiet "
           "--lcm-url 'file://%s?mode=w' 2>&1",
           B, S, log);
  int rc = system(cmd);
  if (!CHECK(rc == 0, "sim_node ran (%d): %s", rc, cmd)) return testlib_summary();

  static params_seen P;
  static states_seen St;
  netns_log_each(log, "EPI_PARAMS", on_params, &P);
  netns_log_each(log, "EPI_STATE", on_state, &St);
  /* and the end-of-run PARAMS at the last cycle (io/end_of_run.h), with the final counters */
  CHECK(P.n == 3 && P.cycle[0] == 0 && P.cycle[1] == 100 && P.cycle[2] == 200,
        "PARAMS at cycles 0, 100 and 200 (%d)", P.n);

  epi_mc_opts reg;
  epi_mc_opts_set_defaults(&reg);
  CHECK(reg.nmoves >= 3, "%d registered moves", reg.nmoves);
  for (int i = 0; i < P.n; i++) {
    int s = -1;
    for (int k = 0; k < St.n; k++)
      if (St.cycle[k] == P.cycle[i]) s = k;
    if (!CHECK(s >= 0, "a STATE at cycle %lld", (long long)P.cycle[i])) continue;
    for (int k = 0; k < reg.nmoves; k++) {
      static const char *const what[3] = {"attempted", "invalid", "accepted"};
      for (int w = 0; w < 3; w++) {
        char name[128];
        snprintf(name, sizeof name, "mc.%s.%s", what[w], reg.move[k]->name);
        double v = -1;
        CHECK(find(&P, i, name, &v), "PARAMS at cycle %lld has %s", (long long)P.cycle[i], name);
        const int c = epi_mc_counter_index(name);
        CHECK(c >= 0 && St.have[s][c] && (double)St.counter[s][c] == v,
              "%s at cycle %lld: PARAMS %.17g, STATE %lld", name, (long long)P.cycle[i], v,
              c >= 0 ? (long long)St.counter[s][c] : -1LL);
        CHECK(epi_config_key_find(name) == NULL, "%s is not a configuration key", name);
      }
    }
    for (int c = 3 * EPI_NMOVES; c < EPI_MC_NCOUNTERS; c++) {
      double v = -1;
      CHECK(find(&P, i, epi_mc_stats_counter_name(c), &v) && (double)St.counter[s][c] == v,
            "PARAMS at cycle %lld: %s %.17g", (long long)P.cycle[i], epi_mc_stats_counter_name(c), v);
    }
  }
  double v0 = -1, v1 = -1;
  CHECK(find(&P, 0, "mc.attempted.displace", &v0) && v0 == 0, "nothing attempted at cycle 0");
  CHECK(P.n == 3 && find(&P, 1, "mc.attempted.displace", &v1) && v1 > 1000,
        "displacements attempted by cycle 100 (%.0f)", v1);

  snprintf(cmd, sizeof cmd, "'%s/epi_loginfo' '%s' >'%s' 2>&1", B, log, out);
  CHECK(system(cmd) == 0, "epi_loginfo ran");
  FILE *f = fopen(out, "r");
  static char text[1 << 16];
  size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
  text[n] = 0;
  if (f) fclose(f);
  CHECK_STR(text, "mc_counters:  # cumulative, in the last PARAMS (cycle 200)", "loginfo: the section");
  for (int k = 0; P.n == 3 && k < reg.nmoves; k++) {
    char line[200];
    double v = -1;
    snprintf(line, sizeof line, "mc.accepted.%s", reg.move[k]->name);
    find(&P, 2, line, &v);
    snprintf(line, sizeof line, "      mc.accepted.%s: %.17g\n", reg.move[k]->name, v);
    CHECK_STR(text, line, "loginfo lists mc.accepted.%s", reg.move[k]->name);
  }

  /* two revisions whose counters differ as well: only params.K is a change; the second
   * announced again at its cycle (as a resumed run does) with one more counter, of a move
   * this build does not have: each counter listed once, with its last value, the unknown
   * one after this build's own */
  char log2[300], cerr[300];
  snprintf(log2, sizeof log2, "%s/rev.lcmlog", T);
  epi_log_writer *lw = epi_log_writer_open(log2, cerr, sizeof cerr);
  char *names[] = {"params.K", "mc.t1", "mc.accepted.split", "mc.accepted.hop"};
  double v[3][4] = {{0.45, 3, 10}, {0.3, 9, 12}, {0.3, 9, 13, 4}};
  for (int r = 0; lw && r < 3; r++) {
    const int rev = r ? 1 : 0;
    epi_params_t pm = {0, "REV", "0123456789abcdef", rev, 100 * rev, r, r < 2 ? 3 : 4, names,
                       v[r], "run: {}\n"};
    unsigned char buf[512];
    int len = epi_params_t_encode(buf, 0, sizeof buf, &pm);
    CHECK(epi_log_writer_write(lw, "EPI_PARAMS", buf, (size_t)len, r, cerr, sizeof cerr) == 0, "%s", cerr);
  }
  CHECK(lw && epi_log_writer_close(lw, cerr, sizeof cerr) == 0, "log of two revisions: %s", cerr);
  snprintf(cmd, sizeof cmd, "'%s/epi_loginfo' '%s' >'%s' 2>&1", B, log2, out);
  CHECK(system(cmd) == 0, "epi_loginfo ran on it");
  f = fopen(out, "r");
  n = f ? fread(text, 1, sizeof text - 1, f) : 0;
  text[n] = 0;
  if (f) fclose(f);
  CHECK_STR(text, "- {revision: 1, cycle: 100, changed: {params.K: [0.45, 0.3]}}",
            "the counters are not among the revisions' changes");
  CHECK_STR(text, "      mc.accepted.split: 13\n      mc.t1: 9\n      mc.accepted.hop: 4\n",
            "the last counters listed, the unknown one last");
  const char *first = strstr(text, "mc.accepted.split");
  CHECK(first && !strstr(first + 1, "mc.accepted.split"), "each counter listed once");
  for (int i = 0; i < P.n; i++)
    for (int k = 0; k < P.nnames[i]; k++) free(P.name[i][k]);
  testlib_scratch_done(T);
  return testlib_summary();
}
