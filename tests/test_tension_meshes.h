/* test_tension_meshes.h - hand-built meshes for the analysis tests (header-only, static).
 *
 *   hex_periodic(nx, ny, l):  regular pointy-top hexagons of side l in a periodic box of
 *                             nx sqrt(3) l by ny 1.5 l (ny even), nx*ny cells, 2 per vertex;
 *   hex_island7(l):           one hexagon and its six neighbours, open box;
 *   square_grid(nx, ny, kind): unit squares, cell (i, j) = i + nx j; open box (island) or
 *                             stripe (periodic along x with nx cells, free in y).
 * Vertices are found by position (tolerance 1e-9 after wrapping), so shared corners are one
 * vertex; epi_mesh_link derives the neighbour slots; J, K = p->J, p->K; caches refreshed.
 */
#ifndef TEST_TENSION_MESHES_H
#define TEST_TENSION_MESHES_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "energy.h"
#include "mesh.h"
#include "params.h"

static inline int32_t tm_vertex(epi_mesh *m, double x, double y)
{
  epi_box_wrap(&m->box, &x, &y);
  for (size_t v = 0; v < m->nv; v++) {
    double dx = m->vxy[2 * v] - x, dy = m->vxy[2 * v + 1] - y;
    epi_box_minimg(&m->box, &dx, &dy);
    if (fabs(dx) < 1e-9 && fabs(dy) < 1e-9) return (int32_t)v;
  }
  return epi_mesh_vertex_add(m, x, y);
}

static inline epi_mesh *tm_finish(epi_mesh *m, const epi_params *p)
{
  int rc = epi_mesh_link(m);
  if (rc) {
    fprintf(stderr, "test mesh: epi_mesh_link failed (%d)\n", rc);
    exit(2);
  }
  for (size_t c = 0; c < m->nc; c++) {
    m->cell[c].J = p->J;
    m->cell[c].K = p->K;
  }
  epi_mesh_cache_refresh(m, p);
  return m;
}

/* Ring of the pointy-top hexagon centred at (cx, cy), CCW from the vertex at 30 degrees. */
static inline void tm_hex_ring(epi_mesh *m, size_t c, double cx, double cy, double l)
{
  int32_t ring[6];
  for (int k = 0; k < 6; k++) {
    double t = M_PI / 6.0 + k * M_PI / 3.0;
    ring[k] = tm_vertex(m, cx + l * cos(t), cy + l * sin(t));
  }
  epi_mesh_cell_set_ring(m, c, ring, 6);
}

static inline epi_mesh *hex_periodic(int nx, int ny, double l, const epi_params *p)
{
  epi_box box = {EPI_BOX_PERIODIC, nx * sqrt(3.0) * l, ny * 1.5 * l};
  epi_mesh *m = epi_mesh_alloc((size_t)(nx * ny), (size_t)(2 * nx * ny + 8), box);
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++)
      tm_hex_ring(m, (size_t)(i + nx * j), sqrt(3.0) * l * (i + 0.5 * (j & 1)) + 0.1,
                  1.5 * l * j + 0.2, l);
  return tm_finish(m, p);
}

static inline epi_mesh *hex_island7(double l, const epi_params *p)
{
  epi_box box = {EPI_BOX_OPEN, 0.0, 0.0};
  epi_mesh *m = epi_mesh_alloc(7, 32, box);
  tm_hex_ring(m, 0, 0.0, 0.0, l);
  for (int k = 0; k < 6; k++) {
    double t = k * M_PI / 3.0, d = sqrt(3.0) * l;
    tm_hex_ring(m, (size_t)(1 + k), d * cos(t), d * sin(t), l);
  }
  return tm_finish(m, p);
}

static inline epi_mesh *square_grid(int nx, int ny, epi_box_kind kind, const epi_params *p)
{
  epi_box box = {kind, (double)nx, 0.0};
  epi_mesh *m = epi_mesh_alloc((size_t)(nx * ny), (size_t)((nx + 1) * (ny + 1)), box);
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      int32_t ring[4] = {tm_vertex(m, i, j), tm_vertex(m, i + 1, j), tm_vertex(m, i + 1, j + 1),
                         tm_vertex(m, i, j + 1)};
      epi_mesh_cell_set_ring(m, (size_t)(i + nx * j), ring, 4);
    }
  return tm_finish(m, p);
}

#endif
