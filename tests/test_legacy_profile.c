/* test_legacy_profile.c - PROFILE messages of both versions decode (io/msg_decode.h).
 *
 *  - tests/data/island_r3_profile_v1.lcmlog.v1 holds the version-1 PROFILE messages that
 *    the analysis_node of that time published while analysing island_r3_v1.lcmlog.v1
 *    (tests/data/README.md).  Every one decodes as version 1 with an empty instance and no
 *    Fig. 4e arrays, and the last one (all 11 states) carries the numbers of the v1-era
 *    profile.csv (tests/data/island_r3_v1/profile.csv) to its printed precision.
 *  - A version-2 message round-trips field for field, the Fig. 4e arrays included.
 *  - Damaged or foreign bytes are refused with a reason.
 */
#include <lcm/lcm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "epi_profile_v1_t.h"
#include "msg_decode.h"
#include "testlib.h"

/* Row r (1-based) of the v1-era profile.csv: traction, stress, cos2theta, abscos, tension. */
static int csv_row(const char *path, int r, double v[5])
{
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[4096];
  int k = -1, rc = -1;
  while (fgets(line, sizeof line, f))
    if (k++ == r - 1) {
      double c[13];
      int row, n;
      if (sscanf(line, "%d,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &row, &n, &c[0],
                 &c[1], &c[2], &c[3], &c[4], &c[5], &c[6], &c[7], &c[8], &c[9], &c[10]) == 13) {
        v[0] = c[0], v[1] = c[2], v[2] = c[7], v[3] = c[8], v[4] = c[9];
        rc = 0;
      }
      break;
    }
  fclose(f);
  return rc;
}

static void test_v1_log(const char *src)
{
  char path[4096], csv[4096], err[300];
  snprintf(path, sizeof path, "%s/tests/data/island_r3_profile_v1.lcmlog.v1", src);
  snprintf(csv, sizeof csv, "%s/tests/data/island_r3_v1/profile.csv", src);
  lcm_eventlog_t *log = lcm_eventlog_create(path, "r");
  if (!CHECK(log != NULL, "open %s", path)) return;
  lcm_eventlog_event_t *ev;
  int n = 0, ok = 0;
  epi_profile_t last;
  memset(&last, 0, sizeof last);
  while ((ev = lcm_eventlog_read_next_event(log)) != NULL) {
    if (strcmp(ev->channel, "EPI_PROFILE") == 0) {
      epi_profile_t m;
      int version = 0;
      n++;
      if (epi_msg_decode_profile(ev->data, (size_t)ev->datalen, &m, &version, err, sizeof err) ==
          0) {
        ok += version == 1 && strcmp(m.instance, "") == 0 && m.nshape == 0 &&
              strncmp(m.run_id, "island-", 7) == 0 && m.nrows >= 1;
        if (last.run_id) epi_profile_t_decode_cleanup(&last);
        last = m;
      } else {
        testlib_note("event %d: %s", n, err);
      }
    }
    lcm_eventlog_free_event(ev);
  }
  lcm_eventlog_destroy(log);
  CHECK(n >= 3, "the v1 log holds %d PROFILE messages", n);
  CHECK_EQ_INT(ok, n, "every v1 PROFILE decodes as version 1, instance \"\", nshape 0");
  if (!last.run_id) return;
  CHECK_EQ_INT(last.states, 11, "the last PROFILE covers all 11 states");
  for (int r = 1; r <= last.nrows; r++) {
    double v[5] = {NAN, NAN, NAN, NAN, NAN};
    if (!CHECK(csv_row(csv, r, v) == 0, "row %d in %s", r, csv)) break;
    const double got[5] = {last.traction[r - 1], last.stress[r - 1], last.cos2theta[r - 1],
                           last.abscos[r - 1], last.tension[r - 1]};
    int same = 1;
    for (int i = 0; i < 5; i++) same &= fabs(got[i] - v[i]) <= 1e-11 * fabs(v[i]) + 1e-300;
    CHECK(same, "row %d: PROFILE traction %.12g ... tension %.12g = profile.csv", r, got[0], got[4]);
  }
  epi_profile_t_decode_cleanup(&last);
}

static void test_v2_and_damage(void)
{
  int32_t nc[2] = {5, 3}, nj[2] = {7, 2};
  double a[2] = {1e-3, 2e-3}, b[2] = {-0.5, 0.25}, c[2] = {1.5, 1.2}, d[2] = {0.01, 0.02};
  epi_profile_t m = {0};
  m.utime = 1, m.run_id = "run", m.instance = "0123456789abcdef", m.seq = 4, m.cycle = 100;
  m.states = 9, m.nrows = 2, m.n_cells = nc, m.n_junctions = nj;
  m.traction = m.traction_sem = m.stress = m.stress_sem = m.offset = m.offset_normal = a;
  m.offset_parallel = m.tension = m.tension_sem = a;
  m.cos2theta = b, m.abscos = c;
  m.mean_tension = 0.4, m.dropped = 3;
  m.nshape = 2, m.cos2theta_sem = d, m.abscos_sem = d, m.aspect = c, m.aspect_sem = d;
  unsigned char buf[2048];
  int len = epi_profile_t_encode(buf, 0, sizeof buf, &m);
  epi_profile_t o;
  int version = 0;
  char err[300];
  if (CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, &version, err, sizeof err) == 0,
            "v2 decodes (%s)", err)) {
    CHECK(version == 2 && strcmp(o.instance, m.instance) == 0 && o.nshape == 2 &&
              o.aspect[1] == 1.2 && o.abscos_sem[0] == 0.01 && o.n_junctions[1] == 2 &&
              o.dropped == 3 && o.cos2theta[0] == -0.5,
          "v2 round trip: instance, Fig. 4e arrays, counts");
    epi_profile_t_decode_cleanup(&o);
  }
  CHECK(epi_msg_decode_profile(buf, (size_t)len - 9, &o, NULL, err, sizeof err) != 0,
        "truncated v2 refused");
  testlib_note("truncated: %s", err);
  buf[3] ^= 0x40;
  CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, NULL, err, sizeof err) != 0 &&
            strstr(err, "fingerprint") != NULL,
        "foreign fingerprint refused: %s", err);
  /* a v1 message with a damaged array length */
  epi_profile_v1_t v1 = {0};
  v1.run_id = "run", v1.nrows = 2, v1.n_cells = nc, v1.n_junctions = nj;
  v1.traction = v1.traction_sem = v1.stress = v1.stress_sem = v1.offset = v1.offset_normal = a;
  v1.offset_parallel = v1.cos2theta = v1.abscos = v1.tension = v1.tension_sem = a;
  len = epi_profile_v1_t_encode(buf, 0, sizeof buf, &v1);
  CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, &version, err, sizeof err) == 0 &&
            version == 1 && o.nshape == 0 && o.nrows == 2,
        "hand-made v1 decodes (%s)", err);
  if (version == 1) epi_profile_t_decode_cleanup(&o);
  int nrows_at = 8 + 8 + 8 + 8 + 8 + 4; /* fingerprint utime run_id("run": 4 + 4) seq cycle states */
  buf[nrows_at] = 0x7f;
  CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, NULL, err, sizeof err) != 0,
        "v1 with a huge nrows refused: %s", err);
}

int main(void)
{
  const char *src = getenv("EPI_SOURCE_DIR");
  if (!CHECK(src != NULL, "EPI_SOURCE_DIR set")) return testlib_summary();
  test_v1_log(src);
  test_v2_and_damage();
  return testlib_summary();
}
