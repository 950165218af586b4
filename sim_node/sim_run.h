/* sim_run.h - one simulation run of sim_node: configuration, tissue, generator, counters.
 *
 * The main loop (main.c) only calls these functions at cycle boundaries, so live control
 * (issue 5: <prefix>CONTROL handled with lcm_handle_timeout(0) between cycles; pause,
 * resume, step, stop, set, checkpoint) slots in between sim_run_step() calls without
 * touching the model code.
 *
 * Determinism: one gsl_rng_mt19937 seeded with run.seed drives both the MC and the
 * substrate noise, in a fixed order (MC cycle, then substrate step), and nothing that
 * depends on wall time reaches the model; same configuration and seed give the same
 * trajectory bit for bit.
 */
#ifndef EPI_SIM_RUN_H
#define EPI_SIM_RUN_H

#include <gsl/gsl_rng.h>
#include <lcm/lcm.h>
#include <stdint.h>

#include "config.h"
#include "instance.h"
#include "mc.h"
#include "mesh.h"
#include "substrate.h"
#include "udpm_buffer.h"

typedef struct sim_run {
  epi_config cfg;     /* effective configuration (live changes land here) */
  epi_mesh *mesh;
  epi_substrate *sub; /* NULL unless substrate.enabled */
  gsl_rng *rng;
  epi_mc_opts mc_opts;
  epi_mc_stats stats; /* since the start of the run */
  int64_t cycle;      /* MC cycles completed */
  double seconds_mc, seconds_substrate; /* wall time in the MC and the substrate steps */
  int32_t revision;   /* parameter revision: bumped by every accepted live change */
  char run_id[EPI_CONFIG_ID_LEN];
  char instance[EPI_INSTANCE_LEN]; /* this process (io/instance.h); new on every start */
  /* The cells each scene override chose when the scene was built: `center` overrides pick
   * by position, which changes as cells move, so a live change of params.J / params.K
   * re-applies the overrides to these cells, not to a new selection. */
  int override_n[EPI_MAX_OVERRIDES];
  int override_cells[EPI_MAX_OVERRIDES][EPI_MAX_OVERRIDE_IDS];

  lcm_t *lcm;         /* borrowed; NULL = publish nothing (unless log is set) */
  struct epi_log_writer *log; /* borrowed: a file://...?mode=w URL is written here instead
                               * of lcm, or --record FILE beside it; every write checked
                               * (io/log_writer.h) */
  struct sim_analysis *inproc; /* borrowed: --with-analysis; PARAMS and STATE go to it, and
                                * STATE then not to lcm (sim_analysis.h) */
  char chan_state[EPI_CONFIG_PREFIX_LEN + 16];
  char chan_params[EPI_CONFIG_PREFIX_LEN + 16];
  int64_t seq_state, seq_params; /* next sequence number per channel */
  int64_t seq_state_first;        /* this process's first STATE seq (0; resumed: the checkpoint's) */
  double cache_drift; /* largest drift the scheduled cache resyncs corrected (this process) */
  /* every STATE that goes on a udpm bus against a subscriber's receive buffer: warned at
   * the first larger one (main.c sets it up; zeroed: nothing checked) */
  epi_udpm_watch udpm;
} sim_run;

/* Build the scene (with its overrides), the basal layer if enabled and the generator.
 * cfg must be finalized.  On error returns NULL with a message; *config_error is set to 1
 * when the configuration is at fault (e.g. an override names a cell the scene lacks),
 * 0 for resource failures. */
/* A run with its configuration, run id and channel names set and nothing else (mesh, rng,
 * substrate NULL): the common start of sim_run_alloc and sim_run_from_checkpoint.  NULL
 * (with a message) when out of memory. */
sim_run *sim_run_new(const epi_config *cfg, lcm_t *lcm, char *err, size_t errlen);

/* *config_error: 1 the configuration is at fault, SIM_RUN_OUT_OF_MEMORY an allocation
 * failed (not the configuration's fault: sim_node's own exit status), 0 anything else. */
#define SIM_RUN_OUT_OF_MEMORY 3
sim_run *sim_run_alloc(const epi_config *cfg, lcm_t *lcm, char *err, size_t errlen,
                       int *config_error);
void sim_run_free(sim_run *r);

/* One MC cycle, then the substrate step (if any); handles the release of an expanding
 * island's confinement.  Returns 0 or an error code with a message. */
int sim_run_step(sim_run *r, char *err, size_t errlen);

/* The monotonic wall clock in seconds (progress lines and the time spent per part). */
double sim_now(void);

/* Total energy E_T (cached per-cell sum). */
double sim_run_energy(const sim_run *r);
/* The noise the next cycle runs at: params.chi, or the annealing schedule's value while
 * r->cycle < run.anneal_cycles. */
double sim_run_chi(const sim_run *r);

/* Change one live-tunable key (as `simctl set NAME VALUE` will): validated against the
 * schema and the cross-key checks, applied to the model, revision bumped.  The caller
 * publishes PARAMS afterwards.  Returns 0 or EPI_EINVAL with a message. */
int sim_run_set(sim_run *r, const char *key, const char *value, char *err, size_t errlen);

/* Publish the state on <prefix>STATE / the parameters on <prefix>PARAMS (sim_publish.c).
 * Return 0, or nonzero with a message. */
int sim_run_publish_state(sim_run *r, char *err, size_t errlen);
/* The encoded size of the STATE message the run would publish now (-1: out of memory). */
long sim_run_state_size(sim_run *r);
/* A STATE of n bytes checked against r->udpm: the warning on stderr, once, at the first
 * STATE larger than a udpm subscriber's buffer (sim_run_publish_state checks each). */
void sim_run_check_state_size(sim_run *r, long n);
int sim_run_publish_params(sim_run *r, char *err, size_t errlen);
/* The run's last PARAMS, with how many STATEs it published (io/end_of_run.h): at the end
 * of the run, after its last STATE.  0, or nonzero with a message. */
int sim_run_publish_end(sim_run *r, char *err, size_t errlen);

#endif
