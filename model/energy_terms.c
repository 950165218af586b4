/* energy_terms.c - the registered energy terms one at a time (energy_terms.h). */
#include "energy_terms.h"

#include <stddef.h>

#define PARAM_NAME(name, scope, def, lo, hi, lo_open, live, help) #name,
#define COUNT(name, scope, def, lo, hi, lo_open, live, help) +1
#define INFO(term, coupling) \
  {#term, coupling, 0 EPI_TERM_PARAMS_##term(COUNT), {EPI_TERM_PARAMS_##term(PARAM_NAME)}},

static const epi_term_info infos[EPI_NTERMS] = {EPI_TERMS_APICAL(INFO, 0) EPI_TERMS_COUPLING(INFO, 1)};

#define FITS(term, unused) \
  _Static_assert(0 EPI_TERM_PARAMS_##term(COUNT) <= EPI_TERM_MAX_PARAMS, "raise EPI_TERM_MAX_PARAMS");
EPI_TERMS(FITS, _)

const epi_term_info *epi_term_info_at(int t) { return t >= 0 && t < EPI_NTERMS ? &infos[t] : NULL; }

double epi_term_energy(int t, const epi_ring_measures *m, const epi_term_cell *tc,
                       const epi_params *p)
{
  switch (t) {
#define CASE(term, unused) \
  case EPI_TERM_ID_##term: return epi_term_##term##_energy(m, tc EPI_TERM_ARGS(term));
    EPI_TERMS(CASE, _)
#undef CASE
  default: return 0.0;
  }
}

void epi_term_gradient(int t, const epi_ring_view *r, const epi_term_cell *tc,
                       const epi_params *p, double *gx, double *gy)
{
  switch (t) {
#define CASE(term, unused)                                          \
  case EPI_TERM_ID_##term:                                          \
    epi_term_##term##_gradient(r, tc EPI_TERM_ARGS(term), gx, gy);  \
    return;
    EPI_TERMS(CASE, _)
#undef CASE
  default: return;
  }
}

double epi_term_edge(int t, double l, int shared, const epi_term_cell *tc, const epi_params *p)
{
  switch (t) {
#define CASE(term, unused) \
  case EPI_TERM_ID_##term: return epi_term_##term##_edge(l, shared, tc EPI_TERM_ARGS(term));
    EPI_TERMS(CASE, _)
#undef CASE
  default: return 0.0;
  }
}

double epi_term_edge_tension(int t, double l, int shared, const epi_term_cell *tc,
                             const epi_params *p)
{
  switch (t) {
#define CASE(term, unused) \
  case EPI_TERM_ID_##term: return epi_term_##term##_edge_tension(l, shared, tc EPI_TERM_ARGS(term));
    EPI_TERMS(CASE, _)
#undef CASE
  default: return 0.0;
  }
}
