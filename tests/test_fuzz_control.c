/* test_fuzz_control.c - issue 5, item 6: 10^4 malformed or random messages on every channel
 * neither crash nor stall sim_node (private network namespace).
 *
 * While a run of 20000 cycles is up, the test publishes 10^4 messages (half while it is
 * paused, half while it steps: a run this small can end before a flood does, and a request
 * after the end gets no reply): random bytes of
 * random length; the right type fingerprint followed by random bytes; real control_t
 * encodings with flipped bytes, truncated, or with a string length made negative / huge /
 * unterminated; and well-formed requests with random text (unknown commands, random keys
 * and values, other run ids) - on CONTROL mostly, and on STATE, PARAMS and REPLY too.
 * After the first half, sim_node still answers a request (and a request received twice
 * byte for byte is answered twice with the same reply, carried out once); it then finishes with status 0 in bounded time, published every state with
 * consecutive sequence numbers (its --record log), counted the malformed
 * messages, and its parameters never changed (revision 0 throughout); analysis_node, fed
 * the same garbage on STATE/PARAMS, is still alive at the end, exits with 0 or 3 (3 = "the
 * input had errors") and analysed every state of the run but those it counted as dropped.
 * What sim_node published is read from its own --record log, not from lcm-logger: under
 * load the logger lost datagrams of the flood (2000 of 2001 states; 27 once, without the
 * kernel counting a drop), which made the test flaky although sim_node had sent them all.
 */
#include <stdint.h>

#include "epi_control_t.h"
#include "epi_params_t.h"
#include "epi_reply_t.h"
#include "epi_state_t.h"
#include "netns_util.h"
#include "testlib.h"
#include "epi_control_v1_t.h"
#include "wire_check.h"

#define NMSG 10000

static uint64_t rs = 88172645463325252ull;
static uint64_t rnd(void)
{
  rs ^= rs << 13;
  rs ^= rs >> 7;
  rs ^= rs << 17;
  return rs;
}

/* the replies to one request id: how many, and their seq (a repeat answered again keeps
 * the first reply's seq; carried out again, it would have the next one) */
typedef struct {
  int64_t want;
  int n;
  int64_t seq[8];
} replies;

static void on_reply(const lcm_recv_buf_t *rbuf, const char *channel, const epi_reply_t *r,
                     void *user)
{
  (void)rbuf;
  (void)channel;
  replies *rp = user;
  if (r->request_id == rp->want && rp->n < 8) rp->seq[rp->n++] = r->seq;
}

/* A well-formed request to the run after a flood (simctl), and the same request twice. */
static void ask_after_flood(const char *B, lcm_t *lcm, const epi_control_t *base, char *cmd,
                            size_t cmdlen, char *out, size_t outlen)
{
  /* and one well-formed request to the run, answered after all that */
  snprintf(cmd, cmdlen, "'%s/simctl' --run-id FUZZ --timeout 5 get params.K 2>&1", B);
  int crc = netns_run(cmd, out, outlen);
  CHECK(crc == 0 && strstr(out, "revision 0"), "the run answers after the fuzz: %s", out);

  /* the same request twice, byte for byte (a client resending after a lost reply): two
   * replies, the second the first again (same seq), the request carried out once */
  replies rp = {0};
  epi_control_t again = *base;
  again.run_id = "FUZZ";
  again.client = "fuzz-again";
  again.command = "get";
  again.name = "params.K";
  again.value = "";
  again.request_id = 424242;
  rp.want = again.request_id;
  epi_reply_t_subscription_t *rsub = epi_reply_t_subscribe(lcm, "EPI_REPLY", on_reply, &rp);
  epi_control_t_publish(lcm, "EPI_CONTROL", &again);
  for (int k = 0; k < 50 && rp.n < 1; k++) lcm_handle_timeout(lcm, 100);
  epi_control_t_publish(lcm, "EPI_CONTROL", &again);
  for (int k = 0; k < 50 && rp.n < 2; k++) lcm_handle_timeout(lcm, 100);
  epi_reply_t_unsubscribe(lcm, rsub);
  CHECK(rp.n == 2 && rp.seq[0] == rp.seq[1],
        "a request received twice is answered twice with the same reply (%d replies, seq %lld, %lld)",
        rp.n, (long long)(rp.n > 0 ? rp.seq[0] : -1), (long long)(rp.n > 1 ? rp.seq[1] : -1));
}

static void put_be64(unsigned char *p, int64_t v)
{
  for (int i = 7; i >= 0; i--, v >>= 8) p[i] = (unsigned char)(v & 0xff);
}

static const char *words[] = {"set", "get", "step", "checkpoint", "frob", "", "params.K",
                              "params.nope", "scene.nx", "cells.1.K", "-1", "nan", "1e308",
                              "run.cycles", "\x01\x02", "OTHER"};

typedef struct {
  int n, bad_rev, back;
  int64_t last_seq, missing;
} seen;

