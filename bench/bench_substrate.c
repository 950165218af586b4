/* bench_substrate - microseconds per cell per cycle of the substrate layer (issue 3, item 8).
 *
 * For confluent (periodic) and island meshes of ~10^2, 10^3, 10^4, 10^5 cells with the
 * model's default parameters: a few MC cycles to disorder the apical layer, a warm-up of
 * basal steps so the contours reach their steady overlap, then timed epi_substrate_step
 * calls, split by stage (relax, contact inhibition, traction, basal update, the mesh cache
 * refresh the step ends with).  Goal (issue 13): the step <= 2.0 us per cell per cycle at
 * m = 50 with noise, from 10^2 to 10^5 cells.  Contact inhibition is also timed with the
 * routine it replaced (the oracle), alternating, and the two outputs compared bit for bit
 * (exit status 2 if they differ).  Each figure is the median over the timed cycles, on the
 * wall clock below 10^3 cells and on the thread's CPU clock from there on (see now()).
 * Each row says whether the step meets its goal, and contact inhibition its own (new/old
 * <= 1/3, "about 3x cheaper").
 *
 * usage: bench_substrate [max_cells]   (default 100000)
 */
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cil_reference.h"
#include "energy.h"
#include "mc.h"
#include "rng.h"
#include "scene.h"
#include "substrate.h"

/* issue 13: the whole substrate step, us per cell per cycle at m = 50 with noise */
#define GOAL_US 2.0
/* issue 13: contact inhibition "about 3x cheaper" than the routine it replaced */
#define GOAL_RATIO (1.0 / 3.0)

/* The clock of a size: the wall clock for the small tissues (a call lasts well under a time
 * slice, so a median over cycles skips the ones another process interrupted), the thread's
 * CPU time from 10^3 cells on (a cycle there spans several time slices of a shared host,
 * and a wall-clock median would count the other tenants' share); its cost per reading
 * (1-5 us on this virtual machine), measured per size, is subtracted from every figure. */
static clockid_t clock_id = CLOCK_MONOTONIC;
static double clock_cost = 0;

