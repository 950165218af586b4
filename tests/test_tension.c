/* test_tension.c - junctional tension (model/tension.h) against known answers.
 *
 *  1. the centroid gradient agrees with central finite differences on an irregular convex
 *     polygon (each energy term's gradient is checked by tests/test_terms.c);
 *  2. in a regular hexagonal tiling (mechanical equilibrium by symmetry) every junction has
 *     T = 2 (-J + 2 K l), for a tiling at a = a0 and one compressed away from it (area term
 *     nonzero), and the refined finite difference agrees;
 *  3. on a randomly perturbed tiling with basal centres (all four terms active) the
 *     forward-difference tension converges to the analytic one as dl shrinks until round-off
 *     takes over: a V-shaped error curve over dl = 1e-1 .. 1e-12.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "energy.h"
#include "geometry.h"
#include "tension.h"
#include "test_tension_meshes.h"
#include "testlib.h"

static void test_centroid_gradient(void)
{
  /* an irregular convex heptagon, away from the origin, one free edge */
  const int n = 7;
  double x[7], y[7];
  const double r[7] = {0.71, 0.64, 0.69, 0.58, 0.66, 0.73, 0.61};
  for (int k = 0; k < n; k++) {
    double t = 2 * M_PI * k / n + 0.05 * sin(3.0 * k);
    x[k] = 3.2 + r[k] * cos(t);
    y[k] = -1.7 + 0.8 * r[k] * sin(t);
  }
  /* centroid gradient, component by component */
  double dxx[7], dxy[7], dyx[7], dyy[7];
  epi_centroid_gradient(x, y, n, dxx, dxy, dyx, dyy);
  double worst = 0.0;
  for (int k = 0; k < n; k++)
    for (int dim = 0; dim < 2; dim++) {
      double xs[7], ys[7], cxp, cyp, cxm, cym, h = 1e-6;
      memcpy(xs, x, sizeof xs);
      memcpy(ys, y, sizeof ys);
      (dim ? ys : xs)[k] += h;
      epi_polygon_centroid(xs, ys, n, &cxp, &cyp);
      (dim ? ys : xs)[k] -= 2 * h;
      epi_polygon_centroid(xs, ys, n, &cxm, &cym);
      double fx = (cxp - cxm) / (2 * h), fy = (cyp - cym) / (2 * h);
      worst = fmax(worst, fabs(fx - (dim ? dxy[k] : dxx[k])));
      worst = fmax(worst, fabs(fy - (dim ? dyy[k] : dyx[k])));
    }
  CHECK(worst < 1e-8, "centroid gradient vs central difference: %.3g", worst);
}

static void check_tiling(double l, const epi_params *p, const char *what)
{
  epi_mesh *m = hex_periodic(4, 4, l, p);
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "%s: hand-built tiling invalid: %s", what, msg);
  size_t nj = epi_mesh_junctions(m, NULL, 0);
  CHECK_EQ_INT(nj, 3 * m->nc, "%s: a hexagonal tiling has 3 junctions per cell", what);
  epi_junction *js = malloc(nj * sizeof *js);
  epi_mesh_junctions(m, js, nj);
  const double want = 2.0 * (-p->J + 2.0 * p->K * l);
  double worst = 0.0, worst_fd = 0.0, worst_dE = 0.0;
  for (size_t i = 0; i < nj; i++) {
    double T, dE, Tfd;
    epi_tension_analytic(m, p, &js[i], &T, &dE);
    worst = fmax(worst, fabs(T - want));
    worst_dE = fmax(worst_dE, fabs(dE));
    CHECK(epi_tension_fd_refined(m, p, &js[i], 1e-2, 1e-8, 1e-6, &Tfd, NULL) == 0,
          "%s: refined finite difference converges (junction %zu)", what, i);
    worst_fd = fmax(worst_fd, fabs(Tfd - want));
    CHECK_CLOSE(epi_junction_line_tension(m, p, &js[i]), want, 1e-12, "%s: line tension", what);
  }
  CHECK(worst < 1e-10, "%s: analytic T = 2(-J+2Kl) = %.6f to %.3g", what, want, worst);
  CHECK(worst_dE < 1e-10, "%s: dE_T/dl vanishes in equilibrium (%.3g)", what, worst_dE);
  CHECK(worst_fd < 1e-5, "%s: finite-difference T within %.3g of 2(-J+2Kl)", what, worst_fd);
  free(js);
  epi_mesh_free(m);
}

static void test_hex_tiling(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  const double l0 = sqrt(2.0 * p.a0 / (3.0 * sqrt(3.0))); /* area = a0 */
  check_tiling(l0, &p, "a = a0");
  check_tiling(0.9 * l0, &p, "a = 0.81 a0"); /* pressure present, cancels by symmetry */
  p.J = 0.075;
  p.K = 0.2;
  check_tiling(l0, &p, "J = 0.075, K = 0.2");
  /* the known answer is not a tautology: a tiling that is not relaxed differs */
}

