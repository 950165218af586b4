/* test_control.c - live control (issue 5, items 1 and 3), in a private network namespace.
 *
 * A. A live change of params.K at a known cycle (the run starts paused, `step 400`, `set`,
 *    `resume`): PARAMS shows revision 1 with K = 0.1 from cycle 400; states up to 400 are
 *    identical to a batch run without the change, later ones carry revision 1; the energy
 *    drops at once (the K P^2 term) and the tissue softens (mean perimeter above the
 *    unchanged run's at the end).
 * B. Refused changes (out of range, unknown name, read-only scene.nx and params.m, wrong
 *    type, euler-unstable gamma, a request for another run) leave the run untouched: every
 *    state is identical (bit for bit, wall clock aside) to a batch run that got no requests,
 *    and no PARAMS revision other than 0 appears.  A checkpoint requested mid-run and
 *    resumed gives the live run's final state bit for bit.
 * C. Ending an anneal live (`set run.anneal_cycles 0` at cycle 200 of a 400-cycle
 *    schedule) is the same change as resuming a cycle-200 checkpoint with --set
 *    run.anneal_cycles=0: the states after 200 are identical bit for bit, and differ from
 *    those of the schedule left alone.
 */
#include <math.h>
#include <stdint.h>

#include "epi_params_t.h"
#include "epi_state_t.h"
#include "netns_util.h"
#include "state_msg.h"
#include "testlib.h"

static const char *B, *S;
static char T[256];

typedef struct {
  int n;
  int64_t cycle[512], seq[512];
  int32_t rev[512];
  double energy[512], perim[512];
  unsigned char *bytes[512]; /* encoding with utime = 0, instance = "", seq_first = 0 */
  int len[512];
} states;

static void on_state(const lcm_eventlog_event_t *ev, void *user)
{
  states *s = user;
  epi_state_t m;
  if (s->n >= 512 || epi_state_t_decode(ev->data, 0, ev->datalen, &m) < 0) return;
  int i = s->n++;
  s->cycle[i] = m.cycle;
  s->seq[i] = m.seq;
  s->rev[i] = m.param_revision;
  s->energy[i] = m.energy;
  double p = 0;
  for (int c = 0; c < m.nc; c++) p += m.perimeter[c];
  s->perim[i] = p / m.nc;
  m.utime = 0;
  m.seq = 0;
  m.instance[0] = 0; /* the process, not the trajectory (in place: cleanup frees it) */
  for (int32_t c = 0; c < m.ncounter; c++) /* where the process's numbering starts: idem */
    if (!strcmp(m.counter_name[c], EPI_STATE_COUNTER_SEQ_FIRST)) m.counter[c] = 0;
  s->len[i] = epi_state_t_encoded_size(&m);
  s->bytes[i] = malloc((size_t)s->len[i]);
  epi_state_t_encode(s->bytes[i], 0, s->len[i], &m);
  epi_state_t_decode_cleanup(&m);
}

typedef struct {
  int n;
  int32_t rev[256];
  int64_t cycle[256];
  double K[256];
} params;

static void on_params(const lcm_eventlog_event_t *ev, void *user)
{
  params *p = user;
  epi_params_t m;
  if (p->n >= 256 || epi_params_t_decode(ev->data, 0, ev->datalen, &m) < 0) return;
  p->rev[p->n] = m.revision;
  p->cycle[p->n] = m.cycle;
  p->K[p->n] = NAN;
  for (int i = 0; i < m.n; i++)
    if (!strcmp(m.name[i], "params.K")) p->K[p->n] = m.value[i];
  p->n++;
  epi_params_t_decode_cleanup(&m);
}

static void load(const char *log, states *s, params *p)
{
  memset(s, 0, sizeof *s);
  netns_log_each(log, "EPI_STATE", on_state, s);
  if (p) {
    memset(p, 0, sizeof *p);
    netns_log_each(log, "EPI_PARAMS", on_params, p);
  }
}

static void release(states *s)
{
  for (int i = 0; i < s->n; i++) free(s->bytes[i]);
}

