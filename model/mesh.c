/* mesh.c - structure of the apical layer: allocation, construction, adjacency queries and
 * the invariant check.  Geometry lives in geometry.c, energies in energy.c, moves in mc_*.c. */
#include "mesh.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "geometry.h"

/* Zeroed memory, 128-byte aligned so that no per-vertex record (mesh.h) straddles two cache
 * lines and each 128-byte cell record is one aligned pair of lines (the unit of the
 * hardware's adjacent-line prefetch); large arrays are 2 MB aligned and asked to use transparent huge pages:
 * the MC touches them at random, and with 4 KB pages a 10^5-cell tissue spends much of an
 * attempt in TLB misses (bench/bench_mc). */
static void *xcalloc(size_t n, size_t size)
{
  const size_t line = 128, huge = (size_t)2 << 20;
  size_t bytes = n * size;
  if (n && bytes / n != size) return NULL;
  const size_t align = bytes < 2 * huge ? line : huge;
  size_t rounded = (bytes + align - 1) / align * align;
  if (rounded == 0) rounded = align;
  void *p = NULL;
  if (posix_memalign(&p, align, rounded)) return NULL;
#ifdef MADV_HUGEPAGE
  if (align == huge) madvise(p, rounded, MADV_HUGEPAGE);
#endif
  memset(p, 0, rounded);
  return p;
}

epi_mesh *epi_mesh_alloc(size_t nc, size_t nv_cap, epi_box box)
{
  epi_mesh *m = calloc(1, sizeof *m);
  if (!m) return NULL;
  m->box = box;
  m->nc = nc;
  m->nv_cap = nv_cap;
  m->vxy = xcalloc(2 * nv_cap, sizeof *m->vxy);
  m->vcells = xcalloc(nv_cap, sizeof *m->vcells);
  m->cell = xcalloc(nc, sizeof *m->cell);
  m->ring = xcalloc(nc * EPI_MAX_SIDES, sizeof *m->ring);
  m->lost_with = xcalloc(nc ? nc : 1, sizeof *m->lost_with);
  if (!m->vxy || !m->vcells || !m->cell || !m->ring || !m->lost_with) {
    epi_mesh_free(m);
    return NULL;
  }
  for (size_t c = 0; c < nc; c++) m->lost_with[c] = -1;
  return m;
}

void epi_mesh_free(epi_mesh *m)
{
  if (!m) return;
  free(m->vxy);
  free(m->vcells);
  free(m->cell);
  free(m->ring);
  free(m->bx);
  free(m->by);
  free(m->lost_with);
  free(m);
}

#define COPY_ARRAY(dst, src, count)                                                           \
  do {                                                                                        \
    if ((src) && (dst)) memcpy((dst), (src), (count) * sizeof *(src));                        \
  } while (0)

epi_mesh *epi_mesh_clone(const epi_mesh *m)
{
  epi_mesh *c = epi_mesh_alloc(m->nc, m->nv_cap, m->box);
  if (!c) return NULL;
  c->nv = m->nv;
  COPY_ARRAY(c->vxy, m->vxy, 2 * m->nv_cap);
  COPY_ARRAY(c->vcells, m->vcells, m->nv_cap);
  COPY_ARRAY(c->cell, m->cell, m->nc);
  COPY_ARRAY(c->ring, m->ring, m->nc * EPI_MAX_SIDES);
  COPY_ARRAY(c->lost_with, m->lost_with, m->nc);
  if (m->bx) {
    if (epi_mesh_basal_alloc(c)) {
      epi_mesh_free(c);
      return NULL;
    }
    COPY_ARRAY(c->bx, m->bx, m->nc);
    COPY_ARRAY(c->by, m->by, m->nc);
  }
  return c;
}

