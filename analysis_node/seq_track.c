/* seq_track.c - sequence numbers of one STATE stream (see seq_track.h). */
#include "seq_track.h"

int seq_track_next(seq_track *t, int64_t seq, int64_t *lost)
{
  *lost = 0;
  if (seq < 0) return SEQ_STRAY;
  /* before the first state the stream "was" at start - 1: a missing first state is a loss
   * like any other gap (issue 15) */
  if (!t->have && t->start >= 0 && t->start <= seq) {
    t->have = 1;
    t->last = t->start - 1;
  }
  if (!t->have) { /* start after seq: not this stream's numbering; take it as it comes */
    t->have = 1;
    t->last = seq;
    t->received = 0;
    return SEQ_NEXT;
  }
  /* last >= -1 and seq >= 0: only last = -1 with seq = INT64_MAX could overflow */
  int64_t ahead = t->last < 0 && seq > SEQ_TRACK_MAX_JUMP ? SEQ_TRACK_MAX_JUMP + 1 : seq - t->last;
  if (ahead > SEQ_TRACK_MAX_JUMP || ahead < -SEQ_TRACK_MAX_JUMP) {
    if (t->stray_run > 0 && seq - t->stray_last == 1) t->stray_run++;
    else t->stray_run = 1;
    t->stray_last = seq;
    if (t->stray_run < SEQ_TRACK_RESYNC) return SEQ_STRAY;
    t->last = seq; /* the stream is over there now */
    t->stray_run = 0;
    t->received = 0;
    return SEQ_NEXT;
  }
  t->stray_run = 0;
  if (ahead <= 0) return SEQ_OLD;
  *lost = ahead - 1 > t->received ? ahead - 1 - t->received : 0;
  t->received = 0;
  t->last = seq;
  return SEQ_NEXT;
}

void seq_track_received(seq_track *t) { t->received++; }
