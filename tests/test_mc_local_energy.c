/* test_mc_local_energy - the dE of every move, computed from the few cells it touches,
 * equals the change of E_T recomputed from scratch; 10^5 random proposals of each kind on a
 * periodic and on an open (island) mesh, and on both with the basal spring term on. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_randist.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "testlib.h"

static void run_case(const char *name, epi_scene *sc, int basal, long nprop)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.chi = 0.02; /* some disorder so that the moves meet varied geometry */
  char err[256];
  epi_mesh *m = epi_scene_build(sc, &p, err, sizeof err);
  if (!CHECK(m != NULL, "%s: scene builds: %s", name, err)) return;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 12345);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats st = {{0}, {0}, {0}, 0, 0};
  for (int k = 0; k < 30; k++) epi_mc_cycle(m, &p, &o, rng, &st);
  if (basal) {
    epi_mesh_basal_alloc(m);
    /* offset the basal centres so the spring term is far from its minimum */
    for (size_t c = 0; c < m->nc; c++) {
      m->bx[c] += 0.3 * gsl_ran_gaussian_ziggurat(rng, 1.0);
      m->by[c] += 0.3 * gsl_ran_gaussian_ziggurat(rng, 1.0);
    }
    epi_mesh_cache_refresh(m, &p);
  }
  long valid[EPI_NMOVES] = {0}, bad[EPI_NMOVES] = {0};
  double worst[EPI_NMOVES] = {0};
  for (int kind = 0; kind < EPI_NMOVES; kind++) {
    for (long t = 0; t < nprop; t++) {
      int32_t v = (int32_t)gsl_rng_uniform_int(rng, m->nv);
      epi_proposal prop;
      epi_mesh *base = m; /* the mesh the proposal is made on */
      if (kind == EPI_MOVE_SPLIT && epi_mesh_vertex_on_outline(m, v) + m->vcells[v].n < 4) {
        /* An ordered tissue has few vertices of degree >= 4: make one by a junction
         * removal (the first half of a T1) on a copy, and split that. */
        if (epi_mc_propose(m, &p, &o, EPI_MOVE_COLLAPSE, v, rng, &prop) != EPI_OK) continue;
        int32_t merged = (prop.v == (int32_t)m->nv - 1) ? prop.w : prop.v;
        base = epi_mesh_clone(m);
        epi_mc_apply(base, &prop);
        v = merged;
      }
      if (epi_mc_propose(base, &p, &o, (epi_move_kind)kind, v, rng, &prop) != EPI_OK) {
        if (base != m) epi_mesh_free(base);
        continue;
      }
      valid[kind]++;
      double e0 = epi_mesh_energy_total(base, &p);
      epi_mesh *m2 = epi_mesh_clone(base);
      if (base != m) epi_mesh_free(base);
      epi_mc_apply(m2, &prop);
      double e1 = epi_mesh_energy_total(m2, &p);
      double diff = fabs((e1 - e0) - prop.dE);
      double scale = fabs(prop.dE) > 1.0 ? fabs(prop.dE) : 1.0;
      if (diff / scale > worst[kind]) worst[kind] = diff / scale;
      if (diff > 1e-9 * scale) bad[kind]++;
      /* the cache after the move is what a full recomputation gives */
      if (fabs(epi_mesh_energy_cached(m2) - e1) > 1e-9 * (1.0 + fabs(e1))) bad[kind]++;
      if (t % 997 == 0) {
        char msg[256];
        int rc = epi_mesh_check(m2, msg, sizeof msg);
        CHECK(rc == 0, "%s %s: mesh after move valid: %s", name, epi_move_name(kind), msg);
      }
      epi_mesh_free(m2);
      /* walk on with the model's own MC (all moves, Metropolis), so that the proposals meet
       * the configurations a run meets */
      epi_mc_attempt(m, &p, &o, rng, &st);
    }
    testlib_note("%s %-8s: %ld valid proposals, worst |dE_local - dE_global| / max(|dE|,1) = %.2e",
                 name, epi_move_name(kind), valid[kind], worst[kind]);
    CHECK(valid[kind] > nprop / 50, "%s %s: enough valid proposals (%ld)", name,
          epi_move_name(kind), valid[kind]);
    CHECK(bad[kind] == 0, "%s %s: %ld proposals with dE mismatch > 1e-9 relative", name,
          epi_move_name(kind), bad[kind]);
  }
  gsl_rng_free(rng);
  epi_mesh_free(m);
}

int main(void)
{
  long nprop = 100000;
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_CONFLUENT;
  sc.nx = sc.ny = 8;
  run_case("periodic", &sc, 0, nprop);
  run_case("periodic+spring", &sc, 1, nprop / 4);
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_ISLAND;
  sc.radius = 4;
  run_case("island", &sc, 0, nprop);
  run_case("island+spring", &sc, 1, nprop / 4);
  return testlib_summary();
}