static double now(void)
{
  struct timespec t;
  clock_gettime(clock_id, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void clock_choose(size_t nc)
{
  clock_id = nc >= 1000 ? CLOCK_THREAD_CPUTIME_ID : CLOCK_MONOTONIC;
  double d[201];
  for (int i = 0; i < 201; i++) {
    double t0 = now();
    d[i] = now() - t0;
  }
  gsl_sort(d, 1, 201);
  clock_cost = gsl_stats_median_from_sorted_data(d, 1, 201);
}

/* per-cycle timings */
enum { T_RELAX, T_CONTACT, T_ORACLE, T_TRACTION, T_BASAL, T_CACHE, T_SUM, T_RATIO, T_STEP, NT };

static double time_oracle(epi_cil *ref, const epi_mesh *m, const double *in, double *out)
{
  double t0 = now();
  epi_cil_apply_reference(ref, &m->box, m->nc, m->bx, m->by, in, out);
  return now() - t0 - clock_cost;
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
  int cycles = (int)(2e5 / m->nc) + 7;
  /* Contact inhibition twice per cycle on the same input, the oracle (the routine before
   * issue 13, tests/testlib/cil_reference.c) and epi_cil_apply, alternating which goes
   * first.  Every stage is timed per cycle and reported as the median over the cycles, and
   * the speed-up as the median of the per-cycle ratios: the host is shared, and a cycle that
   * lost the processor to another process moves a median much less than a sum. */
  clock_choose(m->nc);
  epi_cil *ref = epi_cil_alloc(m->nc, p.m);
  const size_t nr = m->nc * (size_t)p.m;
  double *out_ref = malloc(nr * sizeof *out_ref), *in = malloc(nr * sizeof *in);
  double *t[NT];
  for (int k = 0; k < NT; k++) t[k] = malloc((size_t)cycles * sizeof *t[k]);
  size_t retracted = 0;
  int differ = 0;
  for (int i = 0; i < cycles; i++) {
    double t0 = now();
    epi_substrate_relax(s, &p, integ, rng);
    t[T_RELAX][i] = now() - t0 - clock_cost;
    memcpy(in, epi_substrate_rays(s), nr * sizeof *in); /* the oracle's input, not timed */
    if (i % 2) t[T_ORACLE][i] = time_oracle(ref, m, in, out_ref);
    double t1 = now();
    epi_substrate_contact(s, &m->box, m->bx, m->by);
    t[T_CONTACT][i] = now() - t1 - clock_cost;
    if (i % 2 == 0) t[T_ORACLE][i] = time_oracle(ref, m, in, out_ref);
    differ |= memcmp(out_ref, epi_substrate_rays(s), nr * sizeof *out_ref) != 0;
    double t3 = now();
    epi_substrate_traction(s, p.h0);
    double t4 = now();
    epi_substrate_basal_update(s, m, &p, integ);
    double t5 = now();
    epi_mesh_cache_refresh(m, &p);
    double t6 = now();
    t[T_TRACTION][i] = t4 - t3 - clock_cost;
    t[T_BASAL][i] = t5 - t4 - clock_cost;
    t[T_CACHE][i] = t6 - t5 - clock_cost;
    t[T_SUM][i] = t[T_RELAX][i] + t[T_CONTACT][i] + t[T_TRACTION][i] + t[T_BASAL][i] +
                  t[T_CACHE][i];
    t[T_RATIO][i] = t[T_CONTACT][i] / t[T_ORACLE][i];
    retracted += epi_substrate_retracted(s);
  }
  /* the real entry point, for comparison (includes parameter checks) */
  for (int i = 0; i < cycles; i++) {
    double t7 = now();
    epi_substrate_step(s, m, &p, integ, rng);
    t[T_STEP][i] = now() - t7 - clock_cost;
  }
  double med[NT];
  for (int k = 0; k < NT; k++) {
    gsl_sort(t[k], 1, (size_t)cycles);
    med[k] = gsl_stats_median_from_sorted_data(t[k], 1, (size_t)cycles);
    free(t[k]);
  }
  const double f = 1e6 / m->nc;
  const int met = med[T_SUM] * f <= GOAL_US && med[T_STEP] * f <= GOAL_US;
  const int met_c = med[T_RATIO] <= GOAL_RATIO;
  printf("%-9s %7zu cells %5d cycles %s | relax %.3f  contact %.3f (oracle %.3f, new/old %.2f: "
         "goal <= %.2f %s)  traction %.3f  basal %.3f  cache %.3f | sum %.3f  step %.3f "
         "us/cell/cycle: goal <= %.1f %s | %.1f rays retracted/cell%s\n",
         epi_scene_kind_name(kind), m->nc, cycles, clock_id == CLOCK_MONOTONIC ? "wall" : "cpu ",
         med[T_RELAX] * f, med[T_CONTACT] * f, med[T_ORACLE] * f, med[T_RATIO], GOAL_RATIO,
         met_c ? "met" : "NOT met", med[T_TRACTION] * f, med[T_BASAL] * f, med[T_CACHE] * f,
         med[T_SUM] * f, med[T_STEP] * f, GOAL_US, met ? "met" : "NOT met",
         (double)retracted / cycles / m->nc, differ ? " | OUTPUT DIFFERS FROM THE ORACLE" : "");
  fflush(stdout);
  if (differ) exit(2);
  free(out_ref);
  free(in);
  epi_cil_free(ref);
  epi_substrate_free(s);
  epi_mesh_free(m);
}

int main(int argc, char **argv)
{
  long max_cells = argc > 1 ? atol(argv[1]) : 100000;
  gsl_rng *rng = gsl_rng_alloc(epi_rng_kind_type(EPI_RNG_DEFAULT));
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
