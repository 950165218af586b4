/* mesh.h - the structure of the apical layer: vertices and cells as ordered vertex rings.
 *
 * Vertices (dense, 0..nv-1) carry a position and the set of cells around them; a vertex may
 * have any degree >= 2.  Cells (0..nc-1, never created or destroyed) are counter-clockwise
 * rings of vertex ids; for every ring slot k the mesh also stores the cell across the edge
 * (ring[k], ring[k+1]), or EPI_FREE when that edge is a free edge (island/stripe outline).
 * The outline is not a cell: it is "the outside face", seen only through EPI_FREE slots.
 *
 * Positions are wrapped into the box in periodic directions; every geometric quantity is
 * computed from minimum-image edge vectors (epi_mesh_cell_unwrap).
 *
 * Layout: the MC visits a uniformly random vertex and the ~3 cells around it, so in a large
 * tissue every cache line it touches is a miss (docs/performance.md).  The data one attempt
 * needs are therefore grouped by what is touched together, one record per vertex or cell:
 *   vxy[]     positions, 16 B per vertex (dense: a cell's ring vertices share lines);
 *   vcells[]  the cells around a vertex and their count, 32 B per vertex (two per line);
 *   cell[]    a cell's hot scalars (ring length, J, K, cached energy and measures), a
 *             128-byte pair of lines per cell;
 *   ring[]    a cell's ring slots, vertex id and cell across interleaved, EPI_MAX_SIDES
 *             slots of 8 B per cell: a ring of up to 8 sides is one 64-byte line.
 * Every record array is 128-byte aligned, so no record straddles two lines (or, for cells,
 * two pairs).
 */
#ifndef EPI_MESH_H
#define EPI_MESH_H

#include <stddef.h>
#include <stdint.h>

#include "box.h"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#define EPI_MAX_SIDES 16  /* ring capacity of a cell; moves that exceed it are refused */
#define EPI_MAX_VCELLS 7  /* cells around one vertex; moves that exceed it are refused */
#define EPI_FREE (-1)     /* "no cell across this edge" */

/* Slot k of a cell's ring: vertex k and the cell across the edge from vertex k to k+1. */
typedef struct {
  int32_t v;    /* vertex id (rings run CCW) */
  int32_t nbr;  /* cell across edge k -> k+1, or EPI_FREE */
} epi_ring_slot;

/* The cells around one vertex (half a cache line: two vertices per line), and the vertex's
 * slot in each of their rings: a displacement reads v's ring neighbours in every cell
 * around v, and without the slot it searched each ring for v twice per attempt (the
 * evaluation and the prefetch, ~300 instructions of ~2600: docs/performance.md).  The
 * slots ride in the bytes the cell list leaves free (4 bits each: EPI_MAX_SIDES <= 16), so
 * they cost no memory and no cache line.  Every move that changes a ring keeps them exact
 * (epi_mesh_link, epi_prop_rebuild_vertex_cells, epi_mesh_slots_refresh), and
 * epi_mesh_check compares them with a search of the ring. */
typedef struct {
  _Alignas(32) int32_t cell[EPI_MAX_VCELLS]; /* unordered */
  unsigned int n : 4;                        /* how many */
  unsigned int slot : 4 * EPI_MAX_VCELLS;    /* bits 4q..4q+3: v's slot in cell[q]'s ring */
} epi_vertex_cells;

/* The per-cell scalars an MC attempt reads and writes (two adjacent cache lines, one
 * 128-byte pair: the hardware's adjacent-line prefetch brings both).  The cache holds the
 * ring's measures that the energy terms read (ring_measure.h), so that a displacement
 * updates them from the moved vertex's two edges (mc_displace.c) instead of walking the
 * ring; epi_mesh_cache_refresh recomputes them. */
typedef struct {
  _Alignas(64) double energy; /* E_i of Eq. 7 (cache) */
  double J, K;                /* adhesion and contractility */
  double area, perim;         /* cache */
  double ax, ay;              /* cache: apical centre r_a, area-weighted centroid, wrapped */
  uint8_t n;                  /* ring length */
  double shared_len;          /* cache: length of the edges with a cell across */
  double sum_l2;              /* cache: sum of l^2 over all edges */
} epi_cell;

