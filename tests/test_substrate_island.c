/* test_substrate_island.c - the substrate layer on a real tissue (MC + substrate):
 * - island: row-1 cells (a free edge) have a larger mean outward traction F_p . r_hat than
 *   interior cells, and it is positive (protrusions grow into the free space; CIL retracts
 *   them inside), with the difference well outside its standard error;
 * - the energy cache stays exact through the steps (epi_substrate_step refreshes it), and
 *   the MC's local dE equals the global change of E_T with the spring term on and the
 *   basal centres displaced by the substrate dynamics itself (not by hand);
 * - confluent (periodic) tissue: no systematic traction (mean |<F>| small against the
 *   island edge's), so a periodic box is symmetric on average.
 */
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "energy.h"
#include "mc.h"
#include "rows.h"
#include "scene.h"
#include "substrate.h"
#include "testlib.h"

static int on_edge(const epi_mesh *m, size_t c)
{
  for (int k = 0; k < m->cell[c].n; k++)
    if (epi_mesh_ring(m, c)[k].nbr == EPI_FREE) return 1;
  return 0;
}

/* Local dE of random proposals against E_T before/after applying them. */
static void check_local_dE(const epi_mesh *m, const epi_params *p, gsl_rng *rng, int n)
{
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  int valid = 0, bad = 0;
  double worst = 0;
  for (int t = 0; t < n; t++) {
    int32_t v = (int32_t)gsl_rng_uniform_int(rng, m->nv);
    epi_proposal prop;
    epi_move_kind kind = (epi_move_kind)(t % EPI_NMOVES);
    if (epi_mc_propose(m, p, &o, kind, v, rng, &prop) != EPI_OK) continue;
    valid++;
    double e0 = epi_mesh_energy_total(m, p);
    epi_mesh *m2 = epi_mesh_clone(m);
    epi_mc_apply(m2, &prop);
    double e1 = epi_mesh_energy_total(m2, p);
    double d = fabs((e1 - e0) - prop.dE), scale = fabs(prop.dE) > 1 ? fabs(prop.dE) : 1;
    if (d / scale > worst) worst = d / scale;
    bad += d > 1e-9 * scale;
    epi_mesh_free(m2);
  }
  double off = 0;
  for (size_t c = 0; c < m->nc; c++) off += hypot(m->cell[c].ax - m->bx[c], m->cell[c].ay - m->by[c]);
  CHECK(valid > n / 10 && bad == 0, "local dE = global change with the spring on (%d valid, "
        "%d bad, worst %.2e, mean |dr| %.3f from the substrate run)", valid, bad, worst,
        off / m->nc);
  CHECK(off / m->nc > 1e-3, "basal centres really offset (mean |dr| %.3e)", off / m->nc);
}

int main(void)
{
  epi_params p;
  epi_params_set_defaults(&p);
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_ISLAND;
  sc.radius = 5;
  char err[256];
  epi_mesh *m = epi_scene_build(&sc, &p, err, sizeof err);
  if (!CHECK(m != NULL, "island builds: %s", err)) return testlib_summary();
  epi_mesh_basal_alloc(m);
  epi_mesh_cache_refresh(m, &p);
  epi_substrate *s = epi_substrate_alloc(m->nc, p.m);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 7);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats st = {{0}, {0}, {0}, 0, 0};
  epi_rows *rows = epi_rows_alloc(m->nc);
  const int burn = 150, ncyc = 450;
  /* per-cycle means (one sample per cycle) of the outward traction, edge and interior */
  double *edge = malloc(ncyc * sizeof *edge), *inner = malloc(ncyc * sizeof *inner);
  int ns = 0, cache_bad = 0;
  for (int cyc = 0; cyc < burn + ncyc; cyc++) {
    epi_mc_cycle(m, &p, &o, rng, &st);
    CHECK_EQ_INT(epi_substrate_step(s, m, &p, EPI_INTEGRATOR_EXACT, rng), 0, "step");
    double et = epi_mesh_energy_total(m, &p), ec = epi_mesh_energy_cached(m);
    cache_bad += fabs(et - ec) > 1e-9 * (1 + fabs(et));
    if (cyc < burn) continue;
    epi_rows_compute(rows, m);
    const double *fx = epi_substrate_traction_x(s), *fy = epi_substrate_traction_y(s);
    double se = 0, si = 0;
    int ne = 0, ni = 0;
    for (size_t c = 0; c < m->nc; c++) {
      double tr = fx[c] * rows->rx[c] + fy[c] * rows->ry[c];
      if (on_edge(m, c)) {
        se += tr;
        ne++;
      } else {
        si += tr;
        ni++;
      }
    }
    edge[ns] = se / ne;
    inner[ns] = si / ni;
    ns++;
  }
  CHECK_EQ_INT(cache_bad, 0, "energy cache equals E_T after every substrate step");
  /* cycle means are correlated in time: standard error from blocks of 50 cycles */
  const int bl = 50, nb = ns / bl;
  double be[16];
  for (int b = 0; b < nb; b++) {
    be[b] = gsl_stats_mean(edge + b * bl, 1, bl) - gsl_stats_mean(inner + b * bl, 1, bl);
  }
  double me = gsl_stats_mean(edge, 1, ns), mi = gsl_stats_mean(inner, 1, ns);
  double diff = gsl_stats_mean(be, 1, nb), sem = gsl_stats_sd(be, 1, nb) / sqrt(nb);
  testlib_note("island R=5 (%zu cells): outward traction row 1 %.3e, interior %.3e, "
               "difference %.3e +- %.1e", m->nc, me, mi, diff, sem);
  CHECK(me > 0, "row-1 cells pull outwards on average (%.3e)", me);
  CHECK(diff > 5 * sem && diff > 0, "row 1 outward traction larger than interior (%.3e +- %.1e)",
        diff, sem);
  check_local_dE(m, &p, rng, 3000);

  /* confluent: the mean traction vector over all cells is small against the island edge's */
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_CONFLUENT;
  sc.nx = sc.ny = 8;
  epi_mesh *mc = epi_scene_build(&sc, &p, err, sizeof err);
  if (CHECK(mc != NULL, "confluent builds: %s", err)) {
    epi_mesh_basal_alloc(mc);
    epi_mesh_cache_refresh(mc, &p);
    epi_substrate *sc2 = epi_substrate_alloc(mc->nc, p.m);
    double sx = 0, sy = 0;
    int n = 0;
    for (int cyc = 0; cyc < 300; cyc++) {
      epi_mc_cycle(mc, &p, &o, rng, &st);
      epi_substrate_step(sc2, mc, &p, EPI_INTEGRATOR_EXACT, rng);
      if (cyc < 100) continue;
      for (size_t c = 0; c < mc->nc; c++) {
        sx += epi_substrate_traction_x(sc2)[c];
        sy += epi_substrate_traction_y(sc2)[c];
        n++;
      }
    }
    double mean = hypot(sx / n, sy / n);
    testlib_note("confluent 8x8: |<F>| = %.3e", mean);
    CHECK(mean < 0.2 * me, "confluent: no systematic traction (|<F>| %.3e vs edge %.3e)", mean,
          me);
    epi_substrate_free(sc2);
    epi_mesh_free(mc);
  }
  free(edge);
  free(inner);
  epi_rows_free(rows);
  gsl_rng_free(rng);
  epi_substrate_free(s);
  epi_mesh_free(m);
  return testlib_summary();
}
