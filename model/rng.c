/* rng.c - the generators a run may use (rng.h). */
#include "rng.h"

#include <string.h>

const char *epi_rng_kind_name(epi_rng_kind k)
{
  const gsl_rng_type *t = epi_rng_kind_type(k);
  return t ? t->name : "?";
}

const gsl_rng_type *epi_rng_kind_type(epi_rng_kind k)
{
  switch (k) {
  case EPI_RNG_TAUS2: return gsl_rng_taus2;
  case EPI_RNG_MT19937: return gsl_rng_mt19937;
  }
  return NULL;
}

int epi_rng_kind_of(const gsl_rng *r)
{
  for (int k = 0; k < EPI_RNG_NKINDS; k++)
    if (!strcmp(gsl_rng_name(r), epi_rng_kind_name((epi_rng_kind)k))) return k;
  return -1;
}
