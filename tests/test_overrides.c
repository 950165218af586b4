/* test_overrides.c - the rule that combines per-cell J/K overrides (epi_override_apply), in
 * the one function the scene builder, a live params.J/K change (sim_run_set) and a live
 * cells.<id>.J (sim_control) use: absolute values replace, scales multiply, overrides apply
 * in list order; and the scene builder's result is what epi_scene_cells_set_JK recomputes
 * from the recorded cells after the defaults change. */
#include "scene.h"
#include "testlib.h"

int main(void)
{
  epi_override a = {0}, b = {0};
  a.has_J = 1, a.J = 0.5, a.has_J_scale = 1, a.J_scale = 2.0; /* replace, then scale */
  b.has_K_scale = 1, b.K_scale = 3.0;
  double J = 0.375, K = 0.45;
  epi_override_apply(&a, &J, &K);
  CHECK(J == 1.0 && K == 0.45, "absolute then scale: J %g (want 1), K %g untouched", J, K);
  epi_override_apply(&b, &J, &K);
  CHECK(J == 1.0 && K == 0.45 * 3.0, "second override scales K: %g", K);
  /* order matters: a scale applied before a later absolute value is lost */
  double J2 = 0.375, K2 = 0.45;
  epi_override sc = {0};
  sc.has_J_scale = 1, sc.J_scale = 4.0;
  epi_override_apply(&sc, &J2, &K2);
  epi_override_apply(&a, &J2, &K2);
  CHECK(J2 == 1.0, "a later absolute value wins over an earlier scale: %g", J2);

  epi_params p;
  epi_params_set_defaults(&p);
  epi_scene s;
  epi_scene_set_defaults(&s);
  s.kind = EPI_SCENE_ISLAND;
  s.radius = 3;
  s.n_overrides = 2;
  s.overrides[0] = (epi_override){.center = 3, .has_K = 1, .K = 0.9};
  s.overrides[1] = (epi_override){.n_ids = 2, .ids = {0, 1}, .has_K_scale = 1, .K_scale = 0.5,
                                  .has_J_scale = 1, .J_scale = 1.5};
  char err[256];
  epi_mesh *m = epi_scene_build(&s, &p, err, sizeof err);
  CHECK(m != NULL, "island with overrides: %s", m ? "" : err);
  if (!m) return testlib_summary();
  int n[EPI_MAX_OVERRIDES], cells[EPI_MAX_OVERRIDES][EPI_MAX_OVERRIDE_IDS];
  for (int k = 0; k < s.n_overrides; k++)
    n[k] = epi_scene_override_cells(m, &s.overrides[k], cells[k], EPI_MAX_OVERRIDE_IDS);
  CHECK(n[0] == 3 && n[1] == 2, "override cells: %d, %d", n[0], n[1]);
  int nK = 0;
  for (size_t c = 0; c < m->nc; c++) nK += m->cell[c].K == 0.9;
  CHECK(nK >= 1, "the centre cells got K = 0.9 (%d)", nK);
  CHECK(m->cell[0].J == p.J * 1.5, "cell 0: J scaled: %g", m->cell[0].J);

  epi_mesh *m2 = epi_mesh_clone(m);
  epi_scene_cells_set_JK(&s, &p, n, (const int(*)[EPI_MAX_OVERRIDE_IDS])cells, m2);
  int same = 1;
  for (size_t c = 0; c < m->nc; c++)
    same &= m->cell[c].J == m2->cell[c].J && m->cell[c].K == m2->cell[c].K;
  CHECK(same, "recomputing from the recorded cells gives the builder's J, K for every cell");

  /* a new default reaches the cells no absolute value covers */
  p.K = 0.3;
  epi_scene_cells_set_JK(&s, &p, n, (const int(*)[EPI_MAX_OVERRIDE_IDS])cells, m2);
  int ok = 1;
  for (size_t c = 0; c < m2->nc; c++) {
    double wJ = 0.375, wK = 0.3;
    for (int k = 0; k < s.n_overrides; k++)
      for (int q = 0; q < n[k]; q++)
        if (cells[k][q] == (int)c) epi_override_apply(&s.overrides[k], &wJ, &wK);
    ok &= m2->cell[c].J == wJ && m2->cell[c].K == wK;
  }
  CHECK(ok, "after params.K = 0.3 every cell follows the rule");
  CHECK(m2->cell[0].K == 0.3 * 0.5 || m2->cell[0].K == 0.9 * 0.5, "cell 0: K = %g", m2->cell[0].K);
  epi_mesh_free(m2);
  epi_mesh_free(m);
  return testlib_summary();
}
