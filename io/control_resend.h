/* control_resend.h - control requests sent again until their reply arrives.
 *
 * A request on <prefix>CONTROL or its reply on <prefix>REPLY can be lost: UDP multicast
 * drops datagrams when a socket's buffer or a subscription's queue is full, which happens
 * under load.  sim_node answers a request it has already carried out (the same request id
 * from the same client) with its first reply and does not carry it out twice
 * (sim_node/sim_control.h), so sending the same bytes again is safe.  Every client of the
 * control channel (simctl, analysis_node's `get` when it starts late, view_node's controls)
 * keeps its requests in an outbox: the request goes out at once, then again every
 * EPI_CONTROL_RESEND_S seconds until its reply is marked as answered or its deadline
 * passes.  The clock is the caller's (seconds, monotonic: epi_control_clock_s), so a test
 * can drive it.
 */
#ifndef EPI_CONTROL_RESEND_H
#define EPI_CONTROL_RESEND_H

#include <lcm/lcm.h>
#include <stddef.h>
#include <stdint.h>

#include "epi_control_t.h"

#define EPI_CONTROL_RESEND_S 1.0
#define EPI_CONTROL_OUTBOX_LEN 16 /* requests awaiting a reply at once */

typedef struct {
  int64_t request_id; /* 0: a free slot */
  double next_s;      /* when it goes out again */
  double deadline_s;  /* when it is given up */
  void *bytes;        /* its encoding, sent again as it was */
  int len;
} epi_control_outgoing;

typedef struct {
  char channel[128];
  epi_control_outgoing q[EPI_CONTROL_OUTBOX_LEN];
  int64_t sent, resent, expired; /* counts, for the clients' reports */
} epi_control_outbox;

/* Seconds on CLOCK_MONOTONIC. */
double epi_control_clock_s(void);

/* An empty outbox for requests on `channel` (copied). */
void epi_control_outbox_init(epi_control_outbox *o, const char *channel);

/* Frees the kept encodings; the outbox is empty after. */
void epi_control_outbox_clear(epi_control_outbox *o);

/* Encodes q, publishes it and keeps it until it is answered or now_s + timeout_s.
 * 0; -1 with err set when q cannot be encoded, LCM refuses to publish it, or
 * EPI_CONTROL_OUTBOX_LEN requests already await their replies. */
int epi_control_outbox_send(epi_control_outbox *o, lcm_t *lcm, const epi_control_t *q,
                            double now_s, double timeout_s, char *err, size_t errlen);

/* The reply to request_id arrived: it is not sent again.  1 when it was awaited, else 0. */
int epi_control_outbox_answered(epi_control_outbox *o, int64_t request_id);

/* Sends again each request whose time has come and gives up those past their deadline
 * (counted in `expired`).  The number sent again, or -1 when LCM refused one (it stays and
 * is tried at the next poll). */
int epi_control_outbox_poll(epi_control_outbox *o, lcm_t *lcm, double now_s);

/* Whether request_id still awaits its reply. */
int epi_control_outbox_awaits(const epi_control_outbox *o, int64_t request_id);

#endif
