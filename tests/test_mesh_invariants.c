/* test_mesh_invariants - after 10^5 accepted moves the mesh is still a valid polygon mesh:
 * convex cells with >= 3 sides, symmetric adjacency, vertex fans, cached geometry equal to
 * recomputed geometry, and the periodic box area conserved.  Also on an open island and a
 * stripe, and through whole MC cycles (the pipelined epi_mc_cycle) on a periodic and an open
 * tissue.  The checker itself is shown to catch a broken mesh. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "testlib.h"

/* by_cycles: 0 single attempts; 1 whole MC cycles (epi_mc_cycle, which draws its attempts
 * ahead and meets vertices removed in between); 2 whole cycles in blocked order (blocks of
 * 32 vertices, which removals shrink and splits extend). */
static void run(const char *name, epi_scene *sc, double K, double chi, long want_accepted,
                int by_cycles)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.chi = chi;
  p.K = K;
  char err[256], msg[256];
  epi_mesh *m = epi_scene_build(sc, &p, err, sizeof err);
  if (!CHECK(m != NULL, "%s: scene: %s", name, err)) return;
  double box_area = m->box.lx * m->box.ly;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 7);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  if (by_cycles == 2) {
    o.order = EPI_MC_ORDER_BLOCKED;
    o.block_size = 32;
  }
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  long accepted = 0, checks = 0, attempts = 0;
  while (accepted < want_accepted) {
    if (by_cycles) {
      epi_mc_cycle(m, &p, &o, rng, &st);
      accepted = (long)(st.accepted[0] + st.accepted[1] + st.accepted[2]);
      attempts += 10000; /* check after every cycle */
    } else {
      accepted += epi_mc_attempt(m, &p, &o, rng, &st);
      ++attempts;
    }
    if (attempts % 10000 == 0) {
      checks++;
      if (!CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "%s: after %ld accepted moves: %s",
                 name, accepted, msg))
        break;
    }
  }
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "%s: final mesh valid: %s", name, msg);
  CHECK(st.accepted[EPI_MOVE_SPLIT] > 0 && st.accepted[EPI_MOVE_COLLAPSE] > 0,
        "%s: topological moves were accepted (split %llu, collapse %llu)", name,
        (unsigned long long)st.accepted[1], (unsigned long long)st.accepted[2]);
  if (m->box.kind == EPI_BOX_PERIODIC)
    CHECK_REL(epi_mesh_total_area(m), box_area, 1e-12, "%s: periodic box area conserved", name);
  CHECK_REL(epi_mesh_energy_cached(m), epi_mesh_energy_total(m, &p), 1e-10,
            "%s: cached energy equals the energy from scratch", name);
  testlib_note("%s: %ld accepted (displace %llu, split %llu, collapse %llu), %ld checks, nv %zu",
               name, accepted, (unsigned long long)st.accepted[0],
               (unsigned long long)st.accepted[1], (unsigned long long)st.accepted[2], checks, m->nv);

  /* the checker catches damage: a reversed ring, a broken neighbour slot */
  epi_mesh *bad = epi_mesh_clone(m);
  epi_ring_slot *r = epi_mesh_ring(bad, 0);
  int32_t t = r[0].v;
  r[0].v = r[1].v;
  r[1].v = t;
  CHECK(epi_mesh_check(bad, msg, sizeof msg) != 0, "%s: a swapped ring is caught", name);
  epi_mesh_free(bad);
  bad = epi_mesh_clone(m);
  for (int k = 0; k < bad->cell[0].n; k++)
    if (epi_mesh_ring(bad, 0)[k].nbr != EPI_FREE) {
      epi_mesh_ring(bad, 0)[k].nbr = EPI_FREE;
      break;
    }
  CHECK(epi_mesh_check(bad, msg, sizeof msg) != 0, "%s: a lost neighbour slot is caught", name);
  epi_mesh_free(bad);
  gsl_rng_free(rng);
  epi_mesh_free(m);
}

int main(void)
{
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_CONFLUENT;
  sc.nx = sc.ny = 12;
  run("periodic", &sc, 0.45, 0.01, 100000, 0);
  sc.zeta = 1.2;
  run("periodic zeta=1.2, soft K=0.2", &sc, 0.2, 0.02, 100000, 0);
  run("periodic zeta=1.2, soft K=0.2, MC cycles", &sc, 0.2, 0.02, 100000, 1);
  sc.zeta = 1.0;
  run("periodic liquid (chi = 0.1), MC cycles", &sc, 0.5, 0.1, 300000, 1);
  run("periodic liquid (chi = 0.1), MC cycles in blocked order", &sc, 0.5, 0.1, 300000, 2);
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_ISLAND;
  sc.radius = 5;
  run("island", &sc, 0.45, 0.01, 100000, 0);
  run("island, soft K=0.2, MC cycles", &sc, 0.2, 0.02, 100000, 1);
  run("island, soft K=0.2, MC cycles in blocked order", &sc, 0.2, 0.02, 100000, 2);
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_STRIPE;
  sc.nx = 10;
  sc.width = 5;
  run("stripe", &sc, 0.45, 0.01, 100000, 0);
  return testlib_summary();
}
