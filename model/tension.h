/* tension.h - junctional tension by the ablation protocol of Fig. 2a (MODEL.md).
 *
 * For a cell-cell junction e = (a, b) shared by cells c1 and c2:
 *   E_rest = E_T - sum_{i in {c1, c2}} (-J_i l_e + K_i l_e^2)   (e's own terms removed),
 * the two vertices are pulled apart along e by dl/2 each (a -= u dl/2, b += u dl/2 with
 * u the unit vector from a to b), and
 *   T_e = -(E_rest(dl) - E_rest(0)) / dl,   dl -> 0.
 * Positive T_e is tension, negative compression.  In mechanical equilibrium (zero force on
 * a and b) T_e equals e's own line tension sum_i (-J_i + 2 K_i l_e) = 2 (-J + 2 K l_e).
 *
 * Two evaluations are provided:
 *  - analytic: the directional derivative from the analytic vertex gradients of each
 *    energy term (below), T_e = sum_i (-J_i + 2 K_i l_e) - dE_T/dl;
 *  - finite difference: the forward difference of the protocol with a given dl, computed
 *    from the model's own per-cell energy (epi_cell_evaluate) of the cells around a and b,
 *    and a refinement that shrinks dl until successive values agree.
 * The finite difference has a truncation error O(dl) and a round-off error O(eps E / dl):
 * its error against the analytic value is V-shaped in dl with the minimum near 1e-8.
 *
 * The energy terms (tyssue-style "effectors", one file each in model/terms/) give the
 * gradients and say which part of the energy an edge owns (e's "own terms" and its own line
 * tension); this file sums them over the registry (energy_terms.h).
 */
#ifndef EPI_TENSION_H
#define EPI_TENSION_H

#include <stddef.h>
#include <stdint.h>

#include "box.h"
#include "mesh.h"
#include "params.h"

/* E_i of Eq. 7, the sum of the registered terms (model/terms/; coupling terms only when
 * has_basal); their gradient added into gx, gy when not NULL. */
double epi_cell_energy_gradient(const double *x, const double *y, const epi_ring_slot *ring, int n,
                                double J, double K, const epi_params *p, const epi_box *box,
                                int has_basal, double bx, double by, double *gx, double *gy);

/* A cell-cell junction, listed once: slot k1 of cell c1 is the edge a -> b (CCW in c1) and
 * c2 is the cell across it. */
typedef struct {
  int32_t c1, c2;
  int32_t k1;
  int32_t a, b;
} epi_junction;

/* The cell-cell junctions of the mesh (free edges excluded), each once (from the cell with
 * the smaller id), in (c1, k1) order.  Writes up to cap into out (out may be NULL) and
 * returns the total number. */
size_t epi_mesh_junctions(const epi_mesh *m, epi_junction *out, size_t cap);

/* Junction at slot k of cell c; returns 0 or EPI_EINVAL (bad c/k or a free edge). */
int epi_junction_at(const epi_mesh *m, size_t c, int k, epi_junction *j);

/* Length of the junction (minimum image). */
double epi_junction_length(const epi_mesh *m, const epi_junction *j);

/* e's own line tension: the sum over its two cells of the d/dl of the part of the energy the
 * edge owns in each (epi_terms_edge_tension), sum_i (-J_i + 2 K_i l_e) with the terms of
 * Eq. 7: the equilibrium value of T_e. */
double epi_junction_line_tension(const epi_mesh *m, const epi_params *p, const epi_junction *j);

/* Analytic T_e.  If dEdl is not NULL it receives dE_T/dl along the pull (0 in equilibrium).
 * Returns 0 or an error code. */
int epi_tension_analytic(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                         double *T, double *dEdl);

/* Analytic T_e of the junctions js[0..nj) into T[]: the values of epi_tension_analytic, bit
 * for bit, with each cell's energy gradient computed once per mesh instead of once for each
 * junction around it (about 3 n times).  work: epi_tension_work_size(m) doubles (the
 * gradients by cell and ring slot).  Returns 0 or EPI_EINVAL (a junction not of m). */
size_t epi_tension_work_size(const epi_mesh *m);
int epi_tension_analytic_all(const epi_mesh *m, const epi_params *p, const epi_junction *js,
                             size_t nj, double *T, double *work);

/* Forward-difference T_e with pull dl > 0 (the protocol of Fig. 2a). */
int epi_tension_fd(const epi_mesh *m, const epi_params *p, const epi_junction *j, double dl,
                   double *T);

/* The protocol's refinement: dl = dl0, dl0/10, ... while dl >= dl_min, stopping at the first
 * dl whose value differs from the previous one by at most rtol * max(1, |T|).  T receives
 * the last value, dl_used its dl; returns 0, or EPI_EINVAL when it did not converge (T is
 * then the value at the smallest dl tried).  Suggested: dl0 = 1e-2, dl_min = 1e-8 (round-off
 * dominates below sqrt(eps)), rtol = 1e-5. */
int epi_tension_fd_refined(const epi_mesh *m, const epi_params *p, const epi_junction *j,
                           double dl0, double dl_min, double rtol, double *T, double *dl_used);

#endif
