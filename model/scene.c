/* scene.c - initial tissues from a square lattice (MODEL.md "Scenes"). */
#include "scene.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "energy.h"

static const char *const kind_names[] = {"confluent", "stripe", "island", "expanding_island"};

void epi_scene_set_defaults(epi_scene *s)
{
  memset(s, 0, sizeof *s);
  s->kind = EPI_SCENE_ISLAND;
  s->nx = 16;
  s->ny = 16;
  s->zeta = 1.0;
  s->width = 10;
  s->radius = 8;
  s->release_cycle = 100;
}

const char *epi_scene_kind_name(epi_scene_kind k)
{
  return (k >= 0 && k <= EPI_SCENE_EXPANDING_ISLAND) ? kind_names[k] : "?";
}

int epi_scene_kind_parse(const char *name, epi_scene_kind *k)
{
  for (int i = 0; i <= EPI_SCENE_EXPANDING_ISLAND; i++)
    if (strcmp(name, kind_names[i]) == 0) {
      *k = (epi_scene_kind)i;
      return 0;
    }
  return -1;
}

/* Which lattice cells (i, j) of a gx x gy grid belong to the tissue. */
static int cell_included(const epi_scene *s, int i, int j)
{
  if (s->kind != EPI_SCENE_ISLAND) return 1;
  /* island: cell centres (i + 1/2 - R, j + 1/2 - R) within R of the centre, so that a
   * diameter holds 2R cells (R rows from the edge) and the four central cells are the
   * ones around the origin. */
  double cx = i + 0.5 - s->radius, cy = j + 0.5 - s->radius;
  return cx * cx + cy * cy <= (double)s->radius * s->radius;
}

