/* rows.h - rows from the free edge and the radial / edge-normal direction (MODEL.md).
 *
 * Row 1 = the cells with a free edge; row r+1 = cells across an edge from a row-r cell that
 * have no row yet (breadth-first search over cell neighbours, topological distance).  Cells
 * not connected to the outline (and every cell of a periodic box) get row 0.
 *
 * Direction r_hat per cell:
 *   island (open box):  from the island's area-weighted centre to the cell's apical centre;
 *   stripe:             the outward normal of the nearer edge, +y above the stripe's
 *                       area-weighted centre line, -y below it;
 *   periodic:           none (0, 0).
 *
 * Per-row averaging helpers and the per-cell orientation of the apical long axis are here
 * too, so the analysis and the tests share one definition.
 */
#ifndef EPI_ROWS_H
#define EPI_ROWS_H

#include <stddef.h>

#include "mesh.h"

typedef struct {
  size_t nc, cap;
  int nrows;       /* largest row number (0 when there is no free edge) */
  int *row;        /* [c] */
  double *rx, *ry; /* [c] unit r_hat */
  double cx, cy;   /* island: area-weighted centre; stripe: cy = centre line */
} epi_rows;

epi_rows *epi_rows_alloc(size_t nc);
void epi_rows_free(epi_rows *r);

/* Rows and directions of the mesh (re-sizes r when the mesh has more cells).  Returns 0 or
 * EPI_ENOMEM. */
int epi_rows_compute(epi_rows *r, const epi_mesh *m);

/* Means over the cells of each row of a per-cell quantity: mean[r-1] and count[r-1] for
 * r = 1..rows->nrows (cells with row 0 are ignored; NaN values are skipped).  Rows with no
 * cell get NaN and 0.  Both outputs have room for nrows entries. */
void epi_rows_mean(const epi_rows *rows, const double *per_cell, double *mean, int *count);

/* sigma(r) = sum_{r' <= r} Tr(r') (Eq. 26), for r = 1..nrows (arrays indexed r-1). */
void epi_rows_cumsum(const double *tr, int nrows, double *sigma);

/* Orientation of the long axis (principal axis of the second-moment tensor) of the CCW
 * polygon x,y against the unit direction (rx, ry): cos 2 theta and |cos theta|.  Returns the
 * aspect ratio.  Shapes that are isotropic to round-off (aspect - 1 < EPI_ISOTROPIC_TOL,
 * e.g. regular polygons) have no long axis: cos2 and abscos are NaN, which epi_rows_mean
 * skips, so such cells neither count as aligned nor as perpendicular. */
#define EPI_ISOTROPIC_TOL 1e-9
double epi_polygon_orientation(const double *x, const double *y, int n, double rx, double ry,
                               double *cos2, double *abscos);

#endif
