/* sim_analysis.h - sim_node --with-analysis: analysis_node as a component of sim_node.
 *
 * The analysis (analysis_node_run, analysis_node/analysis_embed.h: the same code as the
 * program) runs in a thread of sim_node, subscribed on an in-process LCM memq://.  sim_node
 * hands it every PARAMS and STATE it emits (sim_publish.c); STATE then stays off the bus,
 * which carries PARAMS, PROFILE, CONTROL/REPLY: kilobytes, whatever the tissue's size
 * (docs/throughput.md).  The outputs (DIR/profile.csv, DIR/summary.yaml) are those
 * analysis_node writes from the run's log.
 *
 * Bounded: at most max_states STATE messages wait for the analysis, and at most max_bytes
 * of them, counted by the sizes of the states actually queued (each is a copy of the
 * encoded state; a tissue's states grow 16-25% as it remodels, so a count sized from the
 * first state would hold that much more), but always 2 (the one being analysed and the
 * next) whatever their size, unless max_states is 1.  A STATE offered while the queue is full is not queued: it is
 * counted here (sim_analysis_finish) and, by its sequence gap, by the analysis as lost, which
 * makes its exit status 4.  PARAMS are always queued (they are small and every state needs
 * its revision).  The simulation never waits for the analysis.
 */
#ifndef EPI_SIM_ANALYSIS_H
#define EPI_SIM_ANALYSIS_H

#include <lcm/lcm.h>
#include <stddef.h>
#include <stdint.h>

#include "cli.h"

typedef struct sim_analysis sim_analysis;

/* Start the analysis thread: analysis_node --lcm-url memq:// --out DIR --prefix PREFIX
 * --run-id RUN_ID, then `args` (more analysis_node options; --lcm-url, --out, --prefix,
 * --run-id, --profile-url, --help and --version are refused with a message), PROFILE on `bus`
 * (NULL: none).  Returns once the analysis is subscribed, or NULL with a message when it
 * refused its options or could not start (its own message is on stderr); *usage is then 1
 * when the options were at fault.  The caller's SIGINT/SIGTERM must be blocked while this
 * runs (the thread inherits the mask, so the signals stay the caller's). */
sim_analysis *sim_analysis_start(const char *dir, const char *prefix, const char *run_id,
                                 const epi_cli_sets *args, lcm_t *bus, long max_states,
                                 long max_bytes, int *usage, char *err, size_t errlen);

/* The default bounds of the queue (sim_node --analysis-queue N, --analysis-queue-mb M). */
#define SIM_ANALYSIS_QUEUE_STATES 1000
#define SIM_ANALYSIS_QUEUE_MB 512

/* Give the analysis one message emitted on `channel` (is_state: a STATE).  0 queued, 1 not
 * queued because the queue was full (counted), -1 LCM refused it. */
int sim_analysis_offer(sim_analysis *a, const char *channel, const void *data, size_t n,
                       int is_state);

/* What the queue held over the run (sim_analysis_finish). */
typedef struct {
  int64_t overflowed;  /* STATE messages never queued */
  long peak_states;    /* the most that waited at once ... */
  long peak_bytes;     /* ... and the most bytes of them at once */
} sim_analysis_queue_report;

/* The run is over: the analysis analyses what is queued (sig SIGTERM; within its
 * --drain-seconds) or only counts it (SIGINT), writes its outputs and ends.  A last STATE
 * the full queue refused is queued now (else no subscriber could know of it).  Returns its
 * exit status (analysis_node's: 0, 1, 3 or 4) with what the queue held, and frees
 * everything. */
int sim_analysis_finish(sim_analysis *a, int sig, sim_analysis_queue_report *rep);

#endif
