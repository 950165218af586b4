/* test_end_of_run.c - states lost after the last one received are counted (io/end_of_run.h).
 *
 * A STATE lost at the end of a stream leaves no gap in the sequence numbers: analysis_node
 * counted only up to the last seq it saw, so a run whose last states were dropped passed as
 * complete (exit 0, states_lost 0).  sim_node now ends a run with a PARAMS that says how many
 * STATEs it published.  From a batch run of an island (61 states) this test writes logs with
 * messages removed and checks analysis_node's account of each:
 *   - the whole log: the announcement is the last event (61 states, last seq 60), nothing
 *     lost, end_of_run_seen: true, exit 0;
 *   - the last 4 STATEs removed: states_lost 4 (and dropped 4), states_published 61, exit 4;
 *   - state 10 and the last 3 removed: 4 lost, the gap and the tail;
 *   - the last 4 STATEs and the announcement removed (a log cut before the end): not seen
 *     (end_of_run_seen: false, said on stderr), states_lost 0 as a lower bound, exit 0;
 *   - an announcement with end.state_seq_last = 59.5: refused, naming the value (exit 3);
 *   - view_node (headless, on the same logs) counts the same tail: lost 4 of the log without
 *     its last 4 STATEs (it counted 0 before), 0 of the whole log, 0 as a lower bound (said
 *     on its closing line) of the cut one;
 *   - sim_node stopped by SIGTERM mid-run: its log ends with the announcement, which counts
 *     every STATE it published.
 */
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "end_of_run.h"
#include "epi_params_t.h"
#include "epi_state_t.h"
#include "log_writer.h"
#include "netns_util.h"
#include "testlib.h"

static const char *B, *S;

static int is_state(const lcm_eventlog_event_t *ev) { return !strcmp(ev->channel, "EPI_STATE"); }

/* The end-of-run values of a PARAMS event: 1 if it has them. */
static int end_values(const lcm_eventlog_event_t *ev, double *published, double *seq_last)
{
  epi_params_t p;
  if (strcmp(ev->channel, "EPI_PARAMS") || epi_params_t_decode(ev->data, 0, ev->datalen, &p) < 0)
    return 0;
  int got = 0;
  for (int i = 0; i < p.n; i++) {
    if (!strcmp(p.name[i], EPI_END_STATES_PUBLISHED)) *published = p.value[i], got |= 1;
    if (!strcmp(p.name[i], EPI_END_STATE_SEQ_LAST)) *seq_last = p.value[i], got |= 2;
  }
  epi_params_t_decode_cleanup(&p);
  return got == 3;
}

/* A copy of E without the STATEs whose seq drop() says, nor the end PARAMS if !with_end;
 * the end PARAMS's end.state_seq_last set to seq_last_to unless NAN. */
static void write_log(const char *path, const netns_events *E, int (*drop)(int64_t seq, int64_t n),
                      int64_t nstates, int with_end, double seq_last_to)
{
  char err[600];
  epi_log_writer *w = epi_log_writer_open(path, err, sizeof err);
  if (!CHECK(w != NULL, "%s", err)) return;
  for (int i = 0; i < E->n; i++) {
    const lcm_eventlog_event_t *ev = E->ev[i];
    double pub, last;
    if (is_state(ev)) {
      epi_state_t m;
      if (epi_state_t_decode(ev->data, 0, ev->datalen, &m) < 0) continue;
      int64_t seq = m.seq;
      epi_state_t_decode_cleanup(&m);
      if (drop && drop(seq, nstates)) continue;
    } else if (end_values(ev, &pub, &last)) {
      if (!with_end) continue;
      if (!isnan(seq_last_to)) {
        epi_params_t p;
        epi_params_t_decode(ev->data, 0, ev->datalen, &p);
        for (int k = 0; k < p.n; k++)
          if (!strcmp(p.name[k], EPI_END_STATE_SEQ_LAST)) p.value[k] = seq_last_to;
        int n = epi_params_t_encoded_size(&p);
        void *b = malloc((size_t)n);
        epi_params_t_encode(b, 0, n, &p);
        CHECK(epi_log_writer_write(w, ev->channel, b, (size_t)n, ev->timestamp, err, sizeof err) == 0,
              "%s", err);
        free(b);
        epi_params_t_decode_cleanup(&p);
        continue;
      }
    }
    CHECK(epi_log_writer_write(w, ev->channel, ev->data, (size_t)ev->datalen, ev->timestamp, err,
                               sizeof err) == 0, "%s", err);
  }
  CHECK(epi_log_writer_close(w, err, sizeof err) == 0, "%s", err);
}

static int drop_tail4(int64_t seq, int64_t n) { return seq >= n - 4; }
static int drop_10_tail3(int64_t seq, int64_t n) { return seq == 10 || seq >= n - 3; }

/* analysis_node on the log into dir (stderr in dir.err); its exit status. */
static int analyse(const char *log, const char *dir)
{
  return netns_wait(netns_spawn_analysis(B, log, dir), 120);
}

