/* bench_publish_rate - highest loss-free STATE publish rate over LCM (docs/throughput.md).
 *
 *   bench_publish_rate CELLS RATE SECONDS [URL]
 *
 * Builds a confluent scene of about CELLS cells, encodes its state message once, and
 * publishes it RATE times per second for SECONDS on <EPI_>STATE with consecutive sequence
 * numbers, while a forked subscriber process (queue capacity 100000, like analysis_node)
 * decodes every message and counts sequence gaps.  Prints one line: cells, bytes per
 * message, rate asked, rate achieved, received, dropped.  Run it inside a private network
 * namespace (scripts/throughput does).
 */
#include <lcm/lcm.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "config.h"
#include "epi_state_t.h"
#include "scene.h"
#include "state_msg.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct {
  long received, dropped, bad;
  int64_t last;
} counts;

static void on_state(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
  counts *c = user;
  epi_state_t m;
  if (epi_state_t_decode(rb->data, 0, (int)rb->data_size, &m) < 0) {
    c->bad++;
    return;
  }
  if (c->received && m.seq > c->last + 1) c->dropped += m.seq - c->last - 1;
  c->last = m.seq;
  c->received++;
  epi_state_t_decode_cleanup(&m);
}

static volatile sig_atomic_t done;
static void on_term(int s) { done = s; }

int main(int argc, char **argv)
{
  if (argc < 4) {
    fprintf(stderr, "usage: bench_publish_rate CELLS RATE SECONDS [URL]\n");
    return 2;
  }
  int cells = atoi(argv[1]);
  double rate = atof(argv[2]), secs = atof(argv[3]);
  const char *url = argc > 4 ? argv[4] : NULL;
  int side = (int)lround(sqrt((double)cells));
  if (side < 3) side = 3;
  epi_config cfg;
  char err[512];
  epi_config_init(&cfg);
  cfg.scene.kind = EPI_SCENE_CONFLUENT;
  cfg.scene.nx = cfg.scene.ny = side;
  epi_mesh *m = epi_scene_build(&cfg.scene, &cfg.params, err, sizeof err);
  if (!m) return fprintf(stderr, "%s\n", err), 1;

  int pipefd[2];
  if (pipe(pipefd)) return 1;
  pid_t child = fork();
  if (child == 0) {
    lcm_t *l = lcm_create(url);
    counts c = {0};
    signal(SIGTERM, on_term);
    lcm_subscription_t *s = lcm_subscribe(l, "EPI_STATE", on_state, &c);
    lcm_subscription_set_queue_capacity(s, 100000);
    if (write(pipefd[1], "r", 1) != 1) _exit(1);
    double quiet_since = now_s();
    while (!done || now_s() - quiet_since < 0.5) {
      if (lcm_handle_timeout(l, 50) > 0) quiet_since = now_s();
      else if (done) break;
    }
    if (write(pipefd[1], &c, sizeof c) != sizeof c) _exit(1);
    _exit(0);
  }
  char ready;
  if (read(pipefd[0], &ready, 1) != 1) return 1;
  usleep(200000);
  lcm_t *l = lcm_create(url);
  epi_state_t msg;
  epi_state_msg_fill(&msg, m, NULL, 0, "bench", 0, 0, 0, 0.0);
  int len = epi_state_t_encoded_size(&msg);
  long n = (long)(rate * secs), sent = 0;
  double t0 = now_s();
  for (long i = 0; i < n; i++) {
    double due = t0 + (double)i / rate, t = now_s();
    if (due > t) usleep((useconds_t)((due - t) * 1e6));
    msg.seq = i;
    if (epi_state_t_publish(l, "EPI_STATE", &msg) == 0) sent++;
  }
  double t1 = now_s();
  usleep(300000);
  kill(child, SIGTERM);
  counts c = {0};
  if (read(pipefd[0], &c, sizeof c) != sizeof c) c.received = -1;
  waitpid(child, NULL, 0);
  /* drops at the end of the run are gaps nobody sees: count what never arrived */
  long lost = sent - c.received;
  printf("cells %zu bytes %d rate %.0f achieved %.1f sent %ld received %ld lost %ld\n", m->nc,
         len, rate, sent / (t1 - t0), sent, c.received, lost);
  epi_state_msg_release(&msg);
  epi_mesh_free(m);
  lcm_destroy(l);
  return 0;
}
