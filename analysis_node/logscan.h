/* logscan.h - strict check of an LCM event log before it is replayed.
 *
 * LCM's own reader silently skips anything between sync words and stops at the first short
 * read, so a damaged log would be analysed as if it were merely shorter.  This scanner
 * walks the framing (sync word 0xEDA1DA01, event number, timestamp, channel length, data
 * length, channel, data; the event number itself is not checked, LCM ignores it) and reports the first event that is not well formed, with its
 * index and byte offset, so the caller can analyse exactly the valid prefix and say so.
 */
#ifndef EPI_LOGSCAN_H
#define EPI_LOGSCAN_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
  int64_t events;      /* well-formed events before the first problem (or in all) */
  int64_t bytes;       /* bytes they span */
  int ok;              /* 1: the whole file is well formed */
  int64_t bad_event;   /* index of the first bad event (== events) */
  int64_t bad_offset;  /* byte offset where it starts */
  char reason[256];    /* what is wrong there */
} epi_logscan;

/* Scan path; returns 0 when the scan ran (see s->ok), -1 when the file cannot be opened
 * (reason set). */
int epi_logscan_file(const char *path, epi_logscan *s);

#endif
