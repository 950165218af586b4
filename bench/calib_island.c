/* calib_island - the calibration driver for gamma, rho, chi (issue 3, item 6;
 * docs/calibration.md).  Runs the island scene with the MC and the substrate layer, linked
 * directly against the model library (no LCM), and prints per-row profiles averaged over
 * states sampled every `every` cycles after `burn` cycles, with standard errors from 10
 * blocks of consecutive samples:
 *   Tr      outward traction F_p . r_hat (Eq. 25)        sigma  its cumulative sum (Eq. 26)
 *   off     |r_a - r_b|;  offn, offp: its |components| normal and parallel to r_hat;
 *   outb    (r_b - r_a) . r_hat (signed: > 0 when the basal side leads outwards)
 *   cos2    <cos 2 theta> of the apical long axis against r_hat (random: 0)
 *   T       junctional tension (analytic, Fig. 2a protocol), junction in its inner row
 * Definitions follow analysis_node (rows.h, tension.h).
 *
 * usage: calib_island [key=value ...]
 *   keys: radius (7) cycles (6000) burn (2000) every (20) seed (1) integrator (exact)
 *         anneal (0) anneal_chi (0.07) anneal_substrate (wait|run, wait)
 *         and any of gamma rho chi h0 s c J K A1 dt (defaults: model/params.c)
 * With anneal=N the run follows the remodelling protocol of sim_node (model/protocol.h,
 * the same function): chi falls from anneal_chi to chi over the first N cycles while the
 * basal layer waits (or runs); `burn` counts from cycle 0, so give burn > N.
 * summary line: "summary Tr1 Tr4/Tr1 off1 off4/off1 cos2_1 T_centre/T_edge"
 */
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "energy.h"
#include "mc.h"
#include "polygon_stats.h"
#include "protocol.h"
#include "rows.h"
#include "scene.h"
#include "substrate.h"
#include "tension.h"

enum { Q_TR, Q_OFF, Q_OFFN, Q_OFFP, Q_OUTB, Q_COS2, Q_T, NQ };
static const char *qname[NQ] = {"Tr", "off", "offn", "offp", "outb", "cos2", "T"};
#define MAXROWS 64

static int setd(const char *kv, const char *key, double *v)
{
  size_t n = strlen(key);
  if (strncmp(kv, key, n) || kv[n] != '=') return 0;
  char *end;
  *v = strtod(kv + n + 1, &end);
  if (*end) {
    fprintf(stderr, "calib_island: %s: not a number\n", kv);
    exit(2);
  }
  return 1;
}

int main(int argc, char **argv)
{
  epi_params p;
  epi_params_set_defaults(&p);
  double radius = 7, cycles = 6000, burn = 2000, every = 20, seed = 1;
  epi_integrator integ = EPI_INTEGRATOR_EXACT;
  double anneal = 0, anneal_chi = 0.07;
  epi_anneal_substrate anneal_sub = EPI_ANNEAL_SUBSTRATE_WAIT;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    double m = p.m;
    if (strncmp(a, "anneal_substrate=", 17) == 0) {
      if (!strcmp(a + 17, "wait")) anneal_sub = EPI_ANNEAL_SUBSTRATE_WAIT;
      else if (!strcmp(a + 17, "run")) anneal_sub = EPI_ANNEAL_SUBSTRATE_RUN;
      else {
        fprintf(stderr, "calib_island: anneal_substrate '%s': allowed are wait, run\n", a + 17);
        return 2;
      }
      continue;
    }
    if (strncmp(a, "integrator=", 11) == 0) {
      if (epi_integrator_parse(a + 11, &integ)) {
        fprintf(stderr, "calib_island: integrator '%s': allowed are euler, exact\n", a + 11);
        return 2;
      }
      continue;
    }
    if (setd(a, "radius", &radius) || setd(a, "cycles", &cycles) || setd(a, "burn", &burn) ||
        setd(a, "every", &every) || setd(a, "seed", &seed) || setd(a, "gamma", &p.gamma) ||
        setd(a, "rho", &p.rho) || setd(a, "chi", &p.chi) || setd(a, "h0", &p.h0) ||
        setd(a, "s", &p.s) || setd(a, "c", &p.c) || setd(a, "J", &p.J) || setd(a, "K", &p.K) ||
        setd(a, "A1", &p.A1) || setd(a, "dt", &p.dt) || setd(a, "anneal", &anneal) ||
        setd(a, "anneal_chi", &anneal_chi))
      continue;
    if (setd(a, "m", &m)) {
      p.m = (int)m;
      continue;
    }
    fprintf(stderr, "calib_island: unknown argument '%s' (see the header of bench/calib_island.c)\n", a);
    return 2;
  }
  char err[256];
  if (epi_substrate_check_params(&p, integ, err, sizeof err)) {
    fprintf(stderr, "calib_island: %s\n", err);
    return 2;
  }
  epi_scene sc;
  epi_scene_set_defaults(&sc);
  sc.kind = EPI_SCENE_ISLAND;
  sc.radius = (int)radius;
  epi_mesh *m = epi_scene_build(&sc, &p, err, sizeof err);
  if (!m) {
    fprintf(stderr, "calib_island: %s\n", err);
    return 1;
  }
  epi_mesh_basal_alloc(m);
  epi_mesh_cache_refresh(m, &p);
  epi_substrate *s = epi_substrate_alloc(m->nc, p.m);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, (unsigned long)seed);
  epi_mc_opts o;
  epi_mc_opts_set_defaults(&o);
  epi_mc_stats st = {{0}, {0}, {0}, 0, 0};
  epi_rows *rows = epi_rows_alloc(m->nc);
  size_t njcap = 4 * m->nc + 16;
  epi_junction *js = malloc(njcap * sizeof *js);
  int nsamp_max = (int)((cycles - burn) / every) + 1, ns = 0, nrows = 0;
  /* series[q][r][sample] */
  double *series = calloc((size_t)NQ * MAXROWS * nsamp_max, sizeof *series);
