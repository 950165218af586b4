/* tissue.h - building blocks the model tests share: a seeded generator, a scene built and
 * run with the model's MC. */
#ifndef EPI_TEST_TISSUE_H
#define EPI_TEST_TISSUE_H

#include <gsl/gsl_rng.h>

#include "mc.h"
#include "scene.h"

/* mt19937 seeded with seed (free with gsl_rng_free). */
gsl_rng *test_rng(unsigned long seed);

/* The scene `kind` of linear size `size` (confluent: size x size; stripe: size along x and
 * size/2 rows; island: radius size; expanding island: size x size) with zeta = 1, built
 * with p; aborts the test (exit 1) with a message if it cannot be built. */
epi_mesh *test_tissue(epi_scene_kind kind, int size, const epi_params *p);

/* Give the mesh basal centres (at the apical centres) and offset each by a Gaussian of
 * standard deviation sd per axis, so that the spring term is far from its minimum; the
 * cache is refreshed. */
void test_basal_offset(epi_mesh *m, const epi_params *p, gsl_rng *rng, double sd);

/* `cycles` MC cycles with the model's moves (stats may be NULL). */
void test_mc_run(epi_mesh *m, const epi_params *p, gsl_rng *rng, long cycles, epi_mc_stats *st);

/* `cycles` MC cycles of a (options oa, generator ra, counters sa) and of b (ob, rb, sb) in
 * turns, the counters zeroed first: two runs that must give the same trajectory. */
void test_mc_lockstep(epi_mesh *a, epi_mesh *b, const epi_params *p, const epi_mc_opts *oa,
                      const epi_mc_opts *ob, gsl_rng *ra, gsl_rng *rb, long cycles,
                      epi_mc_stats *sa, epi_mc_stats *sb);

/* Fraction of cells with n sides, for n = 0..EPI_MAX_SIDES. */
void test_polygon_histogram(const epi_mesh *m, double *frac);

#endif
