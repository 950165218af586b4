#include "tension.h"

#include <math.h>
#include <string.h>

#include "energy.h"
#include "energy_terms.h"
#include "geometry.h"

/* ---- the gradient of E_i: the registered terms' (energy_terms.h) ---------------------- */

double epi_cell_energy_gradient(const double *x, const double *y, const epi_ring_slot *ring, int n,
                                double J, double K, const epi_params *p, const epi_box *box,
                                int has_basal, double bx, double by, double *gx, double *gy)
{
  epi_ring_measures mz;
  epi_ring_measure(x, y, ring, n, &mz);
  const epi_term_cell tc = {J, K, box, bx, by};
  if (gx) {
    const epi_ring_view r = {x, y, ring, n};
    epi_terms_gradient(&r, &tc, p, has_basal, gx, gy);
  }
  return epi_terms_energy(&mz, &tc, p, has_basal);
}

/* ---- junctions ------------------------------------------------------------------------- */

size_t epi_mesh_junctions(const epi_mesh *m, epi_junction *out, size_t cap)
{
  size_t count = 0;
  for (size_t c = 0; c < m->nc; c++) {
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    int n = m->cell[c].n;
    for (int k = 0; k < n; k++) {
      if (ring[k].nbr == EPI_FREE || (size_t)ring[k].nbr <= c) continue;
      if (out && count < cap) {
        out[count].c1 = (int32_t)c;
        out[count].c2 = ring[k].nbr;
        out[count].k1 = k;
        out[count].a = ring[k].v;
        out[count].b = ring[(k + 1) % n].v;
      }
      count++;
    }
  }
  return count;
}

int epi_junction_at(const epi_mesh *m, size_t c, int k, epi_junction *j)
{
  if (c >= m->nc || k < 0 || k >= m->cell[c].n) return EPI_EINVAL;
  const epi_ring_slot *ring = epi_mesh_ring(m, c);
  if (ring[k].nbr == EPI_FREE) return EPI_EINVAL;
  j->c1 = (int32_t)c;
  j->c2 = ring[k].nbr;
  j->k1 = k;
  j->a = ring[k].v;
  j->b = ring[(k + 1) % m->cell[c].n].v;
  return EPI_OK;
}

/* Unit vector and length of a -> b (minimum image). */
static double junction_dir(const epi_mesh *m, const epi_junction *j, double *ux, double *uy)
{
  double dx = m->vxy[2 * j->b] - m->vxy[2 * j->a], dy = m->vxy[2 * j->b + 1] - m->vxy[2 * j->a + 1];
  epi_box_minimg(&m->box, &dx, &dy);
  double l = hypot(dx, dy);
  *ux = (l > 0.0) ? dx / l : 0.0;
  *uy = (l > 0.0) ? dy / l : 0.0;
  return l;
}

double epi_junction_length(const epi_mesh *m, const epi_junction *j)
{
  double ux, uy;
  return junction_dir(m, j, &ux, &uy);
}

/* What the terms read of cell c (the basal centre only when the mesh has one). */
static epi_term_cell term_cell(const epi_mesh *m, size_t c)
{
  const int has_basal = m->bx != NULL;
  const epi_term_cell tc = {m->cell[c].J, m->cell[c].K, &m->box, has_basal ? m->bx[c] : 0.0,
                            has_basal ? m->by[c] : 0.0};
  return tc;
}

/* e's own line tension at its length l. */
static double line_tension_at(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                              double l)
{
  const int has_basal = m->bx != NULL;
  const epi_term_cell t1 = term_cell(m, (size_t)j->c1), t2 = term_cell(m, (size_t)j->c2);
  return epi_terms_edge_tension(l, 1, &t1, p, has_basal) +
         epi_terms_edge_tension(l, 1, &t2, p, has_basal);
}

double epi_junction_line_tension(const epi_mesh *m, const epi_params *p, const epi_junction *j)
{
  return line_tension_at(m, p, j, epi_junction_length(m, j));
}

/* The distinct cells around a or b (at most 2 EPI_MAX_VCELLS). */
static int affected_cells(const epi_mesh *m, const epi_junction *j, int32_t *cells)
{
  int nc = 0;
  const int32_t vs[2] = {j->a, j->b};
  for (int t = 0; t < 2; t++) {
    const epi_vertex_cells *around = &m->vcells[vs[t]];
    const int32_t *vc = around->cell;
    for (int q = 0; q < around->n; q++) {
      int dup = 0;
      for (int r = 0; r < nc; r++) dup |= (cells[r] == vc[q]);
      if (!dup) cells[nc++] = vc[q];
    }
  }
  return nc;
}