_Static_assert(sizeof(epi_vertex_cells) == 32, "epi_vertex_cells is half a cache line");
_Static_assert(EPI_MAX_SIDES <= 16 && EPI_MAX_VCELLS <= 7, "a slot in 4 bits, n and 7 in 32");
_Static_assert(sizeof(epi_cell) == 128, "epi_cell is one 128-byte pair of cache lines");
_Static_assert(EPI_MAX_SIDES >= 8, "epi_ring_find reads 8 slots");

typedef struct {
  epi_box box;

  /* vertices */
  size_t nv, nv_cap;
  double *vxy;               /* [2v], [2v+1]: position */
  epi_vertex_cells *vcells;  /* [v]: the cells around v */

  /* cells; the cache fields of cell[] are kept exact by every accepted move
   * (epi_mesh_cache_refresh rebuilds them) */
  size_t nc;
  epi_cell *cell;            /* [c] */
  epi_ring_slot *ring;       /* [c*EPI_MAX_SIDES + k]: use epi_mesh_ring(m, c)[k] */

  /* basal centre r_b, NULL unless the scene has a substrate layer (energy term c s |dr|^2) */
  double *bx, *by;

  /* [c]: the cell that c last lost its only junction with by a junction removal, or -1:
   * the memory that tells a T1 (a removal, then a formation the other way) from a
   * formation that restores the removed junction (mc_t1.c).  It measures, it never
   * changes a move. */
  int32_t *lost_with;

  /* Bumped by every move's apply that rewrites rings or vertex cell lists (mc_apply.c): the
   * MC cycle reuses a neighbour list found three attempts earlier while it is unchanged
   * (mc.c; within a cycle only the applies change the mesh).  Positions do not count. */
  uint64_t topo_version;
} epi_mesh;

/* The ring of cell c: slots 0 .. m->cell[c].n - 1. */
static inline epi_ring_slot *epi_mesh_ring(const epi_mesh *m, size_t c)
{
  return m->ring + c * EPI_MAX_SIDES;
}

/* Allocate a mesh for nc cells and up to nv_cap vertices; rings empty, nv = 0. */
epi_mesh *epi_mesh_alloc(size_t nc, size_t nv_cap, epi_box box);
void epi_mesh_free(epi_mesh *m);
/* Deep copy. */
epi_mesh *epi_mesh_clone(const epi_mesh *m);
/* Allocate r_b (set to r_a) so that the spring term enters the energy. */
int epi_mesh_basal_alloc(epi_mesh *m);

/* Construction: add a vertex (returns its id or -1 when full); append a ring to a cell.
 * epi_mesh_link() then derives the per-vertex cell sets and the neighbour slots from the
 * rings; it returns 0 or an error code when the rings are not a valid polygon mesh. */
int32_t epi_mesh_vertex_add(epi_mesh *m, double x, double y);
int epi_mesh_cell_set_ring(epi_mesh *m, size_t c, const int32_t *verts, int n);
int epi_mesh_link(epi_mesh *m);

/* Remove vertex v (which no ring may still reference) by moving the last vertex into its
 * slot; returns the old id of the moved vertex (or v if it was last). */
int32_t epi_mesh_vertex_remove(epi_mesh *m, int32_t v);

/* Renumber the vertices in order of first use by cells 0, 1, 2, ...  Cells are laid out
 * so that neighbouring cells have nearby ids (scene.c), so this keeps a cell's vertices
 * close in memory after topological moves have appended new ones.  O(N); changes nothing
 * but vertex ids.  Returns 0 or EPI_ENOMEM. */
int epi_mesh_reorder_vertices(epi_mesh *m);

/* A periodic mesh made of kx x ky copies of the periodic mesh m side by side (box kx lx by
 * ky ly), cells tile by tile; per-cell J and K are copied, the cached energies are not
 * (call epi_mesh_cache_refresh).  The vertex capacity is m's per copy.  NULL if m is not
 * periodic, k < 1 or out of memory.  Used to make large tissues in the state of a relaxed
 * small one (bench/bench_mc). */
epi_mesh *epi_mesh_tile(const epi_mesh *m, int kx, int ky);
/* How often (in MC cycles) sim_node reorders; part of the trajectory, so fixed. */
#define EPI_MESH_REORDER_EVERY 100

/* Slot of vertex v in the ring r of n slots (the first, in a valid ring the only one), or -1.
 * The MC looks up the moved vertex in each of its cells at every attempt, at a slot that is
 * uniform in the ring: a loop that stops at the match mispredicts its exit nearly every time,
 * so the first 8 slots (one cache line; slots up to EPI_MAX_SIDES are always allocated) are
 * compared all at once. */
