#include "analysis.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blocking.h"
#include "geometry.h"
#include "state_check.h"
#include "state_msg.h"
#include "tension.h"

/* The refinement of the finite-difference tension (Fig. 2a): dl from 1e-2 down by decades
 * until two successive values agree to 1e-6 relative; below 1e-8 round-off dominates. */
#define FD_DL0 1e-2
#define FD_DLMIN 1e-8
#define FD_RTOL 1e-6

static int series_push(analysis_series *s, double v)
{
  if (s->n == s->cap) {
    size_t cap = s->cap ? 2 * s->cap : 64;
    double *nv = realloc(s->v, cap * sizeof *nv);
    if (!nv) return -1;
    s->v = nv;
    s->cap = cap;
  }
  s->v[s->n++] = v;
  return 0;
}

analysis *analysis_alloc(void)
{
  analysis *A = calloc(1, sizeof *A);
  if (!A) return NULL;
  epi_polygon_stats_init(&A->poly);
  analysis_remodel_init(&A->remodel);
  A->rows = epi_rows_alloc(16);
  if (!A->rows) {
    free(A);
    return NULL;
  }
  A->first_cycle = A->last_cycle = -1;
  return A;
}

void analysis_free(analysis *A)
{
  if (!A) return;
  for (int q = 0; q < AQ_N; q++) {
    for (int r = 0; r < A->nrows; r++) free(A->row[q][r].v);
    free(A->row[q]);
  }
  free(A->mean_tension.v);
  free(A->bulk_tension.v);
  free(A->positive.v);
  free(A->hexagons.v);
  free(A->cycle.v);
  epi_rows_free(A->rows);
  free(A->scratch);
  free(A->junctions);
  free(A);
}

/* Grow the per-row series to nrows.  A row's series only gets entries from the states that
 * have the row (NaN entries would be skipped by the statistics anyway, and the counts per
 * row are averaged over all states in analysis_finish), so one state with many rows costs
 * its own rows once, not once for every state before and after it. */
static int ensure_rows(analysis *A, int nrows)
{
  if (nrows <= A->nrows) return 0;
  for (int q = 0; q < AQ_N; q++) {
    analysis_series *nr = realloc(A->row[q], (size_t)nrows * sizeof *nr);
    if (!nr) return -1;
    A->row[q] = nr;
    for (int r = A->nrows; r < nrows; r++) memset(&nr[r], 0, sizeof nr[r]);
  }
  A->nrows = nrows;
  return 0;
}

/* The scratch of one state, kept in A from state to state (grown, never shrunk): at 10^4
 * cells a state needs a few MB, which malloc returned to the kernel after each state and
 * had to fault in again for the next (15% of the analysis).  0, or -1 when out of memory. */
static int reserve_scratch(analysis *A, size_t ndouble, size_t njunction)
{
  if (ndouble > A->scratch_cap) {
    double *q = realloc(A->scratch, ndouble * sizeof *q);
    if (!q) return -1;
    A->scratch = q;
    A->scratch_cap = ndouble;
  }
  if (njunction > A->junctions_cap) {
    epi_junction *q = realloc(A->junctions, njunction * sizeof *q);
    if (!q) return -1;
    A->junctions = q;
    A->junctions_cap = njunction;
  }
  return 0;
}

/* Per-cell quantities of one state. */
typedef struct {
  double *tr, *off, *offn, *offp, *cos2, *absc, *asp;
} cell_arrays;

