/* test_wire_check.c - io/wire_check layouts agree with the lcm-gen encodings of every
 * project type (a type changed in lcmtypes/ without its layout fails here), and damaged
 * encodings are refused: every truncation, a negative or huge string length, a string
 * without its NUL, a negative array length, the wrong fingerprint.  The same for the v1
 * types that old logs hold (lcmtypes/legacy/). */
#include <stdlib.h>
#include <string.h>

#include "epi_control_t.h"
#include "epi_params_t.h"
#include "epi_profile_t.h"
#include "epi_profile_v1_t.h"
#include "epi_profile_v2_t.h"
#include "epi_reply_t.h"
#include "epi_state_t.h"
#include "epi_control_v1_t.h"
#include "epi_params_v1_t.h"
#include "epi_reply_v1_t.h"
#include "epi_state_v1_t.h"
#include <dirent.h>
#include <stdio.h>

#include "testlib.h"
#include "wire_check.h"

/* ---- every generated layout against lcm-gen's own code ------------------------------ */

typedef struct {
  unsigned char *p;
  size_t n, cap;
} bytes;

static void put_be(bytes *b, uint64_t v, int size)
{
  if (b->n + (size_t)size > b->cap) {
    b->cap = 2 * (b->n + (size_t)size) + 256;
    b->p = realloc(b->p, b->cap);
  }
  for (int i = size - 1; i >= 0; i--) b->p[b->n++] = (unsigned char)(v >> (8 * i));
}

/* An encoding of `layout` built from the layout alone, with lengths 0..3 (seed-dependent),
 * strings of 0..5 letters and small finite numbers: if the layout is wrong about a field,
 * lcm-gen's decoder reads something else, and the checks of wire_types() see it. */
static void synthesize(const char *layout, int64_t hash, unsigned seed, bytes *b)
{
  char names[32][40];
  int64_t vals[32];
  int nn = 0;
  b->n = 0;
  put_be(b, (uint64_t)hash, 8);
  char buf[2048];
  snprintf(buf, sizeof buf, "%s", layout);
  /* The layout is parsed here on its own, not with io/wire_check.c's parser: the encodings
   * must not share a parsing bug with the checker they test. */
  for (char *save = NULL, *tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
    char *br = strchr(tok, '['), *colon = strchr(tok, ':');
    if (br) *br = 0;
    if (colon && (!br || colon < br)) *colon = 0;
    else colon = NULL;
    int64_t count = 1;
    for (char *d = br; d;) {
      char *end = strchr(d + 1, ']');
      *end = 0;
      int64_t dim = -1;
      if (d[1] >= '0' && d[1] <= '9') dim = atoll(d + 1);
      for (int k = 0; k < nn; k++)
        if (!strcmp(names[k], d + 1)) dim = vals[k];
      count *= dim;
      d = end[1] == '[' ? end + 1 : NULL;
    }
    int size = !strcmp(tok, "i8") || !strcmp(tok, "bool") ? 1 : !strcmp(tok, "i16") ? 2
             : !strcmp(tok, "i32") || !strcmp(tok, "f32")  ? 4 : !strcmp(tok, "str") ? 0 : 8;
    for (int64_t e = 0; e < count; e++) {
      seed = seed * 1103515245u + 12345u;
      unsigned r = (seed >> 16) & 0x7fff;
      if (colon) { /* a length: remembered for the arrays after it */
        snprintf(names[nn], sizeof names[nn], "%s", colon + 1);
        vals[nn++] = r % 4;
        put_be(b, r % 4, size);
      } else if (size == 0) {
        int sl = (int)(r % 6);
        put_be(b, (uint64_t)sl + 1, 4);
        for (int q = 0; q < sl; q++) put_be(b, 'a' + (unsigned)q, 1);
        put_be(b, 0, 1);
      } else if (!strcmp(tok, "bool")) {
        put_be(b, r & 1, 1);
      } else if (!strcmp(tok, "f64")) {
        double x = (double)r / 7;
        uint64_t u;
        memcpy(&u, &x, 8);
        put_be(b, u, 8);
      } else if (!strcmp(tok, "f32")) {
        float x = (float)r / 7;
        uint32_t u;
        memcpy(&u, &x, 4);
        put_be(b, u, 4);
      } else {
        put_be(b, r, size);
      }
    }
  }
}

