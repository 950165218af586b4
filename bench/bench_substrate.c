/* bench_substrate - microseconds per cell per cycle of the substrate layer (issue 3, item 8).
 *
 * For confluent (periodic) and island meshes of ~10^2, 10^3, 10^4, 10^5 cells with the
 * model's default parameters: a few MC cycles to disorder the apical layer, a warm-up of
 * basal steps so the contours reach their steady overlap, then timed epi_substrate_step
 * calls, split by stage (relax, contact inhibition, traction + basal update, the mesh cache
 * refresh the step ends with).  Goal: flat in N and under 5 us per cell per cycle at m = 50.
 *
 * usage: bench_substrate [max_cells]   (default 100000)
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "substrate.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void bench(epi_scene_kind kind, int size, gsl_rng *rng)
{
  epi_params p;
  epi_params_set_defaults(&p);
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = kind;
  sc.nx = sc.ny = size;
  sc.radius = size;
  char err[256];
  epi_mesh *m = epi_scene_build(&sc, &p, err, sizeof err);
  if (!m) {
    fprintf(stderr, "bench_substrate: %s\n", err);
    exit(1);
  }
  epi_mesh_basal_alloc(m);
  epi_mesh_cache_refresh(m, &p);
  epi_substrate *s = epi_substrate_alloc(m->nc, p.m);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats st = {{0}, {0}, {0}, 0, 0};
  const epi_integrator integ = EPI_INTEGRATOR_EXACT;
  for (int i = 0; i < 40; i++) {
    if (i < 3) epi_mc_cycle(m, &p, &o, rng, &st);
    epi_substrate_step(s, m, &p, integ, rng);
  }
  /* about 2 s of work per size at ~4 us per cell and cycle */
  int cycles = (int)(2e5 / m->nc) + 3;
  double t[5] = {0};
  size_t retracted = 0;
  for (int i = 0; i < cycles; i++) {
    double t0 = now();
    epi_substrate_relax(s, &p, integ, rng);
    double t1 = now();
    epi_substrate_contact(s, &m->box, m->bx, m->by);
    double t2 = now();
    epi_substrate_traction(s, p.h0);
    epi_substrate_basal_update(s, m, &p, integ);
    double t3 = now();
    epi_mesh_cache_refresh(m, &p);
    double t4 = now();
    t[0] += t1 - t0;
    t[1] += t2 - t1;
    t[2] += t3 - t2;
    t[3] += t4 - t3;
    retracted += epi_substrate_retracted(s);
  }
  /* the real entry point, for comparison (includes parameter checks) */
  double t5 = now();
  for (int i = 0; i < cycles; i++) epi_substrate_step(s, m, &p, integ, rng);
  t[4] = now() - t5;
  double f = 1e6 / ((double)cycles * m->nc);
  printf("%-9s %7zu cells %5d cycles | relax %.3f  contact %.3f  traction+basal %.3f  "
         "cache %.3f | sum %.3f  step %.3f us/cell/cycle | %.1f rays retracted/cell\n",
         epi_scene_kind_name(kind), m->nc, cycles, t[0] * f, t[1] * f, t[2] * f, t[3] * f,
         (t[0] + t[1] + t[2] + t[3]) * f, t[4] * f, (double)retracted / cycles / m->nc);
  fflush(stdout);
  epi_substrate_free(s);
  epi_mesh_free(m);
}

int main(int argc, char **argv)
{
  long max_cells = argc > 1 ? atol(argv[1]) : 100000;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 1);
  epi_params p;
  epi_params_set_defaults(&p);
  printf("bench_substrate: m = %d, gamma = %g, rho = %g, A1 = %g, integrator exact\n", p.m,
         p.gamma, p.rho, p.A1);
  const int conf[] = {10, 32, 100, 316};   /* 100, 1024, 10^4, ~10^5 cells */
  const int isl[] = {6, 18, 56, 178};      /* pi R^2: ~110, ~1000, ~9900, ~99500 cells */
  for (int i = 0; i < 4; i++)
    if ((long)conf[i] * conf[i] <= max_cells * 1.01) bench(EPI_SCENE_CONFLUENT, conf[i], rng);
  for (int i = 0; i < 4; i++)
    if (M_PI * isl[i] * isl[i] <= max_cells * 1.01) bench(EPI_SCENE_ISLAND, isl[i], rng);
  gsl_rng_free(rng);
  return 0;
}
