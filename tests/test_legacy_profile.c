/* test_legacy_profile.c - PROFILE messages of all three versions decode (io/msg_decode.h)
 * into today's type with named columns (io/profile_msg.h).
 *
 *  - tests/data/island_r3_profile_v1.lcmlog.v1 holds the version-1 PROFILE messages that
 *    the analysis_node of that time published while analysing island_r3_v1.lcmlog.v1
 *    (tests/data/README.md).  Every one decodes as version 1 with an empty instance and no
 *    Fig. 4e columns, and the last one (all 11 states) carries the numbers of the v1-era
 *    profile.csv (tests/data/island_r3_v1/profile.csv) to its printed precision.
 *  - tests/data/island_r3_profile_v2.lcmlog.v2 holds the version-2 messages that the
 *    analysis_node of commit 60905d2 published for the same log; the last carries all 17
 *    columns of that commit's profile.csv (tests/data/island_r3_main/) and its scalars
 *    summary.yaml's numbers.
 *  - A version-3 message round-trips name for name; inconsistent lengths, damaged or
 *    foreign bytes are refused with a reason.
 */
#include <lcm/lcm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "epi_profile_v1_t.h"
#include "msg_decode.h"
#include "profile_msg.h"
#include "testlib.h"

/* Row r (1-based) of column `name` of a profile.csv ("# " lines skipped): 0, or -1. */
static int csv_value(const char *path, int r, const char *name, double *v)
{
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[4096];
  int col = -1, k = 0, rc = -1;
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#') continue;
    line[strcspn(line, "\n")] = 0;
    int i = 0;
    if (col < 0) { /* the column line */
      for (char *t = strtok(line, ","); t; t = strtok(NULL, ","), i++)
        if (strcmp(t, name) == 0) col = i;
      if (col < 0) break;
      continue;
    }
    if (++k != r) continue;
    for (char *t = strtok(line, ","); t; t = strtok(NULL, ","), i++)
      if (i == col) {
        *v = strcmp(t, "nan") == 0 ? NAN : strtod(t, NULL);
        rc = 0;
      }
    break;
  }
  fclose(f);
  return rc;
}

/* The number of `key: value` of a summary.yaml (top level): 0, or -1. */
static int yaml_value(const char *path, const char *key, double *v)
{
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[4096];
  size_t n = strlen(key);
  int rc = -1;
  while (rc && fgets(line, sizeof line, f))
    if (strncmp(line, key, n) == 0 && line[n] == ':') {
      *v = strtod(line + n + 1, NULL);
      rc = 0;
    }
  fclose(f);
  return rc;
}

static int same(double a, double b)
{
  return (isnan(a) && isnan(b)) || fabs(a - b) <= 1e-11 * fabs(b) + 1e-300;
}

/* The last PROFILE of a log (decoded, or run_id NULL), after checking every one's version
 * and column count. */
static epi_profile_t last_of(const char *path, int want_version, int want_cols, int *n)
{
  char err[300];
  epi_profile_t last;
  memset(&last, 0, sizeof last);
  *n = 0;
  lcm_eventlog_t *log = lcm_eventlog_create(path, "r");
  if (!CHECK(log != NULL, "open %s", path)) return last;
  lcm_eventlog_event_t *ev;
  int ok = 0;
  while ((ev = lcm_eventlog_read_next_event(log)) != NULL) {
    if (strcmp(ev->channel, "EPI_PROFILE") == 0) {
      epi_profile_t m;
      int version = 0;
      (*n)++;
      if (epi_msg_decode_profile(ev->data, (size_t)ev->datalen, &m, &version, err, sizeof err) ==
          0) {
        ok += version == want_version && (want_version > 1) == (m.instance[0] != 0) &&
              m.ncols == want_cols && strncmp(m.run_id, "island-", 7) == 0 && m.nrows >= 1 &&
              (epi_profile_msg_column(&m, "cos2theta_sem") != NULL) == (want_version > 1);
        if (last.run_id) epi_profile_t_decode_cleanup(&last);
        last = m;
      } else {
        testlib_note("event %d: %s", *n, err);
      }
    }
    lcm_eventlog_free_event(ev);
  }
  lcm_eventlog_destroy(log);
  CHECK(*n >= 3, "%s holds %d PROFILE messages", path, *n);
  CHECK_EQ_INT(ok, *n, "every PROFILE decodes as version %d with %d columns", want_version,
               want_cols);
  return last;
}