epi_mesh *epi_scene_build(const epi_scene *s, const epi_params *p, char *err, size_t errlen)
{
  int gx, gy, wrap_x = 0, wrap_y = 0;
  epi_box box = {EPI_BOX_OPEN, 0.0, 0.0};
  switch (s->kind) {
  case EPI_SCENE_CONFLUENT:
    gx = s->nx;
    gy = s->ny;
    wrap_x = wrap_y = 1;
    box.kind = EPI_BOX_PERIODIC;
    if (gx < 3 || gy < 3) {
      snprintf(err, errlen, "confluent scene needs nx, ny >= 3 (got %d x %d)", gx, gy);
      return NULL;
    }
    break;
  case EPI_SCENE_STRIPE:
    gx = s->nx;
    gy = s->width;
    wrap_x = 1;
    box.kind = EPI_BOX_STRIPE;
    if (gx < 3 || gy < 1) {
      snprintf(err, errlen, "stripe scene needs nx >= 3 and width >= 1 (got %d, %d)", gx, gy);
      return NULL;
    }
    break;
  case EPI_SCENE_ISLAND:
    gx = gy = 2 * s->radius;
    if (s->radius < 1) {
      snprintf(err, errlen, "island scene needs radius >= 1 (got %d)", s->radius);
      return NULL;
    }
    break;
  case EPI_SCENE_EXPANDING_ISLAND:
    gx = gy = s->nx;
    if (gx < 1) {
      snprintf(err, errlen, "expanding_island scene needs nx >= 1 (got %d)", gx);
      return NULL;
    }
    break;
  default:
    snprintf(err, errlen, "unknown scene kind %d", (int)s->kind);
    return NULL;
  }
  if (!(s->zeta > 0.0)) {
    snprintf(err, errlen, "zeta must be > 0 (got %g)", s->zeta);
    return NULL;
  }
  const double a = sqrt(p->a0 * s->zeta); /* lattice spacing: cell area a0 zeta */
  const int vx_n = wrap_x ? gx : gx + 1, vy_n = wrap_y ? gy : gy + 1;
  box.lx = gx * a;
  box.ly = gy * a;
  /* island: centre the tissue on the origin */
  const double ox = (s->kind == EPI_SCENE_ISLAND) ? -s->radius * a : 0.0;
  const double oy = ox;

  size_t ncells = 0;
  for (int j = 0; j < gy; j++)
    for (int i = 0; i < gx; i++) ncells += cell_included(s, i, j);

  /* Vertex capacity: a tissue of 3-fold vertices has 2 per cell (Euler), plus the outline's
   * 2-fold ones; the square lattice starts near 1 per cell.  Splits beyond the capacity are
   * refused (counted as invalid), never fatal. */
  size_t nv_lattice = (size_t)vx_n * (size_t)vy_n;
  size_t cap = nv_lattice + (3 * ncells) / 2 + 16;
  epi_mesh *m = epi_mesh_alloc(ncells, cap, box);
  if (!m) {
    snprintf(err, errlen, "out of memory for %zu cells", ncells);
    return NULL;
  }
  int32_t *vid = malloc(nv_lattice * sizeof *vid);
  if (!vid) {
    epi_mesh_free(m);
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  for (size_t k = 0; k < nv_lattice; k++) vid[k] = -1;
#define VID(i, j) vid[(size_t)((j) % vy_n) * vx_n + ((i) % vx_n)]
  /* Cells in Z (Morton) order of their lattice position, vertices in order of first use:
   * neighbours in the tissue are then neighbours in memory, which is what keeps the cost
   * of an attempt flat up to 10^6 cells (bench/bench_mc). */
  size_t c = 0;
  const int gmax = gx > gy ? gx : gy;
  int bits = 0;
  while ((1 << bits) < gmax) bits++;
  for (uint64_t z = 0; z < (uint64_t)1 << (2 * bits); z++) {
    int i = 0, j = 0;
    for (int b = 0; b < bits; b++) {
      i |= (int)((z >> (2 * b)) & 1u) << b;
      j |= (int)((z >> (2 * b + 1)) & 1u) << b;
    }
    if (i >= gx || j >= gy || !cell_included(s, i, j)) continue;
    const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
    int32_t ring[4];
    for (int k = 0; k < 4; k++) {
      int32_t *slot = &VID(ci[k], cj[k]);
      if (*slot < 0) *slot = epi_mesh_vertex_add(m, ox + ci[k] * a, oy + cj[k] * a);
      ring[k] = *slot;
    }
    epi_mesh_cell_set_ring(m, c, ring, 4);
    m->cell[c].J = p->J;
    m->cell[c].K = p->K;
    c++;
  }
#undef VID
  free(vid);
  int rc = epi_mesh_link(m);
  if (rc) {
    snprintf(err, errlen, "lattice is not a valid mesh (code %d)", rc);
    epi_mesh_free(m);
    return NULL;
  }
  epi_scene_apply_overrides(s, p, m);
  epi_mesh_cache_refresh(m, p);
  return m;
}

/* Centre of the tissue: the box centre when periodic, else the area-weighted centre. */
static void tissue_centre(const epi_mesh *m, double *x, double *y)
{
  if (m->box.kind == EPI_BOX_PERIODIC) {
    *x = 0.5 * m->box.lx;
    *y = 0.5 * m->box.ly;
    return;
  }
  double sa = 0.0, sx = 0.0, sy = 0.0;
  for (size_t c = 0; c < m->nc; c++) {
    sa += m->cell[c].area;
    sx += m->cell[c].area * m->cell[c].ax;
    sy += m->cell[c].area * m->cell[c].ay;
  }
  *x = sx / sa;
  *y = sy / sa;
  if (m->box.kind == EPI_BOX_STRIPE) *x = 0.5 * m->box.lx;
}

struct dist_id {
  double d2;
  int id;
};

static int cmp_dist_id(const void *a, const void *b)
{
  const struct dist_id *x = a, *y = b;
  if (x->d2 != y->d2) return x->d2 < y->d2 ? -1 : 1;
  return (x->id > y->id) - (x->id < y->id);
}

int epi_scene_override_cells(const epi_mesh *m, const epi_override *o, int *ids, int cap)
{
  if (o->center <= 0) {
    int n = 0;
    for (int k = 0; k < o->n_ids && n < cap; k++)
      if (o->ids[k] >= 0 && (size_t)o->ids[k] < m->nc) ids[n++] = o->ids[k];
    return n;
  }
  /* The `center` cells nearest the tissue centre, ties broken by the lower id. */
  double cx, cy;
  tissue_centre(m, &cx, &cy);
  struct dist_id *d = malloc(m->nc * sizeof *d);
  if (!d) return 0;
  for (size_t c = 0; c < m->nc; c++) {
    double dx = m->cell[c].ax - cx, dy = m->cell[c].ay - cy;
    epi_box_minimg(&m->box, &dx, &dy);
    /* rounded so that lattice-symmetric cells tie exactly and the id decides */
    d[c].d2 = nearbyint((dx * dx + dy * dy) * 1e9);
    d[c].id = (int)c;
  }
  qsort(d, m->nc, sizeof *d, cmp_dist_id);
  int n = 0;
  for (size_t k = 0; k < m->nc && n < o->center && n < cap; k++) ids[n++] = d[k].id;
  free(d);
  return n;
}

void epi_scene_apply_overrides(const epi_scene *s, const epi_params *p, epi_mesh *m)
{
  /* the overrides may select by position: they need the centroids */
  epi_mesh_cache_refresh(m, p);
  for (int k = 0; k < s->n_overrides; k++) {
    const epi_override *o = &s->overrides[k];
    int ids[EPI_MAX_OVERRIDE_IDS];
    int n = epi_scene_override_cells(m, o, ids, EPI_MAX_OVERRIDE_IDS);
    for (int q = 0; q < n; q++) epi_override_apply(o, &m->cell[ids[q]].J, &m->cell[ids[q]].K);
  }
}

void epi_override_apply(const epi_override *o, double *J, double *K)
{
  if (o->has_J) *J = o->J;
  if (o->has_K) *K = o->K;
  if (o->has_J_scale) *J *= o->J_scale;
  if (o->has_K_scale) *K *= o->K_scale;
}

void epi_scene_cells_set_JK(const epi_scene *s, const epi_params *p, const int *n,
                            const int (*cells)[EPI_MAX_OVERRIDE_IDS], epi_mesh *m)
{
  for (size_t c = 0; c < m->nc; c++) {
    m->cell[c].J = p->J;
    m->cell[c].K = p->K;
  }
  for (int k = 0; k < s->n_overrides; k++)
    for (int q = 0; q < n[k]; q++) {
      epi_cell *cell = &m->cell[cells[k][q]];
      epi_override_apply(&s->overrides[k], &cell->J, &cell->K);
    }
}

void epi_scene_confinement(const epi_scene *s, const epi_params *p, double *x0, double *y0,
                           double *x1, double *y1)
{
  double a = sqrt(p->a0 * s->zeta);
  *x0 = 0.0;
  *y0 = 0.0;
  *x1 = s->nx * a;
  *y1 = s->nx * a;
}
