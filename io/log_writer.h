/* log_writer.h - an LCM event log written with every write checked.
 *
 * LCM 1.3.1's file:// provider ignores write errors (lcm_publish still returns 0), so a
 * batch run on a full disk used to stop logging silently and exit 0.  This writer produces
 * the same file - events through LCM's own lcm_eventlog_write_event, so lcm-logplayer,
 * lcm_eventlog_read_next_event and file://PATH?mode=r read it - but owns the FILE: every
 * event is flushed and checked, the end is fsync'ed and fclose'd and checked too.  After a
 * failed write the file is cut back to the last complete event, so what it holds stays a
 * valid log, and the error names the path, the event and strerror(errno).
 */
#ifndef EPI_LOG_WRITER_H
#define EPI_LOG_WRITER_H

#include <stddef.h>
#include <stdint.h>

typedef struct epi_log_writer epi_log_writer;

/* The path of a URL that opens a log for writing: "file://PATH?...mode=w...".  Returns a
 * malloc'ed PATH, or NULL for any other URL (NULL included). */
char *epi_log_writer_url_path(const char *url);

/* Create (truncate) the log at path.  NULL with a message on failure. */
epi_log_writer *epi_log_writer_open(const char *path, char *err, size_t errlen);

/* Append one event (timestamp: microseconds since the epoch, as LCM's provider stamps it).
 * 0, or -1 with a message; after a failure the writer refuses further events and the file
 * holds the complete events before the failed one. */
int epi_log_writer_write(epi_log_writer *w, const char *channel, const void *data, size_t n,
                         int64_t timestamp, char *err, size_t errlen);

/* Events written completely so far. */
int64_t epi_log_writer_events(const epi_log_writer *w);

/* fsync and fclose, checked, and free.  0, or -1 with a message (w is freed either way;
 * NULL is a no-op returning 0). */
int epi_log_writer_close(epi_log_writer *w, char *err, size_t errlen);

#endif
