/* cil.h - contact inhibition of locomotion on protrusion contours (MODEL.md, step 2).
 *
 * A contour is m ray lengths P_k >= 0 at the angles phi_k = 2 pi k / m around a centre; its
 * polygon joins the ray tips in order, so it is star-shaped about the centre and the sector
 * [phi_k, phi_{k+1}) of the plane meets it in the triangle (centre, tip_k, tip_k+1).  That
 * makes "is this point inside B's contour" O(1): the point's angle about B's centre picks
 * the sector, one cross product decides the side of the segment tip_k -> tip_k+1.
 *
 * Rule: a ray tip of cell A that lies strictly inside the contour of another cell B is moved
 * back along A's ray, towards A's centre, to the first point where it meets B's contour
 * (found by walking B's sectors from the tip's sector; usually one or two steps).  When a tip
 * is inside several contours it takes the shortest of those lengths.  Every decision reads
 * the contours as they were before any retraction (P_in) and writes only P_out, so the result
 * does not depend on the order of the cells.  Vectors between centres are minimum images
 * (one image per pair: the box is assumed wider than two contour reaches).
 * Neighbours come from a uniform grid (cell_grid.h) with bins >= 2 max P: O(N m) per call.
 */
#ifndef EPI_CIL_H
#define EPI_CIL_H

#include <stddef.h>
#include <stdint.h>

#include "box.h"
#include "cell_grid.h"

/* Largest number of rays per contour (params.m's range is [3, EPI_CIL_MAX_M]). */
#define EPI_CIL_MAX_M 1024
/* Bins of the cone's half-angle table over cos in [-1, 1] (epi_cil_pair_cone). */
#define EPI_CIL_CONE_BINS 1024

/* Candidates held by epi_cil_apply between flushes (at least 2 EPI_CIL_MAX_M). */
#define EPI_CIL_BATCH 4096
typedef struct epi_cil_batch epi_cil_batch;

typedef struct {
  int m;
  double dphi;       /* 2 pi / m */
  double sin_dphi;   /* sin(2 pi / m) */
  double inv_dphi;   /* m / (2 pi) */
  double *cosj;      /* [m + 1]: cos phi_j, entry m repeats entry 0 */
  double *sinj;      /* [m + 1] */
  epi_cell_grid *grid;
  double *pmax;      /* [nc_cap]: largest ray of each cell in the last call */
  double *pmin;      /* [nc_cap]: shortest non-zero ray (INFINITY if none) */
  double *sx, *sy, *sp; /* [nc_cap]: centres and pmax in the grid's bin order */
  uint8_t *copied;   /* [nc_cap]: P_out's row already copied from P_in (epi_cil_apply) */
  epi_cil_batch *batch; /* epi_cil_apply's candidates (cil.c) */
  int simd;          /* 1: epi_cil_apply's cone loop, sector tests and retraction walks in
                      * AVX2 (set by epi_cil_alloc when the processor has it; 0 forces the
                      * baseline code, same results) */
  float *cone_half;  /* [EPI_CIL_CONE_BINS + 1]: acos(-1 + 2 i / BINS) m / (2 pi), rounded up */
  size_t nc_cap;
  /* statistics of the last epi_cil_apply */
  size_t n_pairs;     /* pairs of cells close enough for their contours to overlap */
  size_t n_inside;    /* ray tips found inside another cell's contour */
  size_t n_retracted; /* rays shortened */
  size_t n_walks_scalar; /* retractions the AVX2 walks left to the scalar walk (a path
                          * through the other cell's centre, or longer than a few sectors) */
} epi_cil;

/* Workspace for up to nc cells (grows on demand) with 3 <= m <= EPI_CIL_MAX_M rays per
 * contour; NULL otherwise. */
epi_cil *epi_cil_alloc(size_t nc, int m);
void epi_cil_free(epi_cil *w);

/* Sector k in [0, m) of the direction (dx, dy): cross(u_k, d) >= 0 and cross(u_k+1, d) < 0
 * (decided with the same cross products everywhere, so sectors tile the plane exactly). */
int epi_cil_sector(const epi_cil *w, double dx, double dy);

/* atan2(y, x) in [0, 2 pi) to ~1e-5 rad, by a polynomial (a first guess of a sector or of
 * a cone's half-angle; exact decisions are left to cross products). */
double epi_cil_angle_guess(double x, double y);

/* The direction of (x, y) in units of rays, in [0, m), to ~1e-4 rays (single precision). */
float epi_cil_direction(const epi_cil *w, double x, double y);

/* 1 if the point d (relative to the contour's centre) is strictly inside the contour P[m]. */
int epi_cil_contains(const epi_cil *w, const double *P, double dx, double dy);

/* Cell A's ray j of length len, with A's centre at D relative to B's centre, has its tip
 * inside B's contour PB.  Returns the length at which the ray, walked back from its tip
 * towards A's centre, first meets B's contour (0 if A's centre itself is inside). */
double epi_cil_retract(const epi_cil *w, const double *PB, double Dx, double Dy, int j,
                       double len);

/* The pieces of epi_cil_apply that tests/testlib/cil_reference.c (the routine before issue 13,
 * kept as the oracle) shares with it:
 * - epi_cil_prepare: the statistics zeroed, P_in checked (no overlap with P_out, finite) and
 *   copied to P_out, each cell's largest ray (w->pmax) and shortest non-zero one (w->pmin,
 *   INFINITY if none), the grid built with bins of twice the largest ray, and the centres
 *   and largest rays in the grid's order (w->sx, sy, sp).  *busy = 0 when no two contours
 *   can overlap (nothing more to do).  EPI_OK, EPI_EINVAL or EPI_ENOMEM;
 * - epi_cil_cone: the rays j0, j0 + 1, ... (nj of them, mod m) of a cell A (largest ray pa,
 *   shortest non-zero la) that can end within pb of B's centre, A's centre being at D from
 *   B's (|D|^2 = D2); returns 0 when none can. */
/* The cone of epi_cil_apply (issue 13): a superset of epi_cil_cone's rays, by the same bound
 * on the half-angle, read from a table (rounded up) instead of a polynomial arctangent, about
 * the centre jc = epi_cil_direction(w, -Dx, -Dy) computed once per pair of cells (the other
 * way round it is half a turn away), with D = |D| = sqrt(D2).  Same returns. */
int epi_cil_pair_cone(const epi_cil *w, double pa, double la, double pb, double D2,
                      double D, float jc, int *j0, int *nj);
int epi_cil_prepare(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                    const double *cy, const double *P_in, double *P_out, int *busy);
int epi_cil_cone(const epi_cil *w, double pa, double la, double pb, double Dx, double Dy,
                 double D2, int *j0, int *nj);

/* Apply contact inhibition to nc contours with centres (cx, cy) in box: reads P_in, writes
 * P_out (both [c*m + j]; they must not overlap).  Returns EPI_OK, EPI_EINVAL (aliasing,
 * non-finite input) or EPI_ENOMEM. */
int epi_cil_apply(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                  const double *cy, const double *P_in, double *P_out);

#endif