int epi_mesh_basal_alloc(epi_mesh *m)
{
  if (m->bx) return EPI_OK;
  m->bx = xcalloc(m->nc, sizeof *m->bx);
  m->by = xcalloc(m->nc, sizeof *m->by);
  if (!m->bx || !m->by) {
    free(m->bx);
    free(m->by);
    m->bx = m->by = NULL;
    return EPI_ENOMEM;
  }
  for (size_t c = 0; c < m->nc; c++) {
    m->bx[c] = m->cell[c].ax;
    m->by[c] = m->cell[c].ay;
  }
  return EPI_OK;
}

int32_t epi_mesh_vertex_add(epi_mesh *m, double x, double y)
{
  if (m->nv >= m->nv_cap) return -1;
  int32_t v = (int32_t)m->nv++;
  epi_box_wrap(&m->box, &x, &y);
  m->vxy[2 * v] = x;
  m->vxy[2 * v + 1] = y;
  m->vcells[v].n = 0;
  return v;
}

int epi_mesh_cell_set_ring(epi_mesh *m, size_t c, const int32_t *verts, int n)
{
  if (c >= m->nc || n < 3 || n > EPI_MAX_SIDES) return EPI_EINVAL;
  epi_ring_slot *r = epi_mesh_ring(m, c);
  for (int k = 0; k < n; k++) {
    if (verts[k] < 0 || (size_t)verts[k] >= m->nv) return EPI_EINVAL;
    r[k].v = verts[k];
    r[k].nbr = EPI_FREE;
  }
  m->cell[c].n = (uint8_t)n;
  return EPI_OK;
}

int epi_mesh_reorder_vertices(epi_mesh *m)
{
  const size_t nv = m->nv;
  int32_t *perm = malloc((nv ? nv : 1) * sizeof *perm); /* old id -> new id */
  double *xy = malloc((nv ? 2 * nv : 1) * sizeof *xy);
  epi_vertex_cells *vc = xcalloc(nv ? nv : 1, sizeof *vc);
  if (!perm || !xy || !vc) {
    free(perm);
    free(xy);
    free(vc);
    return EPI_ENOMEM;
  }
  for (size_t v = 0; v < nv; v++) perm[v] = -1;
  int32_t next = 0;
  for (size_t c = 0; c < m->nc; c++) {
    epi_ring_slot *r = epi_mesh_ring(m, c);
    for (int k = 0; k < m->cell[c].n; k++) {
      if (perm[r[k].v] < 0) perm[r[k].v] = next++;
      r[k].v = perm[r[k].v];
    }
  }
  for (size_t v = 0; v < nv; v++) {
    int32_t w = perm[v];
    xy[2 * w] = m->vxy[2 * v];
    xy[2 * w + 1] = m->vxy[2 * v + 1];
    vc[w] = m->vcells[v];
  }
  memcpy(m->vxy, xy, 2 * nv * sizeof *xy);
  memcpy(m->vcells, vc, nv * sizeof *vc);
  free(perm);
  free(xy);
  free(vc);
  return EPI_OK;
}

epi_mesh *epi_mesh_tile(const epi_mesh *m, int kx, int ky)
{
  if (m->box.kind != EPI_BOX_PERIODIC || kx < 1 || ky < 1) return NULL;
  const size_t nt = (size_t)kx * (size_t)ky, nv = m->nv;
  epi_box box = m->box;
  box.lx *= kx;
  box.ly *= ky;
  epi_mesh *t = epi_mesh_alloc(m->nc * nt, m->nv_cap * nt, box);
  if (!t) return NULL;
  for (int j = 0; j < ky; j++)
    for (int i = 0; i < kx; i++)
      for (size_t v = 0; v < nv; v++)
        epi_mesh_vertex_add(t, m->vxy[2 * v] + i * m->box.lx, m->vxy[2 * v + 1] + j * m->box.ly);
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  int32_t ring[EPI_MAX_SIDES];
  for (int j = 0; j < ky; j++)
    for (int i = 0; i < kx; i++)
      for (size_t c = 0; c < m->nc; c++) {
        /* the cell unwrapped around its first vertex, which stays in tile (i, j); each other
         * vertex is the copy in the tile its unwrapped position falls into */
        const int n = epi_mesh_cell_unwrap(m, c, x, y);
        const epi_ring_slot *r = epi_mesh_ring(m, c);
        for (int k = 0; k < n; k++) {
          const int32_t u = r[k].v;
          int di = (int)lround((x[k] - m->vxy[2 * u]) / m->box.lx);
          int dj = (int)lround((y[k] - m->vxy[2 * u + 1]) / m->box.ly);
          int ti = ((i + di) % kx + kx) % kx, tj = ((j + dj) % ky + ky) % ky;
          ring[k] = (int32_t)((size_t)u + nv * ((size_t)ti + (size_t)kx * (size_t)tj));
        }
        const size_t tc = c + m->nc * ((size_t)i + (size_t)kx * (size_t)j);
        epi_mesh_cell_set_ring(t, tc, ring, n);
        t->cell[tc].J = m->cell[c].J;
        t->cell[tc].K = m->cell[c].K;
      }
  if (epi_mesh_link(t) != EPI_OK) {
    epi_mesh_free(t);
    return NULL;
  }
  return t;
}

