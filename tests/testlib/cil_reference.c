#include "cil_reference.h"

#include <math.h>

int epi_cil_apply_reference(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                            const double *cy, const double *P_in, double *P_out)
{
  const int m = w->m;
  int busy, rc = epi_cil_prepare(w, box, nc, cx, cy, P_in, P_out, &busy);
  if (rc || !busy) return rc;
  const epi_cell_grid *g = w->grid;
  const double *cs = w->cosj, *sn = w->sinj;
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
        int j0, nj;
        if (!epi_cil_cone(w, pa, w->pmin[a], pb, Dx, Dy, D2, &j0, &nj)) continue;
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
