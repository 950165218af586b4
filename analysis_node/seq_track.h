/* seq_track.h - sequence numbers of one STATE stream: lost, repeated, implausible.
 *
 * sim_node numbers its states 0, 1, 2, ... (a resumed run continues), so a gap is a lost
 * message and a repeat or a step back a duplicate or reordering.  A sequence number that
 * is negative or more than SEQ_TRACK_MAX_JUMP away from the last accepted one is not a loss
 * but a message that does not belong to the stream (a crafted seq = INT64_MAX used to make
 * every later state "out of order" and count 9.2e18 dropped): it is refused and the stream
 * keeps its place, unless SEQ_TRACK_RESYNC such messages in a row follow each other
 * (seq, seq + 1, ...), which is the stream itself starting over somewhere else (e.g. the
 * analysis first saw a stray message).  All arithmetic stays within int64_t.
 */
#ifndef EPI_SEQ_TRACK_H
#define EPI_SEQ_TRACK_H

#include <stdint.h>

#define SEQ_TRACK_MAX_JUMP (INT64_C(1) << 20)
#define SEQ_TRACK_RESYNC 3

typedef struct {
  int64_t start;       /* the stream's first seq (0; a resumed process's own first one): a
                        * first state received after it counts the states before as lost */
  int have;
  int64_t last;        /* last accepted */
  int64_t stray_last;  /* last refused jump, and how many consecutive ones */
  int stray_run;
  int64_t received;    /* messages received but refused since the last accepted one */
} seq_track;

enum { SEQ_NEXT = 0, SEQ_OLD = 1, SEQ_STRAY = 2 };

/* A message of the stream arrived but was refused (a damaged state): it fills one place
 * of the next gap, which is then not counted as lost. */
void seq_track_received(seq_track *t);

/* Classify seq: SEQ_NEXT (accept it; *lost gets the messages skipped since the last one, or
 * for the first one since t->start, less those received and refused since), SEQ_OLD (a repeat or reordering: skip) or SEQ_STRAY (negative or an implausible jump:
 * refuse). */
int seq_track_next(seq_track *t, int64_t seq, int64_t *lost);

#endif