int epi_mesh_cell_slot(const epi_mesh *m, size_t c, int32_t v)
{
  return epi_ring_find(epi_mesh_ring(m, c), m->cell[c].n, v);
}

void epi_mesh_cell_slots_store(epi_mesh *m, size_t c)
{
  const epi_ring_slot *r = epi_mesh_ring(m, c);
  for (int k = 0; k < m->cell[c].n; k++) {
    epi_vertex_cells *vc = &m->vcells[r[k].v];
    for (int q = 0; q < vc->n; q++)
      if ((size_t)vc->cell[q] == c) epi_vertex_slot_set(vc, q, k);
  }
}

void epi_mesh_slots_refresh(epi_mesh *m)
{
  for (size_t c = 0; c < m->nc; c++) epi_mesh_cell_slots_store(m, c);
}

int epi_mesh_link(epi_mesh *m)
{
  for (size_t v = 0; v < m->nv; v++) m->vcells[v].n = 0;
  for (size_t c = 0; c < m->nc; c++) {
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    if (m->cell[c].n < 3) return EPI_EMESH;
    for (int k = 0; k < m->cell[c].n; k++) {
      epi_vertex_cells *vc = &m->vcells[r[k].v];
      for (int q = 0; q < k; q++)
        if (r[q].v == r[k].v) return EPI_EMESH; /* a vertex twice in one ring */
      if (vc->n >= EPI_MAX_VCELLS) return EPI_ECAP;
      epi_vertex_slot_set(vc, vc->n, k);
      vc->cell[vc->n++] = (int32_t)c;
    }
  }
  /* Neighbour across directed edge (a, b) of cell c: the cell holding (b, a). */
  for (size_t c = 0; c < m->nc; c++) {
    const int n = m->cell[c].n;
    epi_ring_slot *r = epi_mesh_ring(m, c);
    for (int k = 0; k < n; k++) {
      int32_t a = r[k].v, b = r[(k + 1) % n].v;
      int32_t across = EPI_FREE;
      const epi_vertex_cells *vc = &m->vcells[a];
      for (int q = 0; q < vc->n; q++) {
        int32_t d = vc->cell[q];
        if ((size_t)d == c) continue;
        int sa = epi_mesh_cell_slot(m, (size_t)d, a);
        int nd = m->cell[d].n;
        const epi_ring_slot *rd = epi_mesh_ring(m, (size_t)d);
        int32_t before = rd[(sa + nd - 1) % nd].v;
        int32_t after = rd[(sa + 1) % nd].v;
        if (after == b) return EPI_EMESH; /* same directed edge in two cells */
        if (before == b) {
          if (across != EPI_FREE) return EPI_EMESH;
          across = d;
        }
      }
      r[k].nbr = across;
    }
  }
  for (size_t v = 0; v < m->nv; v++)
    if (m->vcells[v].n == 0) return EPI_EMESH; /* a vertex no cell uses */
  return EPI_OK;
}

