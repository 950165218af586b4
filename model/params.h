/* params.h - the model's numbers (MODEL.md's table).  Names match the YAML keys
 * params.<name>; the parameter table in io/config_schema.c gives their ranges.
 *
 * The energy terms' parameters are declared by the terms themselves (model/terms/, their
 * EPI_TERM_PARAMS_<name> lists: range, default, help) and become fields here in the order of
 * the registry: J, K, lambda, a0 (apical terms), c, s (the apical-basal spring). */
#ifndef EPI_PARAMS_H
#define EPI_PARAMS_H

#include "terms/registry.h"

#define EPI_PARAMS_FIELD(name, scope, def, lo, hi, lo_open, live, help) double name;

typedef struct {
  /* apical vertex model, Eq. 1/7: J, K (defaults of the per-cell values), lambda, a0 */
  EPI_TERMS_APICAL_PARAMS(EPI_PARAMS_FIELD)
  double chi;    /* Metropolis noise */
  double dr;     /* largest vertex displacement, also the largest new junction */
  /* apical-basal coupling, Eq. 6/7: c (apical spring scale), s (intracellular stiffness) */
  EPI_TERMS_COUPLING_PARAMS(EPI_PARAMS_FIELD)
  /* basal protrusions, Eq. 2-5 */
  double gamma; /* regrowth rate */
  double rho;   /* noise intensity */
  double h0;    /* cell-substrate adhesion / motility */
  double A1;    /* target protrusion length */
  double dt;    /* basal time step per MC cycle */
  int m;        /* rays per contour */
} epi_params;

/* MODEL.md's defaults, with the calibrated chi, gamma, rho (docs/calibration.md). */
void epi_params_set_defaults(epi_params *p);

/* Annealing schedule: the noise of MC cycle `cycle` (0-based) when it falls geometrically
 * from chi_start at cycle 0 to chi_end at cycle `cycles`, and stays at chi_end from then on
 * (cycles <= 0: chi_end throughout).  Ordering the square lattice into hexagons needs it
 * (docs/model.md, "Ordering from the square lattice"). */
double epi_params_anneal_chi(double chi_start, double chi_end, long cycles, long cycle);

#endif
