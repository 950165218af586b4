/* box.h - the simulation box and its boundary kind, minimum-image vectors.
 *
 * periodic: both directions wrap (confluent monolayer);
 * stripe:   x wraps, y is free (a stripe of W rows along x);
 * open:     nothing wraps (island).
 */
#ifndef EPI_BOX_H
#define EPI_BOX_H

#include <math.h>

typedef enum { EPI_BOX_PERIODIC = 0, EPI_BOX_STRIPE = 1, EPI_BOX_OPEN = 2 } epi_box_kind;

typedef struct {
  epi_box_kind kind;
  double lx, ly; /* periods (only meaningful in wrapping directions) */
} epi_box;

static inline int epi_box_wraps_x(const epi_box *b) { return b->kind != EPI_BOX_OPEN; }
static inline int epi_box_wraps_y(const epi_box *b) { return b->kind == EPI_BOX_PERIODIC; }

/* Minimum-image version of the vector (dx, dy), in place. */
static inline double epi_box_minimg_1d(double d, double l)
{
  /* Positions are kept in [0, l), so |d| < l + dr almost always and one conditional
   * step suffices; the loops only run for stray inputs.  (Cheaper than nearbyint, which
   * is a library call without SSE4.1, on the MC's hot path.) */
  const double h = 0.5 * l;
  if (!(fabs(d) <= 2.0 * l)) return d - l * nearbyint(d / l); /* far off (or not finite) */
  while (d > h) d -= l;
  while (d < -h) d += l;
  return d;
}

/* epi_box_minimg_1d, bit for bit, without its loops where one step is exact: for |d| <= l
 * (the difference of two points of the box [0, l], which every position and cached centroid
 * is in) it takes at most one step (from d > l/2, d - l >= -l/2 after rounding, and the
 * other way round).  h = l/2.  The MC's hot paths (mc_displace.c, mc_valid.c). */
static inline double epi_box_minimg_near(double d, double l, double h)
{
  if (__builtin_expect(!(fabs(d) <= l), 0)) return epi_box_minimg_1d(d, l);
  return d > h ? d - l : (d < -h ? d + l : d);
}

static inline void epi_box_minimg(const epi_box *b, double *dx, double *dy)
{
  if (b->kind != EPI_BOX_OPEN) *dx = epi_box_minimg_1d(*dx, b->lx);
  if (b->kind == EPI_BOX_PERIODIC) *dy = epi_box_minimg_1d(*dy, b->ly);
}

/* Wrap a position into [0, L) in the wrapping directions, in place. */
static inline void epi_box_wrap(const epi_box *b, double *x, double *y)
{
  if (b->kind != EPI_BOX_OPEN) *x -= b->lx * floor(*x / b->lx);
  if (b->kind == EPI_BOX_PERIODIC) *y -= b->ly * floor(*y / b->ly);
}

const char *epi_box_kind_name(epi_box_kind k);

#endif
