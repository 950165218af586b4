/* log_reader.h - read an LCM event log with LCM's own reader (lcm/eventlog.h), but strictly.
 *
 * lcm_eventlog_read_next_event() skips any bytes before the next sync word and returns NULL
 * both at the end of the file and at a damaged or truncated event, so a damaged log reads
 * as a shorter one.  This wrapper keeps the byte offset of every event and compares it with
 * where the previous one ended, so that skipped bytes and a short last event are reported
 * with their offset and event index instead of passing in silence.
 *
 * It also tells the project's message types apart by their fingerprint (the first eight
 * bytes of an LCM encoding), whatever the channel is called, today's and the version-1
 * ones of lcmtypes/legacy/ alike (io/msg_decode.h decodes both).
 *
 *   epi_log_reader *r = epi_log_reader_open(path, err, len);
 *   const lcm_eventlog_event_t *ev;
 *   while ((rc = epi_log_reader_next(r, &ev, err, len)) == 1) ...
 *   rc 0: clean end; -1: damage at epi_log_reader_offset(r) (err says what).
 */
#ifndef EPI_LOG_READER_H
#define EPI_LOG_READER_H

#include <lcm/eventlog.h>
#include <stddef.h>
#include <stdint.h>


typedef struct epi_log_reader epi_log_reader;

/* NULL with a message when the file cannot be opened. */
epi_log_reader *epi_log_reader_open(const char *path, char *err, size_t errlen);
void epi_log_reader_close(epi_log_reader *r);

/* The next event (valid until the next call): 1; 0 at a clean end of the file; -1 when
 * the bytes at the current offset are not a whole, well-formed event ("offset N (event
 * K): ..." in err). */
int epi_log_reader_next(epi_log_reader *r, const lcm_eventlog_event_t **ev, char *err,
                        size_t errlen);
/* Byte offset of the last event returned (or of the damage after -1), events read, and
 * the size of the file. */
int64_t epi_log_reader_offset(const epi_log_reader *r);
int64_t epi_log_reader_events(const epi_log_reader *r);
int64_t epi_log_reader_size(const epi_log_reader *r);

/* ---- message types ----------------------------------------------------------------------- */

typedef enum {
  EPI_MSG_UNKNOWN = 0,
  EPI_MSG_STATE,
  EPI_MSG_PARAMS,
  EPI_MSG_PROFILE,
  EPI_MSG_CONTROL,
  EPI_MSG_REPLY
} epi_msg_kind;

/* The kind of an encoding by its fingerprint, and (if version is not NULL) its version: 2
 * today's types (3 for profile_t, whose version 2 is lcmtypes/legacy/profile_v2_t.lcm), 1
 * those of lcmtypes/legacy/X_v1_t.lcm, 0 unknown.  Decode any with io/msg_decode.h. */
epi_msg_kind epi_msg_kind_of(const void *data, size_t len, int *version);
/* The version today's programs write of a kind (epi_msg_kind_of's numbering). */
int epi_msg_kind_version(epi_msg_kind k);
/* "epi.state_t", ... ("?" for unknown). */
const char *epi_msg_kind_name(epi_msg_kind k);

#endif