static int junction_valid(const epi_mesh *m, const epi_junction *j)
{
  if (j->c1 < 0 || (size_t)j->c1 >= m->nc || j->c2 < 0 || (size_t)j->c2 >= m->nc) return 0;
  if (j->a < 0 || (size_t)j->a >= m->nv || j->b < 0 || (size_t)j->b >= m->nv) return 0;
  return 1;
}

/* dE_T/dl along the pull of j (a -= u dl/2, b += u dl/2) from the vertex gradients of the
 * cells around a and b: g[q] holds cell cells[q]'s gradient by ring slot, x then y
 * (EPI_MAX_SIDES each).  One sum, in one order (the cells in turn, in each the slots of a
 * and b in ring order), for the single and the batch evaluation. */
static double pull_derivative(const epi_mesh *m, const epi_junction *j, double ux, double uy,
                              const int32_t *cells, int ncell, const double *const *g)
{
  double d = 0.0;
  for (int q = 0; q < ncell; q++) {
    size_t c = (size_t)cells[q];
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    const double *gx = g[q], *gy = g[q] + EPI_MAX_SIDES;
    int ka = -1, kb = -1;
    for (int k = 0; k < m->cell[c].n; k++) {
      if (ring[k].v == j->a) ka = k;
      if (ring[k].v == j->b) kb = k;
    }
    /* a moves by -u dl/2, b by +u dl/2 */
    const double ga = ka >= 0 ? gx[ka] * ux + gy[ka] * uy : 0.0;
    const double gb = kb >= 0 ? gx[kb] * ux + gy[kb] * uy : 0.0;
    if (ka >= 0 && (kb < 0 || ka < kb)) {
      d -= 0.5 * ga;
      if (kb >= 0) d += 0.5 * gb;
    } else if (kb >= 0) {
      d += 0.5 * gb;
      if (ka >= 0) d -= 0.5 * ga;
    }
  }
  return d;
}

/* Cell c's energy gradient by ring slot into g (x in g[0..EPI_MAX_SIDES), y after). */
static void cell_gradient(const epi_mesh *m, const epi_params *p, size_t c, double *g)
{
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  /* the terms add into the slots: zeroed and copied out at a fixed size, which the compiler
   * does in a few vector stores (a variable-size zeroing became two memset calls, 10% of
   * the batch) */
  double gx[EPI_MAX_SIDES] = {0}, gy[EPI_MAX_SIDES] = {0};
  int n = epi_mesh_cell_unwrap(m, c, x, y);
  const int has_basal = m->bx != NULL;
  epi_cell_energy_gradient(x, y, epi_mesh_ring(m, c), n, m->cell[c].J, m->cell[c].K, p, &m->box,
                           has_basal, has_basal ? m->bx[c] : 0.0, has_basal ? m->by[c] : 0.0, gx,
                           gy);
  memcpy(g, gx, sizeof gx);
  memcpy(g + EPI_MAX_SIDES, gy, sizeof gy);
}

/* T_e from the gradients g of the cells around its ends (affected_cells order). */
static double tension_from(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                           const int32_t *cells, int ncell, const double *const *g, double *dEdl)
{
  double ux, uy;
  const double l = junction_dir(m, j, &ux, &uy);
  double d = pull_derivative(m, j, ux, uy, cells, ncell, g);
  if (dEdl) *dEdl = d;
  /* E_rest = E_T - own terms: dE_rest/dl = dE_T/dl - sum_i (-J_i + 2 K_i l). */
  return line_tension_at(m, p, j, l) - d;
}

int epi_tension_analytic(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                         double *T, double *dEdl)
{
  if (!junction_valid(m, j)) return EPI_EINVAL;
  int32_t cells[2 * EPI_MAX_VCELLS];
  int ncell = affected_cells(m, j, cells);
  double buf[2 * EPI_MAX_VCELLS][2 * EPI_MAX_SIDES];
  const double *g[2 * EPI_MAX_VCELLS];
  for (int q = 0; q < ncell; q++) {
    cell_gradient(m, p, (size_t)cells[q], buf[q]);
    g[q] = buf[q];
  }
  *T = tension_from(m, p, j, cells, ncell, g, dEdl);
  return EPI_OK;
}

size_t epi_tension_work_size(const epi_mesh *m) { return m->nc * 2 * EPI_MAX_SIDES; }

