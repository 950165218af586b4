/* test_cil_equivalence.c - epi_cil_apply (batched, issue 13) against the routine it replaced
 * (tests/testlib/cil_reference.c, the oracle), bit for bit:
 * - whole trajectories: confluent (periodic), island and expanding island (compressed, then
 *   free), 1000 cycles each of MC + substrate, once with epi_substrate_step and once with the
 *   same step built around the oracle, from the same seed; every ray length P_j and every
 *   basal centre r_b must be equal (memcmp) after every cycle, and so must the counts of
 *   pairs, tips inside and rays retracted;
 * - the two routines on the same input each cycle also give the same output, so a
 *   difference is reported at the first cycle where it happens; on a processor with AVX2
 *   the new routine runs there with its vectorised sector tests (epi_cil.simd) on even
 *   cycles and with the baseline code on odd ones, so both builds of it are compared (the
 *   AVX2 build: cone loop, sector tests and retraction walks; tests/test_cil_walks.c has the
 *   cases these scenes rarely make).
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cil_reference.h"
#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "substrate.h"
#include "testlib.h"

#define CYCLES 1000

typedef struct {
  epi_mesh *mesh;
  epi_substrate *sub;
  gsl_rng *rng;
  epi_mc_stats st;
} run;

static void run_init(run *r, const epi_scene *sc, const epi_params *p)
{
  char err[256];
  r->mesh = epi_scene_build(sc, p, err, sizeof err);
  if (!r->mesh) {
    fprintf(stderr, "test_cil_equivalence: %s\n", err);
    exit(1);
  }
  epi_mesh_basal_alloc(r->mesh);
  epi_mesh_cache_refresh(r->mesh, p);
  r->sub = epi_substrate_alloc(r->mesh->nc, p->m);
  r->rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r->rng, 11);
  memset(&r->st, 0, sizeof r->st);
}

static void run_free(run *r)
{
  epi_substrate_free(r->sub);
  epi_mesh_free(r->mesh);
  gsl_rng_free(r->rng);
}

static void scene(epi_scene_kind kind, const char *name)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.J = 0.375;
  p.K = 0.45;
  p.h0 = 0.01;
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = kind;
  if (kind == EPI_SCENE_CONFLUENT) sc.nx = sc.ny = 12;
  if (kind == EPI_SCENE_ISLAND) sc.radius = 8;
  if (kind == EPI_SCENE_EXPANDING_ISLAND) {
    sc.nx = 10;
    sc.zeta = 0.7;
  }
  run a, b; /* a: epi_substrate_step; b: the same step with the oracle's contact stage */
  run_init(&a, &sc, &p);
  run_init(&b, &sc, &p);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_cil *ref = epi_cil_alloc(a.mesh->nc, p.m), *fresh = epi_cil_alloc(a.mesh->nc, p.m);
  const size_t nr = a.mesh->nc * (size_t)p.m;
  double *out_ref = malloc(nr * sizeof *out_ref), *out_new = malloc(nr * sizeof *out_new);
  if (!ref || !fresh || !out_ref || !out_new) exit(1);
  int first_bad = -1, same_input_bad = -1, counts_bad = -1;
  double retracted = 0;
  const int have_simd = fresh->simd;
  for (int cyc = 0; cyc < CYCLES && first_bad < 0; cyc++) {
    fresh->simd = have_simd && cyc % 2 == 0;
    epi_mc_cycle(a.mesh, &p, &o, a.rng, &a.st);
    epi_mc_cycle(b.mesh, &p, &o, b.rng, &b.st);
    if (epi_substrate_step(a.sub, a.mesh, &p, EPI_INTEGRATOR_EXACT, a.rng)) exit(1);
    /* b: epi_substrate_step's stages in its order, contact by the oracle */
    epi_substrate_relax(b.sub, &p, EPI_INTEGRATOR_EXACT, b.rng);
    double *P = epi_substrate_rays_mut(b.sub);
    if (epi_cil_apply_reference(ref, &b.mesh->box, b.mesh->nc, b.mesh->bx, b.mesh->by, P,
                                out_ref))
      exit(1);
    /* the new routine on the very same input */
    if (epi_cil_apply(fresh, &b.mesh->box, b.mesh->nc, b.mesh->bx, b.mesh->by, P, out_new))
      exit(1);
    if (same_input_bad < 0 && memcmp(out_new, out_ref, nr * sizeof *out_ref) != 0)
      same_input_bad = cyc;
    if (counts_bad < 0 && (fresh->n_pairs != ref->n_pairs || fresh->n_inside != ref->n_inside ||
                           fresh->n_retracted != ref->n_retracted))
      counts_bad = cyc;
    retracted += (double)ref->n_retracted / b.mesh->nc;
    memcpy(P, out_ref, nr * sizeof *P);
    epi_substrate_traction(b.sub, p.h0);
    epi_substrate_basal_update(b.sub, b.mesh, &p, EPI_INTEGRATOR_EXACT);
    epi_mesh_cache_refresh(b.mesh, &p);
    const size_t nc = a.mesh->nc;
    if (nc != b.mesh->nc ||
        memcmp(epi_substrate_rays(a.sub), epi_substrate_rays(b.sub), nr * sizeof(double)) ||
        memcmp(a.mesh->bx, b.mesh->bx, nc * sizeof(double)) ||
        memcmp(a.mesh->by, b.mesh->by, nc * sizeof(double)) ||
        epi_mesh_energy_cached(a.mesh) != epi_mesh_energy_cached(b.mesh))
      first_bad = cyc;
  }
  CHECK(first_bad < 0, "%s: trajectories with epi_cil_apply and with the oracle identical "
        "(every P_j, r_b and E) for %d cycles (first difference at cycle %d)", name, CYCLES,
        first_bad);
  CHECK(same_input_bad < 0, "%s: same input, same P_out bit for bit (first difference at "
        "cycle %d)", name, same_input_bad);
  CHECK(counts_bad < 0, "%s: same pairs / inside / retracted counts (first difference at "
        "cycle %d)", name, counts_bad);
  testlib_note("%s: the new routine's sector tests %s", name,
               have_simd ? "in AVX2 (even cycles, and the trajectory) and baseline (odd cycles)"
                         : "in baseline code only (no AVX2 on this processor)");
  /* the comparison means something only if contact inhibition was busy */
  CHECK(retracted / CYCLES > 5, "%s: %.1f rays retracted per cell per cycle (> 5)", name,
        retracted / CYCLES);
  free(out_ref);
  free(out_new);
  epi_cil_free(ref);
  epi_cil_free(fresh);
  run_free(&a);
  run_free(&b);
}

int main(void)
{
  scene(EPI_SCENE_CONFLUENT, "confluent 12 x 12");
  scene(EPI_SCENE_ISLAND, "island radius 8");
  scene(EPI_SCENE_EXPANDING_ISLAND, "expanding island 10 x 10, zeta 0.7");
  return testlib_summary();
}
