/* udpm_buffer.c - will a message fit in a udpm subscriber's receive buffer (udpm_buffer.h). */
#include "udpm_buffer.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long read_proc_long(const char *path)
{
  FILE *f = fopen(path, "r");
  long v = -1;
  if (f) {
    if (fscanf(f, "%ld", &v) != 1) v = -1;
    fclose(f);
  }
  return v;
}

long epi_udpm_recv_buffer(const char *url, long *requested, long *rmem_max)
{
  *requested = *rmem_max = -1;
  if (url && *url && strncmp(url, "udpm://", 7) != 0) return 0;
  *rmem_max = read_proc_long("/proc/sys/net/core/rmem_max");
  const char *q = url ? strstr(url, "recv_buf_size=") : NULL;
  *requested = q ? strtol(q + strlen("recv_buf_size="), NULL, 10)
                 : read_proc_long("/proc/sys/net/core/rmem_default");
  if (*rmem_max < 0 || *requested < 0) return -1;
  return *requested < *rmem_max ? *requested : *rmem_max;
}

/* n bytes as a person reads them: kB below 1 MB (a 7 kB buffer is not "0.0 MB") */
static const char *human(double n, char *buf, size_t len)
{
  if (n >= 1048576.0) snprintf(buf, len, "%.1f MB", n / 1048576.0);
  else snprintf(buf, len, "%.1f kB", n / 1024.0);
  return buf;
}

/* The warning for a message of msg_bytes over a buffer of buf bytes (req, max as
 * epi_udpm_recv_buffer gives them). */
static void warning(const char *url, size_t msg_bytes, long buf, long req, long max,
                    const char *what, char *msg, size_t len)
{
  char a[32], b[32];
  snprintf(msg, len,
           "a %s message is %s (%zu bytes), more than the %s receive buffer a udpm subscriber "
           "gets here (asked: %ld bytes%s, net.core.rmem_max %ld): subscribers (analysis_node, "
           "lcm-logger) will lose whole messages.  Instead: analyse in this process "
           "(sim_node --with-analysis DIR --record PATH, or scripts/launch --in-process: STATE "
           "then stays off the bus, PROFILE goes on it), write a log (--lcm-url "
           "'file://PATH?mode=w', or --record PATH) and analyse it afterwards, publish less "
           "(run.publish_every, substrate.contours), or raise net.core.rmem_max outside the "
           "namespace and recv_buf_size in the URL (docs/throughput.md)",
           what, human((double)msg_bytes, a, sizeof a), msg_bytes, human((double)buf, b, sizeof b),
           req, url && strstr(url, "recv_buf_size=") ? " (recv_buf_size)" : " (rmem_default)",
           max);
}

int epi_udpm_check_message(const char *url, size_t msg_bytes, const char *what, char *msg,
                           size_t len)
{
  long req, max;
  long buf = epi_udpm_recv_buffer(url, &req, &max);
  if (buf <= 0 || msg_bytes <= (size_t)buf) return 0;
  warning(url, msg_bytes, buf, req, max, what, msg, len);
  return 1;
}

void epi_udpm_watch_init(epi_udpm_watch *w, const char *url)
{
  memset(w, 0, sizeof *w);
  w->url = url;
  w->buffer = epi_udpm_recv_buffer(url, &w->requested, &w->rmem_max);
}

int epi_udpm_watch_check(epi_udpm_watch *w, size_t msg_bytes, const char *what, char *msg,
                         size_t len)
{
  if (w->buffer <= 0 || w->warned) return 0;
  if (w->checked++ == 0) w->first_bytes = msg_bytes;
  if (msg_bytes <= (size_t)w->buffer) return 0;
  w->warned = 1;
  warning(w->url, msg_bytes, w->buffer, w->requested, w->rmem_max, what, msg, len);
  return 1;
}