/* dir/file's (summary.yaml, view.yaml) value of key as text ("" when missing) */
static void yaml_val(const char *dir, const char *file, const char *key, char *val, size_t len)
{
  char path[400], line[800];
  snprintf(path, sizeof path, "%s/%s", dir, file);
  size_t k = strlen(key);
  val[0] = 0;
  FILE *f = fopen(path, "r");
  while (f && fgets(line, sizeof line, f))
    if (!strncmp(line, key, k) && line[k] == ':' && line[k + 1] == ' ') {
      snprintf(val, len, "%s", line + k + 2);
      val[strcspn(val, "\n")] = 0;
    }
  if (f) fclose(f);
}

static void summary_val(const char *dir, const char *key, char *val, size_t len)
{
  yaml_val(dir, "summary.yaml", key, val, len);
}

static long yaml_int(const char *dir, const char *file, const char *key)
{
  char v[100];
  yaml_val(dir, file, key, v, sizeof v);
  return v[0] ? strtol(v, NULL, 10) : -999;
}

static long summary_int(const char *dir, const char *key) { return yaml_int(dir, "summary.yaml", key); }
static long view_int(const char *dir, const char *key) { return yaml_int(dir, "view.yaml", key); }

static int file_has(const char *path, const char *text)
{
  FILE *f = fopen(path, "r");
  if (!f) return 0;
  char *b = calloc(1, 1 << 20);
  size_t n = fread(b, 1, (1 << 20) - 1, f);
  b[n] = 0;
  fclose(f);
  int has = strstr(b, text) != NULL;
  free(b);
  return has;
}

/* One analysis and its account. */
static void expect(const char *T, const char *name, const char *log, int rc_want, long lost,
                   long published, const char *seen)
{
  char dir[400], v[100], errf[420];
  snprintf(dir, sizeof dir, "%s/%s", T, name);
  snprintf(errf, sizeof errf, "%s.err", dir);
  int rc = analyse(log, dir);
  CHECK_EQ_INT(rc, rc_want, "%s: analysis_node's exit status", name);
  CHECK_EQ_INT(summary_int(dir, "states_lost"), lost, "%s: states_lost", name);
  CHECK_EQ_INT(summary_int(dir, "dropped"), lost, "%s: dropped (as states_lost)", name);
  CHECK_EQ_INT(summary_int(dir, "states_published"), published, "%s: states_published", name);
  CHECK_EQ_INT(summary_int(dir, "states_received") + summary_int(dir, "states_lost"), published,
               "%s: received + lost = published", name);
  summary_val(dir, "end_of_run_seen", v, sizeof v);
  CHECK(!strcmp(v, seen), "%s: end_of_run_seen '%s' (want %s)", name, v, seen);
  if (testlib_failures()) {
    char cmd[600];
    snprintf(cmd, sizeof cmd, "cat '%s' >&2", errf);
    if (system(cmd)) {}
  }
}

/* view_node (headless, one frame in 1000) on the log: view.yaml's lost, lost_after_last and
 * end_of_run_seen, and its closing line. */
static void expect_view(const char *T, const char *name, const char *log, long lost,
                        const char *seen, const char *line)
{
  char vn[300], url[400], dir[400], errf[420], v[100], cmd[600];
  snprintf(vn, sizeof vn, "%s/view_node", B);
  snprintf(url, sizeof url, "file://%s?mode=r&speed=0", log);
  snprintf(dir, sizeof dir, "%s/view_%s", T, name);
  snprintf(errf, sizeof errf, "%s.err", dir);
  char *argv[] = {vn, "--lcm-url", url, "--png-every", "1000", dir, NULL};
  CHECK_EQ_INT(netns_wait(netns_spawn(argv, errf), 120), 0, "view %s: exit status", name);
  CHECK_EQ_INT(view_int(dir, "lost"), lost, "view %s: lost", name);
  CHECK_EQ_INT(view_int(dir, "lost_after_last"), lost, "view %s: lost_after_last", name);
  CHECK_EQ_INT(view_int(dir, "states") + lost, strcmp(seen, "true") ? 57 : 61,
               "view %s: states + lost", name);
  yaml_val(dir, "view.yaml", "end_of_run_seen", v, sizeof v);
  CHECK(!strcmp(v, seen), "view %s: end_of_run_seen '%s' (want %s)", name, v, seen);
  CHECK(file_has(errf, line), "view %s: closing line has '%s'", name, line);
  if (testlib_failures()) {
    snprintf(cmd, sizeof cmd, "cat '%s' >&2", errf);
    if (system(cmd)) {}
  }
}

