/* bench_mc - cost of the apical Monte Carlo on confluent monolayers.
 *
 * For 10^3 .. 10^6 cells: MC attempts per second and ns per attempt of the full move mix
 * (displacement, formation, removal), of displacements alone, and of a minimal hand-written
 * displacement kernel on the same mesh (reference: same energy, same minimum image, no
 * validity checks, no move mix, no statistics); peak memory per cell.
 *
 * Also the cost of displacement proposals at vertices taken in memory order against uniformly
 * random ones (the memory-access share of an attempt), and the number of distinct cache
 * lines an attempt reads.
 *
 * Goals (issue 2): ns/attempt flat within 20% from 10^3 to 10^5 and at most 2x the 10^3 figure
 * at 10^6; displacement within 2x of the reference kernel; under 1 KB per cell.
 *
 * The move mix is also timed in blocked order (run.mc_order: blocked, mc.h), an order of
 * attempts that keeps them within cache-sized blocks of the tissue.
 *
 * Every size is k x k copies of one relaxed 32 x 32 tissue (relaxed_base below).  The
 * ratio to 10^3 is measured in alternating blocks (interleaved_ratio): this host's speed
 * drifts by tens of percent within minutes.
 *
 *   bench_mc [max_cells]     (default 1100000: all four sizes)
 *   bench_mc --profile displacement|mix CYCLES [COPIES]
 *       only CYCLES cycles of that move set on the 9216-cell tissue (COPIES x COPIES copies of
 *       the base: 3; 1 is 10^3 cells, 10 is 10^5), inside profile_run, for
 *       `valgrind --tool=callgrind --toggle-collect=profile_run` (instruction, branch and cache
 *       counts per attempt, which do not depend on the host's load: docs/performance.md)
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "energy.h"
#include "mc.h"
#include "rng.h"
#include "scene.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* CPU time of this process: on a host whose other tenants take most of the cores for
 * minutes, wall time per attempt varies 10x while CPU time stays within tens of percent;
 * the goals below are judged on both and the CPU figure decides. */
static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static size_t mesh_bytes(const epi_mesh *m)
{
  size_t v = m->nv_cap * (2 * sizeof(double) + sizeof(epi_vertex_cells));
  size_t c = m->nc * (sizeof(epi_cell) + EPI_MAX_SIDES * sizeof(epi_ring_slot));
  return v + c;
}

/* The reference: the leanest displacement Metropolis on this mesh (its layout, mesh.h) we
 * can write.  It moves the mesh's vertices but keeps its energies in a copy of the cell
 * records. */
typedef struct {
  size_t nv, nc;
  double *xy;
  const epi_vertex_cells *vc;
  const epi_ring_slot *ring; /* 16 per cell */
  epi_cell *cell;            /* ring length and energy */
  double lx, ly, J, K, lambda, a0, dr, chi;
} ref_mesh;

static double ref_cell_energy(const ref_mesh *r, int32_t c, int32_t v, double vx, double vy)
{
  const int n = r->cell[c].n;
  const epi_ring_slot *ring = r->ring + 16 * c;
  double x[16], y[16];
  for (int k = 0; k < n; k++) {
    int32_t u = ring[k].v;
    double px = (u == v) ? vx : r->xy[2 * u], py = (u == v) ? vy : r->xy[2 * u + 1];
    double dx = px - vx, dy = py - vy;
    dx -= r->lx * nearbyint(dx / r->lx);
    dy -= r->ly * nearbyint(dy / r->ly);
    x[k] = dx;
    y[k] = dy;
  }
  double a2 = 0, sl = 0, sl2 = 0;
  for (int k = 0; k < n; k++) {
    int k1 = (k + 1 == n) ? 0 : k + 1;
    a2 += x[k] * y[k1] - x[k1] * y[k];
    double ex = x[k1] - x[k], ey = y[k1] - y[k], l2 = ex * ex + ey * ey;
    sl2 += l2;
    if (ring[k].nbr >= 0) sl += sqrt(l2);
  }
  double da = 0.5 * a2 - r->a0;
  return -r->J * sl + r->K * sl2 + r->lambda * da * da;
}