static int same_state(const states *a, int i, const states *b, int j)
{
  return a->len[i] == b->len[j] && !memcmp(a->bytes[i], b->bytes[j], (size_t)a->len[i]);
}

/* simctl with args; returns its exit status, output in out. */
static int simctl(const char *run, const char *args, char *out, size_t outlen)
{
  char cmd[1024];
  snprintf(cmd, sizeof cmd, "'%s/simctl' --run-id %s --timeout 5 %s 2>&1", B, run, args);
  return netns_run(cmd, out, outlen);
}

/* Wait until the run reports paused at cycle `cycle` (after a step). */
static int wait_paused_at(const char *run, long cycle)
{
  char out[4096], want[64];
  snprintf(want, sizeof want, "cycle %ld, revision", cycle);
  for (int i = 0; i < 100; i++) {
    if (simctl(run, "get run.cycles", out, sizeof out) == 0 && strstr(out, want) &&
        strstr(out, "paused"))
      return 1;
    usleep(50000);
  }
  return 0;
}

/* Wait until the run answers at all (it subscribes a moment after it starts). */
static int wait_up(const char *run)
{
  char out[4096];
  for (int i = 0; i < 50; i++)
    if (simctl(run, "--timeout 0.2 get run.cycles", out, sizeof out) == 0) return 1;
  return 0;
}

static pid_t start_logger(const char *log)
{
  char url[128];
  snprintf(url, sizeof url, "--lcm-url=%s", NETNS_URL);
  char *argv[] = {"lcm-logger", url, "-q", "-f", (char *)log, NULL};
  pid_t p = netns_spawn(argv, NULL);
  usleep(400000); /* the logger subscribes */
  return p;
}

static void stop(pid_t p, int sig)
{
  kill(p, sig);
  netns_wait(p, 10);
}

/* dst = common[0..n-1] followed by the extra arguments up to NULL, NULL-terminated
 * (dst has room for 32). */
static void args_with(char **dst, char *const *common, size_t n, char *extra1, char *extra2)
{
  size_t k = 0;
  for (size_t i = 0; i < n && k < 29; i++) dst[k++] = common[i];
  if (extra1) dst[k++] = extra1;
  if (extra1 && extra2) dst[k++] = extra2;
  dst[k] = NULL;
}