static void cell_quantities(const epi_mesh *m, const epi_rows *rows, const epi_state_t *msg,
                            cell_arrays *ca)
{
  const int traction = msg->nb == msg->nc && msg->nb > 0;
  for (size_t c = 0; c < m->nc; c++) {
    double rx = rows->rx[c], ry = rows->ry[c];
    ca->tr[c] = traction ? msg->traction_x[c] * rx + msg->traction_y[c] * ry : NAN;
    if (m->bx) {
      double dx = m->cell[c].ax - m->bx[c], dy = m->cell[c].ay - m->by[c];
      epi_box_minimg(&m->box, &dx, &dy);
      ca->off[c] = hypot(dx, dy);
      ca->offn[c] = fabs(dx * rx + dy * ry);
      ca->offp[c] = fabs(-dx * ry + dy * rx);
    } else {
      ca->off[c] = ca->offn[c] = ca->offp[c] = NAN;
    }
    double x[EPI_MAX_SIDES], y[EPI_MAX_SIDES];
    int n = epi_mesh_cell_unwrap(m, c, x, y);
    if (rx == 0.0 && ry == 0.0) {
      ca->cos2[c] = ca->absc[c] = NAN; /* no direction (periodic box, or the very centre) */
      epi_polygon_long_axis(x, y, n, &ca->asp[c]); /* the aspect ratio needs none */
    } else {
      ca->asp[c] = epi_polygon_orientation(x, y, n, rx, ry, &ca->cos2[c], &ca->absc[c]);
    }
  }
}

/* The finite-difference cross-check of the analytic tensions T[] (the protocol of Fig. 2a,
 * refined): on at most ANALYSIS_FD_SAMPLE junctions of the state, every stride-th from an
 * offset that moves on by one with each state, so that a run's states check different
 * junctions (and a tissue of at most that many junctions has all of them checked, every
 * state).  The analytic value is exact; this checks it, at a cost of ~50 cell evaluations
 * per junction, which on all junctions was most of the analysis (docs/throughput.md). */
static void fd_check(analysis *A, const epi_mesh *m, const epi_params *p,
                     const epi_junction *js, size_t nj, const double *T)
{
  const size_t stride = nj > ANALYSIS_FD_SAMPLE ? (nj + ANALYSIS_FD_SAMPLE - 1) / ANALYSIS_FD_SAMPLE : 1;
  for (size_t i = (size_t)(A->states % (int64_t)stride); i < nj; i += stride) {
    double Tfd;
    if (epi_tension_fd_refined(m, p, &js[i], FD_DL0, FD_DLMIN, FD_RTOL, &Tfd, NULL))
      A->fd_unconverged++;
    double d = fabs(Tfd - T[i]);
    if (d > A->fd_max_diff) A->fd_max_diff = d;
    A->fd_sum_diff += d;
    A->fd_n++;
  }
}