static long ref_run(ref_mesh *r, gsl_rng *rng, long attempts)
{
  long acc = 0;
  double enew[8];
  for (long t = 0; t < attempts; t++) {
    int32_t v = (int32_t)gsl_rng_uniform_int(rng, r->nv);
    double d = r->dr * gsl_rng_uniform(rng), th = 2 * M_PI * gsl_rng_uniform(rng);
    double nx = r->xy[2 * v] + d * cos(th), ny = r->xy[2 * v + 1] + d * sin(th);
    double dE = 0;
    const epi_vertex_cells *vc = &r->vc[v];
    for (int q = 0; q < vc->n; q++) {
      int32_t c = vc->cell[q];
      enew[q] = ref_cell_energy(r, c, v, nx, ny);
      dE += enew[q] - r->cell[c].energy;
    }
    if (dE > 0 && gsl_rng_uniform(rng) >= exp(-dE / r->chi)) continue;
    r->xy[2 * v] = nx - r->lx * floor(nx / r->lx);
    r->xy[2 * v + 1] = ny - r->ly * floor(ny / r->ly);
    for (int q = 0; q < vc->n; q++) r->cell[vc->cell[q]].energy = enew[q];
    acc++;
  }
  return acc;
}

/* ns per attempt (wall; CPU into *cpu_ns unless NULL) of about `attempts` attempts of the
 * model's move mix on m. */
static double time_mix_cpu(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng,
                           long attempts, double *cpu_ns)
{
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  int cycles = (int)(attempts / (long)m->nv);
  if (cycles < 1) cycles = 1;
  double t0 = now(), c0 = cpu_now();
  for (int k = 0; k < cycles; k++) epi_mc_cycle(m, p, o, rng, &st);
  const double n = (double)(st.attempted[0] + st.attempted[1] + st.attempted[2]);
  if (cpu_ns) *cpu_ns = 1e9 * (cpu_now() - c0) / n;
  return 1e9 * (now() - t0) / n;
}