int epi_tension_analytic_all(const epi_mesh *m, const epi_params *p, const epi_junction *js,
                             size_t nj, double *T, double *work)
{
  for (size_t i = 0; i < nj; i++)
    if (!junction_valid(m, &js[i])) return EPI_EINVAL;
  /* every cell once: a cell is around the ends of about 3 n junctions */
  for (size_t c = 0; c < m->nc; c++) cell_gradient(m, p, c, work + c * 2 * EPI_MAX_SIDES);
  for (size_t i = 0; i < nj; i++) {
    int32_t cells[2 * EPI_MAX_VCELLS];
    int ncell = affected_cells(m, &js[i], cells);
    const double *g[2 * EPI_MAX_VCELLS];
    for (int q = 0; q < ncell; q++) g[q] = work + (size_t)cells[q] * 2 * EPI_MAX_SIDES;
    T[i] = tension_from(m, p, &js[i], cells, ncell, g, NULL);
  }
  return EPI_OK;
}

/* Slot of the edge (a -> b) in cell c's ring, or -1. */
static int edge_slot(const epi_ring_slot *ring, int n, int32_t a, int32_t b)
{
  for (int k = 0; k < n; k++)
    if (ring[k].v == a && ring[(k + 1) % n].v == b) return k;
  return -1;
}

int epi_tension_fd(const epi_mesh *m, const epi_params *p, const epi_junction *j, double dl,
                   double *T)
{
  if (!junction_valid(m, j) || !(dl > 0.0)) return EPI_EINVAL;
  double ux, uy;
  junction_dir(m, j, &ux, &uy);
  int32_t cells[2 * EPI_MAX_VCELLS];
  int ncell = affected_cells(m, j, cells);
  const int has_basal = m->bx != NULL;
  double dE = 0.0;
  for (int q = 0; q < ncell; q++) {
    size_t c = (size_t)cells[q];
    double x0[EPI_MAX_SIDES], y0[EPI_MAX_SIDES], x1[EPI_MAX_SIDES], y1[EPI_MAX_SIDES];
    int n = epi_mesh_cell_unwrap(m, c, x0, y0);
    const epi_ring_slot *ring = epi_mesh_ring(m, c);
    const double J = m->cell[c].J, K = m->cell[c].K;
    memcpy(x1, x0, sizeof(double) * (size_t)n);
    memcpy(y1, y0, sizeof(double) * (size_t)n);
    for (int k = 0; k < n; k++) {
      if (ring[k].v == j->a) {
        x1[k] -= 0.5 * dl * ux;
        y1[k] -= 0.5 * dl * uy;
      }
      if (ring[k].v == j->b) {
        x1[k] += 0.5 * dl * ux;
        y1[k] += 0.5 * dl * uy;
      }
    }
    double bx = has_basal ? m->bx[c] : 0.0, by = has_basal ? m->by[c] : 0.0;
    epi_cell_eval e0, e1;
    epi_cell_evaluate(x0, y0, ring, n, J, K, p, &m->box, has_basal, bx, by, &e0);
    epi_cell_evaluate(x1, y1, ring, n, J, K, p, &m->box, has_basal, bx, by, &e1);
    double own0 = 0.0, own1 = 0.0;
    /* e's own terms: a -> b in c1's ring, b -> a in c2's. */
    int ks = -1;
    if ((int32_t)c == j->c1) ks = edge_slot(ring, n, j->a, j->b);
    else if ((int32_t)c == j->c2) ks = edge_slot(ring, n, j->b, j->a);
    if (ks >= 0) {
      int k2 = (ks + 1) % n;
      double l0 = hypot(x0[k2] - x0[ks], y0[k2] - y0[ks]);
      double l1 = hypot(x1[k2] - x1[ks], y1[k2] - y1[ks]);
      const epi_term_cell tc = term_cell(m, c);
      own0 = epi_terms_edge(l0, 1, &tc, p, has_basal);
      own1 = epi_terms_edge(l1, 1, &tc, p, has_basal);
    }
    /* difference per cell first: the big per-cell energies cancel before summing */
    dE += (e1.energy - e0.energy) - (own1 - own0);
  }
  *T = -dE / dl;
  return EPI_OK;
}

int epi_tension_fd_refined(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                           double dl0, double dl_min, double rtol, double *T, double *dl_used)
{
  double dl = dl0, prev;
  int rc = epi_tension_fd(m, p, j, dl, &prev);
  if (rc) return rc;
  *T = prev;
  if (dl_used) *dl_used = dl;
  for (;;) {
    dl /= 10.0;
    if (dl < dl_min) return EPI_EINVAL;
    double t;
    rc = epi_tension_fd(m, p, j, dl, &t);
    if (rc) return rc;
    *T = t;
    if (dl_used) *dl_used = dl;
    if (fabs(t - prev) <= rtol * fmax(1.0, fabs(t))) return EPI_OK;
    prev = t;
  }
}