static void part_a(void)
{
  char live[300], batch[300], err[300], out[4096];
  snprintf(live, sizeof live, "%s/a_live.lcmlog", T);
  snprintf(batch, sizeof batch, "%s/a_batch.lcmlog", T);
  snprintf(err, sizeof err, "%s/a_sim.err", T);
  char cfg[300], burl[400];
  snprintf(cfg, sizeof cfg, "%s/config/confluent.yaml", S);
  snprintf(burl, sizeof burl, "file://%s?mode=w", batch);
  char sim[300];
  snprintf(sim, sizeof sim, "%s/sim_node", B);
  char *common[] = {sim, cfg, "--set", "scene.nx=8", "--set", "scene.ny=8", "--seed", "7",
                    "--cycles", "1200", "--set", "run.publish_every=20", "--set", "run.id=LIVE",
                    "--quiet"};
  char *bargv[32], *largv[32];
  args_with(bargv, common, sizeof common / sizeof *common, "--lcm-url", burl);
  CHECK(netns_wait(netns_spawn(bargv, NULL), 60) == 0, "batch run A");

  pid_t logger = start_logger(live);
  args_with(largv, common, sizeof common / sizeof *common, "--paused", NULL);
  pid_t simp = netns_spawn(largv, err);
  CHECK(wait_up("LIVE"), "live run A answers");
  CHECK(simctl("LIVE", "step 400", out, sizeof out) == 0, "step 400 accepted: %s", out);
  CHECK(wait_paused_at("LIVE", 400), "run paused at cycle 400");
  int rc = simctl("LIVE", "set params.K 0.1", out, sizeof out);
  CHECK(rc == 0 && strstr(out, "revision 1"), "set params.K 0.1 accepted with revision 1: %s",
        out);
  CHECK(simctl("LIVE", "get params.K", out, sizeof out) == 0 && strstr(out, "params.K = 0.1"),
        "get shows the new K: %s", out);
  CHECK(simctl("LIVE", "resume", out, sizeof out) == 0, "resume: %s", out);
  CHECK(netns_wait(simp, 60) == 0, "live run A finishes with status 0");
  usleep(300000);
  stop(logger, SIGINT);

  states L, Bt;
  params P;
  load(live, &L, &P);
  load(batch, &Bt, NULL);
  CHECK_EQ_INT(L.n, Bt.n, "states in the live and the batch run");
  int found = 0;
  for (int i = 0; i < P.n; i++)
    if (P.rev[i] == 1) {
      found = 1;
      CHECK(P.K[i] == 0.1 && P.cycle[i] >= 400, "PARAMS revision 1: K %g at cycle %lld", P.K[i],
            (long long)P.cycle[i]);
    }
  CHECK(found, "PARAMS with revision 1 published (%d PARAMS messages)", P.n);
  CHECK(P.n > 0 && P.rev[0] == 0 && P.K[0] == 0.45, "first PARAMS: revision 0, K 0.45");
  int before_same = 1, after_rev = 1, i400 = -1;
  for (int i = 0; i < L.n && i < Bt.n; i++) {
    if (L.cycle[i] <= 400) before_same &= same_state(&L, i, &Bt, i) && L.rev[i] == 0;
    else after_rev &= L.rev[i] == 1;
    if (L.cycle[i] == 420) i400 = i;
    CHECK_EQ_INT(L.seq[i], i, "live STATE seq consecutive");
  }
  CHECK(before_same, "states up to cycle 400 identical to the unchanged run");
  CHECK(after_rev, "states after cycle 400 carry revision 1");
  if (CHECK(i400 > 0, "state at cycle 420 present")) {
    CHECK(L.energy[i400] < 0.8 * Bt.energy[i400],
          "energy drops after K 0.45 -> 0.1: %g vs unchanged %g", L.energy[i400],
          Bt.energy[i400]);
    double pl = 0, pb = 0;
    int k = 0;
    for (int i = L.n - 10; i < L.n; i++, k++) {
      pl += L.perim[i];
      pb += Bt.perim[i];
    }
    pl /= k;
    pb /= k;
    testlib_note("mean perimeter over the last 10 states: changed %.5f, unchanged %.5f", pl, pb);
    CHECK(pl > pb * 1.01, "soft tissue after the change: mean perimeter %.5f > 1.01 x %.5f", pl,
          pb);
  }
  release(&L);
  release(&Bt);
}

