/* sim_progress.h - wall-clock-paced progress lines of sim_node on stderr:
 * cycle, cycles/s, acceptance rate per move kind, junction removals and T1s per cell per
 * 1000 cycles (over the last interval; the final line over the run), energy. */
#ifndef EPI_SIM_PROGRESS_H
#define EPI_SIM_PROGRESS_H

#include <stdint.h>

#include "sim_run.h"

typedef struct {
  double every;      /* seconds between lines; <= 0: none */
  double t0, t_last; /* monotonic clock */
  int64_t cycle0, cycle_last; /* cycle at the start of this process, at the last line */
  epi_mc_stats stats_last;
} sim_progress;

void sim_progress_init(sim_progress *p, const sim_run *r, double every_s);
/* Print a line if `every` seconds have passed since the last one (cheap otherwise). */
void sim_progress_tick(sim_progress *p, const sim_run *r);
/* The summary line of the whole run. */
void sim_progress_final(sim_progress *p, const sim_run *r);

#endif
