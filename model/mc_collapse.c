/* mc_collapse.c - move (iii), junction removal: one of v's edges (uniformly chosen) is
 * collapsed to its midpoint; v takes the merged vertex, the other end is removed.  Refused
 * when it would pinch the tissue (an inner junction joining two outline vertices), merge
 * two edges (the ends share a neighbour) or leave a cell with < 3 sides. */
#include "mc_internal.h"

static int contains(const int32_t *a, int n, int32_t x)
{
  for (int k = 0; k < n; k++)
    if (a[k] == x) return 1;
  return 0;
}

static int32_t pick(const int32_t *nb, int d, double u)
{
  int k = (int)(u * d);
  return nb[k < d ? k : d - 1];
}

int32_t epi_collapse_other_end(const epi_mesh *m, int32_t v, double u)
{
  int32_t nbv[EPI_MAX_VCELLS + 1];
  const int dv = epi_mesh_vertex_neighbours(m, v, nbv);
  return dv < 1 ? -1 : pick(nbv, dv, u);
}

int epi_propose_collapse(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                         int32_t v, gsl_rng *rng, epi_proposal *prop)
{
  return epi_propose_collapse_u(m, p, o, v, gsl_rng_uniform(rng), prop);
}

int epi_propose_collapse_u(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o,
                           int32_t v, double u, epi_proposal *prop)
{
  int32_t nbv[EPI_MAX_VCELLS + 1], nbw[EPI_MAX_VCELLS + 1];
  const int dv = epi_mesh_vertex_neighbours(m, v, nbv);
  if (dv < 1) return EPI_EINVAL;
  const int32_t w = pick(nbv, dv, u);
  const int dw = epi_mesh_vertex_neighbours(m, w, nbw);
  for (int k = 0; k < dv; k++)
    if (nbv[k] != w && contains(nbw, dw, nbv[k])) return EPI_EMESH;

  /* The cells around the merged vertex: the union of both sets. */
  int32_t cells[2 * EPI_MAX_VCELLS];
  int ncell = 0;
  for (int q = 0; q < m->vcells[v].n; q++) cells[ncell++] = m->vcells[v].cell[q];
  for (int q = 0; q < m->vcells[w].n; q++) {
    int32_t c = m->vcells[w].cell[q];
    if (!contains(cells, ncell, c)) cells[ncell++] = c;
  }
  if (ncell > EPI_MAX_VCELLS) return EPI_ECAP;

  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  double dx = m->vxy[2 * w] - ox, dy = m->vxy[2 * w + 1] - oy;
  epi_box_minimg(&m->box, &dx, &dy);
  prop->type = &epi_move_collapse;
  prop->v = v;
  prop->w = w;
  prop->pair[0] = prop->pair[1] = EPI_FREE; /* set below from the rings with the edge */
  prop->pv[0] = ox + 0.5 * dx;
  prop->pv[1] = oy + 0.5 * dy;
  if (!epi_confined_ok(o, prop->pv[0], prop->pv[1])) return EPI_EMESH;
  const epi_pos_override ov = {{v, -1}, {prop->pv[0], 0.0}, {prop->pv[1], 0.0}};

  int edge_free = 0, outline = 0;
  for (int k = 0; k < ncell; k++) {
    const int32_t c = cells[k];
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    const int sv = epi_mesh_cell_slot(m, (size_t)c, v), sw = epi_mesh_cell_slot(m, (size_t)c, w);
    epi_ring_slot *nr = prop->ring[k];
    int first = -1, second = -1; /* the collapsing edge first -> second in this ring */
    if (sv >= 0 && sw >= 0) {
      if ((sv + 1) % n == sw) {
        first = sv;
        second = sw;
      } else if ((sw + 1) % n == sv) {
        first = sw;
        second = sv;
      } else {
        return EPI_EMESH; /* both in the ring but not adjacent: it would pinch this cell */
      }
      if (r[first].nbr == EPI_FREE) edge_free = 1;
      prop->pair[0] = c; /* the cell on this side of the edge, and the one across */
      prop->pair[1] = r[first].nbr;
      if (n - 1 < 3) return EPI_EMESH;
    }
    /* the ring without slot `first`, w renamed v; without branches on the slots (the
     * position of `first` is as likely to be any) */
    int len = 0;
    for (int t = 0; t < n; t++) {
      nr[len] = (epi_ring_slot){(r[t].v == w) ? v : r[t].v, r[t].nbr};
      len += t != first; /* nr[len] is overwritten by the next slot */
    }
    (void)second;
    prop->cell[k] = c;
    prop->n[k] = (uint8_t)len;
    for (int t = 0; t < len; t++)
      outline |= (nr[t].v == v) &
                 ((nr[t].nbr == EPI_FREE) | (nr[epi_ring_prev(t, len)].nbr == EPI_FREE));
  }
  if (!edge_free && epi_mesh_vertex_on_outline(m, v) && epi_mesh_vertex_on_outline(m, w))
    return EPI_EMESH; /* an inner junction across the tissue: merging would pinch it */
  prop->ncell = ncell;

  epi_angle_acc acc;
  epi_angle_acc_init(&acc);
  double dE = 0.0;
  for (int k = 0; k < ncell; k++) {
    int rc = epi_prop_eval_cell(m, p, &ov, ox, oy, cells[k], prop->ring[k], prop->n[k],
                                &prop->eval[k], &acc);
    if (rc) return rc;
    dE += prop->eval[k].energy - m->cell[cells[k]].energy;
  }
  if (!epi_angles_close(&acc, 0, outline)) return EPI_EMESH;
  if (outline && !epi_prop_outline_ok(m, &ov, prop->cell, ncell, prop->n, prop->ring, ox, oy))
    return EPI_EMESH;
  prop->dE = dE;
  return EPI_OK;
}

static int propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                   const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  (void)rng;
  return epi_propose_collapse_u(m, p, o, v, u_ahead[0], prop);
}

static void apply(epi_mesh *m, const epi_proposal *prop)
{
  epi_mesh_set_position(m, prop->v, prop->pv[0], prop->pv[1]);
  epi_prop_store_rings(m, prop);
  epi_prop_rebuild_vertex_cells(m, prop, &prop->v, 1);
  m->vcells[prop->w].n = 0;
  epi_mesh_vertex_remove(m, prop->w);
  epi_prop_store_eval(m, prop);
}

static int32_t other_end(const epi_mesh *m, int32_t v, const double *u_ahead)
{
  return epi_collapse_other_end(m, v, u_ahead[0]);
}

/* one uniform ahead: the one that picks the edge (the cycle prefetches its other end) */
const epi_move_type epi_move_collapse = {"collapse", 1, propose, apply, NULL, other_end,
                                         NULL};
