/* test_cil_walks.c - epi_cil_apply against the oracle (tests/testlib/cil_reference.c) bit for
 * bit on contours the simulated scenes rarely or never make, for the cases its AVX2 code
 * (issue 13) treats apart:
 * - spiky contours (every ray independently uniform in [0, 2 r], a tenth of them zero) of a
 *   few cells at random places, m = 50, 13 and 7: walks across many sectors, which the
 *   vectorised walk leaves to the scalar walk after a few (epi_cil.n_walks_scalar counts
 *   them), cones that wrap around ray 0, tips exactly at zero-length rays;
 * - round contours of cells in a row, their centres on one horizontal line, with rays 0 and
 *   m/2 (along the line) reaching past the next cell's centre: the walk from such a tip
 *   back to A's centre runs through B's centre, where it looks its sector up again (left to
 *   the scalar walk too), and the cones of the row wrap around ray 0;
 * - a periodic box whose cells sit on the seam.
 * Each case runs the AVX2 build (when the processor has it) and the baseline build
 * (epi_cil.simd = 0): the same P_out (memcmp) and the same counts as the oracle's.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cil.h"
#include "cil_reference.h"
#include "testlib.h"

typedef struct {
  long calls, differ, counts_differ, inside, scalar, wraps;
} tally;

/* Both builds of epi_cil_apply against the oracle on one input. */
static void compare(const epi_box *box, size_t nc, int m, const double *cx, const double *cy,
                    const double *P, tally *t)
{
  epi_cil *ref = epi_cil_alloc(nc, m), *w = epi_cil_alloc(nc, m);
  const size_t nr = nc * (size_t)m;
  double *out_ref = malloc(nr * sizeof *out_ref), *out = malloc(nr * sizeof *out);
  if (!ref || !w || !out_ref || !out) exit(1);
  if (epi_cil_apply_reference(ref, box, nc, cx, cy, P, out_ref)) exit(1);
  const int have_simd = w->simd;
  for (int simd = have_simd; simd >= 0; simd--) {
    w->simd = simd;
    if (epi_cil_apply(w, box, nc, cx, cy, P, out)) exit(1);
    t->calls++;
    t->differ += memcmp(out, out_ref, nr * sizeof *out) != 0;
    t->counts_differ += w->n_pairs != ref->n_pairs || w->n_inside != ref->n_inside ||
                        w->n_retracted != ref->n_retracted;
    if (simd) t->scalar += (long)w->n_walks_scalar;
  }
  t->inside += (long)ref->n_inside;
  free(out_ref);
  free(out);
  epi_cil_free(ref);
  epi_cil_free(w);
}

/* The cones of the pairs of cells (as epi_cil_apply takes them) that wrap around ray 0. */
static long wrapping_cones(size_t nc, int m, const double *cx, const double *cy,
                           const double *P)
{
  epi_cil *w = epi_cil_alloc(nc, m);
  if (!w) exit(1);
  long n = 0;
  for (size_t a = 0; a < nc; a++)
    for (size_t b = 0; b < nc; b++) {
      if (a == b) continue;
      double pa = 0, la = INFINITY, pb = 0;
      for (int j = 0; j < m; j++) {
        pa = fmax(pa, P[a * m + j]);
        pb = fmax(pb, P[b * m + j]);
        if (P[a * m + j] > 0) la = fmin(la, P[a * m + j]);
      }
      const double Dx = cx[a] - cx[b], Dy = cy[a] - cy[b], D2 = Dx * Dx + Dy * Dy;
      if (pa == 0 || pb == 0 || D2 >= (pa + pb) * (pa + pb)) continue;
      int j0, nj;
      if (epi_cil_pair_cone(w, pa, la, pb, D2, sqrt(D2), epi_cil_direction(w, -Dx, -Dy), &j0,
                            &nj))
        n += nj < m && j0 + nj > m;
    }
  epi_cil_free(w);
  return n;
}

