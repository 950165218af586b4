/* sim_publish.c - STATE and PARAMS messages of a run (see sim_run.h).
 *
 * PARAMS lists every numeric key of the schema (the same names `simctl set` takes), then
 * "cells.<id>.J" / "cells.<id>.K" for the cells whose value differs from params.J /
 * params.K (the overrides in force), and the effective configuration as YAML.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "epi_params_t.h"
#include "end_of_run.h"
#include "epi_state_t.h"
#include "log_writer.h"
#include "sim_analysis.h"
#include "sim_run.h"
#include "state_msg.h"

static int64_t wall_utime(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

/* One encoded message into the checked log writer (a file:// URL, or --record), to the
 * in-process analysis (--with-analysis: then a STATE does not go to the bus) and/or to the
 * bus; a failed log write is an error that says why.  A STATE the analysis's full queue
 * refuses is counted there (sim_analysis.h), not an error of the run. */
static int emit(sim_run *r, const char *channel, const void *data, int n, int64_t utime,
                char *err, size_t errlen)
{
  const int is_state = !strcmp(channel, r->chan_state);
  if (r->log) {
    char msg[900];
    if (epi_log_writer_write(r->log, channel, data, (size_t)n, utime, msg, sizeof msg) != 0) {
      snprintf(err, errlen, "cycle %lld: %s", (long long)r->cycle, msg);
      return -1;
    }
  }
  if (r->inproc && sim_analysis_offer(r->inproc, channel, data, (size_t)n, is_state) < 0) {
    snprintf(err, errlen, "cycle %lld: handing %s to the in-process analysis failed",
             (long long)r->cycle, channel);
    return -1;
  }
  if (r->lcm && !(is_state && r->inproc) && lcm_publish(r->lcm, channel, data, (unsigned)n) != 0) {
    snprintf(err, errlen, "cycle %lld: publishing %s failed", (long long)r->cycle, channel);
    return -1;
  }
  return 0;
}

/* Encode msg of LCM type T (generated T_encoded_size / T_encode) and emit it; rc gets 0 or
 * nonzero with a message in err. */
#define EMIT(T, r, channel, msg, rc, err, errlen)                                             \
  do {                                                                                        \
    int n_ = T##_encoded_size(msg);                                                           \
    void *b_ = n_ > 0 ? malloc((size_t)n_) : NULL;                                            \
    if (!b_ || T##_encode(b_, 0, n_, msg) != n_) {                                            \
      snprintf(err, errlen, "cycle %lld: cannot encode the %s message", (long long)r->cycle,  \
               channel);                                                                      \
      rc = EPI_ENOMEM;                                                                        \
    } else {                                                                                  \
      rc = emit(r, channel, b_, n_, (msg)->utime, err, errlen);                               \
    }                                                                                         \
    free(b_);                                                                                 \
  } while (0)

long sim_run_state_size(sim_run *r)
{
  epi_state_t msg;
  if (epi_state_msg_fill(&msg, r->mesh, r->sub, r->cfg.substrate.contours, r->run_id,
                         r->seq_state, r->cycle, r->revision, 0.0))
    return -1;
  msg.instance = r->instance;
  long n = epi_state_msg_set_counters(&msg, &r->stats, r->seq_state_first) ? -1
                                                                          : epi_state_t_encoded_size(&msg);
  epi_state_msg_release(&msg);
  return n;
}

void sim_run_check_state_size(sim_run *r, long n)
{
  char warn[1200];
  if (n <= 0 || !epi_udpm_watch_check(&r->udpm, (size_t)n, "STATE", warn, sizeof warn)) return;
  if (r->udpm.checked == 1) fprintf(stderr, "sim_node: warning: %s\n", warn);
  else /* the first fitted: the tissue's states grew as it remodelled */
    fprintf(stderr, "sim_node: warning: cycle %lld: the STATE grew past the buffer (the run's "
            "first was %zu bytes): %s\n", (long long)r->cycle, r->udpm.first_bytes, warn);
}

int sim_run_publish_state(sim_run *r, char *err, size_t errlen)
{
  if (!r->lcm && !r->log && !r->inproc) return 0;
  epi_state_t msg;
  int rc = epi_state_msg_fill(&msg, r->mesh, r->sub, r->cfg.substrate.contours, r->run_id,
                              r->seq_state, r->cycle, r->revision, sim_run_energy(r));
  if (rc) {
    snprintf(err, errlen, "cycle %lld: cannot build the state message (code %d)",
             (long long)r->cycle, rc);
    return rc;
  }
  msg.utime = wall_utime();
  msg.instance = r->instance;
  if ((rc = epi_state_msg_set_counters(&msg, &r->stats, r->seq_state_first)) != 0) {
    epi_state_msg_release(&msg);
    snprintf(err, errlen, "cycle %lld: out of memory for the counters", (long long)r->cycle);
    return rc;
  }
  if (r->lcm && !r->inproc) sim_run_check_state_size(r, epi_state_t_encoded_size(&msg));
  EMIT(epi_state_t, r, r->chan_state, &msg, rc, err, errlen);
  epi_state_msg_release(&msg);
  if (rc) return rc;
  r->seq_state++;
  return 0;
}

/* Per-cell entries: "cells.<id>.J" and "cells.<id>.K" where they differ from the default. */
static size_t count_cell_entries(const sim_run *r)
{
  size_t n = 0;
  for (size_t c = 0; c < r->mesh->nc; c++)
    n += (r->mesh->cell[c].J != r->cfg.params.J) + (r->mesh->cell[c].K != r->cfg.params.K);
  return n;
}

