/* test_cil_cone.c - the cone of rays of epi_cil_apply (epi_cil_pair_cone, issue 13) is a
 * filter, so it must never drop a ray that can reach the other cell:
 * - 10^5 random pairs (m = 50 and m = 7; every distance from overlapping centres to just
 *   out of reach; ray lengths anywhere in [la, pa]): every ray j with some length in
 *   [la, pa] whose tip comes within pb of B's centre lies in the cone, and the cone holds
 *   every ray of epi_cil_cone's (the oracle's) cone;
 * - the other way round, the same cone from the centre half a turn away (as epi_cil_apply
 *   shares it between the two ways of a pair);
 * - and it stays a filter: on average at most 1.5 rays wider than epi_cil_cone's.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cil.h"
#include "testlib.h"

static int in_cone(int j, int j0, int nj, int m) { return ((j - j0) % m + m) % m < nj; }

static void run(gsl_rng *r, int m, int trials)
{
  epi_cil *w = epi_cil_alloc(4, m);
  if (!w) exit(1);
  long missed = 0, not_superset = 0, reaching = 0, kept = 0, kept_old = 0, partial = 0;
  for (int t = 0; t < trials; t++) {
    const double pa = 0.2 + 1.8 * gsl_rng_uniform(r), pb = 0.2 + 1.8 * gsl_rng_uniform(r);
    const double la = pa * gsl_rng_uniform(r);
    const double D = (pa + pb) * (0.02 + gsl_rng_uniform(r));
    const double th = 2 * M_PI * gsl_rng_uniform(r);
    const double Dx = D * cos(th), Dy = D * sin(th), D2 = Dx * Dx + Dy * Dy, Dn = sqrt(D2);
    const int way = t & 1; /* 1: the centre from the other cell's, half a turn away */
    /* (Dx, Dy): A's centre from B's; the cone's centre is the direction of -D */
    float jc = way ? epi_cil_direction(w, Dx, Dy) : epi_cil_direction(w, -Dx, -Dy);
    if (way) jc = jc + 0.5f * m < m ? jc + 0.5f * m : jc - 0.5f * m;
    const double ux = Dx, uy = Dy;
    int j0, nj, o0, onj;
    int any = epi_cil_pair_cone(w, pa, la, pb, D2, Dn, jc, &j0, &nj);
    int oany = epi_cil_cone(w, pa, la, pb, ux, uy, D2, &o0, &onj);
    if (!any) nj = 0;
    if (!oany) onj = 0;
    partial += any && nj < m;
    for (int j = 0; j < m; j++) {
      /* does ray j reach within pb of B's centre for some length in [la, pa]? (densely) */
      int reach = 0;
      for (int q = 0; q <= 32 && !reach; q++) {
        double L = la + (pa - la) * q / 32.0;
        if (L <= 0) continue;
        double x = ux + L * cos(2 * M_PI * j / m), y = uy + L * sin(2 * M_PI * j / m);
        reach = x * x + y * y < pb * pb;
      }
      int in = nj > 0 && in_cone(j, j0, nj, m);
      reaching += reach;
      missed += reach && !in;
      not_superset += onj > 0 && in_cone(j, o0, onj, m) && !in;
      kept += in;
      kept_old += onj > 0 && in_cone(j, o0, onj, m);
    }
  }
  CHECK(missed == 0, "m = %d: no ray that reaches B is left out of the cone (%ld of %ld)", m,
        missed, reaching);
  CHECK(not_superset == 0, "m = %d: the cone holds epi_cil_cone's rays (%ld missing)", m,
        not_superset);
  CHECK(reaching > trials, "m = %d: rays reaching B were tested (%ld)", m, reaching);
  CHECK(partial > trials / 4, "m = %d: cones narrower than the whole contour (%ld of %d)", m,
        partial, trials);
  CHECK(kept <= kept_old + 1.5 * trials, "m = %d: the cone is at most 1.5 rays wider than "
        "epi_cil_cone's on average (%.2f against %.2f)", m, (double)kept / trials,
        (double)kept_old / trials);
  testlib_note("m = %d: mean cone %.2f rays (epi_cil_cone %.2f), %ld of %d pairs narrower "
               "than the contour", m, (double)kept / trials, (double)kept_old / trials, partial,
               trials);
  epi_cil_free(w);
}

int main(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 7);
  run(r, 50, 50000);
  run(r, 7, 50000);
  gsl_rng_free(r);
  return testlib_summary();
}