/* Every type of epi_wire_types[] (all of lcmtypes/ and lcmtypes/legacy/, generated at build
 * time): an encoding made from its layout passes the wire check, which measures exactly its
 * length; lcm-gen's decoder reads exactly that many bytes, its size function agrees, and
 * its encoder writes the same bytes back; every truncation is refused. */
static void wire_types(void)
{
  bytes b = {0}, again = {0};
  for (int t = 0; t < epi_wire_ntypes; t++) {
    const epi_wire_type *w = &epi_wire_types[t];
    int ok = 1;
    for (unsigned seed = 1; seed <= 20 && ok; seed++) {
      synthesize(w->layout, w->hash(), seed, &b);
      char err[200] = "";
      size_t used = 0;
      ok &= CHECK(epi_wire_measure(b.p, b.n, w->hash(), w->layout, &used, err, sizeof err) == 0 &&
                      used == b.n, "%s seed %u: wire check passes, %zu of %zu bytes (%s)", w->name,
                  seed, used, b.n, err);
      void *msg = calloc(1, w->size);
      int got = w->decode(b.p, 0, (int)b.n, msg);
      ok &= CHECK(got == (int)b.n, "%s seed %u: lcm-gen decodes %d of %zu bytes", w->name, seed,
                  got, b.n);
      if (got == (int)b.n) {
        int sz = w->encoded_size(msg);
        ok &= CHECK(sz == (int)b.n, "%s seed %u: encoded size %d", w->name, seed, sz);
        if (sz == (int)b.n) {
          again.p = realloc(again.p, b.n);
          ok &= CHECK(w->encode(again.p, 0, (int)b.n, msg) == (int)b.n &&
                          !memcmp(again.p, b.p, b.n), "%s seed %u: re-encoded bytes identical",
                      w->name, seed);
        }
        w->decode_cleanup(msg);
      }
      free(msg);
      int refused = 0;
      for (size_t n = 0; n < b.n; n++)
        refused += epi_wire_check(b.p, n, w->hash(), w->layout, NULL, 0) != 0;
      ok &= CHECK_EQ_INT(refused, (int)b.n, "%s seed %u: every truncation refused", w->name, seed);
    }
  }
  free(b.p);
  free(again.p);

  /* ... and the table has one type per .lcm file: a new file is picked up by the build */
  const char *src = getenv("EPI_SOURCE_DIR");
  if (!CHECK(src != NULL, "EPI_SOURCE_DIR set")) return;
  int files = 0;
  for (int i = 0; i < 2; i++) {
    char dir[600];
    snprintf(dir, sizeof dir, "%s/lcmtypes%s", src, i ? "/legacy" : "");
    DIR *d = opendir(dir);
    if (!CHECK(d != NULL, "open %s", dir)) continue;
    for (struct dirent *e; (e = readdir(d));) {
      size_t l = strlen(e->d_name);
      if (l > 4 && !strcmp(e->d_name + l - 4, ".lcm")) {
        char name[300];
        snprintf(name, sizeof name, "epi.%.*s", (int)(l - 4), e->d_name);
        int found = 0;
        for (int t = 0; t < epi_wire_ntypes; t++) found |= !strcmp(epi_wire_types[t].name, name);
        CHECK(found, "%s/%s: its type %s has a generated layout", dir, e->d_name, name);
        files++;
      }
    }
    closedir(d);
  }
  CHECK_EQ_INT(epi_wire_ntypes, files, "one generated layout per .lcm file");
}

