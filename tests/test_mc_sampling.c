/* test_mc_sampling - the Metropolis chain samples exp(-E/chi): near a minimum the energy is
 * harmonic in the 2 nv vertex coordinates, two of which (the rigid translations of the
 * periodic tissue) cost nothing, so at small chi <E> - E_min = (nv - 1) chi (half a chi
 * per coordinate).  Checked at two noises with displacement moves through epi_mc_cycle (the
 * pipelined cycle that draws its attempts ahead); a wrong acceptance rule (e.g. exp(-dE /
 * (2 chi)) doubles the ratio), a dE that is not the change of E, or a proposal that is not
 * symmetric would change it.  Hard regime (K = 0.45), a relaxed 6 x 6 tissue, no
 * topological moves.  Measured: 0.997 and 1.006.  The same with the attempts in blocked
 * order (epi_mc_order: blocks of 16 vertices visited in random order), which must sample the
 * same distribution, and with one block (a tissue of at most block_size vertices) is the
 * uniform order draw for draw. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "energy.h"
#include "mc.h"
#include "testlib.h"
#include "tissue.h"

static epi_mc_order order = EPI_MC_ORDER_UNIFORM;

static void cycles(epi_mesh *m, const epi_params *p, gsl_rng *rng, long n, double *mean)
{
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  o.order = order;
  o.block_size = 16; /* 72 vertices: five blocks */
  o.weight[EPI_MOVE_SPLIT] = o.weight[EPI_MOVE_COLLAPSE] = 0.0;
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  double sum = 0.0;
  for (long k = 0; k < n; k++) {
    epi_mc_cycle(m, p, &o, rng, &st);
    sum += epi_mesh_energy_cached(m);
  }
  if (mean) *mean = sum / (double)n;
}

static void check_at_two_noises(const char *name)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.chi = 0.02;
  epi_mesh *m = test_tissue(EPI_SCENE_CONFLUENT, 6, &p);
  gsl_rng *rng = test_rng(5);
  test_mc_run(m, &p, rng, 3000, NULL); /* split the square lattice and relax the topology */
  /* the minimum of this topology: quench with ever smaller steps and noise */
  epi_params q = p;
  for (int s = 0; s < 6; s++) {
    q.dr = 0.02 * pow(0.3, s);
    q.chi = 1e-5 * pow(0.1, s);
    cycles(m, &q, rng, 2000, NULL);
  }
  const double e_min = epi_mesh_energy_cached(m);
  const double dof = (double)m->nv - 1.0; /* (2 nv - 2) / 2 */
  testlib_note("%s: %zu vertices, E_min = %.10f", name, m->nv, e_min);
  const double chis[2] = {5e-5, 2e-4};
  for (int i = 0; i < 2; i++) {
    epi_params t = p;
    t.chi = chis[i];
    t.dr = 3.0 * sqrt(chis[i]); /* steps of the thermal amplitude: acceptance ~ 0.5 */
    cycles(m, &t, rng, 3000, NULL); /* equilibrate */
    double mean;
    cycles(m, &t, rng, 40000, &mean);
    double ratio = (mean - e_min) / (dof * t.chi);
    testlib_note("%s, chi = %g: ratio %.4f", name, t.chi, ratio);
    CHECK(fabs(ratio - 1.0) < 0.08, "%s, chi = %g: <E> - E_min = %.4g = %.3f x (nv - 1) chi (1 "
          "for Boltzmann sampling of a harmonic well)", name, t.chi, mean - e_min, ratio);
  }
  gsl_rng_free(rng);
  epi_mesh_free(m);
}

/* A tissue of at most block_size vertices is one block: the blocked order is then the
 * uniform order, draw for draw (docs/model.md). */
static void one_block_is_uniform(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.chi = 0.02;
  epi_mesh *a = test_tissue(EPI_SCENE_CONFLUENT, 8, &p), *b = epi_mesh_clone(a);
  gsl_rng *ra = test_rng(9), *rb = test_rng(9);
  epi_mc_opts ou, ob;
  epi_mc_opts_set_defaults(&ou);
  epi_mc_opts_set_defaults(&ob);
  ob.order = EPI_MC_ORDER_BLOCKED;
  ob.block_size = 4096;
  epi_mc_stats su, sb;
  test_mc_lockstep(a, b, &p, &ou, &ob, ra, rb, 300, &su, &sb);
  CHECK(a->nv == b->nv && !memcmp(a->vxy, b->vxy, 2 * a->nv * sizeof *a->vxy) &&
            !memcmp(&su, &sb, sizeof su),
        "one block: the same trajectory as the uniform order (%zu vertices, %llu splits)", a->nv,
        (unsigned long long)su.accepted[EPI_MOVE_SPLIT]);
  ob.block_size = 16; /* several blocks: another sequence */
  epi_mc_cycle(b, &p, &ob, rb, &sb);
  epi_mc_cycle(a, &p, &ou, ra, &su);
  CHECK(memcmp(a->vxy, b->vxy, 2 * a->nv * sizeof *a->vxy) != 0,
        "several blocks: another trajectory");
  gsl_rng_free(ra);
  gsl_rng_free(rb);
  epi_mesh_free(a);
  epi_mesh_free(b);
}

int main(void)
{
  one_block_is_uniform();
  order = EPI_MC_ORDER_UNIFORM;
  check_at_two_noises("uniform order");
  order = EPI_MC_ORDER_BLOCKED;
  check_at_two_noises("blocked order");
  return testlib_summary();
}
