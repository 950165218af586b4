/* test_terms.c - every registered energy term (model/terms/registry.h), whatever it is:
 *
 *  1. its gradient (epi_term_gradient, from the ring) against central finite differences of
 *     its energy (epi_term_energy, from the ring's measures): two independent codes;
 *  2. its energy against the full evaluation: the terms' energies summed over the registry
 *     are epi_cell_evaluate's E_i for every cell, and over the cells epi_mesh_energy_total;
 *  3. its line tension against the ablation protocol: the d/dl of the part an edge owns
 *     (epi_term_edge_tension) is the derivative of epi_term_edge, and for every junction the
 *     protocol of Fig. 2a applied to this term alone, by central differences of its energy
 *     with the edge's own part removed, equals the analytic form own tension - dE_t/dl from
 *     its gradient; summed over the terms, that is the model's epi_tension_analytic and
 *     epi_tension_fd_refined (model/tension.c);
 *  4. its parameters are rows params.<name> of the configuration schema.
 * On an island (free edges) and a perturbed periodic tiling, both with basal centres off
 * their cells' centroids and per-cell J and K, so every term is non-zero.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "energy.h"
#include "energy_terms.h"
#include "tension.h"
#include "test_tension_meshes.h"
#include "testlib.h"
#include "tissue.h"

static epi_term_cell cell_of(const epi_mesh *m, size_t c)
{
  epi_term_cell tc = {m->cell[c].J, m->cell[c].K, &m->box, m->bx[c], m->by[c]};
  return tc;
}

static double term_energy_at(int t, const double *x, const double *y, const epi_ring_slot *ring,
                             int n, const epi_term_cell *tc, const epi_params *p)
{
  epi_ring_measures mz;
  epi_ring_measure(x, y, ring, n, &mz);
  return epi_term_energy(t, &mz, tc, p);
}

/* Largest gradient component and sum of |E_t| seen per term over all the meshes: every term
 * must be non-zero on some mesh (a free-edge term is zero on a periodic one). */
static double seen_gradient[EPI_NTERMS], seen_energy[EPI_NTERMS];

/* 1. gradient vs central differences, every cell; worst relative error over the mesh. */
static void check_gradients(const epi_mesh *m, const epi_params *p, const char *what)
{
  for (int t = 0; t < EPI_NTERMS; t++) {
    double worst = 0.0, scale = 0.0;
    for (size_t c = 0; c < m->nc; c++) {
      double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES], gx[EPI_MAX_SIDES] = {0}, gy[EPI_MAX_SIDES] = {0};
      const int n = epi_mesh_cell_unwrap(m, c, x, y);
      const epi_ring_slot *ring = epi_mesh_ring(m, c);
      const epi_term_cell tc = cell_of(m, c);
      const epi_ring_view r = {x, y, ring, n};
      epi_term_gradient(t, &r, &tc, p, gx, gy);
      const double h = 1e-6;
      for (int k = 0; k < n; k++)
        for (int dim = 0; dim < 2; dim++) {
          double *q = dim ? &y[k] : &x[k], save = *q;
          *q = save + h;
          double ep = term_energy_at(t, x, y, ring, n, &tc, p);
          *q = save - h;
          double em = term_energy_at(t, x, y, ring, n, &tc, p);
          *q = save;
          double fd = (ep - em) / (2 * h), an = dim ? gy[k] : gx[k];
          worst = fmax(worst, fabs(fd - an));
          scale = fmax(scale, fabs(an));
        }
    }
    seen_gradient[t] = fmax(seen_gradient[t], scale);
    CHECK(worst <= 1e-7 * scale, "%s: term %s gradient vs central difference: %.3g (scale %.3g)",
          what, epi_term_info_at(t)->name, worst, scale);
  }
}

