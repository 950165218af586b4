/* test_extreme_params - stiff and extreme cases keep a valid mesh and finite energies:
 * no contractility, very stiff junctions or area, strong compression or stretch, zero and
 * very high noise, large moves, and (with the substrate layer) a very motile island. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"
#include "substrate.h"
#include "testlib.h"

typedef struct {
  const char *name;
  epi_scene_kind kind;
  double J, K, lambda, zeta, chi, dr, h0;
  int substrate;
} extreme_case;

int main(void)
{
  const extreme_case cases[] = {
      {"no contractility K=0", EPI_SCENE_CONFLUENT, 0.375, 0.0, 0.5, 1.0, 0.01, 0.1, 0, 0},
      {"stiff junctions K=20", EPI_SCENE_CONFLUENT, 0.375, 20.0, 0.5, 1.0, 0.01, 0.1, 0, 0},
      {"stiff area lambda=100", EPI_SCENE_CONFLUENT, 0.375, 0.45, 100.0, 1.0, 0.01, 0.1, 0, 0},
      {"compressed zeta=0.3", EPI_SCENE_CONFLUENT, 0.375, 0.45, 0.5, 0.3, 0.01, 0.1, 0, 0},
      {"stretched zeta=3", EPI_SCENE_CONFLUENT, 0.375, 0.45, 0.5, 3.0, 0.01, 0.1, 0, 0},
      {"zero noise chi=0", EPI_SCENE_CONFLUENT, 0.375, 0.45, 0.5, 1.0, 0.0, 0.1, 0, 0},
      {"hot chi=10", EPI_SCENE_CONFLUENT, 0.375, 0.45, 0.5, 1.0, 10.0, 0.1, 0, 0},
      {"large moves dr=0.6", EPI_SCENE_CONFLUENT, 0.375, 0.45, 0.5, 1.0, 0.05, 0.6, 0, 0},
      {"hot island chi=1", EPI_SCENE_ISLAND, 0.375, 0.45, 0.5, 1.0, 1.0, 0.1, 0, 0},
      {"island, strong adhesion J=2", EPI_SCENE_ISLAND, 2.0, 0.45, 0.5, 1.0, 0.01, 0.1, 0, 0},
      {"motile island h0=1", EPI_SCENE_ISLAND, 0.375, 0.45, 0.5, 1.0, 0.005, 0.1, 1.0, 1},
      {"hot stripe chi=1", EPI_SCENE_STRIPE, 0.375, 0.45, 0.5, 1.0, 1.0, 0.1, 0, 0},
  };
  for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
    const extreme_case *x = &cases[k];
    epi_params p;
    epi_params_set_defaults(&p);
    p.J = x->J;
    p.K = x->K;
    p.lambda = x->lambda;
    p.chi = x->chi;
    p.dr = x->dr;
    if (x->substrate) p.h0 = x->h0;
    epi_scene sc;
    epi_scene_set_defaults(&sc);
    sc.kind = x->kind;
    sc.nx = sc.ny = 8;
    sc.zeta = x->zeta;
    sc.radius = 4;
    sc.width = 4;
    char err[256], msg[256];
    epi_mesh *m = epi_scene_build(&sc, &p, err, sizeof err);
    if (!CHECK(m != NULL, "%s: builds: %s", x->name, err)) continue;
    epi_substrate *sub = NULL;
    if (x->substrate) {
      epi_mesh_basal_alloc(m);
      sub = epi_substrate_alloc(m->nc, p.m);
    }
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 17 + k);
    epi_mc_opts o;
    epi_mc_opts_set_defaults(&o);
    epi_mc_stats st;
    memset(&st, 0, sizeof st);
    int ok = 1;
    for (int cyc = 0; cyc < 400 && ok; cyc++) {
      epi_mc_cycle(m, &p, &o, rng, &st);
      if (sub) ok = CHECK(epi_substrate_step(sub, m, &p, EPI_INTEGRATOR_EXACT, rng) == 0,
                          "%s: substrate step", x->name);
      if (cyc % 50 == 49)
        ok = ok && CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "%s: cycle %d: %s", x->name, cyc, msg);
    }
    double e = epi_mesh_energy_total(m, &p);
    CHECK(isfinite(e), "%s: energy finite (%g)", x->name, e);
    CHECK_REL(epi_mesh_energy_cached(m), e, 1e-9, "%s: cached energy exact", x->name);
    if (m->box.kind == EPI_BOX_PERIODIC)
      CHECK_REL(epi_mesh_total_area(m), m->box.lx * m->box.ly, 1e-12, "%s: box area", x->name);
    int maxn = 0;
    for (size_t c = 0; c < m->nc; c++) maxn = m->cell[c].n > maxn ? m->cell[c].n : maxn;
    testlib_note("%-28s E=%10.4g  accepted %6llu/%6llu/%6llu  invalid %6llu/%6llu/%6llu  max sides %d",
                 x->name, e, (unsigned long long)st.accepted[0], (unsigned long long)st.accepted[1],
                 (unsigned long long)st.accepted[2], (unsigned long long)st.invalid[0],
                 (unsigned long long)st.invalid[1], (unsigned long long)st.invalid[2], maxn);
    epi_substrate_free(sub);
    gsl_rng_free(rng);
    epi_mesh_free(m);
  }
  return testlib_summary();
}
