/* polygon_stats.h - topology of the apical layer: polygon distribution, <a_n>/<a> against n
 * (Fig. 3b, the "Lewis law" plot) and its fitted slope, hexagon fraction.
 *
 * Also the shape index p = P / sqrt(A) of the cells (regular hexagon 3.722, square 4):
 * its mean and spread separate the regular packing of the hard regime from the irregular
 * one of the soft regime (Fig. 2b).
 *
 * A cell's polygon class n is its ring length (number of sides, equal to the number of
 * neighbours across edges for cells with no free edge).  Counts and areas are pooled over
 * every state added, so fractions and ratios are ensemble averages weighted by cell.
 */
#ifndef EPI_POLYGON_STATS_H
#define EPI_POLYGON_STATS_H

#include <stddef.h>
#include <stdint.h>

#include "mesh.h"

typedef struct {
  uint64_t count[EPI_MAX_SIDES + 1];  /* cells with n sides, n = 0..EPI_MAX_SIDES */
  double area_sum[EPI_MAX_SIDES + 1]; /* sum of their areas */
  uint64_t total;
  double area_total;
  uint64_t shape_n;             /* cells in the shape index sums */
  double shape_sum, shape_sq;   /* sum of p and of p^2 */
} epi_polygon_stats;

void epi_polygon_stats_init(epi_polygon_stats *s);
/* Add one cell; returns EPI_EINVAL when n is outside 0..EPI_MAX_SIDES (not counted). */
int epi_polygon_stats_add(epi_polygon_stats *s, int n, double area);
/* Add one cell's shape index P / sqrt(A); returns EPI_EINVAL (not counted) unless A > 0. */
int epi_polygon_stats_add_shape(epi_polygon_stats *s, double area, double perimeter);
/* Add every cell of the mesh: class, area and shape (from its cached area and perimeter). */
void epi_polygon_stats_add_mesh(epi_polygon_stats *s, const epi_mesh *m);
/* The same for the interior cells only: those with no free edge (rows > 1 of an island or
 * a stripe; every cell of a periodic box).  Outline cells have fewer sides by
 * construction (their free edge replaces a neighbour), so the topology of the packing is
 * read from these. */
void epi_polygon_stats_add_interior(epi_polygon_stats *s, const epi_mesh *m);

/* Fraction of cells with n sides (NaN when nothing was added). */
double epi_polygon_stats_fraction(const epi_polygon_stats *s, int n);
/* <a_n> / <a>; NaN when no cell has n sides. */
double epi_polygon_stats_area_ratio(const epi_polygon_stats *s, int n);
/* Mean and standard deviation (over cells, pooled over states) of the shape index; NaN
 * when nothing was added. */
void epi_polygon_stats_shape(const epi_polygon_stats *s, double *mean, double *sd);

typedef struct {
  double slope, intercept; /* <a_n>/<a> = intercept + slope n */
  double slope_err;        /* standard error of the slope from the fit residuals */
  size_t npoints;          /* polygon classes used */
} epi_lewis_fit;

/* Least-squares line (gsl_fit_linear, unweighted: every class counts once, as in the
 * literature's plots) through (n, <a_n>/<a>) over the classes with at least min_count cells.
 * Returns 0, or EPI_EINVAL with fit->slope = NaN when fewer than 2 classes qualify. */
int epi_polygon_stats_lewis(const epi_polygon_stats *s, uint64_t min_count, epi_lewis_fit *fit);

#endif
