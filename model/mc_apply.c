/* mc_apply.c - the pieces the topological moves' apply functions share: writing a
 * proposal's rings and vertex cell sets into the mesh (the cache and position writers are
 * inline in mc_internal.h). */
#include <string.h>

#include "mc_internal.h"

void epi_prop_store_rings(epi_mesh *m, const epi_proposal *prop)
{
  m->topo_version++;
  for (int k = 0; k < prop->ncell; k++) {
    const int32_t c = prop->cell[k];
    m->cell[c].n = prop->n[k];
    memcpy(epi_mesh_ring(m, (size_t)c), prop->ring[k], prop->n[k] * sizeof prop->ring[k][0]);
  }
}

/* Rebuild the cell sets of the listed vertices from the proposal's rings, and store every
 * ring vertex's slot in the proposal's cells (a ring that gained or lost a vertex moved the
 * slots of the vertices after it; the rings must be stored first). */
void epi_prop_rebuild_vertex_cells(epi_mesh *m, const epi_proposal *prop, const int32_t *verts, int nverts)
{
  m->topo_version++;
  for (int t = 0; t < nverts; t++) m->vcells[verts[t]].n = 0;
  for (int k = 0; k < prop->ncell; k++)
    for (int s = 0; s < prop->n[k]; s++)
      for (int t = 0; t < nverts; t++)
        if (prop->ring[k][s].v == verts[t]) {
          epi_vertex_cells *vc = &m->vcells[verts[t]];
          vc->cell[vc->n++] = prop->cell[k];
        }
  for (int k = 0; k < prop->ncell; k++) epi_mesh_cell_slots_store(m, (size_t)prop->cell[k]);
}
