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
static inline void epi_box_minimg(const epi_box *b, double *dx, double *dy)
{
  if (b->kind != EPI_BOX_OPEN) *dx -= b->lx * nearbyint(*dx / b->lx);
  if (b->kind == EPI_BOX_PERIODIC) *dy -= b->ly * nearbyint(*dy / b->ly);
}

/* Wrap a position into [0, L) in the wrapping directions, in place. */
static inline void epi_box_wrap(const epi_box *b, double *x, double *y)
{
  if (b->kind != EPI_BOX_OPEN) *x -= b->lx * floor(*x / b->lx);
  if (b->kind == EPI_BOX_PERIODIC) *y -= b->ly * floor(*y / b->ly);
}

const char *epi_box_kind_name(epi_box_kind k);

#endif
