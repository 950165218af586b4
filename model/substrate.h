/* substrate.h - the basal layer: protrusion contours, contact inhibition of locomotion,
 * traction and basal-centre update (Eq. 2-6, MODEL.md).
 *
 * Each cell has m rays at phi_j = 2 pi j / m around its basal centre r_b (mesh->bx, by),
 * lengths P_j >= 0.  epi_substrate_step() does, after one MC cycle:
 *   1. relax + noise (euler or exact OU update), clamp at 0;
 *   2. contact inhibition, decided from the pre-retraction contours (order independent),
 *      neighbours found on a uniform grid (O(N m));
 *   3. traction F_p = h0 sum_j P_j u_j (2 pi / m);
 *   4. r_b update dr_b/dt = F_p + s (r_a - r_b) (euler or exact);
 * and then refreshes the mesh's per-cell energy cache (the c s |dr|^2 term changed).
 */
#ifndef EPI_SUBSTRATE_H
#define EPI_SUBSTRATE_H

#include <gsl/gsl_rng.h>
#include <stddef.h>

#include "mesh.h"
#include "params.h"

typedef enum { EPI_INTEGRATOR_EULER = 0, EPI_INTEGRATOR_EXACT = 1 } epi_integrator;

const char *epi_integrator_name(epi_integrator k);
int epi_integrator_parse(const char *name, epi_integrator *k);

typedef struct epi_substrate epi_substrate; /* opaque: see substrate.c */

/* For nc cells with m rays; all P = 0 (Eq. 2).  The mesh must have basal centres
 * (epi_mesh_basal_alloc). */
epi_substrate *epi_substrate_alloc(size_t nc, int m);
void epi_substrate_free(epi_substrate *s);

int epi_substrate_step(epi_substrate *s, epi_mesh *mesh, const epi_params *p,
                       epi_integrator integ, gsl_rng *rng);

/* Read access for publishing and analysis. */
int epi_substrate_m(const epi_substrate *s);
size_t epi_substrate_ncells(const epi_substrate *s);
const double *epi_substrate_rays(const epi_substrate *s);     /* [c*m + j] */
const double *epi_substrate_traction_x(const epi_substrate *s); /* [c] */
const double *epi_substrate_traction_y(const epi_substrate *s);
/* Write access (checkpoint restore, tests). */
double *epi_substrate_rays_mut(epi_substrate *s);

#endif
