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
  for (int t = 0; t < AT_N; t++) free(A->tissue[t].v);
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
  /* one buffer, kept from state to state (reserve_scratch): 7 per-cell arrays, a hook's
   * scratch, the junctions' tensions, the row values of a hook, the cells' gradients */
  const size_t nrs = (size_t)(nr ? nr : 1);
  int fail = reserve_scratch(A, 8 * nc + nj + nrs + epi_tension_work_size(m), nj + 1);
  double *buf = A->scratch;
  epi_junction *js = A->junctions;
  int *cnt = malloc((nrs + nj) * sizeof *cnt);
  if (fail || !cnt) {
    free(cnt);
    snprintf(err, errlen, "out of memory");
    goto out;
  }
  epi_mesh_junctions(m, js, nj);

  cell_arrays ca = {buf,          buf + nc,     buf + 2 * nc, buf + 3 * nc,
                    buf + 4 * nc, buf + 5 * nc, buf + 6 * nc};
  cell_quantities(m, rows, msg, &ca);
  double *scratch = buf + 7 * nc, *T = scratch + nc, *v = T + nj, *work = v + nrs;
  int *jrow = cnt + nrs;

  /* Junctional tension: the analytic value, each cell's gradient computed once (exact: the
   * same numbers as junction by junction); the refined finite difference checks it on a
   * sample (fd_check).  A junction belongs to the row of its inner cell (the larger row
   * number). */
  if (epi_tension_analytic_all(m, p, js, nj, T, work)) {
    snprintf(err, errlen, "a junction does not belong to the mesh");
    free(cnt);
    goto out;
  }
  fd_check(A, m, p, js, nj, T);
  for (size_t i = 0; i < nj; i++) {
    int r1 = rows->row[js[i].c1], r2 = rows->row[js[i].c2];
    jrow[i] = r1 > r2 ? r1 : r2;
  }

  /* every observable of the tables (observables.h): one entry per row, or one number */
  const analysis_obs_state st = {m,       rows,    msg,     p,       nr,      ca.tr,
                                 ca.off,  ca.offn, ca.offp, ca.cos2, ca.absc, ca.asp,
                                 js,      T,       jrow,    nj,      scratch, cnt};
  for (int q = 0; q < AQ_N; q++) {
    for (int r = 0; r < nr; r++) v[r] = NAN;
    analysis_observables_row[q].per_state(&st, v);
    for (int r = 0; r < nr; r++) series_push(&A->row[q][r], v[r]);
  }
  for (int t = 0; t < AT_N; t++)
    if (analysis_observables_tissue[t].per_state) {
      v[0] = NAN;
      analysis_observables_tissue[t].per_state(&st, v);
      series_push(&A->tissue[t], v[0]);
    }
  free(cnt);

  epi_polygon_stats_add_mesh(&A->poly, m);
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

void analysis_result_release(analysis_result *R)
{
  for (int q = 0; q < AQ_N; q++) free(R->row[q]);
  memset(R, 0, sizeof *R);
}

/* The end hooks in table order, so that each may read the results above it (stress the
 * averaged traction, the centre's numbers the profile). */
int analysis_finish(const analysis *A, analysis_result *R)
{
  memset(R, 0, sizeof *R);
  const int nr = A->nrows;
  R->nrows = nr;
  R->states = A->states;
  R->cycle = A->last_cycle;
  for (int q = 0; q < AQ_N; q++)
    if (!(R->row[q] = calloc((size_t)(nr ? nr : 1), sizeof *R->row[q]))) {
      analysis_result_release(R);
      return -1;
    }
  for (int q = 0; q < AQ_N; q++) {
    const analysis_obs_end e = {A, A->row[q], R};
    analysis_observables_row[q].at_end(&e, R->row[q]);
  }
  /* centre: the innermost row that had cells */
  int cr = nr;
  while (cr > 0 && lround(R->row[AQ_n_cells][cr - 1].v) == 0) cr--;
  R->center_row = cr;
  for (int t = 0; t < AT_N; t++) {
    analysis_tissue_value *o = &R->tissue[t];
    o->v = o->sem = o->tau = NAN;
    for (int n = 0; n <= EPI_MAX_SIDES; n++) o->by_sides[n] = NAN;
    const analysis_obs_end e = {A, analysis_observables_tissue[t].per_state ? &A->tissue[t] : NULL,
                                R};
    analysis_observables_tissue[t].at_end(&e, o);
  }
  return 0;
}
