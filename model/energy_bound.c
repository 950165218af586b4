/* energy_bound.c - is the energy bounded below (see energy_bound.h)? */
#include "energy_bound.h"

int epi_energy_unbounded(const epi_mesh *m, size_t *a, size_t *b)
{
  if (m->box.kind == EPI_BOX_PERIODIC) return 0;
  for (size_t c = 0; c < m->nc; c++) {
    if (m->cell[c].K != 0.0) continue;
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    for (int k = 0; k < m->cell[c].n; k++) {
      int32_t d = r[k].nbr;
      if (d == EPI_FREE || m->cell[d].K != 0.0) continue;
      if (m->cell[c].J + m->cell[d].J > 0.0) {
        *a = c;
        *b = (size_t)d;
        return 1;
      }
    }
  }
  return 0;
}
