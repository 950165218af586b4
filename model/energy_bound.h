/* energy_bound.h - is the energy of Eq. 1/7 bounded below for these J and K?
 *
 * E_i = -J_i sum_{shared} l + K_i sum_{all} l^2 + lambda (a_i - a0)^2 (+ c s |dr|^2 >= 0).
 * A shared edge of length l between cells a and b contributes -(J_a + J_b) l +
 * (K_a + K_b) l^2, so with K_a + K_b > 0 it is at least -(J_a + J_b)^2 / (4 (K_a + K_b)),
 * and a cell's sum of l^2 bounds its perimeter (sum l^2 >= P^2 / n): the energy is bounded
 * below whenever every shared edge has K_a + K_b > 0.  If some shared edge has K_a = K_b = 0
 * and J_a + J_b > 0, the edge gains -(J_a + J_b) per unit of length and nothing pays for
 * it: lambda fixes areas, not perimeters (a convex cell of fixed area can be as long as it
 * likes), and the spring c s |dr|^2 can be kept at 0.  In an island or along a stripe's open
 * direction nothing stops the growth (lambda = K = 0, J > 0: |x| = 421 after 2000 cycles).
 * Only a box periodic in both directions bounds every cell (a cell spans less than half of
 * it), so there the energy stays bounded.  J = 0 where K = 0 is harmless (a flat energy).
 */
#ifndef EPI_ENERGY_BOUND_H
#define EPI_ENERGY_BOUND_H

#include <stddef.h>

#include "mesh.h"

/* 1 when the energy is unbounded below (by the rule above), with *a, *b the two cells of
 * the first such edge; else 0. */
int epi_energy_unbounded(const epi_mesh *m, size_t *a, size_t *b);

#endif
