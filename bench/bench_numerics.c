/* bench_numerics - error against run time for each integrator and estimator, and stability
 * on stiff and extreme cases (docs/numerics.md).
 *
 * 1. Protrusion relaxation (Eq. 3, rho = 0, lone cell): |P(T) - A1 (1 - e^{-gamma T})| at
 *    T = 20/gamma for euler and exact over gamma dt = 0.01 .. 4, with the cost per ray step.
 * 2. Protrusion noise: stationary variance against rho^2/(2 gamma) for both integrators.
 * 3. Basal centre (Eq. 6) under a constant traction: error of r_b(T) against the closed form.
 * 4. Junctional tension: analytic directional derivative against the finite difference at
 *    each dl, with the cost per junction.
 *
 *   bench_numerics
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "substrate.h"
#include "tension.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

#define NCELL 1000 /* independent lone cells, so the timing is per ray step of real work */

static void protrusion_relaxation(gsl_rng *rng)
{
  printf("\n1. Protrusion relaxation, rho = 0, gamma = 0.1: error of P at T = 2/gamma against\n"
         "   A1 (1 - e^{-gamma T}), and cost per ray step (%d cells x 50 rays, 200 steps)\n", NCELL);
  printf("   %8s | %12s %10s | %12s %10s\n", "gamma*dt", "euler error", "ns/ray", "exact error",
         "ns/ray");
  const double gdts[] = {0.01, 0.1, 0.2, 0.5, 1.0, 1.5, 1.9, 2.5, 4.0};
  for (int d = 0; d < 9; d++) {
    epi_params p;
    epi_params_set_defaults(&p);
    p.rho = 0.0;
    p.dt = gdts[d] / p.gamma;
    const long steps = lround(2.0 / p.gamma / p.dt);
    const double t_end = steps * p.dt, want = p.A1 * (1.0 - exp(-p.gamma * t_end));
    double err[2], ns[2];
    for (int integ = 0; integ < 2; integ++) {
      epi_substrate *s = epi_substrate_alloc(NCELL, p.m);
      for (long k = 0; k < steps; k++) epi_substrate_relax(s, &p, (epi_integrator)integ, rng);
      /* euler beyond gamma dt = 2 oscillates with growing amplitude (clamped at 0) */
      err[integ] = fabs(epi_substrate_rays(s)[0] - want);
      double t0 = now();
      for (long k = 0; k < 200; k++) epi_substrate_relax(s, &p, (epi_integrator)integ, rng);
      ns[integ] = 1e9 * (now() - t0) / (200.0 * NCELL * p.m);
      epi_substrate_free(s);
    }
    printf("   %8.2f | %12.3e %10.2f | %12.3e %10.2f%s\n", gdts[d], err[0], ns[0], err[1], ns[1],
           gdts[d] >= 2.0 ? "   (euler unstable: refused by the config)" : "");
  }
}

static void protrusion_variance(gsl_rng *rng)
{
  printf("\n2. Stationary variance of P (no clamp reached: A1 = 0.8, rho = 0.05): measured / rho^2/(2 gamma)\n");
  printf("   %8s | %10s %10s | %10s\n", "gamma*dt", "euler", "predicted", "exact");
  const double gdts[] = {0.1, 0.5, 1.0, 1.5};
  for (int d = 0; d < 4; d++) {
    epi_params p;
    epi_params_set_defaults(&p);
    p.gamma = 0.5;
    p.rho = 0.05;
    p.dt = gdts[d] / p.gamma;
    double ratio[2];
    for (int integ = 0; integ < 2; integ++) {
      epi_substrate *s = epi_substrate_alloc(200, p.m);
      for (int k = 0; k < 200; k++) epi_substrate_relax(s, &p, (epi_integrator)integ, rng);
      double sum = 0, sum2 = 0;
      long n = 0;
      for (int k = 0; k < 400; k++) {
        epi_substrate_relax(s, &p, (epi_integrator)integ, rng);
        const double *P = epi_substrate_rays(s);
        for (int q = 0; q < 200 * p.m; q += 7) {
          sum += P[q];
          sum2 += P[q] * P[q];
          n++;
        }
      }
      double var = sum2 / n - (sum / n) * (sum / n);
      ratio[integ] = var / (p.rho * p.rho / (2 * p.gamma));
      epi_substrate_free(s);
    }
    printf("   %8.2f | %10.4f %10.4f | %10.4f\n", gdts[d], ratio[0], 2.0 / (2.0 - gdts[d]), ratio[1]);
  }
}

