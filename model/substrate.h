/* substrate.h - the basal layer: protrusion contours, contact inhibition of locomotion,
 * traction and basal-centre update (Eq. 2-6, MODEL.md).
 *
 * Each cell has m rays at phi_j = 2 pi j / m around its basal centre r_b (mesh->bx, by),
 * lengths P_j >= 0.  epi_substrate_step() does, after one MC cycle:
 *   1. relax + noise (euler or exact OU update), clamp at 0;
 *   2. contact inhibition, decided from the pre-retraction contours (order independent),
 *      neighbours found on a uniform grid (O(N m)), see cil.h;
 *   3. traction F_p = h0 sum_j P_j u_j (2 pi / m);
 *   4. r_b update dr_b/dt = F_p + s (r_a - r_b) (euler or exact);
 * and then refreshes the mesh's per-cell energy cache (the c s |dr|^2 term changed).
 * The four stages are also callable one by one (tests, benchmarks, analysis).
 *
 * Both integrators share the form P <- A1 + (P - A1) a + sigma N(0,1):
 *   euler: a = 1 - gamma dt,      sigma = rho sqrt(dt)
 *   exact: a = exp(-gamma dt),    sigma = rho sqrt((1 - exp(-2 gamma dt)) / (2 gamma))
 * (gamma = 0: sigma = rho sqrt(dt) for both).  Stationary variance without the clamp:
 * euler rho^2 / (gamma (2 - gamma dt)), exact rho^2 / (2 gamma).
 */
#ifndef EPI_SUBSTRATE_H
#define EPI_SUBSTRATE_H

#include <gsl/gsl_rng.h>
#include <stddef.h>

#include "mesh.h"
#include "params.h"

typedef enum { EPI_INTEGRATOR_EULER = 0, EPI_INTEGRATOR_EXACT = 1 } epi_integrator;

const char *epi_integrator_name(epi_integrator k);
/* "euler" or "exact"; returns 0, or -1 for any other name. */
int epi_integrator_parse(const char *name, epi_integrator *k);

typedef struct epi_substrate epi_substrate; /* opaque: see substrate.c */

/* For nc cells with 3 <= m <= 1024 rays; all P = 0 (Eq. 2), tractions 0.  NULL on bad m or no
 * memory.  The mesh passed to the step must have basal centres (epi_mesh_basal_alloc). */
epi_substrate *epi_substrate_alloc(size_t nc, int m);
void epi_substrate_free(epi_substrate *s);

/* Check the parameters the substrate layer uses (gamma, rho, h0, s, A1, dt >= 0 and finite,
 * 3 <= m <= 1024, euler stable: gamma dt < 2 and s dt < 2).  Returns 0, or EPI_EINVAL with a message naming the
 * field, its value and what is allowed (msg may be NULL). */
int epi_substrate_check_params(const epi_params *p, epi_integrator integ, char *msg,
                               size_t msglen);

/* One basal step after an MC cycle (stages 1-4, then epi_mesh_cache_refresh).  Returns
 * EPI_OK, EPI_EINVAL (no basal centres, cell count or m differ, bad parameters) or
 * EPI_ENOMEM. */
int epi_substrate_step(epi_substrate *s, epi_mesh *mesh, const epi_params *p,
                       epi_integrator integ, gsl_rng *rng);

/* The stages.  relax: stage 1 (uses gamma, rho, A1, dt; rho = 0 draws no numbers).
 * contact: stage 2 with the given centres and box.  traction: stage 3 (h0).
 * basal_update: stage 4 on the mesh's bx, by from its ax, ay and the current tractions
 * (s, dt; the exact update handles s = 0 as r_b += F_p dt); it does not refresh the cache. */
void epi_substrate_relax(epi_substrate *s, const epi_params *p, epi_integrator integ,
                         gsl_rng *rng);
int epi_substrate_contact(epi_substrate *s, const epi_box *box, const double *cx,
                          const double *cy);
void epi_substrate_traction(epi_substrate *s, double h0);
int epi_substrate_basal_update(epi_substrate *s, epi_mesh *mesh, const epi_params *p,
                               epi_integrator integ);

/* Read access for publishing and analysis. */
int epi_substrate_m(const epi_substrate *s);
size_t epi_substrate_ncells(const epi_substrate *s);
const double *epi_substrate_rays(const epi_substrate *s);       /* [c*m + j] */
const double *epi_substrate_traction_x(const epi_substrate *s); /* [c] */
const double *epi_substrate_traction_y(const epi_substrate *s);
const double *epi_substrate_cos(const epi_substrate *s);        /* [m]: cos phi_j */
const double *epi_substrate_sin(const epi_substrate *s);        /* [m]: sin phi_j */
/* Rays shortened by contact inhibition in the last contact stage. */
size_t epi_substrate_retracted(const epi_substrate *s);
/* Write access (checkpoint restore, tests).  Call epi_substrate_traction afterwards if the
 * tractions must match the new rays. */
double *epi_substrate_rays_mut(epi_substrate *s);

#endif
