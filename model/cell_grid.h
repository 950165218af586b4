/* cell_grid.h - a uniform grid of points (the cells' basal centres) for neighbour search.
 *
 * The grid's bins are at least `reach` wide, so every point within distance `reach` of a
 * point lies in the 3 x 3 block of bins around it: neighbour search costs O(N) to build
 * (counting sort into a CSR layout) and O(points per block) per query, flat in N.
 *
 * Periodic directions (epi_box_wraps_x/y) wrap the block; when a period holds fewer than 3
 * bins the block's columns (rows) are deduplicated, so no point is visited twice.  In open
 * directions the grid spans the points' bounding box; the number of bins is capped at about
 * 2 N (bins then grow beyond `reach`, which keeps queries correct), so memory stays O(N)
 * even when the points spread out.
 */
#ifndef EPI_CELL_GRID_H
#define EPI_CELL_GRID_H

#include <stddef.h>
#include <stdint.h>

#include "box.h"
#include "mesh.h" /* error codes */

typedef struct {
  epi_box box;
  int nx, ny;          /* bins per direction */
  double x0, y0;       /* lower corner (0 in wrapping directions) */
  double hx, hy;       /* bin sizes, >= reach */
  size_t n;            /* points binned */
  size_t n_cap;        /* capacity of item/bin_of */
  size_t bins_cap;     /* capacity of start */
  int32_t *start;      /* [nx*ny + 1]: bin b holds item[start[b] .. start[b+1]-1] */
  int32_t *item;       /* [n]: point ids, grouped by bin */
  int32_t *bin_of;     /* [n]: bin of each point */
} epi_cell_grid;

/* A grid for up to n_cap points (grows on demand in epi_cell_grid_build). */
epi_cell_grid *epi_cell_grid_alloc(size_t n_cap);
void epi_cell_grid_free(epi_cell_grid *g);

/* Bin the n points (x[i], y[i]) for queries up to distance reach (> 0).  Returns EPI_OK,
 * EPI_EINVAL (reach <= 0 or not finite, a coordinate not finite) or EPI_ENOMEM. */
int epi_cell_grid_build(epi_cell_grid *g, const epi_box *box, size_t n, const double *x,
                        const double *y, double reach);

/* The distinct bins of the 3 x 3 block around point i's bin, into bins[] (capacity 9);
 * returns their number. */
int epi_cell_grid_block(const epi_cell_grid *g, size_t i, int32_t *bins);

#endif