#define SER(q, r, k) series[((size_t)(q) * MAXROWS + (r)) * nsamp_max + (k)]
  double *qc = malloc(NQ * m->nc * sizeof *qc);
  epi_mc_stats st_burn = st;
  const epi_anneal an = {(long)anneal, anneal_chi, anneal_sub};
  for (long cyc = 1; cyc <= (long)cycles; cyc++) {
    if (epi_protocol_cycle(m, s, &p, &an, cyc - 1, &o, integ, rng, &st)) {
      fprintf(stderr, "calib_island: substrate step failed\n");
      return 1;
    }
    if (cyc == (long)burn) st_burn = st; /* the window's remodelling: from here */
    if (cyc <= (long)burn || (cyc - (long)burn) % (long)every || ns >= nsamp_max) continue;
    epi_rows_compute(rows, m);
    if (rows->nrows > nrows) nrows = rows->nrows > MAXROWS ? MAXROWS : rows->nrows;
    const double *fx = epi_substrate_traction_x(s), *fy = epi_substrate_traction_y(s);
    for (size_t c = 0; c < m->nc; c++) {
      double rx = rows->rx[c], ry = rows->ry[c];
      double dx = m->cell[c].ax - m->bx[c], dy = m->cell[c].ay - m->by[c];
      qc[Q_TR * m->nc + c] = fx[c] * rx + fy[c] * ry;
      qc[Q_OFF * m->nc + c] = hypot(dx, dy);
      qc[Q_OFFN * m->nc + c] = fabs(dx * rx + dy * ry);
      qc[Q_OFFP * m->nc + c] = fabs(-dx * ry + dy * rx);
      qc[Q_OUTB * m->nc + c] = -(dx * rx + dy * ry);
      double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES], c2, ac;
      int n = epi_mesh_cell_unwrap(m, c, x, y);
      if (rx == 0 && ry == 0) c2 = NAN;
      else epi_polygon_orientation(x, y, n, rx, ry, &c2, &ac);
      qc[Q_COS2 * m->nc + c] = c2;
    }
    double mean[MAXROWS];
    int cnt[MAXROWS];
    for (int q = 0; q < Q_T; q++) {
      for (int r = 0; r < MAXROWS; r++) mean[r] = NAN;
      epi_rows_mean(rows, qc + q * m->nc, mean, cnt);
      for (int r = 0; r < nrows; r++) SER(q, r, ns) = mean[r];
    }
    size_t nj = epi_mesh_junctions(m, NULL, 0);
    if (nj > njcap) {
      njcap = 2 * nj;
      js = realloc(js, njcap * sizeof *js);
    }
    epi_mesh_junctions(m, js, nj);
    double tsum[MAXROWS] = {0}, tcnt[MAXROWS] = {0};
    for (size_t i = 0; i < nj; i++) {
      double T;
      if (epi_tension_analytic(m, &p, &js[i], &T, NULL)) continue;
      int r1 = rows->row[js[i].c1], r2 = rows->row[js[i].c2], jr = r1 > r2 ? r1 : r2;
      if (jr >= 1 && jr <= nrows) {
        tsum[jr - 1] += T;
        tcnt[jr - 1] += 1;
      }
    }
    for (int r = 0; r < nrows; r++) SER(Q_T, r, ns) = tcnt[r] ? tsum[r] / tcnt[r] : NAN;
    ns++;
  }
  /* mean and blocked SEM per row (10 blocks; rows missing in a sample are skipped) */
  double M[NQ][MAXROWS], E[NQ][MAXROWS];
  for (int q = 0; q < NQ; q++)
    for (int r = 0; r < nrows; r++) {
      const int nb = 10, bl = ns / nb;
      double bm[10];
      int nbm = 0;
      double tot = 0;
      int nt = 0;
      for (int b = 0; b < nb && bl > 0; b++) {
        double sum = 0;
        int k = 0;
        for (int i = b * bl; i < (b + 1) * bl; i++)
          if (!isnan(SER(q, r, i))) sum += SER(q, r, i), k++;
        if (k) bm[nbm++] = sum / k, tot += sum, nt += k;
      }
      M[q][r] = nt ? tot / nt : NAN;
      E[q][r] = nbm > 1 ? gsl_stats_sd(bm, 1, nbm) / sqrt(nbm) : NAN;
    }
  printf("# calib_island radius=%d cells=%zu cycles=%ld burn=%ld every=%ld samples=%d seed=%ld "
         "integrator=%s anneal=%ld anneal_chi=%g anneal_substrate=%s\n# gamma=%g rho=%g chi=%g h0=%g s=%g c=%g J=%g K=%g A1=%g dt=%g m=%d\n",
         sc.radius, m->nc, (long)cycles, (long)burn, (long)every, ns, (long)seed,
         epi_integrator_name(integ), (long)anneal, anneal_chi, epi_anneal_substrate_name(anneal_sub),
         p.gamma, p.rho, p.chi, p.h0, p.s, p.c, p.J, p.K, p.A1, p.dt,
         p.m);
  printf("%-4s", "row");
  for (int q = 0; q < NQ; q++) printf(" %11s %8s", qname[q], "sem");
  printf(" %11s\n", "sigma");
  double sig = 0;
  for (int r = 0; r < nrows; r++) {
    printf("%-4d", r + 1);
    for (int q = 0; q < NQ; q++) printf(" %11.4e %8.1e", M[q][r], E[q][r]);
    sig += M[Q_TR][r];
    printf(" %11.4e\n", sig);
  }
  int r4 = nrows >= 4 ? 3 : nrows - 1;
  printf("summary Tr1 %.4e Tr4/Tr1 %.3f off1 %.4f off4/off1 %.3f cos2_1 %.3f "
         "T_centre/T_edge %.3f\n",
         M[Q_TR][0], M[Q_TR][r4] / M[Q_TR][0], M[Q_OFF][0], M[Q_OFF][r4] / M[Q_OFF][0],
         M[Q_COS2][0], M[Q_T][nrows - 1] / M[Q_T][0]);
  /* the topology of the last state and the remodelling of the window (as summary.yaml) */
  epi_polygon_stats ps;
  epi_polygon_stats_init(&ps);
  epi_polygon_stats_add_interior(&ps, m);
  const double per = 1000.0 / ((double)m->nc * (cycles - burn));
  printf("remodel interior_hexagons %.3f interior_quads %.3f removals %.4f t1 %.4f "
         "(per cell per 1000 cycles after burn)\n",
         epi_polygon_stats_fraction(&ps, 6), epi_polygon_stats_fraction(&ps, 4),
         per * (double)(st.accepted[EPI_MOVE_COLLAPSE] - st_burn.accepted[EPI_MOVE_COLLAPSE]),
         per * (double)(st.t1 - st_burn.t1));
  free(qc);
  free(series);
  free(js);
  epi_rows_free(rows);
  gsl_rng_free(rng);
  epi_substrate_free(s);
  epi_mesh_free(m);
  return 0;
}