int analysis_add_state(analysis *A, const epi_state_t *msg, const epi_params *p, char *err,
                       size_t errlen)
{
  epi_mesh *m = epi_state_msg_to_mesh(msg, p, err, errlen);
  if (!m) return -1;
  int rc = -1;
  size_t nc = m->nc;
  if (epi_rows_compute(A->rows, m)) {
    snprintf(err, errlen, "out of memory");
    goto out;
  }
  const epi_rows *rows = A->rows;
  if (state_check_mesh(m, rows, err, errlen)) goto out;
  if (ensure_rows(A, rows->nrows)) {
    snprintf(err, errlen, "out of memory");
    goto out;
  }
  const int nr = rows->nrows; /* this state's rows: series of deeper rows get no entry */
  size_t nj = epi_mesh_junctions(m, NULL, 0);
  /* one buffer: 7 per-cell arrays, per-row sums, the tensions, the cells' gradients */
  const size_t nrs = (size_t)(nr ? nr : 1);
  int fail = reserve_scratch(A, 7 * nc + 4 * nrs + nj + epi_tension_work_size(m), nj + 1);
  double *buf = A->scratch;
  epi_junction *js = A->junctions;
  int *cnt = malloc(nrs * sizeof *cnt);
  if (fail || !cnt) {
    free(cnt);
    snprintf(err, errlen, "out of memory");
    goto out;
  }
  epi_mesh_junctions(m, js, nj);

  cell_arrays ca = {buf,          buf + nc,     buf + 2 * nc, buf + 3 * nc,
                    buf + 4 * nc, buf + 5 * nc, buf + 6 * nc};
  cell_quantities(m, rows, msg, &ca);
  double *rowmean = buf + 7 * nc, *sigma = rowmean + nr, *tsum = sigma + nr, *tcnt = tsum + nr;
  double *tens = buf + 7 * nc + 4 * nrs, *work = tens + nj;

  /* Row means of the per-cell quantities; rows this state lacks get NaN (count 0). */
  struct {
    int q;
    const double *v;
  } per_cell[] = {{AQ_TRACTION, ca.tr},   {AQ_OFFSET, ca.off}, {AQ_OFFSET_NORMAL, ca.offn},
                  {AQ_OFFSET_PARALLEL, ca.offp}, {AQ_COS2, ca.cos2}, {AQ_ABSCOS, ca.absc},
                  {AQ_ASPECT, ca.asp}};
  for (size_t i = 0; i < sizeof per_cell / sizeof per_cell[0]; i++) {
    for (int r = 0; r < nr; r++) rowmean[r] = NAN, cnt[r] = 0;
    epi_rows_mean(rows, per_cell[i].v, rowmean, cnt);
    for (int r = 0; r < nr; r++) series_push(&A->row[per_cell[i].q][r], rowmean[r]);
    if (per_cell[i].q == AQ_TRACTION) {
      /* sigma(r) = sum of Tr from the edge (Eq. 26) for this state */
      epi_rows_cumsum(rowmean, nr, sigma);
      for (int r = 0; r < nr; r++) series_push(&A->row[AQ_STRESS][r], sigma[r]);
    }
  }
  /* cells per row */
  for (int r = 0; r < nr; r++) cnt[r] = 0;
  for (size_t c = 0; c < nc; c++)
    if (rows->row[c] >= 1 && rows->row[c] <= nr) cnt[rows->row[c] - 1]++;
  for (int r = 0; r < nr; r++) series_push(&A->row[AQ_NCELLS][r], cnt[r]);

  /* Junctional tension: the analytic value, each cell's gradient computed once (exact: the
   * same numbers as junction by junction); the refined finite difference checks it on a
   * sample (fd_check).  A junction belongs to the row of its inner cell (the larger row
   * number). */
  if (epi_tension_analytic_all(m, p, js, nj, tens, work)) {
    snprintf(err, errlen, "a junction does not belong to the mesh");
    free(cnt);
    goto out;
  }
  fd_check(A, m, p, js, nj, tens);
  for (int r = 0; r < nr; r++) tsum[r] = tcnt[r] = 0.0;
  double all = 0.0, bulk = 0.0;
  size_t npos = 0, nbulk = 0;
  for (size_t i = 0; i < nj; i++) {
    const double T = tens[i];
    all += T;
    npos += T > 0.0;
    int r1 = rows->row[js[i].c1], r2 = rows->row[js[i].c2];
    int jr = r1 > r2 ? r1 : r2;
    if (jr >= 1) {
      tsum[jr - 1] += T;
      tcnt[jr - 1] += 1.0;
    }
    if (jr > 1) {
      bulk += T;
      nbulk++;
    }
  }
  for (int r = 0; r < nr; r++) {
    series_push(&A->row[AQ_TENSION][r], tcnt[r] > 0 ? tsum[r] / tcnt[r] : NAN);
    series_push(&A->row[AQ_NJUNCTIONS][r], tcnt[r]);
  }
  series_push(&A->mean_tension, nj ? all / (double)nj : NAN);
  series_push(&A->positive, nj ? (double)npos / (double)nj : NAN);
  series_push(&A->bulk_tension, nbulk ? bulk / (double)nbulk : NAN);
  free(cnt);

  uint64_t hex0 = A->poly.count[6], tot0 = A->poly.total;
  epi_polygon_stats_add_mesh(&A->poly, m);
  series_push(&A->hexagons, A->poly.total > tot0 ? (double)(A->poly.count[6] - hex0) /
                                                       (double)(A->poly.total - tot0)
                                                 : NAN);
  series_push(&A->cycle, (double)msg->cycle);
  analysis_remodel_add(&A->remodel, msg, m);
  if (A->first_cycle < 0) A->first_cycle = msg->cycle;
  A->last_cycle = msg->cycle;
  A->boundary = msg->boundary;
  A->has_traction |= (msg->nb == msg->nc && msg->nb > 0);
  A->states++;
  rc = 0;
out:
  epi_mesh_free(m);
  return rc;
}

