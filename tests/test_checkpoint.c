/* test_checkpoint.c - checkpoint files and bit-identical resumption (issue 5, item 3).
 *
 * 1. Round trip: a scene with a basal layer, rays and a used generator, written and read
 *    back, has every array, counter and the generator state equal bit for bit, and writing
 *    the read copy gives the same bytes.
 * 2. Damage is refused with a message naming the file: truncation, one flipped byte,
 *    a wrong fingerprint, a missing file, a checkpoint of the binary layout before
 *    checkpoint_t (format version 5) and one of another checkpoint_t version.
 * 3. sim_node: one run to n versus a run to k, --checkpoint-out, --resume --cycles n, for an
 *    island with its substrate layer, a confluent monolayer and an expanding island whose
 *    confinement is released between k and n: the final checkpoints agree in every field
 *    (the PARAMS sequence number aside: a resumed run announces its parameters once more),
 *    and the states published after k are identical to the single run's.
 * 4. --resume refuses --set of a key the checkpoint fixes, and --seed.
 * No network: file:// logs only.  CI runs it also on the build with the example move of
 * docs/contributing.md registered (test_checkpoint_rest: sim_node_rest).
 */
#include <gsl/gsl_rng.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "checkpoint.h"
#include "config.h"
#include "energy.h"
#include "epi_state_t.h"
#include "netns_util.h"
#include "scene.h"
#include "state_msg.h"
#include "testlib.h"

static const char *B, *S;
static char T[256];

static int arrays_equal(const epi_mesh *a, const epi_mesh *b)
{
  if (a->nc != b->nc || a->nv != b->nv || a->nv_cap != b->nv_cap || a->box.kind != b->box.kind ||
      a->box.lx != b->box.lx || a->box.ly != b->box.ly)
    return 0;
  size_t nc = a->nc, nv = a->nv;
#define EQ(f, n) (memcmp(a->f, b->f, (n) * sizeof *a->f) == 0)
  int ok = EQ(vxy, 2 * nv) && EQ(cell, nc) && EQ(ring, nc * EPI_MAX_SIDES) && EQ(lost_with, nc);
  /* a vertex's cell set: its count and its n cells in their order (the slots beyond n are
   * not state: a vertex id reused after a removal keeps stale entries there in one run and
   * zeros in a run resumed from a checkpoint, which stores only the live vertices) */
  for (size_t v = 0; ok && v < nv; v++)
    ok = a->vcells[v].n == b->vcells[v].n &&
         !memcmp(a->vcells[v].cell, b->vcells[v].cell, a->vcells[v].n * sizeof(int32_t));
  if (ok && (a->bx || b->bx)) ok = a->bx && b->bx && EQ(bx, nc) && EQ(by, nc);
#undef EQ
  return ok;
}

static size_t file_size(const char *p)
{
  struct stat st;
  return stat(p, &st) ? 0 : (size_t)st.st_size;
}

