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
#include "testlib.h"
#include "wire_check.h"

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
