/* udpm_buffer.h - will a message fit in the receive buffer of a udpm:// subscriber here?
 *
 * LCM's udpm provider asks for SO_RCVBUF = the URL's recv_buf_size (else the kernel's
 * net.core.rmem_default), and the kernel caps the request at net.core.rmem_max (read-only
 * inside a network namespace).  A message is a burst of datagrams; one larger than the
 * buffer overflows it whenever the subscriber's receive thread is not scheduled in time,
 * and LCM then loses the whole message (issue 15: 12 MB states at 10^5 cells, 4 MB buffer).
 */
#ifndef EPI_UDPM_BUFFER_H
#define EPI_UDPM_BUFFER_H

#include <stddef.h>

/* The buffer a subscriber to url gets on this host, in bytes: 0 when url is not udpm://
 * (NULL or "" is LCM's default, udpm); -1 when /proc/sys/net/core cannot be read. */
long epi_udpm_recv_buffer(const char *url, long *requested, long *rmem_max);

/* When a message of msg_bytes would not fit in the buffer of a udpm subscriber to url: 1
 * and a warning (what, the sizes, what to do instead) in msg; else 0. */
int epi_udpm_check_message(const char *url, size_t msg_bytes, const char *what, char *msg,
                           size_t len);

/* The messages of one publisher over a run: a tissue's STATE grows as it remodels (the
 * vertices and ring entries that splits add: a confluent 8 x 8 sheet's first state is 6507
 * bytes, the one 10 cycles later 7851), so the first message's size does not tell whether
 * a later one fits.  Each message is checked against the buffer read once at the start,
 * and the warning is given once, at the first message larger than it. */
typedef struct {
  const char *url;            /* borrowed */
  long buffer;                /* epi_udpm_recv_buffer (<= 0: nothing to check) */
  long requested, rmem_max;
  size_t first_bytes;         /* the first message checked */
  long checked;               /* messages checked */
  int warned;
} epi_udpm_watch;

void epi_udpm_watch_init(epi_udpm_watch *w, const char *url);
/* 1 and the warning in msg (as epi_udpm_check_message) when msg_bytes is the first message
 * of the run larger than the buffer; else 0 (also for every message after the warning). */
int epi_udpm_watch_check(epi_udpm_watch *w, size_t msg_bytes, const char *what, char *msg,
                         size_t len);

#endif