static void part_b(void)
{
  char live[300], batch[300], err[300], out[4096], ck[300], resumed[300];
  snprintf(live, sizeof live, "%s/b_live.lcmlog", T);
  snprintf(batch, sizeof batch, "%s/b_batch.lcmlog", T);
  snprintf(resumed, sizeof resumed, "%s/b_resumed.lcmlog", T);
  snprintf(err, sizeof err, "%s/b_sim.err", T);
  snprintf(ck, sizeof ck, "%s/b_mid.ckpt", T);
  char cfg[300], burl[400], rurl[400], sim[300];
  snprintf(cfg, sizeof cfg, "%s/config/island.yaml", S);
  snprintf(burl, sizeof burl, "file://%s?mode=w", batch);
  snprintf(rurl, sizeof rurl, "file://%s?mode=w", resumed);
  snprintf(sim, sizeof sim, "%s/sim_node", B);
  char *common[] = {sim, cfg, "--set", "scene.radius=4", "--seed", "11", "--cycles", "600",
                    "--set", "run.publish_every=10", "--set", "substrate.integrator=euler",
                    "--set", "run.id=REF", "--quiet", "--checkpoint-dir", T};
  char *argv[32];
  args_with(argv, common, sizeof common / sizeof *common, "--lcm-url", burl);
  CHECK(netns_wait(netns_spawn(argv, NULL), 60) == 0, "batch run B");

  pid_t logger = start_logger(live);
  args_with(argv, common, sizeof common / sizeof *common, "--paused", NULL);
  pid_t simp = netns_spawn(argv, err);
  CHECK(wait_up("REF"), "live run B answers");
  static const struct {
    const char *args, *reason;
  } refused[] = {
      {"set params.K -1", "out of range"},
      {"set params.K 11", "out of range"},
      {"set params.K abc", "not a number"},
      {"set params.nope 1", "unknown key"},
      {"set scene.nx 20", "cannot be changed"},
      {"set params.m 20", "cannot be changed"},
      {"set run.seed 5", "cannot be changed"},
      {"set params.gamma 3", "unstable"},
      {"set params.dt 30", "unstable"},
      {"set run.publish_every 2.5", "integer"},
      {"set cells.9999.K 0.3", "does not exist"},
      {"set cells.3.K -2", "out of range"},
      {"set cells.3.X 1", "expected cells.ID.J"},
      {"step 0", NULL}, /* usage error in simctl itself: exit 2, nothing sent */
      {"frobnicate", NULL},
  };
  for (int round = 0; round < 2; round++) {
    for (size_t i = 0; i < sizeof refused / sizeof *refused; i++) {
      int rc = simctl("REF", refused[i].args, out, sizeof out);
      if (refused[i].reason)
        CHECK(rc == 1 && strstr(out, refused[i].reason) && strstr(out, "revision 0"),
              "'%s' refused (exit %d) with '%s' at revision 0: %s", refused[i].args, rc,
              refused[i].reason, out);
      else
        CHECK(rc == 2, "simctl %s: usage error (exit %d)", refused[i].args, rc);
    }
    if (round == 0) {
      CHECK(simctl("REF", "step 100", out, sizeof out) == 0, "step 100: %s", out);
      CHECK(wait_paused_at("REF", 100), "paused at cycle 100");
      char a[400];
      snprintf(a, sizeof a, "checkpoint %s", strrchr(ck, '/') + 1);
      CHECK(simctl("REF", a, out, sizeof out) == 0 && strstr(out, "cycle 100"),
            "checkpoint at cycle 100: %s", out);
    }
  }
  CHECK(simctl("OTHER", "--timeout 0.5 set params.K 0.2", out, sizeof out) == 3,
        "a request for another run gets no reply (exit 3): %s", out);
  CHECK(simctl("REF", "resume", out, sizeof out) == 0, "resume: %s", out);
  CHECK(netns_wait(simp, 60) == 0, "live run B finishes with status 0");
  usleep(300000);
  stop(logger, SIGINT);

  states L, Bt, R;
  params P;
  load(live, &L, &P);
  load(batch, &Bt, NULL);
  CHECK(L.n == Bt.n && L.n == 61, "61 states live and batch (%d, %d)", L.n, Bt.n);
  int same = 1;
  for (int i = 0; i < L.n && i < Bt.n; i++) same &= same_state(&L, i, &Bt, i);
  CHECK(same, "every state identical to the run that got no requests");
  int revs = 0;
  for (int i = 0; i < P.n; i++) revs += P.rev[i] != 0;
  CHECK(P.n >= 1 && revs == 0, "only PARAMS revision 0 (%d messages)", P.n);
  FILE *f = fopen(err, "r");
  if (f) {
    char line[512];
    while (fgets(line, sizeof line, f)) fprintf(stderr, "  sim_node: %s", line);
    fclose(f);
  }

  /* the mid-run checkpoint continues to the same end */
  char *rargv[] = {sim, "--resume", ck, "--quiet", "--lcm-url", rurl, NULL};
  CHECK(netns_wait(netns_spawn(rargv, NULL), 60) == 0, "resume from the cycle-100 checkpoint");
  load(resumed, &R, NULL);
  CHECK(R.n == 50 && L.n == 61, "resumed run published the 50 states after cycle 100 (%d)", R.n);
  int rsame = R.n == 50 && L.n == 61;
  for (int i = 0; rsame && i < R.n; i++) rsame &= same_state(&R, i, &L, 11 + i);
  CHECK(rsame, "resumed states identical to the live run's from cycle 110 to 600");
  release(&L);
  release(&Bt);
  release(&R);
}