/* 2. energies: sum over terms = E_i of the model, sum over cells = E_T. */
static void check_energies(const epi_mesh *m, const epi_params *p, const char *what)
{
  double worst = 0.0, total = 0.0;
  double per_term[EPI_NTERMS] = {0};
  for (size_t c = 0; c < m->nc; c++) {
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
    const int n = epi_mesh_cell_unwrap(m, c, x, y);
    const epi_term_cell tc = cell_of(m, c);
    double e = 0.0;
    for (int t = 0; t < EPI_NTERMS; t++) {
      double et = term_energy_at(t, x, y, epi_mesh_ring(m, c), n, &tc, p);
      per_term[t] += fabs(et);
      e += et;
    }
    epi_cell_eval ev;
    epi_mesh_cell_evaluate(m, p, c, &ev);
    worst = fmax(worst, fabs(e - ev.energy) / fmax(1.0, fabs(ev.energy)));
    total += e;
  }
  CHECK(worst < 1e-14, "%s: sum of the terms vs epi_cell_evaluate: worst relative %.3g", what,
        worst);
  CHECK_REL(total, epi_mesh_energy_total(m, p), 1e-12, "%s: sum over cells and terms vs E_T",
            what);
  for (int t = 0; t < EPI_NTERMS; t++) seen_energy[t] += per_term[t];
}

/* The distinct cells around the junction's two vertices. */
static int cells_around(const epi_mesh *m, const epi_junction *j, int32_t *cells)
{
  int nc = 0;
  const int32_t vs[2] = {j->a, j->b};
  for (int s = 0; s < 2; s++)
    for (int q = 0; q < m->vcells[vs[s]].n; q++) {
      int32_t c = m->vcells[vs[s]].cell[q], dup = 0;
      for (int r = 0; r < nc; r++) dup |= cells[r] == c;
      if (!dup) cells[nc++] = c;
    }
  return nc;
}

/* Term t's E_rest over the junction's cells with its vertices pulled apart by dl. */
static double rest_energy(const epi_mesh *m, const epi_params *p, int t, const epi_junction *j,
                          double ux, double uy, double dl)
{
  int32_t cells[2 * EPI_MAX_VCELLS];
  const int nc = cells_around(m, j, cells);
  double e = 0.0;
  for (int q = 0; q < nc; q++) {
    const size_t c = (size_t)cells[q];
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
    const int n = epi_mesh_cell_unwrap(m, c, x, y);
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    int ka = -1, kb = -1;
    for (int k = 0; k < n; k++) {
      if (ring[k].v == j->a) ka = k;
      if (ring[k].v == j->b) kb = k;
    }
    if (ka >= 0) x[ka] -= 0.5 * dl * ux, y[ka] -= 0.5 * dl * uy;
    if (kb >= 0) x[kb] += 0.5 * dl * ux, y[kb] += 0.5 * dl * uy;
    const epi_term_cell tc = cell_of(m, c);
    e += term_energy_at(t, x, y, ring, n, &tc, p);
    if ((int32_t)c == j->c1 || (int32_t)c == j->c2)
      e -= epi_term_edge(t, hypot(x[kb] - x[ka], y[kb] - y[ka]), 1, &tc, p);
  }
  return e;
}

/* Term t's analytic tension: own tension in both cells - dE_t/dl from its gradient. */
static double analytic_tension(const epi_mesh *m, const epi_params *p, int t,
                               const epi_junction *j, double ux, double uy, double l)
{
  int32_t cells[2 * EPI_MAX_VCELLS];
  const int nc = cells_around(m, j, cells);
  double d = 0.0;
  for (int q = 0; q < nc; q++) {
    const size_t c = (size_t)cells[q];
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES], gx[EPI_MAX_SIDES] = {0}, gy[EPI_MAX_SIDES] = {0};
    const int n = epi_mesh_cell_unwrap(m, c, x, y);
    const epi_ring_view r = {x, y, epi_mesh_ring(m, c), n};
    const epi_term_cell tc = cell_of(m, c);
    epi_term_gradient(t, &r, &tc, p, gx, gy);
    for (int k = 0; k < n; k++) {
      const double gu = gx[k] * ux + gy[k] * uy;
      if (r.slot[k].v == j->a) d -= 0.5 * gu;
      if (r.slot[k].v == j->b) d += 0.5 * gu;
    }
  }
  const epi_term_cell t1 = cell_of(m, (size_t)j->c1), t2 = cell_of(m, (size_t)j->c2);
  return epi_term_edge_tension(t, l, 1, &t1, p) + epi_term_edge_tension(t, l, 1, &t2, p) - d;
}

