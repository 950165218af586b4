/* test_free_tension.c - the worked example of docs/contributing.md, "Add an energy term",
 * built against the model with tests/examples/free_tension.h registered (CMakeLists.txt):
 * its parameter is a schema row (default, range, --set), it enters E_i of outline cells by
 * sigma_free times their free length and no other cell's, it is live in the MC (a higher
 * sigma_free shortens the outline), and the generic test_terms checks the rest. */
#include <math.h>
#include <string.h>

#include "config.h"
#include "energy.h"
#include "energy_terms.h"
#include "geometry.h"
#include "testlib.h"
#include "tissue.h"

static double outline_length(const epi_mesh *m)
{
  double L = 0.0;
  for (size_t c = 0; c < m->nc; c++) {
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
    const int n = epi_mesh_cell_unwrap(m, c, x, y);
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    for (int k = 0; k < n; k++)
      if (r[k].nbr == EPI_FREE) L += hypot(x[(k + 1) % n] - x[k], y[(k + 1) % n] - y[k]);
  }
  return L;
}

int main(void)
{
  const epi_config_key *k = epi_config_key_find("params.sigma_free");
  CHECK(k != NULL, "params.sigma_free is a row of the schema");
  epi_config cfg;
  epi_config_init(&cfg);
  CHECK(cfg.params.sigma_free == 0.1, "default %g", cfg.params.sigma_free);
  char err[512];
  CHECK(epi_config_set_arg(&cfg, "params.sigma_free=0.3", err, sizeof err) == 0, "--set: %s", err);
  CHECK(cfg.params.sigma_free == 0.3, "set to %g", cfg.params.sigma_free);
  CHECK(epi_config_set_arg(&cfg, "params.sigma_free=-1", err, sizeof err) != 0 &&
            strstr(err, "params.sigma_free") != NULL,
        "out of range refused naming the key: %s", err);

  epi_params p;
  epi_params_set_defaults(&p);
  epi_mesh *m = test_tissue(EPI_SCENE_ISLAND, 3, &p);
  int outline_cells = 0;
  double worst = 0.0;
  for (size_t c = 0; c < m->nc; c++) {
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
    const int n = epi_mesh_cell_unwrap(m, c, x, y);
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    double freel = 0.0, sh = 0.0, l2 = 0.0;
    for (int q = 0; q < n; q++) {
      const double l = hypot(x[(q + 1) % n] - x[q], y[(q + 1) % n] - y[q]);
      l2 += l * l;
      if (r[q].nbr == EPI_FREE) freel += l;
      else sh += l;
    }
    outline_cells += freel > 0.0;
    const double a = epi_polygon_area(x, y, n);
    const double want = -m->cell[c].J * sh + m->cell[c].K * l2 + p.lambda * (a - p.a0) * (a - p.a0) +
                        p.sigma_free * freel;
    epi_cell_eval ev;
    epi_mesh_cell_evaluate(m, &p, c, &ev);
    worst = fmax(worst, fabs(ev.energy - want));
  }
  CHECK(outline_cells > 5, "%d outline cells", outline_cells);
  CHECK(worst < 1e-12, "E_i = Eq. 7 + sigma_free * free length, every cell (worst %.3g)", worst);

  /* in the MC: a strong free-edge tension shortens the outline */
  gsl_rng *rng = test_rng(3);
  epi_mesh *a = epi_mesh_clone(m), *b = epi_mesh_clone(m);
  epi_params pa = p, pb = p;
  pa.sigma_free = 0.0;
  pb.sigma_free = 2.0;
  epi_mesh_cache_refresh(a, &pa);
  epi_mesh_cache_refresh(b, &pb);
  test_mc_run(a, &pa, rng, 300, NULL);
  test_mc_run(b, &pb, rng, 300, NULL);
  const double La = outline_length(a), Lb = outline_length(b);
  CHECK(Lb < 0.97 * La, "outline %.3f with sigma_free = 2 vs %.3f without", Lb, La);
  char msg[256];
  CHECK(epi_mesh_check(b, msg, sizeof msg) == 0, "mesh valid: %s", msg);
  epi_mesh_free(a);
  epi_mesh_free(b);
  epi_mesh_free(m);
  gsl_rng_free(rng);
  return testlib_summary();
}