/* The end-of-run PARAMS again, the same bytes, on the bus only (a log or the in-process
 * analysis has it once): a datagram can be lost like a STATE, and the last STATEs, just
 * before it, are the likeliest to overflow a receive buffer, so the copies are spaced. */
static int repeat_on_bus(sim_run *r, const epi_params_t *msg, char *err, size_t errlen)
{
  int n = epi_params_t_encoded_size(msg);
  void *b = n > 0 ? malloc((size_t)n) : NULL;
  if (!b || epi_params_t_encode(b, 0, n, msg) != n) {
    free(b);
    snprintf(err, errlen, "cycle %lld: cannot encode the %s message", (long long)r->cycle,
             r->chan_params);
    return EPI_ENOMEM;
  }
  int rc = 0;
  long gap_us = EPI_END_OF_RUN_GAP_US;
  for (int rep = 1; rep < EPI_END_OF_RUN_REPEATS && !rc; rep++, gap_us *= 4) {
    const struct timespec gap = {gap_us / 1000000, gap_us % 1000000 * 1000L};
    nanosleep(&gap, NULL);
    if (lcm_publish(r->lcm, r->chan_params, b, (unsigned)n) != 0) {
      snprintf(err, errlen, "cycle %lld: publishing %s failed", (long long)r->cycle,
               r->chan_params);
      rc = -1;
    }
  }
  free(b);
  return rc;
}

/* PARAMS; end: with the end-of-run values (io/end_of_run.h), sent again on the bus */
static int publish_params(sim_run *r, int end, char *err, size_t errlen)
{
  if (!r->lcm && !r->log && !r->inproc) return 0;
  size_t nkeys = 0, i = 0;
  while (epi_config_next_numeric(&i)) nkeys++;
  /* ... then the MC counters by name, as STATE has them (mc.h: mc.attempted.<move>, ...,
   * mc.t1): a new move is a new name, not a format change.  They are not keys: readers
   * that take PARAMS as a configuration skip them (epi_config_key_find). */
  size_t n = nkeys + count_cell_entries(r) + EPI_MC_NCOUNTERS + (end ? 2 : 0);

  epi_params_t msg;
  memset(&msg, 0, sizeof msg);
  msg.name = calloc(n ? n : 1, sizeof *msg.name);
  msg.value = calloc(n ? n : 1, sizeof *msg.value);
  char *names = calloc(n ? n : 1, 32); /* storage for the cells.<id>.X names */
  char cfgerr[256];
  msg.config_yaml = epi_config_to_yaml(&r->cfg, cfgerr, sizeof cfgerr);
  int rc = 0;
  if (!msg.name || !msg.value || !names || !msg.config_yaml) {
    snprintf(err, errlen, "cannot build the parameters message: %s",
             msg.config_yaml ? "out of memory" : cfgerr);
    rc = EPI_ENOMEM;
    goto done;
  }
  size_t k = 0;
  i = 0;
  const epi_config_key *key;
  while ((key = epi_config_next_numeric(&i))) {
    msg.name[k] = (char *)key->path;
    msg.value[k++] = epi_config_key_number(&r->cfg, key);
  }
  for (size_t c = 0; c < r->mesh->nc; c++) {
    const double v[2] = {r->mesh->cell[c].J, r->mesh->cell[c].K};
    const double d[2] = {r->cfg.params.J, r->cfg.params.K};
    for (int q = 0; q < 2; q++)
      if (v[q] != d[q]) {
        char *s = names + 32 * k;
        snprintf(s, 32, "cells.%zu.%c", c, q ? 'K' : 'J');
        msg.name[k] = s;
        msg.value[k++] = v[q];
      }
  }
  for (int c = 0; c < EPI_MC_NCOUNTERS; c++) {
    msg.name[k] = (char *)epi_mc_stats_counter_name(c);
    msg.value[k++] = (double)epi_mc_stats_counter(&r->stats, c); /* exact below 2^53 */
  }
  if (end) { /* seq numbers are exact as doubles below 2^53 */
    msg.name[k] = (char *)EPI_END_STATES_PUBLISHED;
    msg.value[k++] = (double)(r->seq_state - r->seq_state_first);
    msg.name[k] = (char *)EPI_END_STATE_SEQ_LAST;
    msg.value[k++] = (double)(r->seq_state - 1);
  }
  msg.utime = wall_utime();
  msg.run_id = r->run_id;
  msg.instance = r->instance;
  msg.seq = r->seq_params;
  msg.cycle = r->cycle;
  msg.revision = r->revision;
  msg.n = (int32_t)k;
  EMIT(epi_params_t, r, r->chan_params, &msg, rc, err, errlen);
  if (rc) goto done;
  if (end && r->lcm) rc = repeat_on_bus(r, &msg, err, errlen);
  if (rc) goto done;
  r->seq_params++;
done:
  free(msg.name);
  free(msg.value);
  free(names);
  free(msg.config_yaml);
  return rc;
}

int sim_run_publish_params(sim_run *r, char *err, size_t errlen)
{
  return publish_params(r, 0, err, errlen);
}

int sim_run_publish_end(sim_run *r, char *err, size_t errlen)
{
  return publish_params(r, 1, err, errlen);
}
