/* test_analysis_reject.c - issue 9, item 3: analysis_node checks a STATE before trusting it.
 *
 * A batch run of an island (201 states) is copied into a second log with crafted states put
 * between its states 5 and 6, every state renumbered so that all of them are in sequence:
 * a NaN and an infinite vertex coordinate, a NaN J and a NaN K, clockwise rings, a cell
 * made non-convex (one vertex pushed into it), a 12000-cell stripe "tube" of 2000 rows, a
 * basal layer of the wrong length, and (last, with its own seq) a copy of a real state
 * numbered INT64_MAX.  analysis_node on that log:
 *   - rejects all 9, reports the count and the cycle of the first (summary.yaml rejected,
 *     first_rejected_cycle) and exits 3;
 *   - analyses the 201 real states and nothing else: profile.csv is byte for byte the one of
 *     the clean log, 0 dropped (the INT64_MAX seq neither overflows nor blinds it);
 *   - stays small: peak memory within 16 MB of the clean log's (the tube, whose 2000 rows
 *     every later state used to carry, took it to 326 MB on a longer log).
 */
#include <math.h>
#include <stdint.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include "epi_params_t.h"
#include "epi_state_t.h"
#include "log_writer.h"
#include "netns_util.h"
#include "scene.h"
#include "state_msg.h"
#include "testlib.h"

static const char *B, *S;

static void put(epi_log_writer *w, const char *chan, const epi_state_t *m)
{
  char err[600];
  int n = epi_state_t_encoded_size(m);
  void *b = malloc((size_t)n);
  epi_state_t_encode(b, 0, n, m);
  if (epi_log_writer_write(w, chan, b, (size_t)n, 0, err, sizeof err)) CHECK(0, "%s", err);
  free(b);
}

