/* mc_displace.c - move (i): displace a vertex by a distance uniform in [0, dr] in a uniform
 * direction.  The hot path: only the cells around v are evaluated, from the cache. */
#include <math.h>
#include <string.h>

#include "mc_internal.h"

int epi_propose_displace(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                         int32_t v, gsl_rng *rng, epi_proposal *prop)
{
  const double r = p->dr * gsl_rng_uniform(rng);
  const double th = 2.0 * M_PI * gsl_rng_uniform(rng);
  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  const double nx = ox + r * cos(th), ny = oy + r * sin(th);
  if (!epi_confined_ok(o, nx, ny)) return EPI_EMESH;

  prop->kind = EPI_MOVE_DISPLACE;
  prop->v = v;
  prop->w = -1;
  prop->pv[0] = nx;
  prop->pv[1] = ny;
  const epi_pos_override ov = {{v, -1}, {nx, 0.0}, {ny, 0.0}};

  const epi_vertex_cells *around = &m->vcells[v];
  const int nc = around->n;
  const int outline = epi_mesh_vertex_on_outline(m, v);
  /* Angles must be summed only where convexity alone does not guarantee that they close
   * once (see epi_angles_ok): interior vertices of degree >= 4, outline ones with >= 3 cells. */
  const int need_angles = outline ? (nc >= 3) : (nc >= 4);
  double asum[2] = {0.0, 0.0};
  double dE = 0.0;
  prop->ncell = nc;
  for (int q = 0; q < nc; q++) {
    const int32_t c = around->cell[q];
    prop->cell[q] = c;
    int rc = epi_prop_eval_cell(m, p, &ov, ox, oy, c, epi_mesh_ring(m, (size_t)c), m->cell[c].n,
                                &prop->eval[q], need_angles ? asum : NULL);
    if (rc) return rc;
    dE += prop->eval[q].energy - m->cell[c].energy;
  }
  if (need_angles && !epi_angles_ok(asum[0], outline)) return EPI_EMESH;
  if (outline) {
    for (int q = 0; q < nc; q++) {
      int32_t c = prop->cell[q];
      prop->n[q] = m->cell[c].n;
      memcpy(prop->ring[q], epi_mesh_ring(m, (size_t)c), prop->n[q] * sizeof prop->ring[q][0]);
    }
    if (!epi_prop_outline_ok(m, &ov, prop->cell, nc, prop->n, prop->ring, ox, oy))
      return EPI_EMESH;
  }
  prop->dE = dE;
  return EPI_OK;
}