/* 3. line tension vs the ablation protocol, term by term and summed. */
static void check_tensions(const epi_mesh *m, const epi_params *p, const char *what)
{
  const size_t nj = epi_mesh_junctions(m, NULL, 0);
  epi_junction *js = malloc(nj * sizeof *js);
  epi_mesh_junctions(m, js, nj);
  CHECK(nj > 10, "%s: %zu junctions", what, nj);
  double worst_term[EPI_NTERMS] = {0}, worst_edge[EPI_NTERMS] = {0}, worst_sum = 0.0,
         worst_fd = 0.0;
  for (size_t i = 0; i < nj; i++) {
    double dx = m->vxy[2 * js[i].b] - m->vxy[2 * js[i].a];
    double dy = m->vxy[2 * js[i].b + 1] - m->vxy[2 * js[i].a + 1];
    epi_box_minimg(&m->box, &dx, &dy);
    const double l = hypot(dx, dy), ux = dx / l, uy = dy / l, h = 1e-6;
    const epi_term_cell t1 = cell_of(m, (size_t)js[i].c1);
    double sum = 0.0;
    for (int t = 0; t < EPI_NTERMS; t++) {
      const double fd = -(rest_energy(m, p, t, &js[i], ux, uy, h) -
                          rest_energy(m, p, t, &js[i], ux, uy, -h)) / (2 * h);
      const double an = analytic_tension(m, p, t, &js[i], ux, uy, l);
      worst_term[t] = fmax(worst_term[t], fabs(fd - an) / fmax(1.0, fabs(an)));
      sum += an;
      /* the edge's own tension is the derivative of the energy it owns */
      const double de = (epi_term_edge(t, l + h, 1, &t1, p) - epi_term_edge(t, l - h, 1, &t1, p)) /
                        (2 * h);
      worst_edge[t] = fmax(worst_edge[t], fabs(de - epi_term_edge_tension(t, l, 1, &t1, p)));
    }
    double T, Tfd;
    epi_tension_analytic(m, p, &js[i], &T, NULL);
    worst_sum = fmax(worst_sum, fabs(sum - T) / fmax(1.0, fabs(T)));
    epi_tension_fd_refined(m, p, &js[i], 1e-2, 1e-8, 1e-6, &Tfd, NULL);
    worst_fd = fmax(worst_fd, fabs(sum - Tfd));
  }
  for (int t = 0; t < EPI_NTERMS; t++) {
    CHECK(worst_term[t] < 1e-6, "%s: term %s: protocol by central differences vs analytic: %.3g",
          what, epi_term_info_at(t)->name, worst_term[t]);
    CHECK(worst_edge[t] < 1e-7, "%s: term %s: edge tension vs d(edge energy)/dl: %.3g", what,
          epi_term_info_at(t)->name, worst_edge[t]);
  }
  CHECK(worst_sum < 1e-12, "%s: terms' tensions summed vs epi_tension_analytic: %.3g", what,
        worst_sum);
  CHECK(worst_fd < 1e-5, "%s: terms' tensions summed vs epi_tension_fd_refined: %.3g", what,
        worst_fd);
  free(js);
}

