/* test_fuzz_decode.c - issue 9, item 3: fuzzing what the bus delivers, for a bounded time.
 *
 * Targets, each fed mutations of real encodings (an island with its basal layer and
 * contours, PARAMS with its config_yaml, CONTROL and REPLY requests):
 *   STATE   io/msg_decode -> io/state_msg (epi_state_msg_to_mesh) -> epi_mesh_check ->
 *           epi_rows_compute, and in the end analysis_node itself on a log of the mutants;
 *   PARAMS  io/msg_decode -> the config_yaml through io/config (load, then finalize);
 *   CONTROL, REPLY  io/msg_decode;
 *   CHECKPOINT  io/checkpoint (epi_checkpoint_decode: fingerprint, version, checksum, wire
 *           check, lcm-gen's decoder, every field's check, epi_mesh_check) on a checkpoint of
 *           the same island with its substrate, its bytes mutated and, in half of the inputs,
 *           the checksum made right again so that the mutant reaches the checks behind it.
 *   PROFILE io/msg_decode (version 3, and version 2 through the conversion) -> every column
 *           and scalar by name (io/profile_msg.h).
 * Mutations are of two kinds: bytes (flips, truncation, a length field set to -1, 0, huge,
 * extra bytes), and geometry - the message decoded, one field changed consistently and
 * encoded again, so that it passes the wire check and reaches the code behind it: a vertex
 * index out of range or negative, a ring of 0, 2 or 100 sides, ring offsets shifted or
 * negative, rings reversed or rotated, vertices NaN, infinite, 1e308 or merged, the box 0,
 * negative or NaN, boundary 7, nb / m / ncontour out of step, J and K negative or NaN,
 * counts nc / nv / ring_len set to 0 or larger than the arrays (the generated encoder takes
 * the counts as given, so the arrays are re-sized to match).
 * Nothing may crash, hang or (in the sanitizer build) report; analysis_node must exit 0 or 3.
 * Run for EPI_FUZZ_SECONDS per target (default 2; scripts/test.sh's sanitizer build: 20),
 * seeded by EPI_FUZZ_SEED (default fixed, printed).  Every input that ever crashed is kept
 * in tests/data/fuzz/ (TARGET-NAME.bin) and replayed first, and every log that broke
 * analysis_node (NAME.eventlog, an LCM log) is analysed again; on a crash the input being tried is
 * written to $T/last_input by a signal handler, to be kept there.  Found so far:
 * analysis-instance-utf8.eventlog, a PARAMS whose instance is not UTF-8: summary.yaml failed
 * (exit 1) and, with a garbage event on the stack, libyaml freed it twice (io/yaml_out.c
 * now checks every event it makes; analysis_node escapes bus text as \xNN).
 */
#include <math.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <sys/wait.h>

#include "checkpoint.h"
#include "config.h"
#include "epi_control_t.h"
#include "epi_params_t.h"
#include "epi_profile_v2_t.h"
#include "epi_reply_t.h"
#include "epi_state_t.h"
#include "log_writer.h"
#include "msg_decode.h"
#include "profile_msg.h"
#include "netns_util.h"
#include "rows.h"
#include "scene.h"
#include "state_msg.h"
#include "substrate.h"
#include "testlib.h"

static uint64_t rs;
static uint64_t rnd(void)
{
  rs ^= rs << 13;
  rs ^= rs >> 7;
  rs ^= rs << 17;
  return rs;
}
static uint64_t below(uint64_t n) { return n ? rnd() % n : 0; }

/* The input being tried; written out by the crash handler only (a file per input would
 * cost more than the decoding). */
static char last_input[400];
static const void *cur_p;
static size_t cur_n;
static void keep_input(const void *p, size_t n)
{
  cur_p = p;
  cur_n = n;
}