/* analysis_node on log into dir; exit status and peak RSS in kB. */
static int analyse(const char *log, const char *dir, long *maxrss_kb)
{
  pid_t p = netns_spawn_analysis(B, log, dir);
  int st;
  struct rusage ru;
  if (wait4(p, &st, 0, &ru) != p) return -1;
  *maxrss_kb = ru.ru_maxrss;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static long summary_int(const char *dir, const char *key)
{
  char path[400], line[800], fmt[100];
  snprintf(path, sizeof path, "%s/summary.yaml", dir);
  snprintf(fmt, sizeof fmt, "%s: %%ld", key);
  FILE *f = fopen(path, "r");
  long v = -999;
  while (f && fgets(line, sizeof line, f)) sscanf(line, fmt, &v);
  if (f) fclose(f);
  return v;
}

/* The text without its "#" lines (profile.csv's provenance header names the log read, so
 * two analyses of different logs differ there), in place; NULL stays NULL. */
static char *data_lines(char *s)
{
  if (!s) return NULL;
  char *w = s;
  for (char *l = s; *l;) {
    char *nl = strchr(l, '\n');
    size_t n = nl ? (size_t)(nl - l) + 1 : strlen(l);
    if (l[0] != '#') {
      memmove(w, l, n);
      w += n;
    }
    l += n;
  }
  *w = 0;
  return s;
}

static char *slurp(const char *path)
{
  FILE *f = fopen(path, "r");
  if (!f) return strdup("(missing)");
  char *b = calloc(1, 1 << 20);
  fread(b, 1, (1 << 20) - 1, f);
  fclose(f);
  return b;
}

int main(void)
{
  char T[] = "/tmp/test_analysis_reject.XXXXXX";
  if (netns_test_dirs(&B, &S, T)) return 1;
  char base[300], crafted[300], out[4096], err[600];
  snprintf(crafted, sizeof crafted, "%s/crafted.lcmlog", T);
  netns_events E = {0};
  if (!CHECK(netns_island_events(B, S, T, 1000, base, sizeof base, &E, out, sizeof out) == 0,
             "batch run: %s", out))
    return testlib_summary();
  CHECK_EQ_INT(E.n, 203, "events of the batch run (1 PARAMS + 201 STATE + the end PARAMS)");

  epi_log_writer *w = epi_log_writer_open(crafted, err, sizeof err);
  if (!CHECK(w != NULL, "%s", err)) return testlib_summary();
  int64_t seq = 0;
  int nbad = 0;
  int64_t first_bad_cycle = -1;
  for (int i = 0; i < E.n; i++) {
    if (strcmp(E.ev[i]->channel, "EPI_STATE") != 0) {
      epi_log_writer_write(w, E.ev[i]->channel, E.ev[i]->data, (size_t)E.ev[i]->datalen, 0, err,
                           sizeof err);
      continue;
    }
    epi_state_t m;
    epi_state_t_decode(E.ev[i]->data, 0, E.ev[i]->datalen, &m);
    m.seq = seq++;
    put(w, "EPI_STATE", &m);
    if (m.seq == 5) {
      first_bad_cycle = m.cycle;
      /* each crafted state is this one with one thing wrong, in sequence */
      for (int k = 0; k < 8; k++) {
        epi_state_t c;
        epi_state_t_decode(E.ev[i]->data, 0, E.ev[i]->datalen, &c);
        c.seq = seq++;
        epi_state_t tube;
        int is_tube = 0;
        switch (k) {
        case 0: c.vx[3] = NAN; break;
        case 1: c.vy[7] = INFINITY; break;
        case 2: c.J[2] = NAN; break;
        case 3: c.K[5] = NAN; break;
        case 4: /* mirrored: every ring clockwise, the topology intact */
          for (int v = 0; v < c.nv; v++) c.vx[v] = -c.vx[v];
          break;
        case 5: { /* the cell nearest the centre, one vertex pushed inside the chord of its
                   * two ring neighbours (60% of the way from the chord's middle to the
                   * cell's centre), so that its angle exceeds pi whatever the cell's shape
                   * (pushing it 60% towards the centre left some cells convex) */
          int best = 0;
          for (int q = 1; q < c.nc; q++)
            if (hypot(c.apical_x[q], c.apical_y[q]) < hypot(c.apical_x[best], c.apical_y[best]))
              best = q;
          const int32_t *ring = &c.ring[c.ring_offset[best]];
          const int n = c.cell_nv[best];
          int v = ring[0], a = ring[n - 1], b = ring[1];
          const double mx = 0.5 * (c.vx[a] + c.vx[b]), my = 0.5 * (c.vy[a] + c.vy[b]);
          c.vx[v] = mx + 0.6 * (c.apical_x[best] - mx);
          c.vy[v] = my + 0.6 * (c.apical_y[best] - my);
          break;
        }
        case 6: { /* the tube: a stripe 3 cells wide and 4000 rows high */
          epi_scene sc;
          epi_scene_set_defaults(&sc);
          sc.kind = EPI_SCENE_STRIPE;
          sc.nx = 3;
          sc.width = 4000;
          epi_params p = {0};
          p.J = 0.375;
          p.K = 0.45;
          p.lambda = 1;
          p.a0 = 1;
          epi_mesh *mesh = epi_scene_build(&sc, &p, err, sizeof err);
          CHECK(mesh != NULL, "tube: %s", err);
          epi_state_msg_fill(&tube, mesh, NULL, 0, "R", c.seq, c.cycle, 0, 0.0);
          tube.instance = c.instance; /* from the run's own process, so that the check runs */
          epi_mesh_free(mesh);
          is_tube = 1;
          testlib_note("tube: %d cells, %d bytes", tube.nc, epi_state_t_encoded_size(&tube));
          break;
        }
        case 7: /* basal arrays one short of the cells (the island has a basal layer) */
          CHECK_EQ_INT(c.nb, c.nc, "the island's states carry the basal layer");
          c.nb = c.nc - 1;
          break;
        }
        put(w, "EPI_STATE", is_tube ? &tube : &c);
        if (k == 7) c.nb = c.nc;
        if (is_tube) epi_state_msg_release(&tube);
        epi_state_t_decode_cleanup(&c);
        nbad++;
      }
    }
    epi_state_t_decode_cleanup(&m);
  }
  /* a real state numbered INT64_MAX, at the end: the gap arithmetic must not overflow */
  epi_state_t m;
  epi_state_t_decode(E.ev[6]->data, 0, E.ev[6]->datalen, &m);
  m.seq = INT64_MAX;
  put(w, "EPI_STATE", &m);
  epi_state_t_decode_cleanup(&m);
  nbad++;
  CHECK(epi_log_writer_close(w, err, sizeof err) == 0, "%s", err);

  char dclean[300], dbad[300];
  snprintf(dclean, sizeof dclean, "%s/clean", T);
  snprintf(dbad, sizeof dbad, "%s/crafted", T);
  long rss_clean = 0, rss_bad = 0;
  int rc = analyse(base, dclean, &rss_clean);
  CHECK_EQ_INT(rc, 0, "clean log: exit status");
  rc = analyse(crafted, dbad, &rss_bad);
  char errf[400];
  snprintf(errf, sizeof errf, "%s.err", dbad);
  char *msg = slurp(errf);
  CHECK_EQ_INT(rc, 3, "crafted log: exit status (3: input errors)");
  CHECK_EQ_INT(summary_int(dbad, "rejected"), nbad, "states rejected");
  CHECK_EQ_INT(summary_int(dbad, "first_rejected_cycle"), first_bad_cycle, "first rejected cycle");
  CHECK_EQ_INT(summary_int(dbad, "cycles_analyzed"), 201, "states analysed");
  CHECK_EQ_INT(summary_int(dbad, "dropped"), 0, "dropped");
  static const char *why[] = {"vx[3] = nan", "vy[7] = inf", "J[2] = nan", "K[5] = nan",
                              "not counter-clockwise", "not a convex polygon",
                              "the run's scene is island", "basal layer must be absent",
                              "does not follow"};
  for (size_t k = 0; k < sizeof why / sizeof *why; k++)
    CHECK_STR(msg, why[k], "reason %zu reported", k);
  CHECK_STR(msg, "(first rejected state: cycle", "the final line gives the first rejected cycle");
  char pc[400], pb[400];
  snprintf(pc, sizeof pc, "%s/profile.csv", dclean);
  snprintf(pb, sizeof pb, "%s/profile.csv", dbad);
  char *a = data_lines(slurp(pc)), *b = data_lines(slurp(pb));
  CHECK(a && b && strchr(a, '\n') && !strcmp(a, b), "profile.csv identical to the clean log's (%zu and %zu bytes)", strlen(a),
        strlen(b));
  testlib_note("peak memory: clean log %ld kB, crafted log %ld kB", rss_clean, rss_bad);
  CHECK(rss_bad < rss_clean + 16 * 1024, "peak memory within 16 MB of the clean log's");
  free(a);
  free(b);
  free(msg);
  netns_events_free(&E);
  testlib_scratch_done(T);
  return testlib_summary();
}