static void test_old_log(const char *src, const char *log, const char *dir, int version,
                         int ncols)
{
  char path[4096], csv[4096], yaml[4096];
  snprintf(path, sizeof path, "%s/tests/data/%s", src, log);
  snprintf(csv, sizeof csv, "%s/tests/data/%s/profile.csv", src, dir);
  snprintf(yaml, sizeof yaml, "%s/tests/data/%s/summary.yaml", src, dir);
  int n;
  epi_profile_t last = last_of(path, version, ncols, &n);
  if (!last.run_id) return;
  CHECK_EQ_INT(last.states, 11, "the last PROFILE covers all 11 states");
  int good = 0, total = 0;
  for (int c = 0; c < last.ncols; c++)
    for (int r = 1; r <= last.nrows; r++) {
      double want = NAN;
      total++;
      if (csv_value(csv, r, last.column[c], &want) == 0 &&
          same(epi_profile_msg_column(&last, last.column[c])[r - 1], want))
        good++;
      else
        testlib_note("%s row %d: PROFILE %.12g, profile.csv %.12g", last.column[c], r,
                     epi_profile_msg_column(&last, last.column[c])[r - 1], want);
    }
  CHECK(total == last.ncols * last.nrows && good == total,
        "%s: all %d columns x %d rows are %s's (%d of %d)", log, last.ncols, last.nrows, csv,
        good, total);
  const char *keys[] = {"mean_tension", "mean_tension_sem", "tension_positive_fraction",
                        "hexagon_fraction", "lewis_slope"};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    double got, want;
    CHECK(epi_profile_msg_scalar(&last, keys[i], &got) == 0 &&
              yaml_value(yaml, keys[i], &want) == 0 && same(got, want),
          "%s: %s %.12g = summary.yaml's", log, keys[i], got);
  }
  epi_profile_t_decode_cleanup(&last);
}

static void test_v3_and_damage(void)
{
  double val[6] = {5, 3, 1e-3, 2e-3, -0.5, NAN}, sc[3] = {0.4, 0.01, 2.5};
  char *cols[3] = {"n_cells", "traction", "cos2theta"}, *cu[3] = {"count", "force", "1"};
  char *names[3] = {"mean_tension", "mean_tension_sem", "mean_tension_tau_int"};
  char *su[3] = {"force", "force", "states"};
  epi_profile_t m = {0};
  m.utime = 1, m.run_id = "run", m.instance = "0123456789abcdef", m.seq = 4, m.cycle = 100;
  m.states = 9, m.dropped = 3, m.nrows = 2, m.ncols = 3, m.column = cols, m.column_unit = cu;
  m.nvalues = 6, m.value = val, m.n = 3, m.name = names, m.scalar_unit = su, m.scalar = sc;
  unsigned char buf[2048];
  int len = epi_profile_t_encode(buf, 0, sizeof buf, &m);
  epi_profile_t o;
  int version = 0;
  char err[300];
  double x;
  if (CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, &version, err, sizeof err) == 0,
            "v3 decodes (%s)", err)) {
    const double *tr = epi_profile_msg_column(&o, "traction"), *c2 = epi_profile_msg_column(&o, "cos2theta");
    CHECK(version == 3 && strcmp(o.instance, m.instance) == 0 && o.dropped == 3 && tr &&
              tr[1] == 2e-3 && c2 && c2[0] == -0.5 && isnan(c2[1]) &&
              epi_profile_msg_column(&o, "n_cells")[0] == 5 &&
              !epi_profile_msg_column(&o, "aspect") &&
              epi_profile_msg_scalar(&o, "mean_tension_tau_int", &x) == 0 && x == 2.5 &&
              epi_profile_msg_scalar(&o, "bulk_tension", &x) == -1 && isnan(x) &&
              strcmp(o.column_unit[1], "force") == 0,
          "v3 round trip: columns and scalars by name, a missing one NULL / -1");
    epi_profile_t_decode_cleanup(&o);
  }
  m.nvalues = 5; /* not ncols x nrows */
  len = epi_profile_t_encode(buf, 0, sizeof buf, &m);
  CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, NULL, err, sizeof err) != 0 &&
            strstr(err, "nvalues 5") != NULL,
        "nvalues != ncols x nrows refused: %s", err);
  m.nvalues = 6;
  len = epi_profile_t_encode(buf, 0, sizeof buf, &m);
  CHECK(epi_msg_decode_profile(buf, (size_t)len - 9, &o, NULL, err, sizeof err) != 0,
        "truncated v3 refused: %s", err);
  buf[3] ^= 0x40;
  CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, NULL, err, sizeof err) != 0 &&
            strstr(err, "fingerprint") != NULL,
        "foreign fingerprint refused: %s", err);
  /* a v1 message, then the same with a damaged array length */
  int32_t nc[2] = {5, 3}, nj[2] = {7, 2};
  double a[2] = {1e-3, 2e-3};
  epi_profile_v1_t v1 = {0};
  v1.run_id = "run", v1.nrows = 2, v1.n_cells = nc, v1.n_junctions = nj;
  v1.traction = v1.traction_sem = v1.stress = v1.stress_sem = v1.offset = v1.offset_normal = a;
  v1.offset_parallel = v1.cos2theta = v1.abscos = v1.tension = v1.tension_sem = a;
  len = epi_profile_v1_t_encode(buf, 0, sizeof buf, &v1);
  CHECK(epi_msg_decode_profile(buf, (size_t)len, &o, &version, err, sizeof err) == 0 &&
            version == 1 && o.ncols == 13 && o.nrows == 2 &&
            epi_profile_msg_column(&o, "n_junctions")[1] == 2,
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
  test_old_log(src, "island_r3_profile_v1.lcmlog.v1", "island_r3_v1", 1, 13);
  test_old_log(src, "island_r3_profile_v2.lcmlog.v2", "island_r3_main", 2, 17);
  test_v3_and_damage();
  return testlib_summary();
}
