/* params.c - the defaults of MODEL.md's table and the noise schedule. */
#include "params.h"

#include <math.h>

void epi_params_set_defaults(epi_params *p)
{
  /* the energy terms' parameters: their own defaults (model/terms/) */
#define SET_DEFAULT(name, scope, def, lo, hi, lo_open, live, help) p->name = (def);
  EPI_TERMS_PARAMS(SET_DEFAULT)
#undef SET_DEFAULT
  p->chi = 0.005; /* calibrated, docs/calibration.md */
  p->dr = 0.1;
  p->gamma = 0.1; /* calibrated, docs/calibration.md */
  p->rho = 0.05;  /* calibrated, docs/calibration.md */
  p->h0 = 0.01;
  p->A1 = 0.8;
  p->dt = 1.0;
  p->m = 50;
}

double epi_params_anneal_chi(double chi_start, double chi_end, long cycles, long cycle)
{
  if (cycles <= 0 || cycle >= cycles) return chi_end;
  if (cycle <= 0) return chi_start;
  /* geometric: equal ratios per cycle, so every decade of chi gets the same number of cycles */
  return chi_start * pow(chi_end / chi_start, (double)cycle / (double)cycles);
}
