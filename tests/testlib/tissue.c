#include "tissue.h"

#include "rng.h"

#include <gsl/gsl_randist.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

gsl_rng *test_rng(unsigned long seed)
{
  /* the generator of a run (run.rng's default): EPI_TEST_RNG=mt19937 picks the other */
  const char *e = getenv("EPI_TEST_RNG");
  gsl_rng *r = gsl_rng_alloc(epi_rng_kind_type(e && !strcmp(e, "mt19937") ? EPI_RNG_MT19937
                                                                           : EPI_RNG_DEFAULT));
  if (!r) {
    fprintf(stderr, "test_rng: out of memory\n");
    exit(1);
  }
  gsl_rng_set(r, seed);
  return r;
}

epi_mesh *test_tissue(epi_scene_kind kind, int size, const epi_params *p)
{
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = kind;
  sc.nx = sc.ny = size;
  sc.radius = size;
  sc.width = size / 2 > 0 ? size / 2 : 1;
  char err[256];
  epi_mesh *m = epi_scene_build(&sc, p, err, sizeof err);
  if (!m) {
    fprintf(stderr, "test_tissue: %s scene of size %d: %s\n", epi_scene_kind_name(kind), size, err);
    exit(1);
  }
  return m;
}

void test_mc_run(epi_mesh *m, const epi_params *p, gsl_rng *rng, long cycles, epi_mc_stats *st)
{
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats local;
  memset(&local, 0, sizeof local);
  for (long k = 0; k < cycles; k++) epi_mc_cycle(m, p, &o, rng, st ? st : &local);
}

void test_mc_lockstep(epi_mesh *a, epi_mesh *b, const epi_params *p, const epi_mc_opts *oa,
                      const epi_mc_opts *ob, gsl_rng *ra, gsl_rng *rb, long cycles,
                      epi_mc_stats *sa, epi_mc_stats *sb)
{
  memset(sa, 0, sizeof *sa);
  memset(sb, 0, sizeof *sb);
  for (long k = 0; k < cycles; k++) {
    epi_mc_cycle(a, p, oa, ra, sa);
    epi_mc_cycle(b, p, ob, rb, sb);
  }
}

void test_basal_offset(epi_mesh *m, const epi_params *p, gsl_rng *rng, double sd)
{
  if (!m->bx && epi_mesh_basal_alloc(m)) {
    fprintf(stderr, "test_basal_offset: out of memory\n");
    exit(1);
  }
  for (size_t c = 0; c < m->nc; c++) {
    m->bx[c] += sd * gsl_ran_gaussian_ziggurat(rng, 1.0);
    m->by[c] += sd * gsl_ran_gaussian_ziggurat(rng, 1.0);
  }
  epi_mesh_cache_refresh(m, p);
}

void test_polygon_histogram(const epi_mesh *m, double *frac)
{
  for (int k = 0; k <= EPI_MAX_SIDES; k++) frac[k] = 0.0;
  for (size_t c = 0; c < m->nc; c++) frac[m->cell[c].n] += 1.0 / (double)m->nc;
}
