/* spec.h - a sweep specification: a base configuration, a grid of key values, replicate
 * seeds, cycles, the analysis window and what to plot (one YAML file per figure,
 * config/paper/FIG.yaml; docs/figures.md has the format).
 *
 *   name: fig2d                  # [A-Za-z0-9_.-], default: the file's name without .yaml
 *   title: "Fig. 2d: ..."        # optional, for plots
 *   base: ../confluent.yaml      # relative to the spec file
 *   set: {scene.nx: 12}          # fixed values on top of the base (like --set)
 *   grid:                        # the cartesian product of these, in this order ...
 *     params.K: [0.2, 0.3]       #   a list, or
 *     params.J: {from: 0.1, to: 0.3, step: 0.1}   # a range (also {from, to, count})
 *   zip:                         # ... and of these groups, each of keys varied together
 *     - {scene.nx: [8, 12], scene.ny: [8, 12]}
 *   seeds: [1, 2, 3, 4]          # or {from: 1, count: 4}
 *   cycles: 2000                 # run.cycles (default: the base's); or {after_anneal: N}:
 *                                #   run.anneal_cycles + N of each run
 *   analysis: {from_cycle: 500}  # or {after_anneal: N}: from run.anneal_cycles + N
 *   out: out/sweep/fig2d         # relative to the working directory (default out/sweep/NAME)
 *   plot: ../../plots/fig2d.gp   # gnuplot script, relative to the spec file (optional)
 *   pictures: [{point: 0, seed: 1, cycle: 1000, color: tension}]  # epi_render (optional;
 *                                # seed: default the first, cycle: default the last state)
 *   movie: {point: 0, every: 20, color: aspect}  # scripts/movie of one run (optional)
 *
 * Every grid value is checked against the configuration schema (io/config*.c) on the base,
 * and every grid point is finalised (constraints between keys), before anything runs.
 * Errors name SPEC:LINE:COLUMN of the node at fault, the value and what is allowed.
 *
 * Runs are numbered point-major: run = point * nseeds + seed index; points enumerate the
 * grid keys, then the zip groups, the last one fastest.
 */
#ifndef EPI_SWEEP_SPEC_H
#define EPI_SWEEP_SPEC_H

#include <stddef.h>

#include "config.h"

#define EPI_SWEEP_PATH_LEN 1024
#define EPI_SWEEP_NAME_LEN 64
#define EPI_SWEEP_VALUE_LEN 64
#define EPI_SWEEP_SRC_LEN (EPI_SWEEP_PATH_LEN + 48) /* "SPEC:line:col" */
#define EPI_SWEEP_MAX_AXES 16   /* keys the grid and the zip groups vary, together */
#define EPI_SWEEP_MAX_VALUES 1000 /* values of one key */
#define EPI_SWEEP_MAX_RUNS 100000
#define EPI_SWEEP_MAX_SEEDS 1000
#define EPI_SWEEP_MAX_PICTURES 16

/* One key and its values (a grid key, a zipped key, or a fixed `set` key with one value). */
typedef struct {
  char key[EPI_CONFIG_SRC_LEN];
  size_t n;
  char (*value)[EPI_SWEEP_VALUE_LEN];
  char (*src)[EPI_SWEEP_SRC_LEN]; /* SPEC:line:col of each value */
  int factor;                      /* which factor of the product it belongs to */
} epi_sweep_axis;

typedef struct {
  long point;      /* grid point */
  long seed;       /* -1: the first of the spec's seeds */
  long run;        /* run index: point * nseeds + the seed's index (set by the loader) */
  long cycle;      /* -1: the last state */
  char color[16];  /* epi_render --color */
} epi_sweep_picture;

typedef struct {
  char path[EPI_SWEEP_PATH_LEN];  /* the spec file as given */
  char name[EPI_SWEEP_NAME_LEN];
  char title[256];
  char base[EPI_SWEEP_PATH_LEN];  /* resolved against the spec's directory */
  char out[EPI_SWEEP_PATH_LEN];
  char plot[EPI_SWEEP_PATH_LEN];  /* "" = none */
  size_t nset;
  epi_sweep_axis set[EPI_SWEEP_MAX_AXES];
  size_t naxes;
  epi_sweep_axis axis[EPI_SWEEP_MAX_AXES];
  size_t nfactors;
  size_t factor_len[EPI_SWEEP_MAX_AXES]; /* values of each factor */
  size_t nseeds;
  long seed[EPI_SWEEP_MAX_SEEDS];
  long cycles;     /* -1: the base's */
  int cycles_after_anneal; /* cycles counts from the run's run.anneal_cycles */
  long from_cycle;
  int from_after_anneal;   /* from_cycle counts from the run's run.anneal_cycles */
  size_t npictures;
  epi_sweep_picture picture[EPI_SWEEP_MAX_PICTURES];
  int has_movie;
  epi_sweep_picture movie; /* cycle holds --every */
  size_t npoints, nruns;
} epi_sweep_spec;

/* Read and validate a spec.  out_override (NULL: the spec's) replaces `out`.  Returns EPI_OK
 * or EPI_EINVAL / EPI_ENOMEM with one line in err. */
int epi_sweep_spec_load(epi_sweep_spec *sp, const char *path, const char *out_override,
                        char *err, size_t errlen);
void epi_sweep_spec_free(epi_sweep_spec *sp);

/* The value index of each axis at a grid point (idx[naxes]). */
void epi_sweep_spec_point(const epi_sweep_spec *sp, size_t point, size_t *idx);

/* The configuration of one run: base, set, the point's values, seed, cycles; finalised. */
int epi_sweep_spec_config(const epi_sweep_spec *sp, size_t run, epi_config *cfg, char *err,
                          size_t errlen);

/* analysis_node --from-cycle of a run of configuration cfg. */
long epi_sweep_spec_from_cycle(const epi_sweep_spec *sp, const epi_config *cfg);

/* "DIR/runs/NNNN" of a run. */
void epi_sweep_spec_run_dir(const epi_sweep_spec *sp, size_t run, char *buf, size_t len);

#endif
