/* test_mc_angles.c - the angle-closure verdict of the topological moves (epi_angles_close,
 * mc_valid.c) against the rule it replaces: the sum of atan2(a x b, a . b) over the cells
 * around a modified vertex, in order, judged by epi_angles_ok.  The two must agree on every
 * fan, bit for bit in the verdict:
 *  - random closed fans winding once and twice (3 to 7 cells, edges of random lengths, in
 *    random cell order), interior and outline;
 *  - fans with an angle of exactly pi (b = -a) or nearly 0, edges along the axes (y = 0 and
 *    y = -0), fans that do not close (a cell left out);
 * and the verdicts themselves: a fan winding once closes, one winding twice does not.
 */
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_rng.h>

#include "mc_internal.h"
#include "testlib.h"

/* The oracle: the rule as the moves computed it before epi_angles_close. */
static int oracle(const epi_angle_acc *acc, int t, int outline)
{
  double sum = 0.0;
  for (int i = 0; i < acc->n[t]; i++) {
    const double ax = acc->ax[t][i], ay = acc->ay[t][i], bx = acc->bx[t][i], by = acc->by[t][i];
    sum += atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return epi_angles_ok(sum, outline);
}

/* A fan of d edge directions at angles phi[] (CCW), each edge of a random length; cell i
 * spans from edge i to edge i+1; the cells are recorded in a random order (vertex t = 0),
 * leaving out cell `skip` (-1: none). */
static void make_fan(epi_angle_acc *acc, const double *phi, int d, int skip, gsl_rng *rng)
{
  double ex[EPI_PROP_MAXC], ey[EPI_PROP_MAXC];
  for (int i = 0; i < d; i++) {
    const double l = 0.05 + gsl_rng_uniform(rng);
    ex[i] = l * cos(phi[i]);
    ey[i] = l * sin(phi[i]);
  }
  int order[EPI_PROP_MAXC];
  for (int i = 0; i < d; i++) order[i] = i;
  for (int i = d - 1; i > 0; i--) {
    const int j = (int)gsl_rng_uniform_int(rng, (unsigned long)i + 1), x = order[i];
    order[i] = order[j];
    order[j] = x;
  }
  epi_angle_acc_init(acc);
  for (int k = 0; k < d; k++) {
    const int i = order[k], j = i + 1 == d ? 0 : i + 1;
    if (i == skip) continue;
    const int e = acc->n[0]++;
    acc->ax[0][e] = ex[i];
    acc->ay[0][e] = ey[i];
    acc->bx[0][e] = ex[j];
    acc->by[0][e] = ey[j];
  }
}

/* d directions winding w times: random positive gaps below pi summing to 2 pi w. */
static int random_angles(double *phi, int d, int w, gsl_rng *rng)
{
  double g[EPI_PROP_MAXC], s = 0.0;
  for (int i = 0; i < d; i++) s += (g[i] = 0.02 + gsl_rng_uniform(rng));
  const double scale = 2.0 * M_PI * w / s;
  double a = 2.0 * M_PI * gsl_rng_uniform(rng) - M_PI;
  for (int i = 0; i < d; i++) {
    if (g[i] * scale >= M_PI) return 0;
    phi[i] = a;
    a += g[i] * scale;
  }
  return 1;
}

int main(void)
{
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 77);
  long disagree = 0, fans = 0, once_open = 0, twice_closed = 0;
  for (long it = 0; it < 200000; it++) {
    const int w = 1 + (int)(it % 2), d = 3 + (int)gsl_rng_uniform_int(rng, 5);
    double phi[EPI_PROP_MAXC];
    if (!random_angles(phi, d, w, rng)) continue;
    epi_angle_acc acc;
    const int skip = (it % 7 == 3) ? (int)gsl_rng_uniform_int(rng, (unsigned long)d) : -1;
    make_fan(&acc, phi, d, skip, rng);
    for (int outline = 0; outline < 2; outline++) {
      const int got = epi_angles_close(&acc, 0, outline), want = oracle(&acc, 0, outline);
      disagree += got != want;
      fans++;
      if (!outline && skip < 0) {
        once_open += (w == 1 && !got);
        twice_closed += (w == 2 && got);
      }
    }
  }
  CHECK(fans > 150000, "random fans tried: %ld", fans);
  CHECK(disagree == 0, "epi_angles_close agrees with the atan2 sum on random fans (%ld of %ld differ)",
        disagree, fans);
  CHECK(once_open == 0, "an interior fan winding once closes (%ld refused)", once_open);
  CHECK(twice_closed == 0, "an interior fan winding twice does not (%ld passed)", twice_closed);

  /* Degenerate fans, built from exact vectors. */
  struct {
    const char *what;
    int n;
    double v[EPI_PROP_MAXC][2]; /* the edge directions, CCW; cell i from v[i] to v[i+1] */
  } cases[] = {
      {"a straight angle (b = -a)", 3, {{1, 0.25}, {-1, -0.25}, {0.5, -1}}},
      {"edges along the axes", 4, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}},
      {"edges along the axes, y = -0", 4, {{1, -0.0}, {0, 1}, {-1, -0.0}, {0, -1}}},
      {"an angle of nearly 0", 4, {{1, 0}, {1, 1e-300}, {-1, 1}, {0, -1}}},
      {"an angle of nearly pi", 3, {{1, 1}, {-1, -1 + 1e-15}, {1, -1}}},
      {"winding twice, every angle below pi", 6,
       {{1, 0}, {-0.5, 0.8660254}, {-0.5, -0.8660254}, {1, 0.001}, {-0.5, 0.87}, {-0.5, -0.86}}},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++)
    for (int skip = -1; skip < cases[c].n; skip++) {
      epi_angle_acc acc;
      epi_angle_acc_init(&acc);
      for (int i = 0; i < cases[c].n; i++) {
        if (i == skip) continue;
        const int j = i + 1 == cases[c].n ? 0 : i + 1, e = acc.n[0]++;
        acc.ax[0][e] = cases[c].v[i][0];
        acc.ay[0][e] = cases[c].v[i][1];
        acc.bx[0][e] = cases[c].v[j][0];
        acc.by[0][e] = cases[c].v[j][1];
      }
      for (int outline = 0; outline < 2; outline++)
        CHECK(epi_angles_close(&acc, 0, outline) == oracle(&acc, 0, outline),
              "%s (cell %d left out, outline %d): the same verdict as the atan2 sum", cases[c].what,
              skip, outline);
    }
  gsl_rng_free(rng);
  return testlib_summary();
}
