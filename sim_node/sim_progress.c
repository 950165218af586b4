/* sim_progress.c - progress lines on stderr, every run.progress_every seconds of wall time
 * (not every N cycles, so that the rate of lines does not depend on the tissue size). */
#include "sim_progress.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void sim_progress_init(sim_progress *p, const sim_run *r, double every_s)
{
  memset(p, 0, sizeof *p);
  p->every = every_s;
  p->t0 = p->t_last = now_s();
  p->cycle_last = r->cycle;
  p->stats_last = r->stats;
}

static void line(sim_progress *p, const sim_run *r, double t, const char *tag)
{
  double dt = t - p->t_last;
  int64_t dc = r->cycle - p->cycle_last;
  fprintf(stderr, "sim_node: %s%scycle %lld/%ld  %.1f cycles/s  accepted:", tag, *tag ? " " : "",
          (long long)r->cycle, r->cfg.run.cycles, dt > 0 ? (double)dc / dt : 0.0);
  for (int k = 0; k < EPI_NMOVES; k++) {
    uint64_t att = r->stats.attempted[k] - p->stats_last.attempted[k];
    uint64_t acc = r->stats.accepted[k] - p->stats_last.accepted[k];
    fprintf(stderr, " %s %.4f", epi_move_name((epi_move_kind)k),
            att ? (double)acc / (double)att : 0.0);
  }
  fprintf(stderr, "  E %.10g", sim_run_energy(r));
  if (r->cycle < r->cfg.run.anneal_cycles) fprintf(stderr, "  annealing: chi %.4g", sim_run_chi(r));
  fputc('\n', stderr);
  p->t_last = t;
  p->cycle_last = r->cycle;
  p->stats_last = r->stats;
}

void sim_progress_tick(sim_progress *p, const sim_run *r)
{
  if (p->every <= 0) return;
  double t = now_s();
  if (t - p->t_last >= p->every) line(p, r, t, "");
}

void sim_progress_final(sim_progress *p, const sim_run *r)
{
  /* totals over the whole run */
  p->t_last = p->t0;
  p->cycle_last = 0;
  memset(&p->stats_last, 0, sizeof p->stats_last);
  line(p, r, now_s(), "done:");
}