static void spiky(gsl_rng *r, int m, int trials)
{
  tally t = {0};
  long wraps = 0;
  const epi_box box = {EPI_BOX_OPEN, 0, 0};
  for (int k = 0; k < trials; k++) {
    const size_t nc = 2 + gsl_rng_uniform_int(r, 5);
    double cx[6], cy[6], P[6 * 50];
    for (size_t c = 0; c < nc; c++) {
      cx[c] = 1.5 * gsl_rng_uniform(r);
      cy[c] = 1.5 * gsl_rng_uniform(r);
      const double rad = 0.3 + 0.7 * gsl_rng_uniform(r);
      for (int j = 0; j < m; j++)
        P[c * m + j] = gsl_rng_uniform(r) < 0.1 ? 0 : 2 * rad * gsl_rng_uniform(r);
    }
    compare(&box, nc, m, cx, cy, P, &t);
    wraps += wrapping_cones(nc, m, cx, cy, P);
  }
  CHECK(t.differ == 0, "spiky contours, m = %d: P_out equal to the oracle's bit for bit "
        "(%ld of %ld calls differ)", m, t.differ, t.calls);
  CHECK(t.counts_differ == 0, "spiky contours, m = %d: the oracle's pairs, tips inside and "
        "rays retracted (%ld of %ld calls differ)", m, t.counts_differ, t.calls);
  CHECK(t.inside > 10L * trials, "spiky contours, m = %d: tips inside were tested (%ld)", m,
        t.inside);
  CHECK(wraps > trials / 10, "spiky contours, m = %d: cones that wrap around ray 0 (%ld)", m,
        wraps);
  testlib_note("spiky contours, m = %d: %ld tips inside, %ld cones across ray 0, %ld walks "
               "left to the scalar walk by the AVX2 build", m, t.inside, wraps, t.scalar);
  /* (only m = 50's sectors are narrow enough for many walks longer than the vector's few
   * steps; the check runs where the AVX2 build ran) */
  epi_cil *probe = epi_cil_alloc(1, m);
  if (probe && probe->simd && m == 50)
    CHECK(t.scalar > 0, "spiky contours, m = 50: walks longer than the AVX2 walk's steps were "
          "handed on to the scalar walk (%ld)", t.scalar);
  epi_cil_free(probe);
}

static void row(int m)
{
  tally t = {0};
  const epi_box box = {EPI_BOX_OPEN, 0, 0};
  enum { NC = 6 };
  double cx[NC], cy[NC], P[NC * 50];
  for (size_t c = 0; c < NC; c++) {
    cx[c] = 0.75 * (double)c; /* centres 0.75 apart on y = 0.5: D = (+-0.75 k, 0) exactly */
    cy[c] = 0.5;
    /* round, but for rays 0 and m/2 along the row, long enough to pass the next centre */
    for (int j = 0; j < m; j++) P[c * m + j] = j == 0 || 2 * j == m ? 1.0 : 0.5;
  }
  compare(&box, NC, m, cx, cy, P, &t);
  const long wraps = wrapping_cones(NC, m, cx, cy, P);
  CHECK(t.differ == 0 && t.counts_differ == 0, "cells in a row, m = %d: P_out and counts equal "
        "to the oracle's (%ld / %ld of %ld calls differ)", m, t.differ, t.counts_differ,
        t.calls);
  CHECK(t.inside > 0, "cells in a row, m = %d: tips inside (%ld)", m, t.inside);
  CHECK(wraps > 0, "cells in a row, m = %d: cones across ray 0 (%ld)", m, wraps);
  epi_cil *probe = epi_cil_alloc(1, m);
  if (probe && probe->simd)
    CHECK(t.scalar > 0, "cells in a row, m = %d: the walks of ray 0 through the next cell's "
          "centre handed on to the scalar walk (%ld)", m, t.scalar);
  epi_cil_free(probe);
}

static void seam(gsl_rng *r, int trials)
{
  tally t = {0};
  const int m = 50;
  const epi_box box = {EPI_BOX_PERIODIC, 4.0, 4.0};
  for (int k = 0; k < trials; k++) {
    enum { NC = 12 };
    double cx[NC], cy[NC], P[NC * 50];
    for (size_t c = 0; c < NC; c++) {
      /* around the corner (0, 0) of the box, on both sides of both seams */
      cx[c] = fmod(4.0 + 1.2 * (gsl_rng_uniform(r) - 0.5), 4.0);
      cy[c] = fmod(4.0 + 1.2 * (gsl_rng_uniform(r) - 0.5), 4.0);
      for (int j = 0; j < m; j++) P[c * m + j] = 0.2 + 0.5 * gsl_rng_uniform(r);
    }
    compare(&box, NC, m, cx, cy, P, &t);
  }
  CHECK(t.differ == 0 && t.counts_differ == 0, "periodic seam: P_out and counts equal to the "
        "oracle's (%ld / %ld of %ld calls differ)", t.differ, t.counts_differ, t.calls);
  CHECK(t.inside > 10L * trials, "periodic seam: tips inside (%ld)", t.inside);
}

int main(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 13);
  epi_cil *probe = epi_cil_alloc(1, 50);
  testlib_note("%s", probe && probe->simd ? "AVX2 and baseline builds of epi_cil_apply"
                                          : "baseline build only (no AVX2 on this processor)");
  epi_cil_free(probe);
  spiky(r, 50, 3000);
  spiky(r, 13, 2000);
  spiky(r, 7, 2000);
  row(50);
  row(12);
  seam(r, 500);
  gsl_rng_free(r);
  return testlib_summary();
}
