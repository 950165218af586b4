/* sim_control.h - live control of a run: epi.control_t requests on <prefix>CONTROL, one
 * epi.reply_t answer for each on <prefix>REPLY (docs/control.md).
 *
 * Requests are only read at cycle boundaries (sim_control_boundary), so every change
 * lands between two MC cycles and the model code never sees a half-applied request.
 * Commands: set NAME VALUE, get [NAME], pause, resume, step N, checkpoint NAME, stop.
 * A request is obeyed only when its run_id is this run's id and its instance is empty or
 * this process's instance (types v2; a resumed run shares the run id of the run it
 * continues, not its instance); one with an empty run_id is
 * refused with a reply that names the run (so a client can learn it: simctl's probe), and
 * requests for other runs are counted and left alone (no reply: the other run answers).
 * `checkpoint NAME` writes the file NAME (a bare name, io/safe_file.h) in the directory the
 * operator gave (sim_control_set_checkpoint_dir), never over an existing file unless the
 * operator allowed it; without a directory it is refused (docs/security.md).
 *
 * Robustness: every message is checked structurally (io/wire_check.h) before it is
 * decoded, and at most SIM_CONTROL_MAX_PER_BOUNDARY messages are handled per boundary, so
 * a flood of garbage neither crashes the node nor stops it from stepping.  The CONTROL
 * subscription queue holds SIM_CONTROL_QUEUE messages; LCM drops what does not fit (the
 * sender then sees no reply and times out).
 */
#ifndef EPI_SIM_CONTROL_H
#define EPI_SIM_CONTROL_H

#include <signal.h>
#include <stdint.h>
#include <stdio.h>

#include "sim_run.h"

#define SIM_CONTROL_QUEUE 1000
#define SIM_CONTROL_MAX_PER_BOUNDARY 64
/* The last SIM_CONTROL_REMEMBER requests carried out, byte for byte, with their encoded
 * replies: a request that arrives again (simctl resends until it hears a reply, since a
 * datagram can be lost either way) gets the same reply again and is not carried out twice. */
#define SIM_CONTROL_REMEMBER 16

typedef struct sim_control sim_control;

/* Subscribe to <prefix>CONTROL on lcm (the run's own instance).  NULL with a message on
 * failure. */
sim_control *sim_control_alloc(sim_run *r, lcm_t *lcm, char *err, size_t errlen);
void sim_control_free(sim_control *c);

/* At a cycle boundary: handle the requests that have arrived; while paused (and no `step`
 * cycles are left) wait here for more, until resumed, stepped, stopped or *interrupt is
 * set.  Returns 1 when the run should stop (a `stop` request), else 0.  A failure to
 * publish a reply is not fatal (the request was still applied); it is counted. */
int sim_control_boundary(sim_control *c, volatile sig_atomic_t *interrupt);

/* Where `checkpoint NAME` writes: the directory open as dirfd (kept open by the caller;
 * dir is its name for replies); replace = 1 lets a checkpoint replace a file of that name.
 * Until this is called every checkpoint request is refused. */
void sim_control_set_checkpoint_dir(sim_control *c, int dirfd, const char *dir, int replace);

/* Start paused (sim_node --paused): nothing runs until `resume` or `step N`. */
void sim_control_set_paused(sim_control *c, int paused);

/* Call after every completed cycle: counts down the cycles of a `step N`. */
void sim_control_cycle_done(sim_control *c);

/* Counters for the final report. */
typedef struct {
  int64_t requests;    /* addressed to this run and decoded */
  int64_t refused;     /* of those, refused */
  int64_t undecodable; /* malformed messages on CONTROL (ignored) */
  int64_t other_run;   /* requests for other runs (ignored) */
  int64_t other_instance; /* for this run id but another instance (ignored) */
  int64_t reply_failures;
  int64_t repeats; /* a request received again (a client resending after a lost reply):
                    * answered with the first reply, not carried out twice */
} sim_control_counts;

sim_control_counts sim_control_get_counts(const sim_control *c);
void sim_control_print_counts(const sim_control *c, FILE *f);

#endif
