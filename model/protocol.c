/* protocol.c - one cycle of a run: MC at the anneal's chi, then the basal layer (see
 * protocol.h). */
#include "protocol.h"

#include "energy.h"

static const char *const substrate_names[] = {"wait", "run"};

const char *epi_anneal_substrate_name(epi_anneal_substrate k)
{
  return (k == EPI_ANNEAL_SUBSTRATE_WAIT || k == EPI_ANNEAL_SUBSTRATE_RUN) ? substrate_names[k]
                                                                          : "?";
}

double epi_anneal_chi(const epi_anneal *a, const epi_params *p, long cycle)
{
  return epi_params_anneal_chi(a->chi_start, p->chi, a->cycles, cycle);
}

int epi_anneal_substrate_waits(const epi_anneal *a, long cycle)
{
  return a->substrate == EPI_ANNEAL_SUBSTRATE_WAIT && cycle < a->cycles;
}

int epi_protocol_cycle(epi_mesh *m, epi_substrate *sub, const epi_params *p,
                       const epi_anneal *a, long cycle, const epi_mc_opts *o,
                       epi_integrator integ, gsl_rng *rng, epi_mc_stats *st)
{
  epi_params mc = *p;
  mc.chi = epi_anneal_chi(a, p, cycle);
  epi_mc_cycle(m, &mc, o, rng, st);
  if (!sub || !m->bx) return EPI_OK;
  if (!epi_anneal_substrate_waits(a, cycle)) return epi_substrate_step(sub, m, p, integ, rng);
  /* waiting: the basal centre goes where the apical one is, so the spring term c s |dr|^2
   * neither pins the cells to where they were nor pulls them while they remodel */
  for (size_t c = 0; c < m->nc; c++) {
    m->bx[c] = m->cell[c].ax;
    m->by[c] = m->cell[c].ay;
  }
  epi_mesh_cache_refresh(m, p);
  return EPI_OK;
}