static void check_type(const char *what, unsigned char *buf, int len, int64_t hash,
                       const char *layout, int str_len_at, int arr_len_at)
{
  char err[200];
  CHECK(epi_wire_check(buf, (size_t)len, hash, layout, err, sizeof err) == 0, "%s: valid (%s)",
        what, err);
  int refused = 0;
  for (int n = 0; n < len; n++) refused += epi_wire_check(buf, (size_t)n, hash, layout, NULL, 0) != 0;
  CHECK_EQ_INT(refused, len, "%s: every truncation refused", what);
  CHECK(epi_wire_check(buf, (size_t)len, hash ^ 1, layout, NULL, 0) != 0, "%s: wrong fingerprint", what);
  unsigned char save[4];
  memcpy(save, buf + str_len_at, 4);
  const unsigned char neg[4] = {0xff, 0xff, 0xff, 0xfe}, huge[4] = {0x7f, 0, 0, 0}, zero[4] = {0};
  memcpy(buf + str_len_at, neg, 4);
  CHECK(epi_wire_check(buf, (size_t)len, hash, layout, NULL, 0) != 0, "%s: negative string length", what);
  memcpy(buf + str_len_at, huge, 4);
  CHECK(epi_wire_check(buf, (size_t)len, hash, layout, NULL, 0) != 0, "%s: huge string length", what);
  memcpy(buf + str_len_at, zero, 4);
  CHECK(epi_wire_check(buf, (size_t)len, hash, layout, NULL, 0) != 0, "%s: zero string length", what);
  memcpy(buf + str_len_at, save, 4);
  int sl = (buf[str_len_at] << 24) | (buf[str_len_at + 1] << 16) | (buf[str_len_at + 2] << 8) | buf[str_len_at + 3];
  buf[str_len_at + 4 + sl - 1] = 'x';
  CHECK(epi_wire_check(buf, (size_t)len, hash, layout, NULL, 0) != 0, "%s: unterminated string", what);
  buf[str_len_at + 4 + sl - 1] = 0;
  if (arr_len_at >= 0) {
    memcpy(save, buf + arr_len_at, 4);
    memcpy(buf + arr_len_at, neg, 4);
    CHECK(epi_wire_check(buf, (size_t)len, hash, layout, NULL, 0) != 0, "%s: negative array length", what);
    memcpy(buf + arr_len_at, save, 4);
  }
  CHECK(epi_wire_check(buf, (size_t)len, hash, layout, NULL, 0) == 0, "%s: valid again", what);
}

/* The v2 types (instance after run_id; state_t's counters) and their v1 ancestors
 * (lcmtypes/legacy/), each against its own layout. */