int32_t epi_mesh_vertex_remove(epi_mesh *m, int32_t v)
{
  int32_t last = (int32_t)m->nv - 1;
  if (v != last) {
    m->vxy[2 * v] = m->vxy[2 * last];
    m->vxy[2 * v + 1] = m->vxy[2 * last + 1];
    m->vcells[v] = m->vcells[last];
    for (int q = 0; q < m->vcells[v].n; q++) {
      int32_t c = m->vcells[v].cell[q];
      epi_mesh_ring(m, (size_t)c)[epi_vertex_slot(&m->vcells[v], q)].v = v;
    }
  }
  m->nv--;
  return last;
}

int epi_mesh_cell_unwrap(const epi_mesh *m, size_t c, double *x, double *y)
{
  const int n = m->cell[c].n;
  const epi_ring_slot *r = epi_mesh_ring(m, c);
  const double x0 = m->vxy[2 * r[0].v], y0 = m->vxy[2 * r[0].v + 1];
  for (int k = 0; k < n; k++) {
    double dx = m->vxy[2 * r[k].v] - x0, dy = m->vxy[2 * r[k].v + 1] - y0;
    epi_box_minimg(&m->box, &dx, &dy);
    x[k] = x0 + dx;
    y[k] = y0 + dy;
  }
  return n;
}

int epi_mesh_vertex_on_outline(const epi_mesh *m, int32_t v)
{
  if (m->box.kind == EPI_BOX_PERIODIC) return 0; /* no free edges */
  const epi_vertex_cells *vc = &m->vcells[v];
  for (int q = 0; q < vc->n; q++) {
    int32_t c = vc->cell[q];
    int n = m->cell[c].n, s = epi_vertex_slot(vc, q);
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    if (r[s].nbr == EPI_FREE || r[epi_ring_prev(s, n)].nbr == EPI_FREE) return 1;
  }
  return 0;
}

/* The first occurrences among the ncand candidates, at most EPI_MAX_VCELLS + 1 of them
 * (ncand a constant where it is inlined: every compare of a candidate with the earlier ones
 * is then unrolled, without a branch). */
static inline __attribute__((always_inline)) int first_occurrences(const int32_t *cand,
                                                                   int ncand, int32_t *out)
{
  int d = 0;
  int32_t sink; /* where a candidate goes once the list is full (out has no room for it) */
  for (int i = 0; i < ncand; i++) {
    int seen = 0;
    for (int j = 0; j < i; j++) seen |= cand[j] == cand[i];
    const int room = d < EPI_MAX_VCELLS + 1;
    *(room ? &out[d] : &sink) = cand[i];
    d += (!seen) & room;
  }
  return d;
}

/* The candidates are the next and the previous vertex in each of v's cells, in that order;
 * a candidate is kept when it is its first occurrence among them (and the list is not full).
 * That is the list of a search of the kept ones per candidate (until 2026-12-15): a repeat of
 * a kept candidate is dropped both ways, and one of a dropped candidate was dropped because
 * the list was full, as it stays.  The junction removal picks its edge in this order at
 * every attempt (twice: the cycle's prefetch of the other end, then the proposal), so the
 * first occurrences are found without a loop per candidate over the kept ones (~350
 * instructions at a 3-fold vertex, docs/performance.md "Branch s8-mix"), with the 15
 * compares of a vertex of three cells (nearly every one in a confluent tissue) unrolled. */
int epi_mesh_vertex_neighbours(const epi_mesh *m, int32_t v, int32_t *out)
{
  const epi_vertex_cells *vc = &m->vcells[v];
  const int nc = vc->n;
  int32_t cand[2 * EPI_MAX_VCELLS];
  for (int q = 0; q < nc; q++) {
    const int32_t c = vc->cell[q];
    const int n = m->cell[c].n, s = epi_vertex_slot(vc, q);
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    cand[2 * q] = r[epi_ring_next(s, n)].v;
    cand[2 * q + 1] = r[epi_ring_prev(s, n)].v;
  }
  if (nc == 3) return first_occurrences(cand, 6, out);
  return first_occurrences(cand, 2 * nc, out);
}

