/* control_resend.c - control requests sent again until their reply arrives
 * (control_resend.h). */
#include "control_resend.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double epi_control_clock_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void epi_control_outbox_init(epi_control_outbox *o, const char *channel)
{
  memset(o, 0, sizeof *o);
  snprintf(o->channel, sizeof o->channel, "%s", channel);
}

static void forget(epi_control_outgoing *g)
{
  free(g->bytes);
  memset(g, 0, sizeof *g);
}

void epi_control_outbox_clear(epi_control_outbox *o)
{
  for (int i = 0; i < EPI_CONTROL_OUTBOX_LEN; i++) forget(&o->q[i]);
}

int epi_control_outbox_send(epi_control_outbox *o, lcm_t *lcm, const epi_control_t *q,
                            double now_s, double timeout_s, char *err, size_t errlen)
{
  epi_control_outgoing *g = NULL;
  for (int i = 0; i < EPI_CONTROL_OUTBOX_LEN && !g; i++)
    if (!o->q[i].request_id) g = &o->q[i];
  if (!g) {
    snprintf(err, errlen, "%d requests on %s still await their replies: wait for one",
             EPI_CONTROL_OUTBOX_LEN, o->channel);
    return -1;
  }
  const int len = epi_control_t_encoded_size(q);
  void *bytes = len > 0 ? malloc((size_t)len) : NULL;
  if (!bytes || epi_control_t_encode(bytes, 0, len, q) != len) {
    free(bytes);
    snprintf(err, errlen, "cannot encode the request for %s", o->channel);
    return -1;
  }
  if (lcm_publish(lcm, o->channel, bytes, (unsigned)len) != 0) {
    free(bytes);
    snprintf(err, errlen, "cannot publish on %s", o->channel);
    return -1;
  }
  *g = (epi_control_outgoing){q->request_id, now_s + EPI_CONTROL_RESEND_S, now_s + timeout_s,
                              bytes, len};
  o->sent++;
  return 0;
}

int epi_control_outbox_answered(epi_control_outbox *o, int64_t request_id)
{
  for (int i = 0; i < EPI_CONTROL_OUTBOX_LEN; i++)
    if (request_id && o->q[i].request_id == request_id) {
      forget(&o->q[i]);
      return 1;
    }
  return 0;
}

int epi_control_outbox_awaits(const epi_control_outbox *o, int64_t request_id)
{
  for (int i = 0; i < EPI_CONTROL_OUTBOX_LEN; i++)
    if (request_id && o->q[i].request_id == request_id) return 1;
  return 0;
}

int epi_control_outbox_poll(epi_control_outbox *o, lcm_t *lcm, double now_s)
{
  int n = 0, failed = 0;
  for (int i = 0; i < EPI_CONTROL_OUTBOX_LEN; i++) {
    epi_control_outgoing *g = &o->q[i];
    if (!g->request_id) continue;
    if (now_s >= g->deadline_s) {
      forget(g);
      o->expired++;
      continue;
    }
    if (now_s < g->next_s) continue;
    if (lcm_publish(lcm, o->channel, g->bytes, (unsigned)g->len) != 0) {
      failed = 1;
      continue;
    }
    g->next_s = now_s + EPI_CONTROL_RESEND_S;
    o->resent++;
    n++;
  }
  return failed ? -1 : n;
}
