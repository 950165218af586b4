/* state_msg.h - tissue state <-> epi_state_t message. */
#ifndef EPI_STATE_MSG_H
#define EPI_STATE_MSG_H

#include "epi_state_t.h"
#include "mc.h"
#include "mesh.h"
#include "params.h"
#include "substrate.h"

/* Fill msg from the mesh (and the substrate layer if sub != NULL; contours if
 * with_contours).  Arrays are malloc'ed: release with epi_state_msg_release().
 * run_id is borrowed (not copied). */
int epi_state_msg_fill(epi_state_t *msg, const epi_mesh *m, const epi_substrate *sub,
                       int with_contours, const char *run_id, int64_t seq, int64_t cycle,
                       int32_t param_revision, double energy);
void epi_state_msg_release(epi_state_t *msg);

/* The counter that says where this process's STATE numbering starts: 0 for a fresh run, the
 * checkpoint's next seq for a resumed one.  A subscriber counts the states before its first
 * one from there as lost (a missing first state is a loss, issue 15), not from 0. */
#define EPI_STATE_COUNTER_SEQ_FIRST "seq_first"

/* Set msg's named counters (types v2) to the MC statistics st (mc.h) and, last,
 * EPI_STATE_COUNTER_SEQ_FIRST = seq_first: the arrays are malloc'ed, released by
 * epi_state_msg_release.  EPI_OK or EPI_ENOMEM. */
int epi_state_msg_set_counters(epi_state_t *msg, const epi_mc_stats *st, int64_t seq_first);
/* The counter `name` of msg: 0 with *value, or -1 when msg has none of that name (a
 * v1 message has no counters at all). */
int epi_state_msg_counter(const epi_state_t *msg, const char *name, int64_t *value);
/* The index (0 .. EPI_MC_NCOUNTERS-1, mc.h) of the MC counter called name, or -1: STATE and
 * PARAMS carry them by these names (PARAMS beside the configuration keys, which they are
 * not). */
int epi_mc_counter_index(const char *name);
/* 1 when name is an MC counter's name of any build ("mc." names: the counters of its
 * registered moves, mc.t1, mc.restored; no configuration key starts so), else 0: readers
 * that list or skip counters by this take those of moves this program does not have too. */
int epi_mc_counter_name(const char *name);

/* Rebuild a mesh from a state message (cells, rings, per-cell J, K, basal centres when
 * present), linked and with its cache computed with p.  Returns NULL and a message when
 * the state is not a valid mesh. */
epi_mesh *epi_state_msg_to_mesh(const epi_state_t *msg, const epi_params *p, char *err,
                                size_t errlen);

#endif