static void on_state(const lcm_eventlog_event_t *ev, void *user)
{
  seen *s = user;
  epi_state_t m;
  /* the log holds the fuzzer's garbage STATE messages too: check before decoding */
  if (epi_wire_check(ev->data, (size_t)ev->datalen, __epi_state_t_get_hash(),
                     epi_wire_layout_state, NULL, 0) ||
      epi_state_t_decode(ev->data, 0, ev->datalen, &m) < 0)
    return;
  if (!strcmp(m.run_id, "FUZZ")) {
    if (s->n && m.seq > s->last_seq + 1) s->missing += m.seq - s->last_seq - 1;
    if (s->n && m.seq <= s->last_seq) s->back++;
    s->bad_rev += m.param_revision != 0;
    s->last_seq = m.seq;
    s->n++;
  }
  epi_state_t_decode_cleanup(&m);
}

int main(int argc, char **argv)
{
  const char *B = getenv("EPI_BUILD_DIR"), *S = getenv("EPI_SOURCE_DIR");
  if (!B || !S) return fprintf(stderr, "FAIL: EPI_BUILD_DIR / EPI_SOURCE_DIR not set\n"), 1;
  netns_enter(argc, argv);
  char T[128], log[200], simerr[200], anerr[200], cfg[300], sim[300], an[300], outdir[200];
  snprintf(T, sizeof T, "/tmp/test_fuzz.%d", (int)getpid());
  mkdir(T, 0777);
  snprintf(log, sizeof log, "%s/run.lcmlog", T);
  snprintf(simerr, sizeof simerr, "%s/sim.err", T);
  snprintf(anerr, sizeof anerr, "%s/an.err", T);
  snprintf(outdir, sizeof outdir, "%s/an", T);
  snprintf(cfg, sizeof cfg, "%s/config/island.yaml", S);
  snprintf(sim, sizeof sim, "%s/sim_node", B);
  snprintf(an, sizeof an, "%s/analysis_node", B);

  char *aargv[] = {an, "--run-id", "FUZZ", "--out", outdir, "--publish-every", "0", NULL};
  pid_t anp = netns_spawn(aargv, anerr);
  netns_wait_text(anerr, "listening on", 5);
  usleep(300000);
  /* the configuration's remodelling protocol off (anneal, sampling window): this test is
   * about the bus, and analysis_node must take every state */
  char *sargv[] = {sim, cfg, "--set", "scene.radius=4", "--cycles", "20000", "--set",
                   "run.publish_every=10", "--set", "run.id=FUZZ", "--set",
                   "run.progress_every=0", "--set", "run.anneal_cycles=0", "--set",
                   "run.sample_from=0", "--paused", "--record", log, NULL};
  double t0 = netns_now();
  pid_t simp = netns_spawn(sargv, simerr);

  lcm_t *lcm = lcm_create(NETNS_URL);
  if (!CHECK(lcm != NULL, "lcm_create")) return testlib_summary();
  /* a real request to mutate (addressed to another run: if a mutation still decodes, it is
   * ignored or refused, never a change of the run) */
  epi_control_t base = {0, "OTHER", "", 1, 7, "fuzz", "set", "params.K", "0.3", 0, ""};
  unsigned char enc[512];
  int elen = epi_control_t_encode(enc, 0, sizeof enc, &base);
  const char *chans[] = {"EPI_CONTROL", "EPI_CONTROL", "EPI_CONTROL", "EPI_CONTROL",
                         "EPI_STATE", "EPI_PARAMS", "EPI_REPLY"};
  /* v1 control bytes are read too (io/msg_decode.h): fuzz that path as well */
  const int64_t hashes[] = {__epi_control_t_get_hash(), __epi_control_t_get_hash(),
                            __epi_control_t_get_hash(), __epi_control_v1_t_get_hash(),
                            __epi_state_t_get_hash(), __epi_params_t_get_hash(),
                            __epi_reply_t_get_hash()};
  int sent = 0;
  char cmd[600], out[4096];
  for (int i = 0; i < NMSG; i++) {
    if (i == NMSG / 2) { /* the first half to a paused run; answered, then it steps */
      ask_after_flood(B, lcm, &base, cmd, sizeof cmd, out, sizeof out);
      snprintf(cmd, sizeof cmd, "'%s/simctl' --run-id FUZZ --timeout 5 resume 2>&1", B);
      CHECK(netns_run(cmd, out, sizeof out) == 0, "the run resumes after half the flood: %s", out);
    }
    int ch = (int)(rnd() % 7);
    unsigned char buf[600];
    int len = 0;
    switch (rnd() % 5) {
    case 0: /* random bytes */
      len = (int)(rnd() % 400);
      for (int k = 0; k < len; k++) buf[k] = (unsigned char)rnd();
      break;
    case 1: /* right fingerprint, random body */
      len = 8 + (int)(rnd() % 400);
      put_be64(buf, hashes[ch]);
      for (int k = 8; k < len; k++) buf[k] = (unsigned char)rnd();
      break;
    case 2: { /* a real control encoding, damaged */
      memcpy(buf, enc, (size_t)elen);
      len = elen;
      int kind = (int)(rnd() % 4);
      if (kind == 0) len = (int)(rnd() % (unsigned)elen); /* truncated */
      else if (kind == 1)
        for (int f = 0; f < 3; f++) buf[rnd() % (unsigned)elen] ^= (unsigned char)(1u << (rnd() % 8));
      else if (kind == 2) { /* the run_id string length (after fingerprint and utime) */
        const int32_t bad[] = {-1, -2147483647, 0, 0x7fffffff, 100000};
        int32_t v = bad[rnd() % 5];
        for (int b = 0; b < 4; b++) buf[16 + b] = (unsigned char)(v >> (24 - 8 * b));
      } else { /* strip a terminating NUL */
        for (int k = elen - 1; k > 8; k--)
          if (buf[k] == 0 && rnd() % 3 == 0) { buf[k] = 'x'; break; }
      }
      break;
    }
    default: { /* well-formed, random text */
      epi_control_t q = base;
      q.run_id = rnd() % 4 ? "OTHER" : "NOTFUZZ";
      q.command = (char *)words[rnd() % 16];
      q.name = (char *)words[rnd() % 16];
      q.value = (char *)words[rnd() % 16];
      q.count = (int64_t)rnd();
      len = epi_control_t_encode(buf, 0, sizeof buf, &q);
      ch = 0;
      break;
    }
    }
    if (len < 0) len = 0;
    if (lcm_publish(lcm, chans[ch], buf, (unsigned)len) == 0) sent++;
    if (i % 100 == 99) usleep(20000); /* about 5000 per second: a flood, not a socket overrun */
  }
  CHECK(sent == NMSG, "%d of %d fuzz messages published", sent, NMSG);

  int rc = netns_wait(simp, 60);
  double dt = netns_now() - t0;
  CHECK_EQ_INT(rc, 0, "sim_node survives and finishes (status; -1 = killed after 60 s)");
  testlib_note("run with fuzz took %.2f s", dt);
  usleep(500000);
  int st, arc;
  if (waitpid(anp, &st, WNOHANG) == anp) {
    arc = WIFEXITED(st) ? WEXITSTATUS(st) : -2 - WTERMSIG(st);
    CHECK(0, "analysis_node still alive after the garbage (it ended: status %d)", arc);
  } else {
    kill(anp, SIGTERM);
    arc = netns_wait(anp, 20);
  }
  CHECK(arc == 0 || arc == 3, "analysis_node exits 0 or 3 (got %d; < 0: crashed or hung)", arc);

  /* what sim_node published, as it published it (--record): no network in between */
  seen s = {0};
  netns_log_each(log, "EPI_STATE", on_state, &s);
  CHECK_EQ_INT(s.n, 2001, "states of the run published");
  CHECK_EQ_INT(s.missing + s.back, 0, "STATE sequence numbers consecutive");
  CHECK_EQ_INT(s.last_seq, 2000, "last state published has seq 2000");
  CHECK_EQ_INT(s.bad_rev, 0, "parameters never changed");

  FILE *f = fopen(simerr, "r");
  char line[600];
  long malformed = -1, other = -1, req = -1, refused = -1, repeats = -1;
  while (f && fgets(line, sizeof line, f))
    if (strstr(line, "control:"))
      sscanf(strstr(line, "control:"), "control: %ld requests (%ld refused), %ld malformed "
             "messages ignored, %ld for other runs ignored, %*d for other instances of this "
             "run ignored, %ld repeats", &req, &refused, &malformed, &other, &repeats);
  if (f) fclose(f);
  testlib_note("sim_node: %ld requests (%ld refused), %ld malformed, %ld for other runs", req,
               refused, malformed, other);
  CHECK(malformed > 1000, "malformed CONTROL messages counted (%ld)", malformed);
  CHECK(other > 100, "requests for other runs ignored (%ld)", other);
  CHECK(repeats >= 1, "sim_node counts the repeat it answered again (%ld repeats)", repeats);

  char sumf[300];
  snprintf(sumf, sizeof sumf, "%s/summary.yaml", outdir);
  f = fopen(sumf, "r");
  long analyzed = -1, dropped = -1;
  while (f && fgets(line, sizeof line, f)) {
    sscanf(line, "cycles_analyzed: %ld", &analyzed);
    sscanf(line, "dropped: %ld", &dropped);
  }
  if (f) fclose(f);
  /* over UDP under load a datagram can be lost; the analysis must then count it */
  testlib_note("analysis_node: %ld states analysed, %ld counted as dropped", analyzed, dropped);
  CHECK(dropped >= 0 && analyzed + dropped == 2001, "analysis_node analysed every state of the "
        "run but those it counted as dropped (%ld + %ld)", analyzed, dropped);
  lcm_destroy(lcm);
  testlib_scratch_done(T);
  return testlib_summary();
}