int epi_mesh_vertex_fan(const epi_mesh *m, int32_t v, int32_t *faces, int32_t *nbrs)
{
  const int nc = m->vcells[v].n;
  int32_t cells[EPI_MAX_VCELLS], nxt[EPI_MAX_VCELLS], prv[EPI_MAX_VCELLS];
  for (int q = 0; q < nc; q++) {
    int32_t c = m->vcells[v].cell[q];
    int n = m->cell[c].n, s = epi_vertex_slot(&m->vcells[v], q);
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    cells[q] = c;
    nxt[q] = r[epi_ring_next(s, n)].v; /* the cell's sector at v runs CCW from nxt to prv */
    prv[q] = r[epi_ring_prev(s, n)].v;
  }
  /* The first cell: one whose nxt is no other cell's prv (after the outside), else any. */
  int first = 0, outline = 0;
  for (int q = 0; q < nc; q++) {
    int has_before = 0;
    for (int t = 0; t < nc; t++)
      if (t != q && prv[t] == nxt[q]) has_before = 1;
    if (!has_before) {
      first = q;
      outline = 1;
      break;
    }
  }
  int d = 0, cur = first;
  uint32_t used = 0;
  for (;;) {
    faces[d] = cells[cur];
    nbrs[d] = nxt[cur];
    d++;
    used |= 1u << cur;
    int next = -1;
    for (int t = 0; t < nc; t++)
      if (!(used & (1u << t)) && nxt[t] == prv[cur]) next = t;
    if (next < 0) {
      if (outline) {
        faces[d] = EPI_FREE;
        nbrs[d] = prv[cur];
        d++;
      }
      break;
    }
    cur = next;
  }
  return d;
}

double epi_mesh_total_area(const epi_mesh *m)
{
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  long double a = 0.0L;
  for (size_t c = 0; c < m->nc; c++) {
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    a += epi_polygon_area(x, y, n);
  }
  return (double)a;
}

#define FAIL(...)                                                                             \
  do {                                                                                        \
    if (msg) snprintf(msg, msglen, __VA_ARGS__);                                              \
    return EPI_EMESH;                                                                         \
  } while (0)

