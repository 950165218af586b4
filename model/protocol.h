/* protocol.h - one cycle of a run as every driver makes it (sim_node, bench/calib_island):
 * the MC cycle at the noise of the annealing schedule, then the basal layer's step, which
 * waits while the anneal lasts unless told to run (docs/model.md, "Remodelled scenes").
 *
 * Annealing: chi falls geometrically from anneal_chi at cycle 0 to params.chi at cycle
 * anneal_cycles and stays there (epi_params_anneal_chi).  While the basal layer waits,
 * each basal centre follows its apical centre after every MC cycle (r_b = r_a: no offset,
 * no spring energy), the protrusions stay at length 0 and the traction at 0: at the end
 * of the anneal the basal layer starts from rest on the remodelled tissue, as it starts on
 * the lattice in a run without anneal.
 */
#ifndef EPI_PROTOCOL_H
#define EPI_PROTOCOL_H

#include <gsl/gsl_rng.h>

#include "mc.h"
#include "mesh.h"
#include "params.h"
#include "substrate.h"

typedef enum { EPI_ANNEAL_SUBSTRATE_WAIT = 0, EPI_ANNEAL_SUBSTRATE_RUN = 1 } epi_anneal_substrate;

const char *epi_anneal_substrate_name(epi_anneal_substrate k);

typedef struct {
  long cycles;                    /* length of the anneal (0: none) */
  double chi_start;               /* chi at cycle 0 */
  epi_anneal_substrate substrate; /* the basal layer during the anneal */
} epi_anneal;

/* The noise of cycle `cycle` (0-based: the cycle about to run): p->chi after the anneal. */
double epi_anneal_chi(const epi_anneal *a, const epi_params *p, long cycle);
/* 1 while the anneal holds the basal layer at cycle `cycle`. */
int epi_anneal_substrate_waits(const epi_anneal *a, long cycle);

/* Run cycle `cycle` (0-based): one MC cycle (epi_mc_cycle, at epi_anneal_chi), then the
 * basal step (epi_substrate_step) or, while it waits, r_b = r_a and the cache refreshed.
 * sub may be NULL (no basal layer).  Returns EPI_OK or the substrate step's error. */
int epi_protocol_cycle(epi_mesh *m, epi_substrate *sub, const epi_params *p,
                       const epi_anneal *a, long cycle, const epi_mc_opts *o,
                       epi_integrator integ, gsl_rng *rng, epi_mc_stats *st);

#endif