static inline int epi_ring_find(const epi_ring_slot *r, int n, int32_t v)
{
#ifdef __SSE2__
  /* four 16-byte compares of {v, nbr, v, nbr}; the even bits of the masks are the v fields
   * (a cell id across may equal v), slot k at bit 2k: ~16 instructions instead of ~38 */
  const __m128i key = _mm_set1_epi32(v);
  const __m128i *p = (const __m128i *)(const void *)r;
  unsigned hit = 0;
  for (int i = 0; i < 4; i++)
    hit |= (unsigned)_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_loadu_si128(p + i), key)))
           << (4 * i);
  hit &= 0x5555u & (unsigned)((1ull << (2 * (n < 8 ? n : 8))) - 1u); /* slots n.. are stale */
  if (hit) return __builtin_ctz(hit) >> 1;
#else
  unsigned hit = 0;
  for (int k = 0; k < 8; k++) hit |= (unsigned)(r[k].v == v) << k;
  hit &= (unsigned)((1ull << n) - 1u); /* slots n.. are stale (n <= EPI_MAX_SIDES < 64) */
  if (hit) return __builtin_ctz(hit);
#endif
  for (int k = 8; k < n; k++)
    if (r[k].v == v) return k;
  return -1;
}

/* The slot before and after slot k in a ring of n, without a branch (a conditional move; k
 * is as likely to be any slot: a branch on k == 0 mispredicts). */
static inline int epi_ring_prev(int k, int n) { return k == 0 ? n - 1 : k - 1; }
static inline int epi_ring_next(int k, int n) { return k + 1 == n ? 0 : k + 1; }

/* Slot of vertex v in cell c's ring, or -1. */
int epi_mesh_cell_slot(const epi_mesh *m, size_t c, int32_t v);

/* The slot of the vertex of record vc in the ring of its q-th cell, vc->cell[q] (as stored:
 * equal to epi_ring_find in a mesh that passes epi_mesh_check), and setting it. */
static inline int epi_vertex_slot(const epi_vertex_cells *vc, int q)
{
  return (int)((vc->slot >> (4 * q)) & 15u);
}
static inline void epi_vertex_slot_set(epi_vertex_cells *vc, int q, int k)
{
  vc->slot = (vc->slot & ~(15u << (4 * q))) | ((unsigned)k << (4 * q));
}
/* Store, for every vertex of cell c's ring, its slot in c (each must list c; one that does
 * not is left as it is, for epi_mesh_check to report); and the same for every cell. */
void epi_mesh_cell_slots_store(epi_mesh *m, size_t c);
void epi_mesh_slots_refresh(epi_mesh *m);

/* Unwrapped coordinates of cell c's ring (relative to its first vertex, minimum-image edge
 * by edge) into x[], y[]; returns the ring length. */
int epi_mesh_cell_unwrap(const epi_mesh *m, size_t c, double *x, double *y);

/* 1 if v lies on the outline (some edge at v is free). */
int epi_mesh_vertex_on_outline(const epi_mesh *m, int32_t v);
/* The distinct neighbour vertices of v into nb[] (capacity EPI_MAX_VCELLS+1); returns the
 * degree. */
int epi_mesh_vertex_neighbours(const epi_mesh *m, int32_t v, int32_t *nb);

/* Cyclic (CCW) order of the faces around v: faces[k] is a cell or EPI_FREE (the outside),
 * lying between the edges to nbr[k] and nbr[k+1].  Returns the degree d (= number of faces). */
int epi_mesh_vertex_fan(const epi_mesh *m, int32_t v, int32_t *faces, int32_t *nbrs);

/* Check every structural invariant (rings, slots, vertex sets, convexity, >= 3 sides, box
 * area in periodic boxes, cache consistency).  Returns 0, or writes a message and returns
 * an error code. */
int epi_mesh_check(const epi_mesh *m, char *msg, size_t msglen);

/* Sum of cell areas. */
double epi_mesh_total_area(const epi_mesh *m);

/* Error codes. */
enum {
  EPI_OK = 0,
  EPI_ENOMEM = 1,
  EPI_EINVAL = 2,
  EPI_EMESH = 3, /* not a valid polygon mesh */
  EPI_ECAP = 4   /* a capacity (EPI_MAX_SIDES, EPI_MAX_VCELLS, nv_cap) would be exceeded */
};

#endif
