/* test_mesh_tile - epi_mesh_tile makes kx x ky copies of a relaxed periodic tissue: a valid
 * mesh (epi_mesh_check) with kx ky times the cells, vertices, energy and polygon counts,
 * the box area conserved, every copy's cell the same polygon as the original's shifted by
 * whole periods, per-cell K overrides kept, and the full MC runs on it.  Refused for a
 * non-periodic mesh. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "energy.h"
#include "geometry.h"
#include "mc.h"
#include "scene.h"
#include "testlib.h"
#include "tissue.h"

int main(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  p.chi = 0.02;
  epi_mesh *m = test_tissue(EPI_SCENE_CONFLUENT, 6, &p);
  m->cell[4].K = 1.2 * p.K; /* a per-cell override must be copied */
  epi_mesh_cache_refresh(m, &p);
  gsl_rng *rng = test_rng(3);
  test_mc_run(m, &p, rng, 300, NULL); /* an irregular tissue, vertices crossing the box */
  const int kx = 3, ky = 2, nt = kx * ky;
  epi_mesh *t = epi_mesh_tile(m, kx, ky);
  if (!CHECK(t != NULL, "tiled")) return testlib_summary();
  epi_mesh_cache_refresh(t, &p);
  char msg[256];
  CHECK(epi_mesh_check(t, msg, sizeof msg) == 0, "tiled mesh valid: %s", msg);
  CHECK_EQ_INT((int)t->nc, nt * (int)m->nc, "cells");
  CHECK_EQ_INT((int)t->nv, nt * (int)m->nv, "vertices");
  const double e = epi_mesh_energy_total(m, &p), et = epi_mesh_energy_total(t, &p);
  CHECK_CLOSE(et / nt, e, 1e-9 * fabs(e), "energy: %.12g per copy against %.12g", et / nt, e);
  CHECK_CLOSE(epi_mesh_total_area(t), t->box.lx * t->box.ly, 1e-9 * t->box.lx * t->box.ly,
              "the cells cover the box");
  double f[EPI_MAX_SIDES + 1], ft[EPI_MAX_SIDES + 1];
  test_polygon_histogram(m, f);
  test_polygon_histogram(t, ft);
  int same_hist = 1;
  for (int k = 0; k <= EPI_MAX_SIDES; k++) same_hist &= fabs(f[k] - ft[k]) < 1e-12;
  CHECK(same_hist, "same polygon distribution");
  /* copy (i, j) of cell c: the same polygon shifted by (i lx, j ly) */
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES], xt[EPI_MAX_SIDES], yt[EPI_MAX_SIDES];
  double worst = 0.0;
  int same_k = 1;
  for (int j = 0; j < ky; j++)
    for (int i = 0; i < kx; i++)
      for (size_t c = 0; c < m->nc; c++) {
        size_t tc = c + m->nc * (size_t)(i + kx * j);
        int n = epi_mesh_cell_unwrap(m, c, x, y), nt2 = epi_mesh_cell_unwrap(t, tc, xt, yt);
        if (n != nt2) {
          worst = INFINITY;
          continue;
        }
        for (int k = 0; k < n; k++) {
          double dx = xt[k] - x[k] - i * m->box.lx, dy = yt[k] - y[k] - j * m->box.ly;
          worst = fmax(worst, hypot(dx, dy));
        }
        same_k &= t->cell[tc].K == m->cell[c].K && t->cell[tc].J == m->cell[c].J;
      }
  CHECK(worst < 1e-9, "every copy is the original shifted by whole periods (worst %.3g)", worst);
  CHECK(same_k, "per-cell J and K copied (cell 4 of every copy has K = %g)", t->cell[4].K);
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  test_mc_run(t, &p, rng, 200, &st);
  CHECK(epi_mesh_check(t, msg, sizeof msg) == 0, "after 200 MC cycles: %s", msg);
  CHECK(st.accepted[EPI_MOVE_DISPLACE] > 0, "the MC moves vertices of the tiled mesh");
  epi_mesh *island = test_tissue(EPI_SCENE_ISLAND, 3, &p);
  CHECK(epi_mesh_tile(island, 2, 2) == NULL, "an island is not tiled");
  CHECK(epi_mesh_tile(m, 0, 2) == NULL, "kx = 0 refused");
  epi_mesh_free(island);
  epi_mesh_free(t);
  epi_mesh_free(m);
  gsl_rng_free(rng);
  return testlib_summary();
}