static void basal_centre(void)
{
  printf("\n3. Basal centre under a constant traction (one ray pair asymmetric): |r_b(T) - exact| at T = 5/s\n");
  printf("   %8s | %12s | %12s\n", "s*dt", "euler", "exact");
  const double sdts[] = {0.001, 0.01, 0.1, 0.5, 1.0, 1.9};
  for (int d = 0; d < 6; d++) {
    epi_params p;
    epi_params_set_defaults(&p);
    p.s = 0.01;
    p.dt = sdts[d] / p.s;
    epi_scene sc;
    epi_scene_set_defaults(&sc);
    sc.kind = EPI_SCENE_ISLAND;
    sc.radius = 1;
    char err[128];
    double e[2];
    for (int integ = 0; integ < 2; integ++) {
      epi_mesh *m = epi_scene_build(&sc, &p, err, sizeof err);
      epi_mesh_basal_alloc(m);
      epi_substrate *s = epi_substrate_alloc(m->nc, p.m);
      double *P = epi_substrate_rays_mut(s);
      for (size_t q = 0; q < m->nc * (size_t)p.m; q++) P[q] = 0.5;
      for (size_t c = 0; c < m->nc; c++) P[c * p.m] = 1.5; /* ray 0 longer: F along +x */
      epi_substrate_traction(s, p.h0);
      const double F = epi_substrate_traction_x(s)[0];
      const long steps = lround(5.0 / p.s / p.dt);
      const double t = steps * p.dt;
      for (long k = 0; k < steps; k++) epi_substrate_basal_update(s, m, &p, (epi_integrator)integ);
      /* dr_b/dt = F + s (r_a - r_b) with r_b(0) = r_a: offset(t) = F/s (1 - e^{-s t}) */
      double offs = m->bx[0] - m->cell[0].ax, want = F / p.s * (1.0 - exp(-p.s * t));
      e[integ] = fabs(offs - want) / (F / p.s);
      epi_substrate_free(s);
      epi_mesh_free(m);
    }
    printf("   %8.3f | %12.3e | %12.3e   (relative to F/s)\n", sdts[d], e[0], e[1]);
  }
}

static void tension_estimators(gsl_rng *rng)
{
  printf("\n4. Junctional tension: finite difference against the analytic derivative (periodic 10x10 after 300 cycles)\n");
  epi_params p;
  epi_params_set_defaults(&p);
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_CONFLUENT;
  sc.nx = sc.ny = 10;
  char err[128];
  epi_mesh *m = epi_scene_build(&sc, &p, err, sizeof err);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  for (int k = 0; k < 300; k++) epi_mc_cycle(m, &p, &o, rng, &st);
  size_t nj = epi_mesh_junctions(m, NULL, 0);
  epi_junction js[1024];
  if (nj > 1024) nj = 1024;
  epi_mesh_junctions(m, js, nj);
  double Ta[1024];
  double t0 = now();
  for (size_t k = 0; k < nj; k++) epi_tension_analytic(m, &p, &js[k], &Ta[k], NULL);
  double us_an = 1e6 * (now() - t0) / nj;
  printf("   analytic: %.2f us/junction (%zu junctions)\n", us_an, nj);
  printf("   %10s | %14s %14s | %12s\n", "dl", "max |T_fd-T|", "mean |T_fd-T|", "us/junction");
  for (double dl = 1e-1; dl >= 1e-13; dl /= 10) {
    double mx = 0, mean = 0;
    t0 = now();
    for (size_t k = 0; k < nj; k++) {
      double T;
      epi_tension_fd(m, &p, &js[k], dl, &T);
      double e = fabs(T - Ta[k]);
      mx = fmax(mx, e);
      mean += e / nj;
    }
    printf("   %10.0e | %14.3e %14.3e | %12.2f\n", dl, mx, mean, 1e6 * (now() - t0) / nj);
  }
  epi_mesh_free(m);
}

int main(void)
{
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 5);
  printf("bench_numerics: error against run time, integrators and estimators\n");
  protrusion_relaxation(rng);
  protrusion_variance(rng);
  basal_centre();
  tension_estimators(rng);
  gsl_rng_free(rng);
  return 0;
}