static void round_trip(void)
{
  epi_config cfg;
  char err[600];
  epi_config_init(&cfg);
  CHECK(epi_config_load_string(&cfg, "scene: {type: island, radius: 3}\n", "inline", err,
                               sizeof err) == 0, "config: %s", err);
  CHECK(epi_config_finalize(&cfg, err, sizeof err) == 0, "finalize: %s", err);
  epi_mesh *m = epi_scene_build(&cfg.scene, &cfg.params, err, sizeof err);
  if (!CHECK(m != NULL, "scene: %s", err)) return;
  epi_mesh_basal_alloc(m);
  epi_substrate *sub = epi_substrate_alloc(m->nc, cfg.params.m);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 42);
  for (int i = 0; i < 3; i++) epi_substrate_step(sub, m, &cfg.params, EPI_INTEGRATOR_EXACT, rng);
  epi_mc_stats st = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, 10, 11};
  epi_checkpoint ck;
  memset(&ck, 0, sizeof ck);
  ck.config_yaml = epi_config_to_yaml(&cfg, err, sizeof err);
  snprintf(ck.run_id, sizeof ck.run_id, "round-trip");
  ck.cycle = 1234;
  ck.revision = 5;
  ck.seq_state = 77;
  ck.seq_params = 8;
  ck.stats = st;
  epi_mc_opts_set_defaults(&ck.mc_opts);
  ck.mc_opts.confined = 1;
  ck.mc_opts.box_x1 = 3.5;
  ck.n_overrides = 1;
  ck.override_n[0] = 2;
  ck.override_cells[0][0] = 3;
  ck.override_cells[0][1] = 5;
  ck.mesh = m;
  ck.sub = sub;
  ck.rng = rng;
  char p1[300], p2[300];
  snprintf(p1, sizeof p1, "%s/rt1.ckpt", T);
  snprintf(p2, sizeof p2, "%s/rt2.ckpt", T);
  size_t bytes = 0;
  CHECK(epi_checkpoint_write(p1, &ck, &bytes, err, sizeof err) == 0, "write: %s", err);
  CHECK(bytes == file_size(p1) && bytes > 0, "reported size %zu = file size", bytes);

  epi_checkpoint rd;
  if (CHECK(epi_checkpoint_read(p1, &rd, err, sizeof err) == 0, "read: %s", err)) {
    CHECK(!strcmp(rd.config_yaml, ck.config_yaml), "configuration text");
    CHECK(!strcmp(rd.run_id, "round-trip"), "run id");
    CHECK(rd.cycle == 1234 && rd.revision == 5 && rd.seq_state == 77 && rd.seq_params == 8,
          "counters");
    CHECK(!memcmp(&rd.stats, &st, sizeof st), "MC statistics");
    CHECK(rd.mc_opts.confined == 1 && rd.mc_opts.box_x1 == 3.5 &&
              !memcmp(rd.mc_opts.weight, ck.mc_opts.weight, sizeof ck.mc_opts.weight),
          "MC options");
    CHECK(rd.n_overrides == 1 && rd.override_n[0] == 2 && rd.override_cells[0][1] == 5,
          "override cells");
    CHECK(arrays_equal(m, rd.mesh), "every mesh array bit for bit");
    CHECK(rd.sub && !memcmp(epi_substrate_rays(sub), epi_substrate_rays(rd.sub),
                            m->nc * (size_t)cfg.params.m * sizeof(double)),
          "rays bit for bit");
    CHECK(rd.traction_x && !memcmp(rd.traction_x, epi_substrate_traction_x(sub),
                                   m->nc * sizeof(double)), "tractions stored");
    CHECK(gsl_rng_size(rd.rng) == gsl_rng_size(rng) &&
              !memcmp(gsl_rng_state(rd.rng), gsl_rng_state(rng), gsl_rng_size(rng)),
          "generator state");
    int same = 1;
    for (int i = 0; i < 1000; i++) same &= gsl_rng_get(rd.rng) == gsl_rng_get(rng);
    CHECK(same, "restored generator continues the same sequence");
    /* the tractions are derived from the rays (sim_node recomputes them on resume) */
    epi_substrate_traction(rd.sub, cfg.params.h0);
    CHECK(epi_checkpoint_write(p2, &rd, NULL, err, sizeof err) == 0, "rewrite: %s", err);
    epi_checkpoint_release(&rd);
  }
  epi_checkpoint_write(p1, &ck, NULL, err, sizeof err); /* generator advanced equally */
  char cmd[700];
  snprintf(cmd, sizeof cmd, "cmp -s '%s' '%s'", p1, p2);
  CHECK(system(cmd) == 0, "writing a read checkpoint gives the same bytes");

  /* damage */
  size_t n = file_size(p1);
  FILE *f = fopen(p1, "rb");
  unsigned char *data = malloc(n);
  if (f && data && fread(data, 1, n, f) == n) {
    fclose(f);
    struct {
      const char *what, *expect;
      size_t len;
      long flip;
    } cases[] = {
        {"truncated", "truncated", n / 2, -1},
        {"one byte flipped", "checksum", n, (long)(n / 3)},
        {"bad fingerprint", "not an epi.checkpoint_t", n, 0},
        {"empty", "not an epi.checkpoint_t", 0, -1},
        {"the end cut off", "truncated", n - 9, -1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
      char p[300];
      snprintf(p, sizeof p, "%s/bad%zu.ckpt", T, i);
      FILE *g = fopen(p, "wb");
      if (cases[i].flip >= 0) data[cases[i].flip] ^= 0x10;
      fwrite(data, 1, cases[i].len, g);
      fclose(g);
      if (cases[i].flip >= 0) data[cases[i].flip] ^= 0x10;
      epi_checkpoint bad;
      int rc = epi_checkpoint_read(p, &bad, err, sizeof err);
      CHECK(rc != 0, "%s checkpoint refused", cases[i].what);
      CHECK_STR(err, cases[i].expect, "%s: message", cases[i].what);
      CHECK_STR(err, p, "%s: message names the file", cases[i].what);
      CHECK(bad.mesh == NULL && bad.rng == NULL, "%s: nothing left allocated", cases[i].what);
    }
    /* a checkpoint of the binary layout before checkpoint_t (format version 5: "EPICKPT\n",
     * the version, the byte-order mark, records), and a checkpoint_t of another version */
    struct {
      const char *what;
      unsigned char head[16];
      size_t nhead;
      int version;
    } old[] = {{"version 5 (binary layout)", "EPICKPT\n\5\0\0\0\4\3\2\1", 16, 5},
               {"checkpoint_t version 7", "", 0, 7}};
    for (size_t i = 0; i < sizeof old / sizeof *old; i++) {
      char p[300], want[120];
      snprintf(p, sizeof p, "%s/old%zu.ckpt", T, i);
      unsigned char save[16];
      memcpy(save, data, 16);
      if (old[i].nhead) memcpy(data, old[i].head, old[i].nhead);
      else data[11] = (unsigned char)old[i].version; /* the big-endian int32 after the fingerprint */
      FILE *g = fopen(p, "wb");
      fwrite(data, 1, n, g);
      fclose(g);
      memcpy(data, save, 16);
      epi_checkpoint ock;
      snprintf(want, sizeof want, "checkpoint version %d, this program reads version %d",
               old[i].version, EPI_CHECKPOINT_VERSION);
      CHECK(epi_checkpoint_read(p, &ock, err, sizeof err) != 0, "%s refused", old[i].what);
      CHECK_STR(err, want, "%s: message", old[i].what);
      CHECK_STR(err, p, "%s: message names the file", old[i].what);
      if (old[i].nhead) CHECK_STR(err, "start it again", "%s: says what to do", old[i].what);
    }
    CHECK(EPI_CHECKPOINT_VERSION == 6 && data[11] == 6, "the file says version 6");
  } else if (f) {
    fclose(f);
  }
  free(data);
  epi_checkpoint missing;
  CHECK(epi_checkpoint_read("/nonexistent/x.ckpt", &missing, err, sizeof err) != 0 &&
            strstr(err, "/nonexistent/x.ckpt"), "missing file: %s", err);
  free(ck.config_yaml);
  epi_substrate_free(sub);
  epi_mesh_free(m);
  gsl_rng_free(rng);
}

