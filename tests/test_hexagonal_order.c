/* test_hexagonal_order - polygon order of a confluent monolayer (Fig. 2b).
 *
 * 1. Hexagonal order is the hard regime's stable state: a hexagonal (brick) tiling made
 *    from the square lattice by splitting its 4-fold vertices with alternating cuts keeps
 *    (relaxed) >= 90% hexagons under the full MC at K = 0.5 (hard), and loses it at K = 0.2
 *    (soft) at the same noise.
 * From the square lattice the order is reached only by annealing chi: that is
 * tests/test_fig2b_order.sh (docs/model.md, "Ordering from the square lattice"). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "testlib.h"
#include "tissue.h"

#define N 12

/* Brick tiling: split lattice vertex (i, j) along one diagonal in even rows, the other in
 * odd rows, so that every cell gains exactly two sides. */
static void make_brick(epi_mesh *m, const epi_params *p, gsl_rng *rng)
{
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  const size_t n0 = m->nv;
  const double a = sqrt(p->a0); /* lattice spacing at zeta = 1 */
  for (size_t v = 0; v < n0; v++) {
    int j = (int)lround(m->vxy[2 * v + 1] / a); /* the lattice row of the vertex */
    for (int t = 0; t < 100; t++) {
      epi_proposal pr;
      if (epi_mc_propose(m, p, &o, EPI_MOVE_SPLIT, (int32_t)v, rng, &pr) != EPI_OK) continue;
      double dx = pr.pv[0] - pr.pw[0], dy = pr.pv[1] - pr.pw[1];
      if ((dx * dy > 0) == (j % 2 == 0)) {
        epi_mc_apply(m, &pr);
        break;
      }
    }
  }
}

static double run_from_brick(double K, double chi, long cycles)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.K = K;
  p.chi = chi;
  char msg[256];
  epi_mesh *m = test_tissue(EPI_SCENE_CONFLUENT, N, &p);
  gsl_rng *rng = test_rng(11);
  make_brick(m, &p, rng);
  /* relax the new short junctions (displacements only, nearly no noise) before the test */
  epi_mc_opts relax;
  epi_mc_opts_set_defaults(&relax);
  relax.weight[EPI_MOVE_SPLIT] = relax.weight[EPI_MOVE_COLLAPSE] = 0.0;
  epi_params cold = p;
  cold.chi = 1e-4;
  epi_mc_stats st0;
  memset(&st0, 0, sizeof st0);
  for (int k = 0; k < 2000; k++) epi_mc_cycle(m, &cold, &relax, rng, &st0);
  double f[EPI_MAX_SIDES + 1];
  test_polygon_histogram(m, f);
  CHECK(f[6] > 0.95, "K=%g: the brick tiling is hexagonal (%.3f)", K, f[6]);
  test_mc_run(m, &p, rng, cycles, NULL);
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "mesh valid: %s", msg);
  test_polygon_histogram(m, f);
  testlib_note("from brick, K=%g chi=%g, %ld cycles: 4:%.3f 5:%.3f 6:%.3f 7:%.3f 8:%.3f", K, chi,
               cycles, f[4], f[5], f[6], f[7], f[8]);
  gsl_rng_free(rng);
  epi_mesh_free(m);
  return f[6];
}

int main(void)
{
  double hard = run_from_brick(0.5, 0.04, 5000);
  double soft = run_from_brick(0.2, 0.04, 5000);
  CHECK(hard >= 0.90, "hard regime keeps hexagonal order (%.3f >= 0.90)", hard);
  CHECK(soft <= 0.75, "soft regime loses it at the same noise (%.3f <= 0.75)", soft);

  return testlib_summary();
}
