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
  p->cycle0 = p->cycle_last = r->cycle;
  p->stats_last = r->stats;
}

/* speed over the cycles since the last line (cycles_timed, in this process), the MC's
 * statistics over the cycles since stats_last (dc) */
static void line(sim_progress *p, const sim_run *r, double t, int64_t cycles_timed,
                 const char *tag)
{
  double dt = t - p->t_last;
  int64_t dc = r->cycle - p->cycle_last;
  fprintf(stderr, "sim_node: %s%scycle %lld/%ld  %.1f cycles/s  accepted:", tag, *tag ? " " : "",
          (long long)r->cycle, r->cfg.run.cycles, dt > 0 ? (double)cycles_timed / dt : 0.0);
  for (int k = 0; k < EPI_NMOVES; k++) {
    uint64_t att = r->stats.attempted[k] - p->stats_last.attempted[k];
    uint64_t acc = r->stats.accepted[k] - p->stats_last.accepted[k];
    fprintf(stderr, " %s %.4f", epi_move_name((epi_move_kind)k),
            att ? (double)acc / (double)att : 0.0);
  }
  /* remodelling over the interval: junction removals and T1s (model/mc_t1.c) per cell
   * per 1000 cycles, the rates summary.yaml reports over its window */
  const double per = dc > 0 ? 1000.0 / ((double)dc * (double)r->mesh->nc) : 0.0;
  fprintf(stderr, "  per cell per 1000 cycles: removals %.3g T1 %.3g",
          per * (double)(r->stats.accepted[EPI_MOVE_COLLAPSE] -
                         p->stats_last.accepted[EPI_MOVE_COLLAPSE]),
          per * (double)(r->stats.t1 - p->stats_last.t1));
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
  if (t - p->t_last >= p->every) line(p, r, t, r->cycle - p->cycle_last, "");
}

void sim_progress_final(sim_progress *p, const sim_run *r)
{
  /* totals over the whole run (the statistics of a resumed run include the cycles before
   * its checkpoint); the speed is this process's */
  p->t_last = p->t0;
  p->cycle_last = 0;
  memset(&p->stats_last, 0, sizeof p->stats_last);
  line(p, r, now_s(), r->cycle - p->cycle0, "done:");
}