/* Basal centres off the centroids and per-cell J and K, so that every term is non-zero. */
static void perturb(epi_mesh *m, const epi_params *p, gsl_rng *rng)
{
  if (!m->bx) epi_mesh_basal_alloc(m);
  epi_mesh_cache_refresh(m, p);
  for (size_t c = 0; c < m->nc; c++) {
    m->bx[c] = m->cell[c].ax + 0.3 * (gsl_rng_uniform(rng) - 0.5);
    m->by[c] = m->cell[c].ay + 0.3 * (gsl_rng_uniform(rng) - 0.5);
    m->cell[c].J = p->J * (1.0 + 0.2 * (gsl_rng_uniform(rng) - 0.5));
    m->cell[c].K = p->K * (1.0 + 0.2 * (gsl_rng_uniform(rng) - 0.5));
  }
  epi_mesh_cache_refresh(m, p);
}

static void check_all(epi_mesh *m, const epi_params *p, const char *what)
{
  char msg[256];
  CHECK(epi_mesh_check(m, msg, sizeof msg) == 0, "%s: valid mesh: %s", what, msg);
  check_gradients(m, p, what);
  check_energies(m, p, what);
  check_tensions(m, p, what);
}

static void check_registry(void)
{
  CHECK(EPI_NTERMS >= 4, "the four terms of Eq. 7 are registered (%d)", EPI_NTERMS);
  for (int t = 0; t < EPI_NTERMS; t++) {
    const epi_term_info *ti = epi_term_info_at(t);
    CHECK(ti && ti->name[0], "term %d has a name", t);
    for (int k = 0; ti && k < ti->nparams; k++) {
      char key[64];
      snprintf(key, sizeof key, "params.%s", ti->param[k]);
      const epi_config_key *ck = epi_config_key_find(key);
      CHECK(ck != NULL && ck->type == EPI_CFG_DOUBLE, "term %s: %s is a row of the schema",
            ti->name, key);
    }
  }
  CHECK(epi_term_info_at(EPI_NTERMS) == NULL, "no term past the end");
}

int main(void)
{
  check_registry();
  epi_params p;
  epi_params_set_defaults(&p);
  /* a term that ships off (its parameter 0 by default: the trajectories stay bit for bit,
   * docs/contributing.md) is checked switched on, at 0.1 or its range's maximum */
#define SWITCH_ON(name, scope, def, lo, hi, lo_open, live, help) \
  if (p.name == 0.0) p.name = fmin(0.1, (hi));
  EPI_TERMS_PARAMS(SWITCH_ON)
#undef SWITCH_ON
  p.a0 = 1.1; /* the area term's gradient is not zero at a = a0 */
  gsl_rng *rng = test_rng(11);

  epi_mesh *island = test_tissue(EPI_SCENE_ISLAND, 3, &p);
  test_mc_run(island, &p, rng, 50, NULL);
  perturb(island, &p, rng);
  check_all(island, &p, "island");
  epi_mesh_free(island);

  const double l0 = sqrt(2.0 * p.a0 / (3.0 * sqrt(3.0)));
  epi_mesh *hex = hex_periodic(4, 4, 0.95 * l0, &p);
  for (size_t v = 0; v < hex->nv; v++) {
    hex->vxy[2 * v] += 0.05 * (gsl_rng_uniform(rng) - 0.5);
    hex->vxy[2 * v + 1] += 0.05 * (gsl_rng_uniform(rng) - 0.5);
  }
  perturb(hex, &p, rng);
  check_all(hex, &p, "periodic");
  epi_mesh_free(hex);

  for (int t = 0; t < EPI_NTERMS; t++) {
    CHECK(seen_gradient[t] > 1e-4, "term %s has a gradient (largest component %.3g)",
          epi_term_info_at(t)->name, seen_gradient[t]);
    CHECK(seen_energy[t] > 1e-6, "term %s contributes (sum |E_t| = %.3g)",
          epi_term_info_at(t)->name, seen_energy[t]);
  }
  gsl_rng_free(rng);
  return testlib_summary();
}
