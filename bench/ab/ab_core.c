/* ab_core.c - one build's side of scripts/ab-mc: the same fixed Monte Carlo workload, compiled
 * against the headers of the commit under test and linked with that commit's model library.
 *
 * scripts/ab-mc compiles this file once per commit with -DAB_TAG=<tag>, links it with the
 * commit's libepi_model.a into one relocatable object (ld -r) and makes every symbol but
 * <tag>_ab_* local (objcopy --keep-global-symbol), so several builds of the model live in
 * one process (ab_main.c) and are timed in alternation.  It uses only the API common to the
 * builds it compares (epi_scene_build, epi_mc_cycle, epi_mesh_tile, the weight[] table).
 *
 * Not in CMake's glob (bench/*.c): it is built by scripts/ab-mc only. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "energy.h"
#include "mc.h"
#include "scene.h"

#ifndef AB_TAG
#error "compile with -DAB_TAG=<tag>"
#endif
#define AB_CAT2(a, b) a##_##b
#define AB_CAT(a, b) AB_CAT2(a, b)
#define AB_FN(name) AB_CAT(AB_TAG, name)

#ifdef AB_CALLGRIND
#include <valgrind/callgrind.h>
#endif

/* The generator a run of that commit uses: run.rng's default (model/rng.h) where the commit
 * has one, mt19937 (the only one) before. */
#if __has_include("rng.h")
#include "rng.h"
#define AB_RNG_TYPE epi_rng_kind_type(EPI_RNG_DEFAULT)
#else
#define AB_RNG_TYPE gsl_rng_mt19937
#endif

typedef struct {
  epi_params p;
  epi_mc_opts o[2]; /* 0: the move mix (default weights), 1: displacements only */
  epi_mesh *m;
  gsl_rng *rng;
} ab_state;

/* The relaxed 32 x 32 confluent tissue of bench_mc (BASE_CYCLES cycles from the square
 * lattice at seed 2), tiled copies x copies, vertices in cell order, the cache refreshed,
 * and the run's generator at seed 1. */
void *AB_FN(ab_setup)(int copies, int base_cycles)
{
  ab_state *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  epi_params_set_defaults(&s->p);
  epi_mc_opts_set_defaults(&s->o[0]);
  s->o[1] = s->o[0];
  s->o[1].weight[EPI_MOVE_SPLIT] = s->o[1].weight[EPI_MOVE_COLLAPSE] = 0.0;
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_CONFLUENT;
  sc.nx = sc.ny = 32;
  char err[256];
  epi_mesh *base = epi_scene_build(&sc, &s->p, err, sizeof err);
  if (!base) {
    fprintf(stderr, "ab_core: %s\n", err);
    exit(1);
  }
  gsl_rng *rng = gsl_rng_alloc(AB_RNG_TYPE);
  gsl_rng_set(rng, 2);
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  for (int k = 0; k < base_cycles; k++) {
    epi_mc_cycle(base, &s->p, &s->o[0], rng, &st);
    if ((k + 1) % EPI_MESH_REORDER_EVERY == 0) epi_mesh_reorder_vertices(base);
  }
  gsl_rng_free(rng);
  s->m = epi_mesh_tile(base, copies, copies);
  epi_mesh_free(base);
  if (!s->m || epi_mesh_reorder_vertices(s->m) != EPI_OK) {
    fprintf(stderr, "ab_core: out of memory\n");
    exit(1);
  }
  epi_mesh_cache_refresh(s->m, &s->p);
  s->rng = gsl_rng_alloc(AB_RNG_TYPE);
  gsl_rng_set(s->rng, 1);
  return s;
}

/* The measured part: `cycles` MC cycles in mode 0 (mix) or 1 (displacements); noinline so
 * that callgrind's --toggle-collect can name it. */
__attribute__((noinline)) uint64_t AB_FN(ab_cycles)(void *h, int mode, int cycles)
{
  ab_state *s = h;
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
#ifdef AB_CALLGRIND
  CALLGRIND_START_INSTRUMENTATION;
#endif
  for (int k = 0; k < cycles; k++) epi_mc_cycle(s->m, &s->p, &s->o[mode], s->rng, &st);
#ifdef AB_CALLGRIND
  CALLGRIND_STOP_INSTRUMENTATION;
#endif
  uint64_t n = 0;
  for (int i = 0; i < EPI_NMOVES; i++) n += st.attempted[i];
  return n;
}

/* A fingerprint of the state: vertex count and the bits of the sums of positions and of
 * the cached cell energies (equal across builds iff the trajectories are, in practice). */
void AB_FN(ab_fingerprint)(void *h, char *out, size_t len)
{
  const ab_state *s = h;
  double sx = 0, se = 0;
  for (size_t v = 0; v < s->m->nv; v++) sx += s->m->vxy[2 * v] + 3.0 * s->m->vxy[2 * v + 1];
  for (size_t c = 0; c < s->m->nc; c++) se += s->m->cell[c].energy;
  uint64_t bx, be;
  memcpy(&bx, &sx, 8);
  memcpy(&be, &se, 8);
  snprintf(out, len, "nv=%zu x=%016llx e=%016llx", s->m->nv, (unsigned long long)bx,
           (unsigned long long)be);
}

size_t AB_FN(ab_vertices)(void *h) { return ((ab_state *)h)->m->nv; }
