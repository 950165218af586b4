/* log_writer.c - an LCM event log written with every write checked (see log_writer.h). */
#include "log_writer.h"

#include <errno.h>
#include <fcntl.h>
#include <lcm/eventlog.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

struct epi_log_writer {
  lcm_eventlog_t log; /* LCM's public struct around our own FILE: LCM writes the events */
  char *path;
  off_t good;         /* end of the last complete event */
  int64_t complete;   /* events before it */
  int failed;
};

char *epi_log_writer_url_path(const char *url)
{
  if (!url || strncmp(url, "file://", 7) != 0) return NULL;
  const char *p = url + 7, *q = strchr(p, '?');
  if (!q) return NULL; /* LCM's default mode is r */
  /* the query is key=value pairs separated by '&' */
  int write = 0;
  for (const char *a = q + 1; *a;) {
    size_t len = strcspn(a, "&");
    if (len == 6 && !strncmp(a, "mode=w", 6)) write = 1;
    else if (len > 5 && !strncmp(a, "mode=", 5)) write = 0;
    a += len + (a[len] == '&');
  }
  if (!write) return NULL;
  char *path = malloc((size_t)(q - p) + 1);
  if (path) {
    memcpy(path, p, (size_t)(q - p));
    path[q - p] = 0;
  }
  return path;
}

epi_log_writer *epi_log_writer_open(const char *path, char *err, size_t errlen)
{
  epi_log_writer *w = calloc(1, sizeof *w);
  if (w) w->path = strdup(path);
  if (!w || !w->path) {
    free(w);
    snprintf(err, errlen, "%s: out of memory", path);
    return NULL;
  }
  int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0 || !(w->log.f = fdopen(fd, "wb"))) {
    snprintf(err, errlen, "%s: cannot create the log: %s", path, strerror(errno));
    if (fd >= 0) close(fd);
    free(w->path);
    free(w);
    return NULL;
  }
  return w;
}

int epi_log_writer_write(epi_log_writer *w, const char *channel, const void *data, size_t n,
                         int64_t timestamp, char *err, size_t errlen)
{
  if (w->failed) {
    snprintf(err, errlen, "%s: the log failed before; nothing more is written", w->path);
    return -1;
  }
  size_t cl = strlen(channel);
  if (n > INT32_MAX || cl > 255) {
    snprintf(err, errlen, "%s: event %lld on %s: %zu bytes do not fit an LCM event", w->path,
             (long long)w->log.eventcount, channel, n);
    return -1;
  }
  lcm_eventlog_event_t ev = {w->complete, timestamp, (int32_t)cl, (int32_t)n, (char *)channel,
                             (void *)data};
  /* a buffered write fails late: flush every event, so the failure is this event's */
  errno = 0;
  int bad = lcm_eventlog_write_event(&w->log, &ev) != 0;
  if (!bad) bad = fflush(w->log.f) != 0;
  if (bad) {
    int e = errno ? errno : EIO;
    w->failed = 1;
    /* cut the partial event off: the file stays a valid log of the complete ones */
    clearerr(w->log.f);
    int cut = ftruncate(fileno(w->log.f), w->good);
    snprintf(err, errlen, "%s: writing event %lld (%zu bytes on %s) failed: %s; the log holds "
             "the %lld complete events before it%s", w->path, (long long)w->complete, n,
             channel, strerror(e), (long long)w->complete,
             cut ? " (and a partial one: it could not be cut off)" : "");
    return -1;
  }
  w->good = ftello(w->log.f);
  w->complete++;
  return 0;
}

int64_t epi_log_writer_events(const epi_log_writer *w) { return w->complete; }

int epi_log_writer_close(epi_log_writer *w, char *err, size_t errlen)
{
  if (!w) return 0;
  int rc = 0;
  const char *step = NULL;
  int e = 0;
  if (fflush(w->log.f) != 0) step = "write", e = errno;
  else if (fsync(fileno(w->log.f)) != 0) step = "fsync", e = errno;
  if (fclose(w->log.f) != 0 && !step) step = "close", e = errno;
  if (step) {
    snprintf(err, errlen, "%s: %s of the log failed: %s", w->path, step, strerror(e));
    rc = -1;
  }
  free(w->path);
  free(w);
  return rc;
}
