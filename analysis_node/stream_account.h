/* stream_account.h - where every STATE of the followed stream went (issue 15).
 *
 * published = the states the stream numbered up to the last one seen (last seq + 1 - the
 * stream's first seq), or up to sim_node's last with its end-of-run count (below); each of them was either lost (a sequence gap, the first state
 * included, or LCM's subscription queue full) or received.  A received state was analysed,
 * skipped on purpose (before --from-cycle, after --to-cycle, no PARAMS, rejected: counted
 * in summary.yaml's other keys) or left unanalysed: still queued when the drain time after
 * SIGTERM ran out (or at once after SIGINT), then only counted.  Any lost or unanalysed
 * state makes analysis_node's exit status nonzero.
 *
 * States lost after the last one received leave no gap: sim_node's end-of-run announcement
 * (io/end_of_run.h) gives the last seq, and stream_account_close counts those too.  Without
 * it (the sender killed, the announcement lost, a log older than it) end_seen stays 0 and
 * lost is a lower bound.
 */
#ifndef EPI_ANALYSIS_STREAM_ACCOUNT_H
#define EPI_ANALYSIS_STREAM_ACCOUNT_H

#include <stdint.h>
#include <stdio.h>

typedef struct {
  int64_t last_seq;   /* highest seq received (-1: none) */
  int64_t received;   /* states of the stream delivered (repeats not counted) */
  int64_t analysed;
  int64_t lost;       /* sequence gaps, from first_seq on */
  int64_t unanalysed; /* received, only counted: the drain time ran out */
  int counted_all;    /* 0: the queue was still not empty when counting stopped */
  int64_t lost_warned; /* lost when the last "lost" line was printed */
  /* sim_node's end-of-run count (io/end_of_run.h) */
  int end_seen;          /* its announcement arrived */
  int64_t end_seq_last;  /* the seq of its last STATE */
  int64_t end_published; /* its STATEs in all */
  int64_t tail_lost;     /* states after the last one received, counted by stream_account_close */
} stream_account;

void stream_account_init(stream_account *s);
/* A state of the stream with sequence number seq arrived, with lost states before it. */
void stream_account_received(stream_account *s, int64_t seq, int64_t lost);
/* last seq + 1 - the stream's first seq, as received + lost (also right after a resync);
 * after stream_account_close with the end-of-run count, sim_node's last seq + 1 - first */
int64_t stream_account_published(const stream_account *s);
/* sim_node's end-of-run announcement: its last STATE's seq and how many it published.
 * Repeats of it are harmless (the largest last seq is kept). */
void stream_account_end(stream_account *s, int64_t seq_last, int64_t published);
/* The states after the last one received that the announcement counts, less refused_since
 * (as stream_account_close would count them now, without counting them): 0 without it.
 * view_node shows them live, before its stream ends. */
int64_t stream_account_tail(const stream_account *s, int64_t refused_since);
/* At the end of the stream: the states after the last one received that the announcement
 * counts (less refused_since, the messages received but refused since that one, which are
 * counted as received) go to lost; returns how many (0 without the announcement, when the
 * tail is not known). */
int64_t stream_account_close(stream_account *s, int64_t refused_since);
/* Nonzero when a state was lost or left unanalysed. */
int stream_account_incomplete(const stream_account *s);
/* One line "analysis_node: N states lost (...)" on f when more were lost since the last
 * such line: the live loss is said as it happens, not only at the end. */
void stream_account_warn_new_loss(stream_account *s, FILE *f);

#endif