static void on_crash(int sig)
{
  int fd = open(last_input, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (cur_p && write(fd, cur_p, cur_n) < 0) sig = sig; /* nothing more can be done here */
    close(fd);
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

/* ---- byte-level mutation ------------------------------------------------------------- */

static size_t mutate_bytes(unsigned char *buf, size_t n, size_t cap)
{
  switch (below(5)) {
  case 0: /* flips */
    for (int k = 0, f = 1 + (int)below(8); k < f && n; k++) buf[below(n)] ^= (unsigned char)(1u << below(8));
    return n;
  case 1: /* truncated */
    return below(n + 1);
  case 2: { /* a 32-bit big-endian length somewhere set to a bad value */
    if (n < 12) return n;
    static const int32_t bad[] = {-1, 0, 0x7fffffff, 0x40000000, 100000, -2147483647 - 1};
    size_t at = 8 + below(n - 11);
    int32_t v = bad[below(6)];
    for (int b = 0; b < 4; b++) buf[at + b] = (unsigned char)((uint32_t)v >> (24 - 8 * b));
    return n;
  }
  case 3: /* extra bytes */
    while (n < cap && below(4)) buf[n++] = (unsigned char)rnd();
    return n;
  default: /* a run of random bytes */
    for (size_t k = below(n), e = k + below(64); k < e && k < n; k++) buf[k] = (unsigned char)rnd();
    return n;
  }
}

/* ---- geometry-level mutation of a state ------------------------------------------------ */

static const double weird[] = {NAN, INFINITY, -INFINITY, 1e308, -1e308, 0.0, -0.0, 1e-320, 5e5};

/* A fresh array of n doubles: the first min(n, old_n) of old, the rest weird. */
static double *resized(const double *old, int32_t old_n, int32_t n)
{
  double *v = malloc((size_t)(n > 0 ? n : 1) * sizeof *v);
  for (int32_t i = 0; i < n; i++) v[i] = i < old_n ? old[i] : weird[below(9)];
  return v;
}

/* m is a decoded copy; arrays it replaces are malloc'ed and remembered in o (freed by the
 * caller, who cleans up the decoder's own arrays from a copy of m made before). */
typedef struct {
  void *p[32];
  int n;
} owned;
static void *own(owned *o, void *p)
{
  if (o->n < 32) o->p[o->n++] = p;
  return p;
}

static void mutate_state(epi_state_t *m, owned *o)
{
  const int32_t nv = m->nv, nc = m->nc;
  switch (below(14)) {
  case 0: if (m->ring_len) m->ring[below((uint64_t)m->ring_len)] = (int32_t)(below(3) ? nv + (int32_t)below(5) : -1 - (int32_t)below(5)); break;
  case 1: if (nc) m->cell_nv[below((uint64_t)nc)] = (int16_t)(below(2) ? below(3) : 100); break;
  case 2: if (nc) m->ring_offset[below((uint64_t)nc)] += below(2) ? -(int32_t)below(1000) - 1 : (int32_t)below(1000) + 1; break;
  case 3: { /* reverse or rotate one ring */
    if (!nc) break;
    int c = (int)below((uint64_t)nc);
    int n = m->cell_nv[c];
    if (m->ring_offset[c] < 0 || n < 0 || (int64_t)m->ring_offset[c] + n > m->ring_len) break;
    int32_t *r = m->ring + m->ring_offset[c];
    if (below(2))
      for (int a = 0, b = n - 1; a < b; a++, b--) { int32_t t = r[a]; r[a] = r[b]; r[b] = t; }
    else if (n > 1) { int32_t t = r[0]; memmove(r, r + 1, (size_t)(n - 1) * sizeof *r); r[n - 1] = t; }
    break;
  }
  case 4: if (nv) { double *v = below(2) ? m->vx : m->vy; v[below((uint64_t)nv)] = weird[below(9)]; } break;
  case 5: if (nv > 1) { int a = (int)below((uint64_t)nv), b = (int)below((uint64_t)nv); m->vx[a] = m->vx[b]; m->vy[a] = m->vy[b]; } break;
  case 6: m->box_lx = weird[below(9)], m->box_ly = below(2) ? weird[below(9)] : -m->box_ly; break;
  case 7: m->boundary = (int8_t)(below(2) ? 7 : (int)below(3)); break;
  case 8: if (nc) { double *v = below(2) ? m->J : m->K; v[below((uint64_t)nc)] = below(2) ? -1.0 : weird[below(9)]; } break;
  case 9: { /* nb out of step with nc (arrays re-sized to the new count) */
    int32_t nb = below(2) ? nc - 1 : nc + 1 + (int32_t)below(10);
    if (nb < 0) nb = 0;
    m->basal_x = own(o, resized(m->basal_x, m->nb, nb));
    m->basal_y = own(o, resized(m->basal_y, m->nb, nb));
    m->traction_x = own(o, resized(m->traction_x, m->nb, nb));
    m->traction_y = own(o, resized(m->traction_y, m->nb, nb));
    m->nb = nb;
    break;
  }
  case 10: { /* contours out of step */
    int32_t n = (int32_t)below(2000);
    float *v = own(o, malloc((size_t)(n ? n : 1) * sizeof *v));
    for (int32_t i = 0; i < n; i++) v[i] = i < m->ncontour ? m->contour[i] : (float)weird[below(9)];
    m->contour = v;
    m->ncontour = n;
    if (below(2)) m->m = (int32_t)below(3) - 1;
    break;
  }
  case 11: { /* nv larger or smaller than the rings need */
    int32_t n = below(2) ? (int32_t)below((uint64_t)nv + 1) : nv + 1 + (int32_t)below(50);
    m->vx = own(o, resized(m->vx, nv, n));
    m->vy = own(o, resized(m->vy, nv, n));
    m->nv = n;
    break;
  }
  case 12: { /* nc smaller (the per-cell arrays keep their first nc entries) */
    m->nc = (int32_t)below((uint64_t)nc + 1);
    if (m->nb > m->nc) m->nb = m->nc; /* counts never above the arrays' lengths */
    int64_t want = (int64_t)m->nc * m->m;
    if (want >= 0 && want < m->ncontour) m->ncontour = (int32_t)want;
    break;
  }
  default: /* ring_len shorter than the rings */
    m->ring_len = (int32_t)below((uint64_t)m->ring_len + 1);
    break;
  }
}

/* ---- the targets ---------------------------------------------------------------------- */

static epi_params P;

static void try_state(const unsigned char *buf, size_t n)
{
  keep_input(buf, n);
  epi_state_t m;
  char err[600];
  if (epi_msg_decode_state(buf, n, &m, NULL, err, sizeof err)) return;
  epi_mesh *mesh = epi_state_msg_to_mesh(&m, &P, err, sizeof err);
  if (mesh) {
    epi_mesh_check(mesh, err, sizeof err);
    epi_rows *r = epi_rows_alloc(mesh->nc);
    if (r) epi_rows_compute(r, mesh);
    epi_rows_free(r);
    epi_mesh_free(mesh);
  }
  epi_state_t_decode_cleanup(&m);
}

static void try_params(const unsigned char *buf, size_t n)
{
  keep_input(buf, n);
  epi_params_t m;
  char err[600];
  if (epi_msg_decode_params(buf, n, &m, NULL, err, sizeof err)) return;
  epi_config *cfg = malloc(sizeof *cfg);
  epi_config_init(cfg);
  if (epi_config_load_string(cfg, m.config_yaml, "PARAMS config_yaml", err, sizeof err) == 0)
    epi_config_finalize(cfg, err, sizeof err);
  free(cfg);
  epi_params_t_decode_cleanup(&m);
}

static void try_control(const unsigned char *buf, size_t n)
{
  keep_input(buf, n);
  epi_control_t m;
  if (epi_msg_decode_control(buf, n, &m, NULL, NULL, 0) == 0) epi_control_t_decode_cleanup(&m);
}

static void try_reply(const unsigned char *buf, size_t n)
{
  keep_input(buf, n);
  epi_reply_t m;
  if (epi_msg_decode_reply(buf, n, &m, NULL, NULL, 0) == 0) epi_reply_t_decode_cleanup(&m);
}

static void try_checkpoint(const unsigned char *buf, size_t n)
{
  keep_input(buf, n);
  epi_checkpoint ck;
  char err[600];
  if (epi_checkpoint_decode(buf, n, "fuzz", &ck, err, sizeof err) == 0) epi_checkpoint_release(&ck);
}

static volatile double keep_sum; /* what try_profile read, so that the reads are not elided */

static void try_profile(const unsigned char *buf, size_t n)
{
  keep_input(buf, n);
  epi_profile_t m;
  if (epi_msg_decode_profile(buf, n, &m, NULL, NULL, 0) != 0) return;
  double sum = 0.0, x;
  for (int32_t c = 0; c < m.ncols; c++) {
    const double *v = epi_profile_msg_column(&m, m.column[c]);
    for (int32_t r = 0; v && r < m.nrows; r++) sum += v[r];
  }
  for (int32_t i = 0; i < m.n; i++) sum += epi_profile_msg_scalar(&m, m.name[i], &x) == 0 ? x : 0.0;
  keep_sum += sum; /* the reads happen */
  epi_profile_t_decode_cleanup(&m);
}

/* YAML text mutations of the config inside PARAMS: keys, values and structure. */
static char *mutate_yaml(const char *y)
{
  static const char *ins[] = {"\n  K: nan\n", "\n  J: 1e400\n", "\nscene:\n  nx: 10000\n  ny: 10000\n",
                              ": [", "{{{{", "\n- - - -\n", "\n&a [*a]\n", "\t", "\nparams: 7\n",
                              "\nrun:\n  cycles: -1\n", "\"\\u0000\"", "\n  m: 1024\n"};
  size_t n = strlen(y);
  const char *s = ins[below(12)];
  size_t at = below(n + 1), sl = strlen(s);
  char *out = malloc(n + sl + 1);
  memcpy(out, y, at);
  memcpy(out + at, s, sl);
  memcpy(out + at + sl, y + at, n - at + 1);
  return out;
}

typedef struct {
  const char *name;
  void (*fn)(const unsigned char *, size_t);
} target;

static long replay_kept(const char *dir, const target *t, int nt)
{
  DIR *d = opendir(dir);
  long n = 0;
  struct dirent *e;
  while (d && (e = readdir(d))) {
    for (int i = 0; i < nt; i++) {
      size_t l = strlen(t[i].name);
      if (strncmp(e->d_name, t[i].name, l) || e->d_name[l] != '-') continue;
      char path[1200];
      snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
      FILE *f = fopen(path, "rb");
      if (!f) continue;
      static unsigned char buf[1 << 20];
      size_t len = fread(buf, 1, sizeof buf, f);
      fclose(f);
      t[i].fn(buf, len);
      n++;
    }
  }
  if (d) closedir(d);
  return n;
}

/* analysis_node on the log: it must end normally (0, or 3 for input errors) with no
 * sanitizer report, and its summary.yaml must be there (a failed write is exit 1). */
static void analyse(const char *B, const char *log, const char *T, const char *what)
{
  char cmd[2400], anout[500];
  snprintf(anout, sizeof anout, "%s/an.out", T);
  snprintf(cmd, sizeof cmd, "'%s/analysis_node' --lcm-url 'file://%s?mode=r&speed=0' --out '%s/an' >'%s' 2>&1",
           B, log, T, anout);
  int rc = netns_run(cmd, NULL, 0);
  FILE *f = fopen(anout, "r");
  static char out[1 << 16];
  size_t on = f ? fread(out, 1, sizeof out - 1, f) : 0;
  out[on] = 0;
  if (f) fclose(f);
  const char *last = on > 300 ? out + on - 300 : out;
  CHECK(rc == 0 || rc == 3, "analysis_node on %s exits 0 or 3 (got %d): ...%s", what, rc, last);
  CHECK(!strstr(out, "runtime error") && !strstr(out, "Sanitizer"), "%s: no sanitizer report", what);
}

static unsigned char *encode_state(const epi_state_t *m, size_t *n)
{
  int len = epi_state_t_encoded_size(m);
  unsigned char *b = malloc((size_t)len + 4096);
  *n = (size_t)epi_state_t_encode(b, 0, len, m);
  return b;
}

int main(void)
{
  const char *B = getenv("EPI_BUILD_DIR"), *S = getenv("EPI_SOURCE_DIR");
  if (!B || !S) return fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n"), 1;
  double seconds = getenv("EPI_FUZZ_SECONDS") ? atof(getenv("EPI_FUZZ_SECONDS")) : 2.0;
  rs = getenv("EPI_FUZZ_SEED") ? strtoull(getenv("EPI_FUZZ_SEED"), NULL, 0) : 0x9e3779b97f4a7c15ull;
  if (!rs) rs = 1;
  testlib_note("seed %llu, %.1f s per target", (unsigned long long)rs, seconds);
  char T[] = "/tmp/test_fuzz_decode.XXXXXX";
  if (!mkdtemp(T)) return 1;
  snprintf(last_input, sizeof last_input, "%s/last_input", T);
  testlib_note("on a crash the input is in %s: keep it as tests/data/fuzz/TARGET-NAME.bin",
               last_input);
  int sigs[] = {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL};
  for (size_t i = 0; i < sizeof sigs / sizeof *sigs; i++) signal(sigs[i], on_crash);

  /* the real encodings mutated: an island with basal layer and contours */
  P = (epi_params){.J = 0.375, .K = 0.45, .lambda = 1, .a0 = 1, .m = 16};
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_ISLAND;
  sc.radius = 3;
  char err[600];
  epi_mesh *mesh = epi_scene_build(&sc, &P, err, sizeof err);
  if (!CHECK(mesh && epi_mesh_basal_alloc(mesh) == 0, "scene: %s", err)) return testlib_summary();
  for (size_t c = 0; c < mesh->nc; c++) mesh->bx[c] = mesh->cell[c].ax, mesh->by[c] = mesh->cell[c].ay;
  epi_substrate *sub = epi_substrate_alloc(mesh->nc, P.m);
  epi_state_t st;
  epi_state_msg_fill(&st, mesh, sub, 1, "FUZZ", 1, 10, 0, 1.0);
  st.instance = "0123456789abcdef";
  size_t st_n;
  unsigned char *st_enc = encode_state(&st, &st_n);
  epi_state_msg_release(&st);

  epi_config *cfg = malloc(sizeof *cfg);
  epi_config_init(cfg);
  char path[400];
  snprintf(path, sizeof path, "%s/config/island.yaml", S);
  CHECK(epi_config_load_file(cfg, path, err, sizeof err) == 0, "%s", err);
  char *yaml = epi_config_to_yaml(cfg, err, sizeof err);
  free(cfg);
  char *names[] = {"params.K", "params.J"};
  double values[] = {0.45, 0.375};
  epi_params_t pm = {0, "FUZZ", "0123456789abcdef", 0, 0, 0, 2, names, values, yaml};
  epi_control_t cm = {0, "FUZZ", "0123456789abcdef", 1, 7, "fuzz", "set", "params.K", "0.3", 4, "x.ckpt"};
  double rv[] = {1.0};
  epi_reply_t rm = {0, "FUZZ", "0123456789abcdef", 1, 7, "fuzz", 1, "ok", 0, 10, 0, 1, names, rv};

  /* PROFILE of versions 3 and 2 (what analysis_node and the one before it published) */
  char *pcol[3] = {"n_cells", "traction", "traction_sem"}, *pu[3] = {"count", "force", "force"};
  double pval[6] = {5, 3, 1e-3, 2e-3, 1e-4, NAN}, psc[2] = {0.4, 0.01}, pa[2] = {1, 2};
  char *pname[2] = {"mean_tension", "mean_tension_sem"};
  epi_profile_t pf = {0, "FUZZ", "0123456789abcdef", 1, 7, 3, 0, 2, 3, pcol, pu, 6, pval, 2, pname, pu, psc};
  int32_t pn[2] = {5, 3};
  epi_profile_v2_t pf2 = {0, "FUZZ", "0123456789abcdef", 1, 7, 3, 2, pn, pa, pa, pa, pa, pa, pa, pa, pa,
                          pa, pa, pa, pn, 0.1, 0.2, 0.3, 0.4, 0.5, 6, 2, pa, pa, pa, pa};

  const target targets[] = {{"STATE", try_state}, {"PARAMS", try_params},
                            {"CONTROL", try_control}, {"REPLY", try_reply},
                            {"PROFILE", try_profile}, {"CHECKPOINT", try_checkpoint}};
  enum { NT = sizeof targets / sizeof *targets };
  char kept[600];
  snprintf(kept, sizeof kept, "%s/tests/data/fuzz", S);
  long nk = replay_kept(kept, targets, NT);
  testlib_note("replayed %ld kept inputs from tests/data/fuzz", nk);

  static unsigned char buf[1 << 21];
  long counts[NT] = {0};
  /* a checkpoint of the island (its substrate, a used generator), as a file holds it */
  unsigned char *ck_enc = NULL;
  size_t ck_n = 0;
  {
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    epi_checkpoint ck;
    memset(&ck, 0, sizeof ck);
    ck.config_yaml = yaml;
    snprintf(ck.run_id, sizeof ck.run_id, "FUZZ");
    epi_mc_opts_set_defaults(&ck.mc_opts);
    ck.n_overrides = 1;
    ck.override_n[0] = 2;
    ck.override_cells[0][1] = 3;
    ck.mesh = mesh;
    ck.sub = sub;
    ck.rng = rng;
    char ckp[400];
    snprintf(ckp, sizeof ckp, "%s/f.ckpt", T);
    CHECK(epi_checkpoint_write(ckp, &ck, &ck_n, err, sizeof err) == 0, "checkpoint: %s", err);
    FILE *f = fopen(ckp, "rb");
    ck_enc = malloc(ck_n);
    CHECK(f && ck_enc && fread(ck_enc, 1, ck_n, f) == ck_n, "read %s", ckp);
    if (f) fclose(f);
    gsl_rng_free(rng);
    epi_checkpoint back;
    CHECK(epi_checkpoint_decode(ck_enc, ck_n, ckp, &back, err, sizeof err) == 0,
          "the unmutated checkpoint decodes: %s", err);
    epi_checkpoint_release(&back);
  }
  char logp[400];
  snprintf(logp, sizeof logp, "%s/mutants.lcmlog", T);
  epi_log_writer *lw = epi_log_writer_open(logp, err, sizeof err);
  {
    int n = epi_params_t_encoded_size(&pm);
    epi_params_t_encode(buf, 0, n, &pm);
    epi_log_writer_write(lw, "EPI_PARAMS", buf, (size_t)n, 0, err, sizeof err);
  }
  for (int t = 0; t < NT; t++) {
    double end = netns_now() + seconds;
    while (netns_now() < end) {
      size_t n = 0;
      if (t == 0) {
        epi_state_t m;
        if (below(3)) { /* geometry: decode, change, encode */
          epi_state_t_decode(st_enc, 0, (int)st_n, &m);
          epi_state_t orig = m; /* the decoder's arrays and counts, for its cleanup */
          owned o = {{0}, 0};
          for (int k = 0, nm = 1 + (int)below(3); k < nm; k++) mutate_state(&m, &o);
          m.seq = counts[0] + 2;
          int len = epi_state_t_encoded_size(&m);
          if (len > 0 && (size_t)len <= sizeof buf) n = (size_t)epi_state_t_encode(buf, 0, len, &m);
          for (int k = 0; k < o.n; k++) free(o.p[k]);
          epi_state_t_decode_cleanup(&orig);
        } else {
          memcpy(buf, st_enc, st_n);
          n = mutate_bytes(buf, st_n, sizeof buf);
        }
        if (n && counts[0] % 4 == 0) epi_log_writer_write(lw, "EPI_STATE", buf, n, 0, err, sizeof err);
        try_state(buf, n);
      } else if (t == 1) {
        epi_params_t m = pm;
        char *y = NULL;
        if (below(2)) m.config_yaml = y = mutate_yaml(yaml);
        int len = epi_params_t_encoded_size(&m);
        n = (size_t)epi_params_t_encode(buf, 0, len, &m);
        free(y);
        if (below(2)) n = mutate_bytes(buf, n, sizeof buf);
        if (counts[1] % 8 == 0) epi_log_writer_write(lw, "EPI_PARAMS", buf, n, 0, err, sizeof err);
        try_params(buf, n);
      } else if (t == 2) {
        int len = epi_control_t_encoded_size(&cm);
        n = mutate_bytes(buf, (size_t)epi_control_t_encode(buf, 0, len, &cm), sizeof buf);
        try_control(buf, n);
      } else if (t == 3) {
        int len = epi_reply_t_encoded_size(&rm);
        n = mutate_bytes(buf, (size_t)epi_reply_t_encode(buf, 0, len, &rm), sizeof buf);
        try_reply(buf, n);
      } else if (t == 4 && below(2)) {
        int len = epi_profile_t_encoded_size(&pf);
        n = mutate_bytes(buf, (size_t)epi_profile_t_encode(buf, 0, len, &pf), sizeof buf);
        try_profile(buf, n);
      } else if (t == 4) {
        int len = epi_profile_v2_t_encoded_size(&pf2);
        n = mutate_bytes(buf, (size_t)epi_profile_v2_t_encode(buf, 0, len, &pf2), sizeof buf);
        try_profile(buf, n);
      } else {
        memcpy(buf, ck_enc, ck_n);
        n = mutate_bytes(buf, ck_n, sizeof buf);
        if (n >= 8 && below(2)) { /* past the checksum, to the checks behind it */
          uint64_t sum = epi_checkpoint_checksum(buf, n);
          for (int i = 0; i < 8; i++) buf[n - 1 - i] = (unsigned char)(sum >> (8 * i));
        }
        try_checkpoint(buf, n);
      }
      counts[t]++;
    }
  }
  CHECK(epi_log_writer_close(lw, err, sizeof err) == 0, "%s", err);
  testlib_note("inputs: STATE %ld, PARAMS %ld, CONTROL %ld, REPLY %ld, PROFILE %ld, CHECKPOINT %ld",
               counts[0], counts[1], counts[2], counts[3], counts[4], counts[5]);
  for (int t = 0; t < NT; t++) CHECK(counts[t] > 100, "%s: more than 100 inputs (%ld)", targets[t].name, counts[t]);

  /* analysis_node on a log of the mutants, and on the logs that once broke it */
  analyse(B, logp, T, "mutants");
  DIR *d = opendir(kept);
  struct dirent *e;
  while (d && (e = readdir(d))) {
    size_t l = strlen(e->d_name);
    if (l < 9 || strcmp(e->d_name + l - 9, ".eventlog")) continue; /* *.lcmlog is git-ignored */
    char p[1200];
    snprintf(p, sizeof p, "%s/%s", kept, e->d_name);
    analyse(B, p, T, e->d_name);
  }
  if (d) closedir(d);

  epi_substrate_free(sub);
  epi_mesh_free(mesh);
  free(st_enc);
  free(ck_enc);
  free(yaml);
  testlib_scratch_done(T);
  return testlib_summary();
}