static double time_mix(epi_mesh *m, const epi_params *p, const epi_mc_opts *o, gsl_rng *rng,
                       long attempts)
{
  return time_mix_cpu(m, p, o, rng, attempts, NULL);
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Every size is measured in the same state: a relaxed 32 x 32 tissue (2000 cycles from
 * the square lattice, past its transient of many junction formations and removals), tiled
 * k x k times (epi_mesh_tile), so that the local structure, the acceptance rates and the
 * rate of topological changes do not depend on the size; only the memory does. */
#define BASE_SIDE 32
#define BASE_CYCLES 2000

static epi_mesh *relaxed_base(const epi_params *p, const epi_mc_opts *o, gsl_rng *rng)
{
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_CONFLUENT;
  sc.nx = sc.ny = BASE_SIDE;
  char err[256];
  epi_mesh *m = epi_scene_build(&sc, p, err, sizeof err);
  if (!m) {
    fprintf(stderr, "bench_mc: %s\n", err);
    exit(1);
  }
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  for (int k = 0; k < BASE_CYCLES; k++) {
    epi_mc_cycle(m, p, o, rng, &st);
    if ((k + 1) % EPI_MESH_REORDER_EVERY == 0) epi_mesh_reorder_vertices(m);
  }
  return m;
}

/* k x k copies of the base, vertices in cell order (as sim_node keeps them, every
 * EPI_MESH_REORDER_EVERY cycles). */
static epi_mesh *tiled_tissue(const epi_mesh *base, int k, const epi_params *p)
{
  epi_mesh *m = epi_mesh_tile(base, k, k);
  if (!m || epi_mesh_reorder_vertices(m) != EPI_OK) {
    fprintf(stderr, "bench_mc: out of memory for %d x %d copies of the base tissue\n", k, k);
    exit(1);
  }
  epi_mesh_cache_refresh(m, p);
  return m;
}

/* Distinct 64-byte lines an attempt at v reads from the mesh arrays: its position and cell
 * list, its cells' records and first ring lines, their ring vertices' positions; for a
 * junction removal also those of the other end (the memory traffic that the prefetching
 * in model/mc.c has to hide).  Averaged over uniformly random vertices. */
typedef struct {
  uintptr_t line[256];
  int n;
} line_set;

static void line_touch(line_set *s, const void *p)
{
  const uintptr_t l = (uintptr_t)p >> 6;
  for (int i = 0; i < s->n; i++)
    if (s->line[i] == l) return;
  if (s->n < 256) s->line[s->n++] = l;
}

static void line_touch_vertex(line_set *s, const epi_mesh *m, int32_t v)
{
  line_touch(s, &m->vxy[2 * v]);
  line_touch(s, &m->vcells[v]);
  const epi_vertex_cells *vc = &m->vcells[v];
  for (int q = 0; q < vc->n; q++) {
    const int32_t c = vc->cell[q];
    const epi_ring_slot *r = epi_mesh_ring(m, (size_t)c);
    line_touch(s, &m->cell[c]);
    for (int k = 0; k < m->cell[c].n; k++) {
      line_touch(s, &r[k]);
      line_touch(s, &m->vxy[2 * r[k].v]);
    }
  }
}

static void lines_per_attempt(const epi_mesh *m, gsl_rng *rng, double *displace, double *removal)
{
  const int n = 20000;
  double d = 0.0, r = 0.0;
  line_set s;
  for (int i = 0; i < n; i++) {
    int32_t v = (int32_t)gsl_rng_uniform_int(rng, m->nv), nb[EPI_MAX_VCELLS + 1];
    s.n = 0;
    line_touch_vertex(&s, m, v);
    d += s.n;
    int deg = epi_mesh_vertex_neighbours(m, v, nb);
    if (deg > 0) line_touch_vertex(&s, m, nb[gsl_rng_uniform_int(rng, (unsigned long)deg)]);
    r += s.n;
  }
  *displace = d / n;
  *removal = r / n;
}

/* This host's speed changes by up to 2x within minutes (other tenants), so the flatness
 * figures are measured against the 10^3 tissue in NPAIR alternating pairs of blocks: the
 * median of the pairs' ratios, and the ratio of the two series' minima (each the speed of
 * the calmest moment it saw). */
#define NPAIR 7
static void interleaved_ratio(epi_mesh *m, const epi_mc_opts *o, epi_mesh *small,
                              const epi_mc_opts *o_small, const epi_params *p, gsl_rng *rng,
                              double *median, double *of_min, double *cpu_median)
{
  double q[NPAIR], qc[NPAIR], a_min = INFINITY, b_min = INFINITY;
  for (int i = 0; i < NPAIR; i++) {
    double ac, bc;
    double a = time_mix_cpu(small, p, o_small, rng, 1000000, &ac);
    double b = time_mix_cpu(m, p, o, rng, 1000000, &bc);
    q[i] = b / a;
    qc[i] = bc / ac;
    a_min = fmin(a_min, a);
    b_min = fmin(b_min, b);
  }
  qsort(q, NPAIR, sizeof q[0], cmp_double);
  qsort(qc, NPAIR, sizeof qc[0], cmp_double);
  *median = q[NPAIR / 2];
  *of_min = b_min / a_min;
  if (cpu_median) *cpu_median = qc[NPAIR / 2];
}

/* ---- the goals of issue 13 ---------------------------------------------------------------- */

static void goal_line(const char *what, double wall, double cpu, double goal)
{
  printf("  goal: %-44s wall %5.2f  cpu %5.2f  (goal <= %.2f): %s\n", what, wall, cpu, goal,
         cpu <= goal ? "met" : "not met");
}

#ifdef EPI_MCLIMIT
/* goal_line with the ratio of the blocks' minima too (goals_floor): met when both the
 * median ratio (CPU) and the minima's meet the goal. */
static void goal_line_minima(const char *what, double wall, double cpu, double minima,
                             double goal)
{
  printf("  goal: %-44s wall %5.2f  cpu %5.2f  minima %5.2f  (goal <= %.2f): %s\n", what, wall,
         cpu, minima, goal, cpu <= goal && minima <= goal ? "met" : "not met");
}

/* The ratio of the fastest half-block to the fastest floor block (CPU), printed beside the
 * goal and not deciding it: when the host's speed alternates within a block (the halves
 * before and after the floor then differ by tens of percent), the block means mix fast and
 * slow phases, and the fastest of each side is the steadiest reading of the two codes' cost
 * at the host's usual speed (a run at 20:29 UTC on 2026-12-15: median 1.70, minima 2.36,
 * fastest halves 2.05, while an even run gave 1.95 and 2.04). */
static void fastest_line(const char *what, double fastest, double goal)
{
  printf("        %-44s fastest halves / fastest floor block %5.2f (goal <= %.2f, not deciding)\n",
         what, fastest, goal);
}

/* One block of the floor kernel prog, ../shared/anchors/mclimit.c built by CMake with
 * -DUSE_GSL (and -DPREFETCH for EPI_MCLIMIT_PREFETCH; not copied into the tree): a run of it
 * at n cells (three repetitions of ~2 x 10^6 attempts); its median wall and CPU ns per
 * attempt.  Returns 0, or -1 if it did not run. */
static int floor_block(const char *prog, long n, double *wall, double *cpu)
{
  char cmd[1200], line[1024];
  snprintf(cmd, sizeof cmd, "'%s' %ld", prog, n);
  FILE *f = popen(cmd, "r");
  if (!f) return -1;
  int got = 0;
  while (fgets(line, sizeof line, f)) {
    long nn;
    int nx, ny;
    double r1, r2, r3;
    if (line[0] != '#' &&
        sscanf(line, "%ld %d %d %lf %lf %lf | %lf %lf", &nn, &nx, &ny, &r1, &r2, &r3, wall, cpu) == 8)
      got = 1;
  }
  return (pclose(f) == 0 && got) ? 0 : -1;
}

/* At 10^4 cells: displacements alone and the move mix against the floor, in NALT alternating
 * blocks, each the engine's half-block (displacement, mix), the floor, the other half-block:
 * the engine's figure of a block is the mean of the halves before and after its floor run,
 * so that a host speed drifting during the block (the floor's run takes ~4.5 s: mclimit
 * cannot be run shorter) weighs on both sides alike; the medians of the blocks' ratios, and
 * the ratio of the blocks' minima (CPU).  The minima guard against a host whose speed alternates with a period
 * near a block's length: the slow phases may fall on the floor's blocks more often than on
 * the engine's (a run at 18:15 UTC on 2026-12-15 had the floor at 80.6-116.3 ns and the
 * median ratio at 1.54, the minima's at 2.15).  "met" needs both. */
#define NALT 5
static void goals_floor(const epi_mesh *base)
{
  epi_params p;
  epi_params_set_defaults(&p);
  gsl_rng *rng = gsl_rng_alloc(epi_rng_kind_type(EPI_RNG_DEFAULT));
  gsl_rng_set(rng, 3);
  epi_mc_opts o, od;
  epi_mc_opts_set_defaults(&o);
  od = o;
  od.weight[EPI_MOVE_SPLIT] = od.weight[EPI_MOVE_COLLAPSE] = 0.0;
  epi_mesh *m = tiled_tissue(base, 3, &p); /* 9216 cells */
  double rd[NALT], rdc[NALT], rm[NALT], rmc[NALT], fw[NALT], fc[NALT];
  double min_f = INFINITY, min_d = INFINITY, min_m = INFINITY; /* CPU ns per attempt */
  double min_dh = INFINITY, min_mh = INFINITY; /* the fastest halves, CPU */
  for (int i = 0; i < NALT; i++) {
    double dc1, mc1, dc2, mc2;
    const double d1 = time_mix_cpu(m, &p, &od, rng, 1500000, &dc1);
    const double x1 = time_mix_cpu(m, &p, &o, rng, 1500000, &mc1);
    if (floor_block(EPI_MCLIMIT, 10000, &fw[i], &fc[i])) {
      printf("bench_mc: the floor kernel %s did not run: no floor goals\n", EPI_MCLIMIT);
      epi_mesh_free(m);
      gsl_rng_free(rng);
      return;
    }
    const double d2 = time_mix_cpu(m, &p, &od, rng, 1500000, &dc2);
    const double x2 = time_mix_cpu(m, &p, &o, rng, 1500000, &mc2);
    /* the halves have the same number of cycles: their mean is the block's figure */
    const double d = 0.5 * (d1 + d2), dc = 0.5 * (dc1 + dc2);
    const double x = 0.5 * (x1 + x2), mc = 0.5 * (mc1 + mc2);
    rd[i] = d / fw[i], rdc[i] = dc / fc[i], rm[i] = x / fw[i], rmc[i] = mc / fc[i];
    min_f = fc[i] < min_f ? fc[i] : min_f;
    min_d = dc < min_d ? dc : min_d;
    min_m = mc < min_m ? mc : min_m;
    min_dh = fmin(min_dh, fmin(dc1, dc2));
    min_mh = fmin(min_mh, fmin(mc1, mc2));
    printf("  block %d: floor %6.1f ns (cpu %6.1f)  displacement %6.1f (cpu %6.1f: %6.1f before, "
           "%6.1f after)  mix %6.1f (cpu %6.1f: %6.1f, %6.1f)\n",
           i + 1, fw[i], fc[i], d, dc, dc1, dc2, x, mc, mc1, mc2);
    fflush(stdout);
  }
  qsort(rd, NALT, sizeof rd[0], cmp_double);
  qsort(rdc, NALT, sizeof rdc[0], cmp_double);
  qsort(rm, NALT, sizeof rm[0], cmp_double);
  qsort(rmc, NALT, sizeof rmc[0], cmp_double);
  goal_line_minima("10^4 cells: displacement / floor", rd[NALT / 2], rdc[NALT / 2],
                   min_d / min_f, 1.5);
  goal_line_minima("10^4 cells: move mix / floor", rm[NALT / 2], rmc[NALT / 2], min_m / min_f,
                   2.0);
  fastest_line("10^4 cells: displacement / floor", min_dh / min_f, 1.5);
  fastest_line("10^4 cells: move mix / floor", min_mh / min_f, 2.0);
  epi_mesh_free(m);
  gsl_rng_free(rng);
}

#ifdef EPI_MCLIMIT_PREFETCH
/* The host's own flatness in these minutes: the floor kernel with its software prefetch (8
 * moves ahead) at 10^3 cells, at n, and at 10^3 again, CPU time, n against the mean of the
 * two 10^3 runs; and the engine's flatness (measured just before) against it.  Information
 * beside the goal, not deciding it: on 2026-12-15 the same engine binary read 1.17-1.56 at
 * 10^5 and 1.69-2.55 at 10^6 within 45 minutes, and the prefetching floor's 10^6 / 10^3
 * read 1.45-2.25 (docs/performance.md, branch s9-flat). */
static void floor_flatness_line(const char *what, long n, double flat_cpu)
{
  double w, c0, c1, c2;
  if (floor_block(EPI_MCLIMIT_PREFETCH, 1000, &w, &c0) ||
      floor_block(EPI_MCLIMIT_PREFETCH, n, &w, &c1) ||
      floor_block(EPI_MCLIMIT_PREFETCH, 1000, &w, &c2)) {
    printf("bench_mc: the floor kernel %s did not run: no floor flatness\n", EPI_MCLIMIT_PREFETCH);
    return;
  }
  const double ff = c1 / (0.5 * (c0 + c2));
  printf("        %-44s floor (prefetching) at %ld / at 1000 cells: cpu %5.2f (%.1f / %.1f, %.1f "
         "ns); mix's ratio / floor's %5.2f (not deciding)\n",
         what, n, ff, c1, c0, c2, flat_cpu / ff);
}
#endif
#endif

static void bench_size(const epi_mesh *base, int copies, int with_ref, epi_mesh *small)
{
  epi_params p;
  epi_params_set_defaults(&p);
  gsl_rng *rng = gsl_rng_alloc(epi_rng_kind_type(EPI_RNG_DEFAULT));
  gsl_rng_set(rng, 1);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mesh *m = tiled_tissue(base, copies, &p);
  double t0;

  const long target = 4000000; /* attempts per measurement */
  const double ns_mix = time_mix(m, &p, &o, rng, target);

  epi_mc_opts od = o;
  od.weight[EPI_MOVE_SPLIT] = od.weight[EPI_MOVE_COLLAPSE] = 0.0;
  const double ns_disp = time_mix(m, &p, &od, rng, target);
  const long att_disp = target;
  /* before the reference kernel, which leaves the mesh's cached energies stale */
  double flat = 1.0, flat_min = 1.0;
  double flat_cpu = 1.0;
  if (small) interleaved_ratio(m, &o, small, &o, &p, rng, &flat, &flat_min, &flat_cpu);
  /* the same move mix in blocked order (epi_mc_order), against the 10^3 tissue in the
   * model's uniform order */
  epi_mc_opts ob = o;
  ob.order = EPI_MC_ORDER_BLOCKED;
  const double ns_blocked = time_mix(m, &p, &ob, rng, target);
  double flat_b = 1.0, flat_b_min = 1.0;
  if (small) interleaved_ratio(m, &ob, small, &o, &p, rng, &flat_b, &flat_b_min, NULL);
  printf("%9zu cells %9zu vertices: mix %7.1f ns/attempt (%5.2f M/s)  displacement %7.1f ns",
         m->nc, m->nv, ns_mix, 1e3 / ns_mix, ns_disp);
  if (with_ref) {
    ref_mesh r = {m->nv, m->nc, m->vxy, m->vcells, m->ring, NULL,
                  m->box.lx, m->box.ly, p.J, p.K, p.lambda, p.a0, p.dr, p.chi};
    r.cell = aligned_alloc(sizeof *r.cell, m->nc * sizeof *r.cell);
    memcpy(r.cell, m->cell, m->nc * sizeof *r.cell);
    t0 = now();
    ref_run(&r, rng, att_disp);
    double ns_ref = 1e9 * (now() - t0) / att_disp;
    printf("  reference %7.1f ns  ratio %.2f", ns_ref, ns_disp / ns_ref);
    free(r.cell);
    epi_mesh_cache_refresh(m, &p); /* the kernel moved vertices without updating the cache */
  }
  /* The same displacement proposals (evaluated, not applied) at vertices in memory order
   * and at uniformly random vertices: the difference is the cost of the memory accesses. */
  {
    epi_proposal pr;
    const long n = 2000000;
    long valid = 0;
    t0 = now();
    for (long k = 0; k < n; k++)
      valid += epi_mc_propose(m, &p, &o, EPI_MOVE_DISPLACE, (int32_t)(k % (long)m->nv), rng, &pr) == 0;
    double t_seq = now() - t0;
    t0 = now();
    for (long k = 0; k < n; k++)
      valid += epi_mc_propose(m, &p, &o, EPI_MOVE_DISPLACE,
                              (int32_t)gsl_rng_uniform_int(rng, m->nv), rng, &pr) == 0;
    double t_rnd = now() - t0;
    printf("  proposals: in order %6.1f ns, random %6.1f ns", 1e9 * t_seq / n, 1e9 * t_rnd / n);
    if (valid == 0) printf(" (none valid!)");
  }
  if (small) printf("  mix / mix at 10^3, interleaved: median %.2f, of minima %.2f", flat, flat_min);
  printf("  blocked order: mix %7.1f ns", ns_blocked);
  if (small) printf(" (/ mix at 10^3: median %.2f, of minima %.2f)", flat_b, flat_b_min);
  double lines_d, lines_r;
  lines_per_attempt(m, rng, &lines_d, &lines_r);
  printf("  lines read: displacement %.1f, removal %.1f", lines_d, lines_r);
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  printf("  mesh %4.0f B/cell  peak RSS %6.1f MB (%4.0f B/cell)\n",
         (double)mesh_bytes(m) / m->nc, ru.ru_maxrss / 1024.0, ru.ru_maxrss * 1024.0 / m->nc);
  /* goals: uniform order flat from 10^3 (<= 1.25x at 10^5, <= 2x at 10^6); <= 400 B/cell */
  if (small && m->nc > 50000) {
    const double goal = m->nc > 500000 ? 2.0 : 1.25;
    char what[64];
    snprintf(what, sizeof what, "%zu cells: mix / mix at 10^3 (uniform)", m->nc);
    goal_line(what, flat, flat_cpu, goal);
#ifdef EPI_MCLIMIT_PREFETCH
    floor_flatness_line(what, m->nc > 500000 ? 1000000 : 100000, flat_cpu);
#endif
  }
  printf("  goal: %-44s %5.0f B/cell (goal <= 400): %s\n", "mesh memory", (double)mesh_bytes(m) / m->nc,
         mesh_bytes(m) <= 400 * m->nc ? "met" : "not met");
  fflush(stdout);
  gsl_rng_free(rng);
  epi_mesh_free(m);
}

/* The profiled part of --profile (not inlined: callgrind's --toggle-collect names it). */
__attribute__((noinline)) static void profile_run(epi_mesh *m, const epi_params *p,
                                                  const epi_mc_opts *o, gsl_rng *rng, int cycles,
                                                  epi_mc_stats *st)
{
  for (int k = 0; k < cycles; k++) epi_mc_cycle(m, p, o, rng, st);
}

/* --profile on the relaxed base tissue (as main's); p: the defaults, o: the default table;
 * what: "displacement" or "mix". */
static void profile(const epi_mesh *base, const epi_params *p, epi_mc_opts o, const char *what,
                   int cycles, int copies)
{
  const int disp = !strcmp(what, "displacement");
  epi_mesh *m = tiled_tissue(base, copies, p);
  if (disp) o.weight[EPI_MOVE_SPLIT] = o.weight[EPI_MOVE_COLLAPSE] = 0.0;
  gsl_rng *rng = gsl_rng_alloc(epi_rng_kind_type(EPI_RNG_DEFAULT));
  gsl_rng_set(rng, 3);
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  const double c0 = cpu_now();
  profile_run(m, p, &o, rng, cycles, &st);
  const double n = (double)(st.attempted[0] + st.attempted[1] + st.attempted[2]);
  printf("bench_mc --profile %s: %zu cells, %.0f attempts in profile_run, %.1f ns/attempt (CPU)\n",
         what, m->nc, n, 1e9 * (cpu_now() - c0) / n);
  epi_mesh_free(m);
  gsl_rng_free(rng);
}

/* argv's integer `s` named `what`, within [lo, hi]; else a message naming it and -1. */
static long arg_long(const char *s, const char *what, long lo, long hi)
{
  char *end;
  errno = 0;
  const long x = strtol(s, &end, 10);
  if (errno || end == s || *end || x < lo || x > hi) {
    fprintf(stderr, "bench_mc: %s '%s': an integer from %ld to %ld is allowed\n", what, s, lo,
            hi);
    return -1;
  }
  return x;
}

int main(int argc, char **argv)
{
  static const char usage[] = "bench_mc: usage: bench_mc [max_cells] | bench_mc --profile "
                              "displacement|mix CYCLES [COPIES] (CYCLES >= 1, COPIES 1..32, "
                              "default 3)\n";
  const int prof = argc > 1 && !strcmp(argv[1], "--profile");
  long cycles = 0, ncopies = 3, max_cells = 1100000;
  if (prof) {
    if (argc < 4 || argc > 5) {
      fputs(usage, stderr);
      return 2;
    }
    if (strcmp(argv[2], "displacement") && strcmp(argv[2], "mix")) {
      fprintf(stderr, "bench_mc: move set '%s': displacement or mix is allowed\n", argv[2]);
      return 2;
    }
    cycles = arg_long(argv[3], "CYCLES", 1, INT_MAX);
    if (argc == 5) ncopies = arg_long(argv[4], "COPIES", 1, 32);
    if (cycles < 0 || ncopies < 0) return 2;
  } else if (argc > 2) {
    fputs(usage, stderr);
    return 2;
  } else if (argc == 2 && (max_cells = arg_long(argv[1], "max_cells", 1, LONG_MAX)) < 0) {
    return 2;
  }
  const int copies[] = {1, 3, 10, 32}; /* 1024, 9216, 102400, 1048576 cells */
  epi_params p;
  epi_params_set_defaults(&p);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  gsl_rng *rng = gsl_rng_alloc(epi_rng_kind_type(EPI_RNG_DEFAULT));
  gsl_rng_set(rng, 2);
  epi_mesh *base = relaxed_base(&p, &o, rng);
  if (prof) {
    profile(base, &p, o, argv[2], (int)cycles, (int)ncopies);
    epi_mesh_free(base);
    gsl_rng_free(rng);
    return 0;
  }
  printf("bench_mc: confluent periodic monolayer, K=0.45 J=0.375, 1/3 of each move; k x k "
         "copies of a %d x %d tissue relaxed for %d cycles\n", BASE_SIDE, BASE_SIDE, BASE_CYCLES);
  epi_mesh *small = tiled_tissue(base, 1, &p); /* the yardstick of flatness */
#ifdef EPI_MCLIMIT
  if (max_cells >= 9216) goals_floor(base);
#else
  printf("bench_mc: built without ../shared/anchors/mclimit.c: no floor goals\n");
#endif
  for (int i = 0; i < 4; i++) {
    long cells = (long)copies[i] * copies[i] * BASE_SIDE * BASE_SIDE;
    if (cells <= max_cells) bench_size(base, copies[i], 1, i ? small : NULL);
  }
  epi_mesh_free(small);
  epi_mesh_free(base);
  gsl_rng_free(rng);
  return 0;
}