/* Blocking over the non-NaN entries of a series. */
static void stats_of(const analysis_series *s, double *mean, double *sem, double *tau)
{
  double *v = malloc((s->n ? s->n : 1) * sizeof *v);
  size_t k = 0;
  if (v)
    for (size_t i = 0; i < s->n; i++)
      if (!isnan(s->v[i])) v[k++] = s->v[i];
  epi_blocking_result b;
  epi_blocking_analyse(v, k, &b);
  free(v);
  if (mean) *mean = b.mean;
  if (sem) *sem = b.sem;
  if (tau) *tau = b.tau_int;
}

void analysis_series_stats(const analysis_series *s, double *mean, double *sem, double *tau)
{
  stats_of(s, mean, sem, tau);
}

/* Mean of a count over all `states` states: the states without the row counted 0. */
static double mean_over_states(const analysis_series *s, int64_t states)
{
  double sum = 0.0;
  for (size_t i = 0; i < s->n; i++) sum += s->v[i];
  return states > 0 ? sum / (double)states : NAN;
}

/* The mean of the nonzero values (0 when there are none): the junctions of a row per state
 * over the states in which the row had junctions, i.e. over the states its tension averages.
 * A mean over all states made a row that existed in a few states only (the first states of
 * an island, before it rounds off its lattice corners) report n_junctions 0 beside a
 * tension, after rounding. */
static double mean_of_nonzero(const analysis_series *s)
{
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < s->n; i++)
    if (s->v[i] != 0.0) {
      sum += s->v[i];
      n++;
    }
  return n ? sum / (double)n : 0.0;
}

void analysis_profile_release(epi_profile_t *prof)
{
  free(prof->n_cells);
  free(prof->traction);
  free(prof->traction_sem);
  free(prof->stress);
  free(prof->stress_sem);
  free(prof->offset);
  free(prof->offset_normal);
  free(prof->offset_parallel);
  free(prof->cos2theta);
  free(prof->abscos);
  free(prof->tension);
  free(prof->tension_sem);
  free(prof->n_junctions);
  free(prof->cos2theta_sem);
  free(prof->abscos_sem);
  free(prof->aspect);
  free(prof->aspect_sem);
  memset(prof, 0, sizeof *prof);
}

