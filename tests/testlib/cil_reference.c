#include "cil_reference.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h" /* error codes */

/* Per-cell largest and shortest non-zero ray (as epi_cil_apply), into w->pmax / w->pmin. */
static int reach_of_cells(epi_cil *w, size_t nc, const double *P_in, double *pall)
{
  const int m = w->m;
  if (nc > w->nc_cap) {
    double **arr[5] = {&w->pmax, &w->pmin, &w->sx, &w->sy, &w->sp};
    for (int i = 0; i < 5; i++) {
      double *pm = realloc(*arr[i], nc * sizeof *pm);
      if (!pm) return EPI_ENOMEM;
      *arr[i] = pm;
    }
    w->nc_cap = nc;
  }
  *pall = 0;
  for (size_t c = 0; c < nc; c++) {
    const double *P = P_in + c * m;
    double pm = 0, pn = INFINITY;
    for (int j = 0; j < m; j++) {
      pm = P[j] > pm ? P[j] : pm;
      pn = P[j] > 0 && P[j] < pn ? P[j] : pn;
    }
    if (!isfinite(pm)) return EPI_EINVAL;
    w->pmax[c] = pm;
    w->pmin[c] = pn;
    *pall = pm > *pall ? pm : *pall;
  }
  return EPI_OK;
}

int epi_cil_apply_reference(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                            const double *cy, const double *P_in, double *P_out)
{
  const int m = w->m;
  const size_t nr = nc * (size_t)m;
  w->n_pairs = w->n_inside = w->n_retracted = 0;
  if (P_in < P_out + nr && P_out < P_in + nr && nr > 0) return EPI_EINVAL;
  double pall;
  int rc = reach_of_cells(w, nc, P_in, &pall);
  if (rc) return rc;
  memcpy(P_out, P_in, nr * sizeof *P_out);
  if (pall == 0 || nc < 2) return EPI_OK;
  rc = epi_cell_grid_build(w->grid, box, nc, cx, cy, 2.0 * pall);
  if (rc) return rc;
  const epi_cell_grid *g = w->grid;
  const double *cs = w->cosj, *sn = w->sinj;
  for (size_t t = 0; t < nc; t++) {
    int32_t c = g->item[t];
    w->sx[t] = cx[c];
    w->sy[t] = cy[c];
    w->sp[t] = w->pmax[c];
  }
  for (size_t ta = 0; ta < nc; ta++) {
    const size_t a = (size_t)g->item[ta];
    const double pa = w->sp[ta];
    if (pa == 0) continue;
    const double ax = w->sx[ta], ay = w->sy[ta];
    const double *PA = P_in + a * m;
    double *out = P_out + a * m;
    int32_t bins[9];
    int nb = epi_cell_grid_block(g, a, bins);
    for (int q = 0; q < nb; q++) {
      for (int32_t t = g->start[bins[q]]; t < g->start[bins[q] + 1]; t++) {
        const double pb = w->sp[t];
        if ((size_t)t == ta || pb == 0) continue;
        double Dx = ax - w->sx[t], Dy = ay - w->sy[t];
        epi_box_minimg(box, &Dx, &Dy);
        double reach = pa + pb;
        if (Dx * Dx + Dy * Dy >= reach * reach) continue;
        const size_t b = (size_t)g->item[t];
        w->n_pairs++;
        const double *PB = P_in + b * m;
        const double pb2 = pb * pb, D2 = Dx * Dx + Dy * Dy;
        int j0 = 0, nj = m;
        {
          const double D = sqrt(D2), la = w->pmin[a];
          double L = D2 > pb2 ? sqrt(D2 - pb2) : la;
          L = L < la ? la : (L > pa ? pa : L);
          double gmin = (D2 + L * L - pb2) / (2 * L * D);
          if (gmin >= 1) continue;
          if (gmin > -1) {
            double half = epi_cil_angle_guess(gmin, sqrt(1 - gmin * gmin)) * w->inv_dphi;
            double jc = epi_cil_angle_guess(-Dx, -Dy) * w->inv_dphi;
            int lo = (int)floor(jc - half) - 1, hi = (int)ceil(jc + half) + 1;
            if (hi - lo + 1 < m) {
              j0 = ((lo % m) + m) % m;
              nj = hi - lo + 1;
            }
          }
        }
        int cand[EPI_CIL_MAX_M], nc2 = 0;
        for (int q2 = 0, j = j0; q2 < nj; q2++, j = j + 1 == m ? 0 : j + 1) {
          double L = PA[j];
          double dx = Dx + L * cs[j], dy = Dy + L * sn[j];
          cand[nc2] = j;
          nc2 += (dx * dx + dy * dy < pb2) & (L > 0);
        }
        for (int q2 = 0; q2 < nc2; q2++) {
          const int j = cand[q2];
          const double L = PA[j];
          double dx = Dx + L * cs[j], dy = Dy + L * sn[j];
          if (!epi_cil_contains(w, PB, dx, dy)) continue;
          w->n_inside++;
          double Ln = epi_cil_retract(w, PB, Dx, Dy, j, L);
          if (Ln < out[j]) {
            if (out[j] == L) w->n_retracted++;
            out[j] = Ln;
          }
        }
      }
    }
  }
  return EPI_OK;
}