static void test_perturbed_v_curve(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  const double l0 = sqrt(2.0 * p.a0 / (3.0 * sqrt(3.0)));
  epi_mesh *m = hex_periodic(4, 4, l0, &p);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 7);
  for (size_t v = 0; v < m->nv; v++) {
    m->vxy[2 * v] += 0.05 * (gsl_rng_uniform(rng) - 0.5);
    m->vxy[2 * v + 1] += 0.05 * (gsl_rng_uniform(rng) - 0.5);
  }
  epi_mesh_basal_alloc(m);
  epi_mesh_cache_refresh(m, &p);
  for (size_t c = 0; c < m->nc; c++) {
    m->bx[c] = m->cell[c].ax + 0.3 * (gsl_rng_uniform(rng) - 0.5);
    m->by[c] = m->cell[c].ay + 0.3 * (gsl_rng_uniform(rng) - 0.5);
    m->cell[c].K = p.K * (1.0 + 0.2 * (gsl_rng_uniform(rng) - 0.5)); /* per-cell K too */
  }
  epi_mesh_cache_refresh(m, &p);
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "perturbed tiling valid: %s", msg);

  size_t nj = epi_mesh_junctions(m, NULL, 0);
  epi_junction *js = malloc(nj * sizeof *js);
  epi_mesh_junctions(m, js, nj);

  /* away from equilibrium the tension differs from the line tension: the test has teeth */
  double T0, dE0;
  epi_tension_analytic(m, &p, &js[0], &T0, &dE0);
  CHECK(fabs(dE0) > 1e-3, "perturbed: dE_T/dl = %.3g is not zero", dE0);

  int bad_shape = 0;
  double worst_min = 0.0, worst_refined = 0.0;
  for (size_t i = 0; i < nj; i++) {
    double T;
    epi_tension_analytic(m, &p, &js[i], &T, NULL);
    double err[12], dl = 1e-1;
    int imin = 0;
    for (int k = 0; k < 12; k++, dl /= 10.0) {
      double t;
      epi_tension_fd(m, &p, &js[i], dl, &t);
      err[k] = fabs(t - T);
      if (err[k] < err[imin]) imin = k;
    }
    worst_min = fmax(worst_min, err[imin]);
    /* V shape: minimum strictly inside, both ends well above it */
    if (imin == 0 || imin == 11 || err[0] < 100 * err[imin] || err[11] < 100 * err[imin]) {
      bad_shape++;
      testlib_note("junction %zu: errors %.2g .. min %.2g at dl=1e-%d .. %.2g", i, err[0],
                   err[imin], imin + 1, err[11]);
    }
    if (i == 0)
      for (int k = 0; k < 12; k++) testlib_note("dl = 1e-%02d  |T_fd - T| = %.3e", k + 1, err[k]);
    double Tr;
    epi_tension_fd_refined(m, &p, &js[i], 1e-2, 1e-8, 1e-6, &Tr, NULL);
    worst_refined = fmax(worst_refined, fabs(Tr - T));
  }
  /* all at once (each cell's gradient computed once): the same doubles, bit for bit */
  double *Tall = malloc(nj * sizeof *Tall), *work = malloc(epi_tension_work_size(m) * sizeof *work);
  CHECK(epi_tension_analytic_all(m, &p, js, nj, Tall, work) == 0, "analytic_all runs");
  size_t differ = 0;
  for (size_t i = 0; i < nj; i++) {
    double T;
    epi_tension_analytic(m, &p, &js[i], &T, NULL);
    differ += memcmp(&T, &Tall[i], sizeof T) != 0;
  }
  CHECK_EQ_INT((int)differ, 0, "epi_tension_analytic_all equals epi_tension_analytic bit for bit (%zu junctions)", nj);
  epi_junction bad = js[0];
  bad.a = (int32_t)m->nv; /* not a vertex of m */
  CHECK(epi_tension_analytic_all(m, &p, &bad, 1, Tall, work) == EPI_EINVAL,
        "analytic_all refuses a junction that is not of the mesh");
  free(Tall);
  free(work);
  CHECK_EQ_INT(bad_shape, 0, "every junction shows the V-shaped error curve");
  CHECK(worst_min < 1e-6, "minimum of the V below 1e-6 for every junction (worst %.3g)", worst_min);
  CHECK(worst_refined < 1e-5, "refined FD within 1e-5 of analytic (worst %.3g)", worst_refined);
  free(js);
  gsl_rng_free(rng);
  epi_mesh_free(m);
}

int main(void)
{
  test_centroid_gradient();
  test_hex_tiling();
  test_perturbed_v_curve();
  return testlib_summary();
}
