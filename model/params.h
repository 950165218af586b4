/* params.h - the model's numbers (MODEL.md's table).  Names match the YAML keys
 * params.<name>; the parameter table in io/config_schema.c gives their ranges. */
#ifndef EPI_PARAMS_H
#define EPI_PARAMS_H

typedef struct {
  /* apical vertex model, Eq. 1/7 */
  double J;      /* cell-cell adhesion (default per-cell value) */
  double K;      /* junctional contractility (default per-cell value) */
  double lambda; /* area elasticity */
  double a0;     /* preferred apical area */
  double chi;    /* Metropolis noise */
  double dr;     /* largest vertex displacement, also the largest new junction */
  /* apical-basal coupling, Eq. 6/7 */
  double c; /* apical spring scale */
  double s; /* intracellular stiffness */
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