static void part_c(void)
{
  char live[300], err[300], out[4096], ck[300], cutp[300], keptp[300], cut[400], kept[400];
  snprintf(live, sizeof live, "%s/c_live.lcmlog", T);
  snprintf(err, sizeof err, "%s/c_sim.err", T);
  snprintf(ck, sizeof ck, "%s/c_mid.ckpt", T);
  snprintf(cutp, sizeof cutp, "%s/c_cut.lcmlog", T);
  snprintf(keptp, sizeof keptp, "%s/c_kept.lcmlog", T);
  snprintf(cut, sizeof cut, "file://%s?mode=w", cutp);
  snprintf(kept, sizeof kept, "file://%s?mode=w", keptp);
  char cfg[300], sim[300];
  snprintf(cfg, sizeof cfg, "%s/config/confluent.yaml", S);
  snprintf(sim, sizeof sim, "%s/sim_node", B);
  char *argv[] = {sim, cfg, "--set", "scene.nx=8", "--set", "scene.ny=8", "--seed", "3",
                  "--cycles", "600", "--set", "run.publish_every=20", "--set",
                  "run.anneal_cycles=400", "--set", "run.anneal_chi=0.05", "--set",
                  "run.id=ANN", "--quiet", "--paused", "--checkpoint-dir", T, NULL};
  pid_t logger = start_logger(live);
  pid_t simp = netns_spawn(argv, err);
  CHECK(wait_up("ANN"), "live run C answers");
  CHECK(simctl("ANN", "step 200", out, sizeof out) == 0, "step 200: %s", out);
  CHECK(wait_paused_at("ANN", 200), "paused at cycle 200");
  char a[400];
  snprintf(a, sizeof a, "checkpoint %s", strrchr(ck, '/') + 1);
  CHECK(simctl("ANN", a, out, sizeof out) == 0, "checkpoint at cycle 200: %s", out);
  CHECK(simctl("ANN", "set run.anneal_cycles 0", out, sizeof out) == 0 && strstr(out, "revision 1"),
        "set run.anneal_cycles 0 accepted: %s", out);
  CHECK(simctl("ANN", "resume", out, sizeof out) == 0, "resume: %s", out);
  CHECK(netns_wait(simp, 60) == 0, "live run C finishes with status 0");
  usleep(300000);
  stop(logger, SIGINT);

  char *cargv[] = {sim, "--resume", ck, "--set", "run.anneal_cycles=0", "--quiet", "--lcm-url",
                   cut, NULL};
  CHECK(netns_wait(netns_spawn(cargv, NULL), 60) == 0, "resume with --set run.anneal_cycles=0");
  char *kargv[] = {sim, "--resume", ck, "--quiet", "--lcm-url", kept, NULL};
  CHECK(netns_wait(netns_spawn(kargv, NULL), 60) == 0, "resume with the schedule unchanged");
  states L, C, K;
  load(live, &L, NULL);
  load(cutp, &C, NULL);
  load(keptp, &K, NULL);
  testlib_note("part C: %d live states, %d and %d resumed", L.n, C.n, K.n);
  /* live: cycles 0, 20, ..., 600 (31 states); resumed: 220 .. 600 (20 states) */
  int ok_n = L.n == 31 && C.n == 20 && K.n == 20;
  CHECK(ok_n, "31 live states, 20 after the checkpoint in each resumed run (%d, %d, %d)", L.n,
        C.n, K.n);
  int same = ok_n, differs = 0;
  for (int i = 0; ok_n && i < C.n; i++) {
    same &= same_state(&C, i, &L, 11 + i);
    differs |= !same_state(&K, i, &L, 11 + i);
  }
  CHECK(same, "ending the anneal live = resuming with --set run.anneal_cycles=0 (bit for bit)");
  CHECK(differs, "and differs from the run that kept annealing");
  release(&L);
  release(&C);
  release(&K);
}

int main(int argc, char **argv)
{
  B = getenv("EPI_BUILD_DIR");
  S = getenv("EPI_SOURCE_DIR");
  if (!B || !S) {
    fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n");
    return 1;
  }
  netns_enter(argc, argv);
  snprintf(T, sizeof T, "/tmp/test_control.%d", (int)getpid());
  mkdir(T, 0777);
  part_a();
  part_b();
  part_c();
  testlib_scratch_done(T);
  return testlib_summary();
}