/* STATE events of a log, re-encoded with utime = 0 (the only wall-clock field),
 * instance = "" (the process: a resumed run is a new one; kept in inst) and the counter
 * seq_first = 0 (where the process's numbering starts; the first state's kept in first). */
typedef struct {
  int n;
  char inst[64];
  long long seq0, first; /* the first state's seq and seq_first counter (-1: none) */
  int64_t cycle[1024];
  unsigned char *bytes[1024];
  int len[1024];
} states;

static void on_state(const lcm_eventlog_event_t *ev, void *user)
{
  states *s = user;
  epi_state_t m;
  if (s->n >= 1024 || epi_state_t_decode(ev->data, 0, ev->datalen, &m) < 0) return;
  m.utime = 0;
  if (!s->n) snprintf(s->inst, sizeof s->inst, "%s", m.instance);
  m.instance[0] = 0;
  if (!s->n) s->seq0 = m.seq, s->first = -1;
  for (int32_t c = 0; c < m.ncounter; c++)
    if (!strcmp(m.counter_name[c], EPI_STATE_COUNTER_SEQ_FIRST)) {
      if (!s->n) s->first = m.counter[c];
      m.counter[c] = 0;
    }
  int i = s->n++;
  s->cycle[i] = m.cycle;
  s->len[i] = epi_state_t_encoded_size(&m);
  s->bytes[i] = malloc((size_t)s->len[i]);
  epi_state_t_encode(s->bytes[i], 0, s->len[i], &m);
  epi_state_t_decode_cleanup(&m);
}

