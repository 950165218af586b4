/* test_control_resend.c - io/control_resend.h: a control request goes out again, byte for
 * byte, every EPI_CONTROL_RESEND_S seconds until it is answered or its deadline passes, and
 * an outbox that is full refuses a new request with a reason.  One process, memq://, and
 * the test's own clock (no sleeping). */
#include <stdlib.h>
#include <string.h>

#include "control_client.h"
#include "control_resend.h"
#include "testlib.h"

#define MAXGOT 64

typedef struct {
  int n;
  int len[MAXGOT];
  unsigned char *bytes[MAXGOT];
} inbox;

static void on_control(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
  inbox *b = user;
  (void)channel;
  if (b->n >= MAXGOT) return;
  b->bytes[b->n] = malloc(rb->data_size);
  memcpy(b->bytes[b->n], rb->data, rb->data_size);
  b->len[b->n++] = (int)rb->data_size;
}

/* Handles what memq queued; the number of messages received since `before`. */
static int drain(lcm_t *lcm, const inbox *b, int before)
{
  while (lcm_handle_timeout(lcm, 0) > 0) {
  }
  return b->n - before;
}

static int same_bytes(const inbox *b, int i, int k)
{
  return b->len[i] == b->len[k] && !memcmp(b->bytes[i], b->bytes[k], (size_t)b->len[i]);
}

int main(void)
{
  lcm_t *lcm = lcm_create("memq://");
  if (!lcm) return CHECK(0, "memq:// opens"), testlib_summary();
  inbox b = {0};
  lcm_subscription_t *s = lcm_subscribe(lcm, "T_CONTROL", on_control, &b);
  lcm_subscription_set_queue_capacity(s, MAXGOT);

  epi_control_outbox o;
  epi_control_outbox_init(&o, "T_CONTROL");
  char err[200] = "";
  epi_control_t q;
  epi_control_request(&q, "set", "params.K", "run-a", "", "test_client");
  q.value = "2.5";
  const double t0 = 100.0;

  /* sent at once; not again before a second has passed, then again every second */
  CHECK(epi_control_outbox_send(&o, lcm, &q, t0, 5.0, err, sizeof err) == 0, "send: %s", err);
  CHECK_EQ_INT(drain(lcm, &b, 0), 1, "the request goes out at once");
  CHECK(epi_control_outbox_awaits(&o, q.request_id), "it awaits its reply");
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 0.99), 0, "nothing resent before 1 s");
  CHECK_EQ_INT(drain(lcm, &b, 1), 0, "nothing published before 1 s");
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 1.0), 1, "resent at 1 s");
  CHECK_EQ_INT(drain(lcm, &b, 1), 1, "one message at 1 s");
  CHECK(same_bytes(&b, 0, 1), "the resend is the same bytes (sim_node matches it as a repeat)");
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 1.5), 0, "not again within its second");
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 2.2), 1, "again after another second");
  CHECK_EQ_INT(drain(lcm, &b, 2), 1, "one more message");
  CHECK(same_bytes(&b, 0, 2), "the second resend is the same bytes too");
  epi_control_t back;
  CHECK(b.n >= 3 && epi_control_t_decode(b.bytes[2], 0, b.len[2], &back) == b.len[2] &&
            back.request_id == q.request_id && !strcmp(back.value, "2.5"),
        "a resend decodes to the request");
  if (b.n >= 3) epi_control_t_decode_cleanup(&back);

  /* answered: never again */
  CHECK_EQ_INT(epi_control_outbox_answered(&o, q.request_id), 1, "the reply was awaited");
  CHECK_EQ_INT(epi_control_outbox_answered(&o, q.request_id), 0, "a second reply is not");
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 3.5), 0, "answered: not resent");
  CHECK_EQ_INT(drain(lcm, &b, 3), 0, "answered: nothing published");

  /* unanswered: given up at its deadline */
  epi_control_t q2;
  epi_control_request(&q2, "get", "", "run-a", "", "test_client");
  CHECK(epi_control_outbox_send(&o, lcm, &q2, t0, 2.5, err, sizeof err) == 0, "send 2: %s", err);
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 1.0), 1, "request 2 resent at 1 s");
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 2.0), 1, "request 2 resent at 2 s");
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 2.5), 0, "not at its deadline");
  CHECK(!epi_control_outbox_awaits(&o, q2.request_id), "given up at its deadline");
  CHECK_EQ_INT(o.expired, 1, "counted as expired");
  CHECK_EQ_INT(o.sent, 2, "two requests sent");
  CHECK_EQ_INT(o.resent, 4, "four resends in all");

  /* full: a request more is refused with the reason, the others are kept */
  int64_t first_id = 0;
  for (int i = 0; i < EPI_CONTROL_OUTBOX_LEN; i++) {
    epi_control_request(&q2, "get", "run.id", "run-a", "", "test_client");
    if (!i) first_id = q2.request_id;
    CHECK(epi_control_outbox_send(&o, lcm, &q2, t0, 60.0, err, sizeof err) == 0,
          "fill %d: %s", i, err);
  }
  epi_control_request(&q2, "get", "run.id", "run-a", "", "test_client");
  CHECK(epi_control_outbox_send(&o, lcm, &q2, t0, 60.0, err, sizeof err) == -1,
        "a request more than the outbox holds is refused");
  CHECK(strstr(err, "await their replies") && strstr(err, "T_CONTROL"), "its reason: %s", err);
  CHECK(epi_control_outbox_awaits(&o, first_id), "the waiting requests are kept");
  int before = drain(lcm, &b, 0);
  CHECK_EQ_INT(epi_control_outbox_poll(&o, lcm, t0 + 1.0), EPI_CONTROL_OUTBOX_LEN,
               "every waiting request resent");
  CHECK_EQ_INT(drain(lcm, &b, before), EPI_CONTROL_OUTBOX_LEN, "and published");
  CHECK(epi_control_outbox_answered(&o, first_id) &&
            epi_control_outbox_send(&o, lcm, &q2, t0, 60.0, err, sizeof err) == 0,
        "a slot freed by a reply takes a request: %s", err);

  epi_control_outbox_clear(&o);
  CHECK(!epi_control_outbox_awaits(&o, q2.request_id), "cleared");
  for (int i = 0; i < b.n; i++) free(b.bytes[i]);
  lcm_destroy(lcm);
  return testlib_summary();
}
