/* log_reader.c - strict reading of LCM event logs (see log_reader.h). */
#include "log_reader.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "epi_control_t.h"
#include "epi_control_v1_t.h"
#include "epi_params_t.h"
#include "epi_params_v1_t.h"
#include "epi_profile_t.h"
#include "epi_profile_v1_t.h"
#include "epi_profile_v2_t.h"
#include "epi_reply_t.h"
#include "epi_reply_v1_t.h"
#include "epi_state_t.h"
#include "epi_state_v1_t.h"

#define EVENT_HEADER 28 /* sync word 4, event number 8, timestamp 8, channel and data length 4+4 */

struct epi_log_reader {
  lcm_eventlog_t *log;
  lcm_eventlog_event_t *ev;
  int64_t size;
  int64_t end;    /* where the last good event ended */
  int64_t offset; /* where it started */
  int64_t events;
  int failed;
};

epi_log_reader *epi_log_reader_open(const char *path, char *err, size_t errlen)
{
  epi_log_reader *r = calloc(1, sizeof *r);
  if (!r) return snprintf(err, errlen, "out of memory"), NULL;
  r->log = lcm_eventlog_create(path, "r");
  if (!r->log) {
    snprintf(err, errlen, "%s: cannot open log: %s", path, strerror(errno));
    free(r);
    return NULL;
  }
  if (fseeko(r->log->f, 0, SEEK_END) || (r->size = ftello(r->log->f)) < 0 ||
      fseeko(r->log->f, 0, SEEK_SET)) {
    snprintf(err, errlen, "%s: cannot seek: %s", path, strerror(errno));
    epi_log_reader_close(r);
    return NULL;
  }
  return r;
}

void epi_log_reader_close(epi_log_reader *r)
{
  if (!r) return;
  if (r->ev) lcm_eventlog_free_event(r->ev);
  if (r->log) lcm_eventlog_destroy(r->log);
  free(r);
}

static int read_be(FILE *f, int n, uint64_t *v)
{
  unsigned char b[8];
  if (fread(b, 1, (size_t)n, f) != (size_t)n) return -1;
  *v = 0;
  for (int i = 0; i < n; i++) *v = (*v << 8) | b[i];
  return 0;
}

/* LCM's reader gave up somewhere at or after r->end (it also refuses an event whose next
 * header is not a sync word): walk the framing from there to name the first event that is
 * not whole, and its offset. */
static void diagnose(epi_log_reader *r, char *err, size_t errlen)
{
  FILE *f = r->log->f;
  int64_t off = r->end, k = r->events;
  for (;; k++) {
    r->offset = off;
    uint64_t magic, num, ts, cl, dl;
    const int64_t left = r->size - off;
    if (fseeko(f, off, SEEK_SET) || read_be(f, 4, &magic) || read_be(f, 8, &num) ||
        read_be(f, 8, &ts) || read_be(f, 4, &cl) || read_be(f, 4, &dl)) {
      snprintf(err, errlen, "offset %lld (event %lld): truncated event header (%lld of %d "
               "bytes)", (long long)off, (long long)k, (long long)left, EVENT_HEADER);
      return;
    }
    if ((uint32_t)magic != 0xEDA1DA01u) {
      snprintf(err, errlen, "offset %lld (event %lld): no sync word (0x%08llx, expected "
               "0xEDA1DA01): bytes that are not an event", (long long)off, (long long)k,
               (unsigned long long)magic);
      return;
    }
    if ((int32_t)cl <= 0 || (int32_t)cl >= 1000 || (int32_t)dl < 0) {
      snprintf(err, errlen, "offset %lld (event %lld): channel length %d or data length %d "
               "out of range", (long long)off, (long long)k, (int32_t)cl, (int32_t)dl);
      return;
    }
    const int64_t n = EVENT_HEADER + (int64_t)cl + (int64_t)dl;
    if (n > left) {
      snprintf(err, errlen, "offset %lld (event %lld): truncated event (%lld bytes of %lld)",
               (long long)off, (long long)k, (long long)left, (long long)n);
      return;
    }
    off += n;
    if (off == r->size) {
      r->offset = r->end;
      snprintf(err, errlen, "offset %lld (event %lld): LCM's reader refused a well-framed "
               "event", (long long)r->end, (long long)r->events);
      return;
    }
  }
}

