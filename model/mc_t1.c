/* mc_t1.c - counting T1 transitions in the Monte Carlo (mc.h, docs/model.md "T1").
 *
 * MODEL.md: "a T1 transition is a removal followed by a formation the other way".  A
 * removal of the junction between cells C and D (when it was their only one) merges its
 * two ends into one vertex, around which C and D are no longer neighbours; a formation at
 * that vertex then either joins C and D again (the removal undone) or joins two cells A, B
 * that were not neighbours, with C on one side of the new junction and D on the other:
 * the neighbour exchange.  The vertex ids change under the moves (a removal deletes one,
 * the mesh renumbers them), the cells never do, so the memory is per cell: lost_with[C] =
 * D and lost_with[D] = C after the removal; a pair is "lost" while both entries still
 * point at each other (a cell's newer removal overwrites its entry).  The memory only
 * measures: no move reads it to decide anything.
 */
#include "mc.h"

/* 1 if cells a and b share a junction in these rings of a (n slots) */
static int ring_has_nbr(const epi_ring_slot *r, int n, int32_t b)
{
  for (int k = 0; k < n; k++)
    if (r[k].nbr == b) return 1;
  return 0;
}

/* The proposal's new ring of cell c, or NULL if the proposal does not touch c. */
static int prop_ring(const epi_proposal *prop, int32_t c, const epi_ring_slot **r)
{
  for (int k = 0; k < prop->ncell; k++)
    if (prop->cell[k] == c) {
      *r = prop->ring[k];
      return prop->n[k];
    }
  return -1;
}

/* Which of the split's two vertices the new ring r (n slots) holds: 1 = v only, 2 = w
 * only, 3 = both (the two cells the new junction joins), 0 = neither. */
static int side(const epi_ring_slot *r, int n, int32_t v, int32_t w)
{
  int s = 0;
  for (int k = 0; k < n; k++) s |= (r[k].v == v) | ((r[k].v == w) << 1);
  return s;
}

static int lost_pair(const epi_mesh *m, int32_t a, int32_t b)
{
  return a >= 0 && b >= 0 && m->lost_with[a] == b && m->lost_with[b] == a;
}

void epi_mc_t1_account(epi_mesh *m, const epi_proposal *prop, epi_mc_stats *st)
{
  if (!m->lost_with) return;
  const int32_t a = prop->pair[0], b = prop->pair[1];
  if (a < 0 || b < 0 || a == b) return; /* at the outline: no pair of cells */
  const epi_ring_slot *r;
  if (prop->type == &epi_move_collapse) {
    /* still neighbours elsewhere (possible in small periodic boxes)? then nothing is lost */
    const int n = prop_ring(prop, a, &r);
    if (n < 0 || ring_has_nbr(r, n, b)) return;
    m->lost_with[a] = b;
    m->lost_with[b] = a;
    return;
  }
  if (prop->type != &epi_move_split) return;
  /* a new pair of neighbours? (the current ring of a, before the move) */
  if (ring_has_nbr(epi_mesh_ring(m, (size_t)a), m->cell[a].n, b)) return;
  if (lost_pair(m, a, b)) {
    m->lost_with[a] = m->lost_with[b] = -1;
    if (st) st->restored++;
    return;
  }
  /* a lost pair across the new junction: one cell at v only, its partner at w only */
  for (int k = 0; k < prop->ncell; k++) {
    const int32_t c = prop->cell[k];
    const int32_t d = m->lost_with[c];
    if (side(prop->ring[k], prop->n[k], prop->v, prop->w) != 1 || !lost_pair(m, c, d)) continue;
    const int nd = prop_ring(prop, d, &r);
    if (nd < 0 || side(r, nd, prop->v, prop->w) != 2) continue;
    m->lost_with[c] = m->lost_with[d] = -1;
    if (st) st->t1++;
    return;
  }
}
