/* mc_split.c - move (ii), junction formation: a vertex of degree >= 4 is split into two
 * vertices joined by a new junction.  The cyclic order of its edges is cut into two
 * contiguous groups of >= 2 (uniformly among the d(d-3)/2 cuts); v keeps group 1, the new
 * vertex takes group 2; the two faces at the cuts become neighbours across the new
 * junction, of length uniform in (0, dr], centred on v and oriented from group 2 to
 * group 1. */
#include <math.h>

#include "mc_internal.h"

int epi_propose_split(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                      gsl_rng *rng, epi_proposal *prop)
{
  if (epi_split_impossible(m, v)) return EPI_EINVAL; /* without reading the rings */
  int32_t faces[EPI_MAX_VCELLS + 1], nbrs[EPI_MAX_VCELLS + 1];
  const int d = epi_mesh_vertex_fan(m, v, faces, nbrs);
  if (d < 4) return EPI_EINVAL;
  if (m->nv >= m->nv_cap) return EPI_ECAP;

  /* Cut faces a < b: group 1 = nbrs[a+1..b], group 2 = the rest. */
  int ncut = 0, ca[EPI_MAX_VCELLS * EPI_MAX_VCELLS], cb[EPI_MAX_VCELLS * EPI_MAX_VCELLS];
  for (int a = 0; a < d; a++)
    for (int b = a + 2; b < d; b++)
      if (d - (b - a) >= 2) {
        ca[ncut] = a;
        cb[ncut] = b;
        ncut++;
      }
  const int pick = (int)gsl_rng_uniform_int(rng, (unsigned long)ncut);
  const int a = ca[pick], b = cb[pick];
  const double len = p->dr * (1.0 - gsl_rng_uniform(rng)); /* (0, dr] */

  const double ox = m->vxy[2 * v], oy = m->vxy[2 * v + 1];
  double ux = 0.0, uy = 0.0;
  for (int i = 1; i <= d; i++) {
    int k = (a + i) % d; /* nbrs[a+1 .. a+d] */
    double dx = m->vxy[2 * nbrs[k]] - ox, dy = m->vxy[2 * nbrs[k] + 1] - oy;
    epi_box_minimg(&m->box, &dx, &dy);
    double l = hypot(dx, dy), sign = (i <= b - a) ? 1.0 : -1.0;
    if (l == 0.0) return EPI_EMESH;
    ux += sign * dx / l;
    uy += sign * dy / l;
  }
  double un = hypot(ux, uy);
  if (un < 1e-12) return EPI_EMESH;
  ux /= un;
  uy /= un;
  const int32_t w = (int32_t)m->nv;
  prop->type = &epi_move_split;
  prop->v = v;
  prop->w = w;
  prop->pair[0] = faces[a];
  prop->pair[1] = faces[b];
  prop->pv[0] = ox + 0.5 * len * ux;
  prop->pv[1] = oy + 0.5 * len * uy;
  prop->pw[0] = ox - 0.5 * len * ux;
  prop->pw[1] = oy - 0.5 * len * uy;
  if (!epi_confined_ok(o, prop->pv[0], prop->pv[1]) || !epi_confined_ok(o, prop->pw[0], prop->pw[1]))
    return EPI_EMESH;
  const epi_pos_override ov = {{v, w}, {prop->pv[0], prop->pw[0]}, {prop->pv[1], prop->pw[1]}};

  int ncell = 0, cells_v = 0, cells_w = 0, outline_v = 0, outline_w = 0;
  for (int f = 0; f < d; f++) {
    const int in_g1 = (f >= a && f <= b), in_g2 = (f >= b || f <= a);
    if (faces[f] == EPI_FREE) {
      outline_v |= in_g1;
      outline_w |= in_g2;
      continue;
    }
    cells_v += in_g1;
    cells_w += in_g2;
    const int32_t c = faces[f];
    const int n = m->cell[c].n, s = epi_mesh_cell_slot(m, (size_t)c, v);
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    epi_ring_slot *nr = prop->ring[ncell];
    int k = 0;
    if ((f == a || f == b) && n + 1 > EPI_MAX_SIDES) return EPI_ECAP;
    for (int t = 0; t < n; t++) {
      if (t != s) {
        nr[k++] = r[t];
      } else if (f == a) { /* prv (group 1), v, w, nxt (group 2) */
        nr[k++] = (epi_ring_slot){v, faces[b]};
        nr[k++] = (epi_ring_slot){w, r[t].nbr};
      } else if (f == b) { /* prv (group 2), w, v, nxt (group 1) */
        nr[k++] = (epi_ring_slot){w, faces[a]};
        nr[k++] = (epi_ring_slot){v, r[t].nbr};
      } else {
        nr[k++] = (epi_ring_slot){in_g1 ? v : w, r[t].nbr};
      }
    }
    prop->cell[ncell] = c;
    prop->n[ncell] = (uint8_t)k;
    ncell++;
  }
  if (cells_v > EPI_MAX_VCELLS || cells_w > EPI_MAX_VCELLS) return EPI_ECAP;
  prop->ncell = ncell;

  epi_angle_acc acc;
  epi_angle_acc_init(&acc);
  double dE = 0.0;
  for (int k = 0; k < ncell; k++) {
    int rc = epi_prop_eval_cell(m, p, &ov, ox, oy, prop->cell[k], prop->ring[k], prop->n[k],
                                &prop->eval[k], &acc);
    if (rc) return rc;
    dE += prop->eval[k].energy - m->cell[prop->cell[k]].energy;
  }
  if (!epi_angles_close(&acc, 0, outline_v) || !epi_angles_close(&acc, 1, outline_w))
    return EPI_EMESH;
  if ((outline_v || outline_w) &&
      !epi_prop_outline_ok(m, &ov, prop->cell, ncell, prop->n, prop->ring, ox, oy))
    return EPI_EMESH;
  prop->dE = dE;
  return EPI_OK;
}

static int propose(const epi_mesh *m, const epi_params *p, const epi_mc_opts *o, int32_t v,
                   const double *u_ahead, gsl_rng *rng, epi_proposal *prop)
{
  (void)u_ahead;
  return epi_propose_split(m, p, o, v, rng, prop);
}

static void apply(epi_mesh *m, const epi_proposal *prop)
{
  int32_t w = epi_mesh_vertex_add(m, prop->pw[0], prop->pw[1]);
  (void)w; /* == prop->w: the proposal was made against this nv */
  epi_mesh_set_position(m, prop->v, prop->pv[0], prop->pv[1]);
  epi_prop_store_rings(m, prop);
  const int32_t verts[2] = {prop->v, prop->w};
  epi_prop_rebuild_vertex_cells(m, prop, verts, 2);
  epi_prop_store_eval(m, prop);
}

const epi_move_type epi_move_split = {"split", 0, propose, apply, epi_split_impossible, NULL,
                                     NULL, NULL};
