/* mc_displace.h - the parts of the displacement (model/mc_displace.c) that the MC driver
 * (model/mc.c) calls on every displacement attempt, inline, so that the driver reaches them
 * without the move type's function pointers: the draw of the new position, the prefetch of
 * the positions its evaluation reads, and the apply.  mc_displace.c's move type calls the
 * same functions, so the hook and the inlined path are one code (not part of the public
 * API).  An including file defines HAVE_INLINE before any GSL header (GSL's inline
 * gsl_rng_uniform: the same generator calls). */
#ifndef EPI_MC_DISPLACE_H
#define EPI_MC_DISPLACE_H

#include <math.h>

#include "energy.h"
#include "mc_internal.h"

/* The new position of v: the distance uniform in [0, dr], the direction uniform: that of a
 * point drawn uniformly in the unit disc by rejection from the square (4/pi pairs of
 * uniforms on average, no cos/sin; until 2026-12-15 the angle was drawn and its cos and sin
 * taken, the same law). */
static inline void epi_displace_draw(const epi_mesh *m, const epi_params *p, int32_t v,
                                     gsl_rng *rng, double *nx, double *ny)
{
  const double r = p->dr * gsl_rng_uniform(rng);
  double ux, uy, q;
  do {
    ux = 2.0 * gsl_rng_uniform(rng) - 1.0;
    uy = 2.0 * gsl_rng_uniform(rng) - 1.0;
    q = ux * ux + uy * uy;
  } while (q > 1.0 || q == 0.0);
  const double f = r / sqrt(q);
  *nx = m->vxy[2 * v] + f * ux;
  *ny = m->vxy[2 * v + 1] + f * uy;
}

/* The positions the evaluation reads (mc_displace.c, displace_cell): in each cell around v,
 * v's two ring neighbours and theirs (the rest of the ring is not read); and the second line
 * of each cell record (shared_len, sum_l2), which the cycle's prefetch of the cells (three
 * attempts earlier) leaves out: prefetched there, with the first, it made displacements 30%
 * slower at 10^4 cells; here 9% faster (docs/performance.md).  Called once v's cell list,
 * cells and rings have arrived.  always_inline: GCC 12 deleted the calls of it that it did
 * not inline (model/mc.c, "Software prefetch"). */
static inline __attribute__((always_inline)) void
epi_displace_prefetch_n(const epi_mesh *m, int32_t v, int ncell)
{
  const epi_vertex_cells *vc = &m->vcells[v];
  const int nc = ncell ? ncell : vc->n;
  for (int q = 0; q < nc; q++) {
    const int32_t c = vc->cell[q];
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    const int k = epi_vertex_slot(vc, q);
    __builtin_prefetch((const char *)&m->cell[c] + 64);
    if (n < 3) continue;
    /* q (slot k + 1) is the previous ring vertex p of the cell across v-q, which prefetches
     * it, unless v-q is a free edge (then it is left to arrive when read) */
    const int km = epi_ring_prev(k, n), kmm = epi_ring_prev(km, n);
    const int kpp = epi_ring_next(epi_ring_next(k, n), n);
    __builtin_prefetch(&m->vxy[2 * r[kmm].v]);
    __builtin_prefetch(&m->vxy[2 * r[km].v]);
    __builtin_prefetch(&m->vxy[2 * r[kpp].v]);
  }
}

/* ncell: the loop unrolled at a vertex of 3 cells (nearly every one). */
static inline __attribute__((always_inline)) void
epi_displace_prefetch(const epi_mesh *m, int32_t v)
{
  if (m->vcells[v].n == 3) epi_displace_prefetch_n(m, v, 3);
  else epi_displace_prefetch_n(m, v, 0);
}

/* Apply an accepted displacement: v's new position (wrapped into the box) and its cells'
 * new caches. */
static inline void epi_displace_apply(epi_mesh *m, const epi_proposal *prop)
{
  epi_mesh_set_position(m, prop->v, prop->pv[0], prop->pv[1]);
  epi_prop_store_eval(m, prop);
}

#endif