int epi_log_reader_next(epi_log_reader *r, const lcm_eventlog_event_t **out, char *err,
                        size_t errlen)
{
  if (r->ev) lcm_eventlog_free_event(r->ev);
  r->ev = NULL;
  *out = NULL;
  if (r->end == r->size) return 0;
  if (r->failed) {
    snprintf(err, errlen, "offset %lld: the log is damaged there", (long long)r->offset);
    return -1;
  }
  lcm_eventlog_event_t *ev = lcm_eventlog_read_next_event(r->log);
  r->offset = r->end;
  const int64_t now = ev ? ftello(r->log->f) : 0;
  const int64_t start = ev ? now - EVENT_HEADER - ev->channellen - ev->datalen : 0;
  if (!ev || start != r->end) {
    if (ev) lcm_eventlog_free_event(ev);
    diagnose(r, err, errlen);
    r->failed = 1;
    return -1;
  }
  r->ev = ev;
  r->offset = start;
  r->end = now;
  r->events++;
  *out = ev;
  return 1;
}

int64_t epi_log_reader_offset(const epi_log_reader *r) { return r->offset; }
int64_t epi_log_reader_events(const epi_log_reader *r) { return r->events; }
int64_t epi_log_reader_size(const epi_log_reader *r) { return r->size; }

/* ---- message types ----------------------------------------------------------------------- */

static int64_t fingerprint(const void *data, size_t len)
{
  if (len < 8) return 0;
  const unsigned char *p = data;
  uint64_t v = 0;
  for (int i = 0; i < 8; i++) v = (v << 8) | p[i];
  return (int64_t)v;
}

epi_msg_kind epi_msg_kind_of(const void *data, size_t len, int *version)
{
  const int64_t h = fingerprint(data, len);
  if (version) *version = 2;
  if (!h) return EPI_MSG_UNKNOWN;
  if (h == __epi_state_t_get_hash()) return EPI_MSG_STATE;
  if (h == __epi_params_t_get_hash()) return EPI_MSG_PARAMS;
  if (h == __epi_profile_v2_t_get_hash()) return EPI_MSG_PROFILE;
  if (h == __epi_profile_t_get_hash()) {
    if (version) *version = 3; /* named columns (lcmtypes/profile_t.lcm) */
    return EPI_MSG_PROFILE;
  }
  if (h == __epi_control_t_get_hash()) return EPI_MSG_CONTROL;
  if (h == __epi_reply_t_get_hash()) return EPI_MSG_REPLY;
  /* logs written before types v2 (lcmtypes/legacy/) */
  if (version) *version = 1;
  if (h == __epi_state_v1_t_get_hash()) return EPI_MSG_STATE;
  if (h == __epi_params_v1_t_get_hash()) return EPI_MSG_PARAMS;
  if (h == __epi_profile_v1_t_get_hash()) return EPI_MSG_PROFILE;
  if (h == __epi_control_v1_t_get_hash()) return EPI_MSG_CONTROL;
  if (h == __epi_reply_v1_t_get_hash()) return EPI_MSG_REPLY;
  if (version) *version = 0;
  return EPI_MSG_UNKNOWN;
}

int epi_msg_kind_version(epi_msg_kind k) { return k == EPI_MSG_PROFILE ? 3 : 2; }

const char *epi_msg_kind_name(epi_msg_kind k)
{
  static const char *const names[] = {"?", "epi.state_t", "epi.params_t", "epi.profile_t",
                                      "epi.control_t", "epi.reply_t"};
  return (unsigned)k < sizeof names / sizeof names[0] ? names[k] : "?";
}
