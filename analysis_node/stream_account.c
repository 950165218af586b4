/* stream_account.c - where every STATE of the followed stream went (see stream_account.h). */
#include "stream_account.h"

void stream_account_init(stream_account *s)
{
  *s = (stream_account){0};
  s->last_seq = -1;
  s->counted_all = 1;
}

void stream_account_received(stream_account *s, int64_t seq, int64_t lost)
{
  s->received++;
  s->lost += lost;
  if (seq > s->last_seq) s->last_seq = seq;
}

int64_t stream_account_published(const stream_account *s)
{
  /* seq_track keeps last_seq within SEQ_TRACK_MAX_JUMP of first_seq, or resyncs it:
   * received + lost is the count whatever the numbering did */
  return s->received + s->lost;
}

void stream_account_end(stream_account *s, int64_t seq_last, int64_t published)
{
  if (s->end_seen && seq_last <= s->end_seq_last) return;
  s->end_seen = 1;
  s->end_seq_last = seq_last;
  s->end_published = published;
}

int64_t stream_account_tail(const stream_account *s, int64_t refused_since)
{
  if (!s->end_seen) return 0;
  /* nothing received: the announcement's own first seq is where the stream started */
  int64_t before = s->last_seq >= 0 ? s->last_seq : s->end_seq_last - s->end_published;
  int64_t tail = s->end_seq_last - before - refused_since;
  return tail > 0 ? tail : 0;
}

int64_t stream_account_close(stream_account *s, int64_t refused_since)
{
  int64_t tail = stream_account_tail(s, refused_since);
  if (tail <= 0) return 0;
  s->lost += tail;
  s->tail_lost += tail;
  return tail;
}

int stream_account_incomplete(const stream_account *s)
{
  return s->lost > 0 || s->unanalysed > 0 || !s->counted_all;
}

void stream_account_warn_new_loss(stream_account *s, FILE *f)
{
  if (s->lost <= s->lost_warned) return;
  fprintf(f, "analysis_node: LOST %lld states so far (%lld new; last seq %lld, %lld received): "
          "the kernel's socket buffer or the subscription queue overflowed "
          "(docs/throughput.md)\n",
          (long long)s->lost, (long long)(s->lost - s->lost_warned), (long long)s->last_seq,
          (long long)s->received);
  s->lost_warned = s->lost;
}
