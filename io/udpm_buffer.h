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

#endif