static int sh(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int sh(const char *fmt, ...)
{
  char cmd[2048];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(cmd, sizeof cmd, fmt, ap);
  va_end(ap);
  int st = system(cmd);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void split_run(const char *name, const char *config, const char *sets, int k, int n)
{
  char full[300], half[300], res[300];
  snprintf(full, sizeof full, "%s/%s_full", T, name);
  snprintf(half, sizeof half, "%s/%s_half", T, name);
  snprintf(res, sizeof res, "%s/%s_res", T, name);
  int rc1 = sh("'%s/" TESTLIB_SIM_NODE "' '%s/config/%s' %s --set run.id=%s --seed 9 "
               "--cycles %d --quiet "
               "--lcm-url 'file://%s.lcmlog?mode=w' --checkpoint-out '%s.ckpt'",
               B, S, config, sets, name, n, full, full);
  int rc2 = sh("'%s/" TESTLIB_SIM_NODE "' '%s/config/%s' %s --set run.id=%s --seed 9 "
               "--cycles %d --quiet "
               "--lcm-url 'file://%s.lcmlog?mode=w' --checkpoint-out '%s.ckpt'",
               B, S, config, sets, name, k, half, half);
  int rc3 = sh("'%s/" TESTLIB_SIM_NODE "' --resume '%s.ckpt' --cycles %d --quiet "
               "--lcm-url 'file://%s.lcmlog?mode=w' --checkpoint-out '%s.ckpt'",
               B, half, n, res, res);
  if (!CHECK(rc1 == 0 && rc2 == 0 && rc3 == 0, "%s: runs (%d, %d, %d)", name, rc1, rc2, rc3))
    return;
  char p[400], err[600];
  epi_checkpoint a, b;
  snprintf(p, sizeof p, "%s.ckpt", full);
  int ra = epi_checkpoint_read(p, &a, err, sizeof err);
  CHECK(ra == 0, "%s: %s", name, err);
  snprintf(p, sizeof p, "%s.ckpt", res);
  int rb = epi_checkpoint_read(p, &b, err, sizeof err);
  CHECK(rb == 0, "%s: %s", name, err);
  if (!ra && !rb) {
    CHECK(a.cycle == n && b.cycle == n, "%s: both at cycle %d (%lld, %lld)", name, n,
          (long long)a.cycle, (long long)b.cycle);
    CHECK(!strcmp(a.config_yaml, b.config_yaml), "%s: same configuration", name);
    CHECK(!strcmp(a.run_id, b.run_id) && a.revision == b.revision, "%s: run id, revision", name);
    CHECK_EQ_INT(a.seq_state, b.seq_state, "%s: STATE sequence continues", name);
    /* the first part's end-of-run PARAMS (io/end_of_run.h) and the resumed one's start */
    CHECK_EQ_INT(a.seq_params + 2, b.seq_params,
                 "%s: PARAMS announced once more at the first part's end and once on resume", name);
    CHECK(!memcmp(&a.stats, &b.stats, sizeof a.stats), "%s: MC statistics", name);
    CHECK(!memcmp(&a.mc_opts, &b.mc_opts, sizeof a.mc_opts), "%s: MC options", name);
    CHECK(arrays_equal(a.mesh, b.mesh), "%s: mesh and its cache bit for bit", name);
    CHECK(!a.sub == !b.sub, "%s: basal layer in both", name);
    if (a.sub && b.sub)
      CHECK(!memcmp(epi_substrate_rays(a.sub), epi_substrate_rays(b.sub),
                    a.mesh->nc * (size_t)epi_substrate_m(a.sub) * sizeof(double)) &&
                !memcmp(a.traction_x, b.traction_x, a.mesh->nc * sizeof(double)),
            "%s: rays and tractions bit for bit", name);
    CHECK(!memcmp(gsl_rng_state(a.rng), gsl_rng_state(b.rng), gsl_rng_size(a.rng)),
          "%s: generator state", name);
  }
  if (!ra) epi_checkpoint_release(&a);
  if (!rb) epi_checkpoint_release(&b);

  states F, R;
  memset(&F, 0, sizeof F);
  memset(&R, 0, sizeof R);
  snprintf(p, sizeof p, "%s.lcmlog", full);
  netns_log_each(p, "EPI_STATE", on_state, &F);
  snprintf(p, sizeof p, "%s.lcmlog", res);
  netns_log_each(p, "EPI_STATE", on_state, &R);
  int off = -1;
  for (int i = 0; i < F.n; i++)
    if (R.n && F.cycle[i] == R.cycle[0]) off = i;
  int same = off >= 0 && F.n - off == R.n && R.n > 0;
  for (int i = 0; same && i < R.n; i++)
    same = F.len[off + i] == R.len[i] && !memcmp(F.bytes[off + i], R.bytes[i], (size_t)R.len[i]);
  CHECK(same, "%s: the %d states after cycle %d identical to the single run's (seq included)",
        name, R.n, k);
  CHECK(F.first == 0 && R.first == R.seq0 && R.seq0 > 0,
        "%s: seq_first is 0 for the single run, the resumed process's first seq (%lld) for it "
        "(got %lld and %lld)", name, R.seq0, F.first, R.first);
  CHECK(strlen(R.inst) == 16 && strcmp(F.inst, R.inst) != 0,
        "%s: the resumed process has a new instance (%s, single run %s)", name, R.inst, F.inst);
  for (int i = 0; i < F.n; i++) free(F.bytes[i]);
  for (int i = 0; i < R.n; i++) free(R.bytes[i]);
}

int main(void)
{
  B = getenv("EPI_BUILD_DIR");
  S = getenv("EPI_SOURCE_DIR");
  if (!B || !S) {
    fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n");
    return 1;
  }
  snprintf(T, sizeof T, "/tmp/test_checkpoint.%d", (int)getpid());
  mkdir(T, 0777);
  round_trip();
  split_run("island", "island.yaml", "--set scene.radius=4 --set run.publish_every=10", 130, 300);
  split_run("confluent", "confluent.yaml",
            "--set scene.nx=8 --set scene.ny=8 --set run.publish_every=10 "
            "--set 'scene.overrides=[]' --set scene.overrides.0.center=4 "
            "--set scene.overrides.0.K_scale=1.2",
            170, 400);
  /* stopped in the middle of an annealing schedule: chi depends on the cycle */
  split_run("annealed", "hexagonal_order.yaml",
            "--set scene.nx=6 --set scene.ny=6 --set run.publish_every=10 "
            "--set run.anneal_cycles=300 --set run.anneal_chi=0.1",
            150, 400);
  split_run("expanding", "expanding_island.yaml",
            "--set scene.nx=6 --set scene.release_cycle=100 --set run.publish_every=10", 60, 250);
  /* the other generator (run.rng; the checkpoint stores its type and state) */
  split_run("mt19937", "confluent.yaml",
            "--set scene.nx=6 --set scene.ny=6 --set run.publish_every=10 --set run.rng=mt19937",
            110, 260);

  /* refusals */
  char cmd[1200], out[4096];
  snprintf(cmd, sizeof cmd, "'%s/" TESTLIB_SIM_NODE "' --resume '%s/island_half.ckpt' "
           "--set scene.radius=5 --quiet --lcm-url 'file://%s/x.lcmlog?mode=w' 2>&1", B, T, T);
  CHECK(netns_run(cmd, out, sizeof out) == 2 && strstr(out, "fixed by the checkpoint"),
        "--resume with --set scene.radius refused: %s", out);
  snprintf(cmd, sizeof cmd,
           "'%s/" TESTLIB_SIM_NODE "' --resume '%s/island_half.ckpt' --seed 4 --quiet 2>&1",
           B, T);
  CHECK(netns_run(cmd, out, sizeof out) == 2 && strstr(out, "--seed"),
        "--resume with --seed refused: %s", out);
  snprintf(cmd, sizeof cmd, "'%s/" TESTLIB_SIM_NODE "' --resume '%s/bad1.ckpt' --quiet 2>&1", B, T);
  CHECK(netns_run(cmd, out, sizeof out) == 2 && strstr(out, "checksum"),
        "--resume of a damaged file refused: %s", out);

  testlib_scratch_done(T);
  return testlib_summary();
}