int analysis_finish(const analysis *A, epi_profile_t *prof, analysis_summary *sum)
{
  memset(prof, 0, sizeof *prof);
  memset(sum, 0, sizeof *sum);
  const int nr = A->nrows;
  const size_t sz = (size_t)(nr ? nr : 1);
  prof->nrows = prof->nshape = nr;
  prof->states = (int32_t)A->states;
  prof->cycle = A->last_cycle;
  prof->n_cells = calloc(sz, sizeof(int32_t));
  prof->n_junctions = calloc(sz, sizeof(int32_t));
  double **d[] = {&prof->traction, &prof->traction_sem, &prof->stress,       &prof->stress_sem,
                  &prof->offset,   &prof->offset_normal, &prof->offset_parallel,
                  &prof->cos2theta, &prof->abscos,      &prof->tension,      &prof->tension_sem,
                  &prof->cos2theta_sem, &prof->abscos_sem, &prof->aspect,    &prof->aspect_sem};
  int fail = !prof->n_cells || !prof->n_junctions;
  for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
    *d[i] = calloc(sz, sizeof(double));
    fail |= !*d[i];
  }
  if (fail) {
    analysis_profile_release(prof);
    return -1;
  }
  for (int r = 0; r < nr; r++) {
    prof->n_cells[r] = (int32_t)lround(mean_over_states(&A->row[AQ_NCELLS][r], A->states));
    prof->n_junctions[r] = (int32_t)lround(mean_of_nonzero(&A->row[AQ_NJUNCTIONS][r]));
    stats_of(&A->row[AQ_TRACTION][r], &prof->traction[r], &prof->traction_sem[r], NULL);
    stats_of(&A->row[AQ_STRESS][r], NULL, &prof->stress_sem[r], NULL);
    stats_of(&A->row[AQ_OFFSET][r], &prof->offset[r], NULL, NULL);
    stats_of(&A->row[AQ_OFFSET_NORMAL][r], &prof->offset_normal[r], NULL, NULL);
    stats_of(&A->row[AQ_OFFSET_PARALLEL][r], &prof->offset_parallel[r], NULL, NULL);
    stats_of(&A->row[AQ_COS2][r], &prof->cos2theta[r], &prof->cos2theta_sem[r], NULL);
    stats_of(&A->row[AQ_ABSCOS][r], &prof->abscos[r], &prof->abscos_sem[r], NULL);
    stats_of(&A->row[AQ_ASPECT][r], &prof->aspect[r], &prof->aspect_sem[r], NULL);
    stats_of(&A->row[AQ_TENSION][r], &prof->tension[r], &prof->tension_sem[r], NULL);
  }
  /* Eq. 26 on the averaged profile, so that stress is exactly the cumulative sum of the
   * reported traction; its error bar comes from the per-state sigma series above. */
  epi_rows_cumsum(prof->traction, nr, prof->stress);

  stats_of(&A->mean_tension, &sum->mean_tension, &sum->mean_tension_sem, &sum->mean_tension_tau);
  stats_of(&A->bulk_tension, &sum->bulk_tension, &sum->bulk_tension_sem, NULL);
  stats_of(&A->positive, &sum->positive_fraction, &sum->positive_fraction_sem, NULL);
  sum->hexagon_fraction = epi_polygon_stats_fraction(&A->poly, 6);
  epi_polygon_stats_shape(&A->poly, &sum->shape_index, &sum->shape_index_sd);
  epi_polygon_stats_lewis(&A->poly, ANALYSIS_LEWIS_MIN_COUNT, &sum->lewis);
  sum->edge_traction = nr ? prof->traction[0] : NAN;
  /* centre: the innermost row that had cells */
  int cr = nr;
  while (cr > 0 && prof->n_cells[cr - 1] == 0) cr--;
  sum->center_row = cr;
  sum->center_traction = cr ? prof->traction[cr - 1] : NAN;
  sum->center_traction_sem = cr ? prof->traction_sem[cr - 1] : NAN;
  sum->center_stress = cr ? prof->stress[cr - 1] : NAN;
  sum->center_stress_sem = cr ? prof->stress_sem[cr - 1] : NAN;
  sum->center_tension = cr ? prof->tension[cr - 1] : NAN;
  sum->center_tension_sem = cr ? prof->tension_sem[cr - 1] : NAN;
  sum->fd_max_diff = A->fd_n ? A->fd_max_diff : NAN;
  sum->fd_mean_diff = A->fd_n ? A->fd_sum_diff / (double)A->fd_n : NAN;
  sum->fd_n = A->fd_n;
  sum->fd_unconverged = A->fd_unconverged;
  prof->mean_tension = sum->mean_tension;
  prof->mean_tension_sem = sum->mean_tension_sem;
  prof->tension_positive_fraction = sum->positive_fraction;
  prof->hexagon_fraction = sum->hexagon_fraction;
  prof->lewis_slope = sum->lewis.slope;
  return 0;
}