int main(void)
{
  char T[] = "/tmp/test_end_of_run.XXXXXX";
  if (netns_test_dirs(&B, &S, T)) return 1;
  char base[300], lg[300], out[4096];
  netns_events E = {0};
  if (!CHECK(netns_island_events(B, S, T, 300, base, sizeof base, &E, out, sizeof out) == 0,
             "batch run: %s", out))
    return testlib_summary();
  CHECK_EQ_INT(E.n, 63, "events of the batch run (PARAMS, 61 STATEs, the end PARAMS)");
  double pub = -1, last = -2;
  CHECK(E.n > 0 && end_values(E.ev[E.n - 1], &pub, &last), "the last event is the end PARAMS");
  CHECK_EQ_INT((long)pub, 61, "end.states_published");
  CHECK_EQ_INT((long)last, 60, "end.state_seq_last");

  expect(T, "whole", base, 0, 0, 61, "true");
  expect_view(T, "whole", base, 0, "true", "0 lost (0 after the last one received)");
  snprintf(lg, sizeof lg, "%s/tail4.lcmlog", T);
  write_log(lg, &E, drop_tail4, 61, 1, NAN);
  expect(T, "tail4", lg, 4, 4, 61, "true");
  expect_view(T, "tail4", lg, 4, "true", "4 lost (4 after the last one received)");
  char errf[400];
  snprintf(errf, sizeof errf, "%s/tail4.err", T);
  CHECK(file_has(errf, "LOST 4 states after the last one received"), "tail4: stderr says so");
  snprintf(lg, sizeof lg, "%s/gap_tail3.lcmlog", T);
  write_log(lg, &E, drop_10_tail3, 61, 1, NAN);
  expect(T, "gap_tail3", lg, 4, 4, 61, "true");
  snprintf(lg, sizeof lg, "%s/cut.lcmlog", T);
  write_log(lg, &E, drop_tail4, 61, 0, NAN);
  expect(T, "cut", lg, 0, 0, 57, "false");
  expect_view(T, "cut", lg, 0, "false", "0 lost (0 after the last one received; no end-of-run "
              "count from sim_node: a lower bound)");
  snprintf(errf, sizeof errf, "%s/cut.err", T);
  CHECK(file_has(errf, "ended without sim_node's end-of-run count"), "cut: stderr says so");
  CHECK(file_has(errf, "is a lower bound"), "cut: stderr says the count is a lower bound");

  /* a damaged announcement: refused with its value, not counted */
  snprintf(lg, sizeof lg, "%s/bad.lcmlog", T);
  write_log(lg, &E, drop_tail4, 61, 1, 59.5);
  char dir[400];
  snprintf(dir, sizeof dir, "%s/bad", T);
  CHECK_EQ_INT(analyse(lg, dir), 3, "bad end value: exit 3 (input error)");
  snprintf(errf, sizeof errf, "%s/bad.err", T);
  CHECK(file_has(errf, "end.state_seq_last = 59.5: a whole number"), "bad end value named on stderr");
  CHECK(file_has(errf, "ended without sim_node's end-of-run count"), "bad end value: not seen");
  netns_events_free(&E);

  /* SIGTERM mid-run: the log still ends with the count of every STATE published */
  snprintf(lg, sizeof lg, "%s/term.lcmlog", T);
  char sim[300], cfg[300], url[400];
  snprintf(sim, sizeof sim, "%s/sim_node", B);
  snprintf(cfg, sizeof cfg, "%s/config/island.yaml", S);
  snprintf(url, sizeof url, "file://%s?mode=w", lg);
  char *argv[] = {sim, cfg, "--set", "scene.radius=4", "--cycles", "100000000", "--set",
                  "run.publish_every=1", "--set", "run.params_every=0", "--set", "run.id=R",
                  "--quiet", "--set", "run.anneal_cycles=0", "--lcm-url", url, NULL};
  char simerr[400];
  snprintf(simerr, sizeof simerr, "%s/term.err", T);
  pid_t p = netns_spawn(argv, simerr);
  /* the first PARAMS and a few STATEs written: the loop runs, the handler is in place */
  struct stat st;
  double t0 = netns_now();
  while ((stat(lg, &st) != 0 || st.st_size < 200000) && netns_now() - t0 < 60) usleep(20000);
  kill(p, SIGTERM);
  int rc = netns_wait(p, 60);
  CHECK_EQ_INT(rc, 1, "sim_node stopped by SIGTERM: exit 1");
  netns_log_each(lg, NULL, netns_events_keep, &E);
  long nstates = 0;
  for (int i = 0; i < E.n; i++) nstates += is_state(E.ev[i]);
  pub = last = -3;
  CHECK(E.n > 2 && end_values(E.ev[E.n - 1], &pub, &last), "SIGTERM: the last event is the end PARAMS");
  CHECK(nstates > 2, "SIGTERM: %ld states before it", nstates);
  CHECK_EQ_INT((long)pub, nstates, "SIGTERM: end.states_published is the STATEs in the log");
  CHECK_EQ_INT((long)last, nstates - 1, "SIGTERM: end.state_seq_last");
  netns_events_free(&E);
  if (!testlib_failures()) testlib_scratch_done(T);
  return testlib_summary();
}