int main(void)
{
  wire_types();
  unsigned char buf[4096];
  char *names[] = {"a", "params.K"};
  double vals[] = {1, 2};
  /* v2: run_id is the first string everywhere: fingerprint (8) + utime (8); then instance */
  epi_control_t c = {1, "run", "0123456789abcdef", 2, 3, "cli", "set", "params.K", "0.3", 4,
                     "/tmp/x"};
  int len = epi_control_t_encode(buf, 0, sizeof buf, &c);
  check_type("control_t", buf, len, __epi_control_t_get_hash(), epi_wire_layout_control, 16, -1);
  check_type("control_t instance", buf, len, __epi_control_t_get_hash(),
             epi_wire_layout_control, 24, -1);

  epi_reply_t r = {1, "run", "abc", 2, 3, "cli", 1, "ok", 4, 5, 0, 2, names, vals};
  len = epi_reply_t_encode(buf, 0, sizeof buf, &r);
  /* n: after utime, run_id(4+4), instance(4+4), seq, request_id, client(4+4), ok,
   * reason(4+3), revision, cycle, paused */
  int n_at = 8 + 8 + 8 + 8 + 8 + 8 + 8 + 1 + 7 + 4 + 8 + 1;
  check_type("reply_t", buf, len, __epi_reply_t_get_hash(), epi_wire_layout_reply, 16, n_at);

  epi_params_t p = {1, "run", "abc", 2, 3, 4, 2, names, vals, "scene: {}\n"};
  len = epi_params_t_encode(buf, 0, sizeof buf, &p);
  check_type("params_t", buf, len, __epi_params_t_get_hash(), epi_wire_layout_params, 16,
             8 + 8 + 8 + 8 + 8 + 8 + 4);

  epi_state_t s;
  memset(&s, 0, sizeof s);
  double vx[3] = {0, 1, 0}, vy[3] = {0, 0, 1}, d1[1] = {0.5};
  int16_t cn[1] = {3};
  int32_t off[1] = {0}, ring[3] = {0, 1, 2};
  float contour[3] = {1, 2, 3};
  char *cnames[2] = {"mc.accepted.split", "mc.t1"};
  int64_t cvals[2] = {7, 3};
/* the fields v1 and v2 share, on a one-triangle tissue */
#define FILL_STATE(x)                                                                      \
  do {                                                                                     \
    (x).run_id = "run";                                                                    \
    (x).nv = 3, (x).vx = vx, (x).vy = vy;                                                  \
    (x).nc = 1, (x).ring_len = 3, (x).cell_nv = cn, (x).ring_offset = off, (x).ring = ring; \
    (x).apical_x = (x).apical_y = (x).area = (x).perimeter = (x).cell_energy = (x).J =     \
        (x).K = d1;                                                                        \
    (x).nb = 1, (x).basal_x = (x).basal_y = (x).traction_x = (x).traction_y = d1;          \
    (x).m = 3, (x).ncontour = 3, (x).contour = contour;                                    \
  } while (0)
  FILL_STATE(s);
  s.instance = "abc";
  s.ncounter = 2, s.counter_name = cnames, s.counter = cvals;
  len = epi_state_t_encode(buf, 0, sizeof buf, &s);
  check_type("state_t", buf, len, __epi_state_t_get_hash(), epi_wire_layout_state, 16,
             8 + 8 + 8 + 8 + 8 + 8 + 4 + 1 + 32);
  /* the counters at the end: ncounter (4), the names (4 + 18, 4 + 6 bytes), the values
   * (2 x 8): the first name's length and ncounter */
  check_type("state_t counters", buf, len, __epi_state_t_get_hash(), epi_wire_layout_state,
             len - 16 - 10 - 22, len - 16 - 10 - 22 - 4);

  /* v1 */
  epi_control_v1_t c1 = {1, "run", 2, 3, "cli", "set", "params.K", "0.3", 4, "/tmp/x"};
  len = epi_control_v1_t_encode(buf, 0, sizeof buf, &c1);
  check_type("control_v1_t", buf, len, __epi_control_v1_t_get_hash(),
             epi_wire_layout_control_v1, 16, -1);
  epi_reply_v1_t r1 = {1, "run", 2, 3, "cli", 1, "ok", 4, 5, 0, 2, names, vals};
  len = epi_reply_v1_t_encode(buf, 0, sizeof buf, &r1);
  check_type("reply_v1_t", buf, len, __epi_reply_v1_t_get_hash(), epi_wire_layout_reply_v1, 16,
             n_at - 8);
  epi_params_v1_t p1 = {1, "run", 2, 3, 4, 2, names, vals, "scene: {}\n"};
  len = epi_params_v1_t_encode(buf, 0, sizeof buf, &p1);
  check_type("params_v1_t", buf, len, __epi_params_v1_t_get_hash(), epi_wire_layout_params_v1,
             16, 8 + 8 + 8 + 8 + 8 + 4);
  epi_state_v1_t s1;
  memset(&s1, 0, sizeof s1);
  FILL_STATE(s1);
  len = epi_state_v1_t_encode(buf, 0, sizeof buf, &s1);
  check_type("state_v1_t", buf, len, __epi_state_v1_t_get_hash(), epi_wire_layout_state_v1, 16,
             8 + 8 + 8 + 8 + 8 + 4 + 1 + 32);

  /* profile_t: v3 (named columns and scalars), v2 (instance; nshape and the Fig. 4e arrays
   * at the end) and v1 */
  {
    int32_t pn[2] = {5, 3};
    double pa[2] = {1, 2}, pv[4] = {1, 2, 3, 4};
    char *cols[2] = {"traction", "traction_sem"}, *units[2] = {"force", "force"};
    char *snames[2] = {"mean_tension", "mean_tension_sem"};
    epi_profile_t pr3 = {1, "run", "abc", 2, 3, 4, 6, 2, 2, cols, units, 4, pv, 2, snames, units, pa};
    len = epi_profile_t_encode(buf, 0, sizeof buf, &pr3);
    /* ncols after utime, run_id (4+4), instance (4+4), seq, cycle, states, dropped, nrows */
    check_type("profile_t", buf, len, __epi_profile_t_get_hash(), epi_wire_layout_profile, 16,
               8 + 8 + 8 + 8 + 8 + 8 + 4 + 8 + 4);
    /* n: the last arrays (2 names of 13 and 17 bytes, 2 units of 6, 2 doubles) and their length */
    check_type("profile_t n", buf, len, __epi_profile_t_get_hash(), epi_wire_layout_profile, 16,
               len - (4 + 13) - (4 + 17) - 2 * (4 + 6) - 2 * 8 - 4);
    epi_profile_v2_t pr = {1, "run", "abc", 2, 3, 4, 2, pn, pa, pa, pa, pa, pa, pa, pa, pa, pa, pa,
                           pa, pn, 0.1, 0.2, 0.3, 0.4, 0.5, 6, 2, pa, pa, pa, pa};
    len = epi_profile_v2_t_encode(buf, 0, sizeof buf, &pr);
    /* nrows after utime, run_id (4+4), instance (4+4), seq, cycle, states */
    check_type("profile_v2_t", buf, len, __epi_profile_v2_t_get_hash(),
               epi_wire_layout_profile_v2, 16, 8 + 8 + 8 + 8 + 8 + 8 + 4);
    /* nshape: the last 4 arrays of 2 doubles and their length */
    check_type("profile_v2_t nshape", buf, len, __epi_profile_v2_t_get_hash(),
               epi_wire_layout_profile_v2, 16, len - 4 * 16 - 4);
    epi_profile_v1_t pr1 = {1, "run", 2, 3, 4, 2, pn, pa, pa, pa, pa, pa, pa, pa, pa, pa, pa,
                            pa, pn, 0.1, 0.2, 0.3, 0.4, 0.5, 6};
    len = epi_profile_v1_t_encode(buf, 0, sizeof buf, &pr1);
    check_type("profile_v1_t", buf, len, __epi_profile_v1_t_get_hash(),
               epi_wire_layout_profile_v1, 16, 8 + 8 + 8 + 8 + 8 + 4);
    CHECK(__epi_profile_v2_t_get_hash() != __epi_profile_v1_t_get_hash() &&
              __epi_profile_t_get_hash() != __epi_profile_v2_t_get_hash() &&
              __epi_profile_t_get_hash() != __epi_profile_v1_t_get_hash(),
          "profile_t's three versions have three fingerprints");
  }

  /* the fingerprints the committed v1 log holds (tests/data/README.md): the legacy
   * structs keep them, and v2 has new ones */
  CHECK(__epi_state_v1_t_get_hash() == (int64_t)0x858c19acfee98ce6ULL,
        "state_v1_t fingerprint 0x%016llx is v1's", (unsigned long long)__epi_state_v1_t_get_hash());
  CHECK(__epi_params_v1_t_get_hash() == (int64_t)0xc4377dbb55f03ee4ULL,
        "params_v1_t fingerprint 0x%016llx is v1's",
        (unsigned long long)__epi_params_v1_t_get_hash());
  CHECK(__epi_state_t_get_hash() != __epi_state_v1_t_get_hash() &&
            __epi_params_t_get_hash() != __epi_params_v1_t_get_hash() &&
            __epi_control_t_get_hash() != __epi_control_v1_t_get_hash() &&
            __epi_reply_t_get_hash() != __epi_reply_v1_t_get_hash(),
        "v2 fingerprints differ from v1's");
  return testlib_summary();
}