int epi_mesh_check(const epi_mesh *m, char *msg, size_t msglen)
{
  double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
  /* every position finite: NaN passes every tolerance test written as `> tol` */
  for (size_t v = 0; v < m->nv; v++)
    if (!isfinite(m->vxy[2 * v]) || !isfinite(m->vxy[2 * v + 1]))
      FAIL("vertex %zu at (%g, %g): not finite", v, m->vxy[2 * v], m->vxy[2 * v + 1]);
  for (size_t c = 0; c < m->nc; c++) {
    const int n = m->cell[c].n;
    const epi_ring_slot *r = epi_mesh_ring(m, c);
    if (n < 3 || n > EPI_MAX_SIDES) FAIL("cell %zu has %d sides", c, n);
    for (int k = 0; k < n; k++) {
      if (r[k].v < 0 || (size_t)r[k].v >= m->nv) FAIL("cell %zu slot %d: vertex %d out of range", c, k, r[k].v);
      for (int q = 0; q < k; q++)
        if (r[q].v == r[k].v) FAIL("cell %zu: vertex %d twice", c, r[k].v);
      /* vertex set contains c */
      const epi_vertex_cells *vc = &m->vcells[r[k].v];
      int found = 0;
      for (int q = 0; q < vc->n; q++)
        if ((size_t)vc->cell[q] == c) found = 1;
      if (!found) FAIL("vertex %d does not list its cell %zu", r[k].v, c);
      /* neighbour slot symmetric: the cell across holds the reversed edge, pointing back */
      int32_t a = r[k].v, b = r[(k + 1) % n].v, d = r[k].nbr;
      if (d != EPI_FREE) {
        if (d < 0 || (size_t)d >= m->nc) FAIL("cell %zu slot %d: neighbour %d out of range", c, k, d);
        int sb = epi_mesh_cell_slot(m, (size_t)d, b);
        int nd = m->cell[d].n;
        const epi_ring_slot *rd = epi_mesh_ring(m, (size_t)d);
        if (sb < 0 || rd[(sb + 1) % nd].v != a)
          FAIL("cell %zu edge (%d,%d): neighbour %d lacks the reversed edge", c, a, b, d);
        if (rd[sb].nbr != (int32_t)c)
          FAIL("cell %zu edge (%d,%d): neighbour %d does not point back", c, a, b, d);
      } else {
        /* a free edge must not be held reversed by any other cell */
        const epi_vertex_cells *vb = &m->vcells[b];
        for (int q = 0; q < vb->n; q++) {
          int32_t e = vb->cell[q];
          if ((size_t)e == c) continue;
          int sb = epi_mesh_cell_slot(m, (size_t)e, b);
          if (epi_mesh_ring(m, (size_t)e)[(sb + 1) % m->cell[e].n].v == a)
            FAIL("cell %zu edge (%d,%d) marked free but cell %d holds it", c, a, b, e);
        }
      }
    }
    epi_mesh_cell_unwrap(m, c, x, y);
    if (!epi_polygon_is_convex(x, y, n)) FAIL("cell %zu is not convex", c);
  }
  for (size_t v = 0; v < m->nv; v++) {
    const epi_vertex_cells *vc = &m->vcells[v];
    if (vc->n == 0) FAIL("vertex %zu belongs to no cell", v);
    for (int q = 0; q < vc->n; q++) {
      const int s = epi_mesh_cell_slot(m, (size_t)vc->cell[q], (int32_t)v);
      if (s < 0) FAIL("vertex %zu lists cell %d which does not hold it", v, vc->cell[q]);
      if (epi_vertex_slot(vc, q) != s)
        FAIL("vertex %zu: stored slot %d in cell %d, the ring has it at %d", v,
             epi_vertex_slot(vc, q), vc->cell[q], s);
    }
    int32_t faces[EPI_MAX_VCELLS + 1], nbrs[EPI_MAX_VCELLS + 1];
    int d = epi_mesh_vertex_fan(m, (int32_t)v, faces, nbrs);
    int ncell = 0;
    for (int k = 0; k < d; k++) ncell += faces[k] != EPI_FREE;
    if (ncell != vc->n) FAIL("vertex %zu: cells around it do not form one fan", v);
    if (d < 2) FAIL("vertex %zu has degree %d", v, d);
  }
  if (m->box.kind == EPI_BOX_PERIODIC) {
    double a = epi_mesh_total_area(m), want = m->box.lx * m->box.ly;
    /* written so that NaN fails too (a comparison with NaN is false) */
    if (!(fabs(a - want) <= 1e-9 * want)) FAIL("periodic box area %.12g != sum of cell areas %.12g", want, a);
  }
  /* the geometric part of the cache (the energy needs the parameters: see energy.c) */
  for (size_t c = 0; c < m->nc; c++) {
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    double cx, cy, a = epi_polygon_centroid(x, y, n, &cx, &cy);
    const epi_cell *e = &m->cell[c];
    double dx = cx - e->ax, dy = cy - e->ay;
    epi_box_minimg(&m->box, &dx, &dy);
    if (!(fabs(a - e->area) <= 1e-9 * (1.0 + fabs(a))) || !(hypot(dx, dy) <= 1e-9 * (1.0 + sqrt(fabs(a)))))
      FAIL("cell %zu: cached area/centre (%.12g, %.12g, %.12g) != recomputed (%.12g, %.12g, %.12g)", c,
           e->area, e->ax, e->ay, a, cx, cy);
  }
  return EPI_OK;
}
