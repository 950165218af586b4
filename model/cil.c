/* cil.c - contact inhibition of locomotion on protrusion contours (cil.h; MODEL.md, step
 * 2): each ray whose tip lies inside another cell's contour retracts to that contour.  The
 * pairs of cells come from the grid of centres, each restricted to a cone of rays; the
 * candidates of many pairs are batched, and their sectors tested and their retractions
 * walked in long loops (the AVX2 paths in cil_avx2.c, the batch's layout in cil_batch.h). */
#include "cil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cil_batch.h"
#include "mesh.h" /* error codes */

epi_cil *epi_cil_alloc(size_t nc, int m)
{
  if (m < 3 || m > EPI_CIL_MAX_M) return NULL;
  epi_cil *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->m = m;
#if EPI_CIL_HAVE_AVX2
  w->simd = __builtin_cpu_supports("avx2") != 0;
#endif
  w->dphi = 2.0 * M_PI / m;
  w->sin_dphi = sin(w->dphi);
  w->inv_dphi = m / (2.0 * M_PI);
  w->cosj = malloc((size_t)(m + 1) * sizeof *w->cosj);
  w->sinj = malloc((size_t)(m + 1) * sizeof *w->sinj);
  w->nc_cap = nc ? nc : 1;
  w->pmax = malloc(w->nc_cap * sizeof *w->pmax);
  w->pmin = malloc(w->nc_cap * sizeof *w->pmin);
  w->sx = malloc(w->nc_cap * sizeof *w->sx);
  w->sy = malloc(w->nc_cap * sizeof *w->sy);
  w->sp = malloc(w->nc_cap * sizeof *w->sp);
  w->copied = malloc(w->nc_cap);
  w->batch = malloc(sizeof *w->batch);
  w->grid = epi_cell_grid_alloc(w->nc_cap);
  w->cone_half = malloc((EPI_CIL_CONE_BINS + 1) * sizeof *w->cone_half);
  if (!w->cosj || !w->sinj || !w->pmax || !w->pmin || !w->sx || !w->sy || !w->sp || !w->grid ||
      !w->cone_half || !w->copied || !w->batch) {
    epi_cil_free(w);
    return NULL;
  }
  for (int bits = 0; bits < 16; bits++) {
    int t = 0;
    for (int i = 0; i < 4; i++)
      if (bits >> i & 1) {
        w->batch->perm_epi32[bits][t] = i;
        w->batch->perm_pd[bits][2 * t] = 2 * i;
        w->batch->perm_pd[bits][2 * t + 1] = 2 * i + 1;
        t++;
      }
    for (; t < 4; t++) { /* the lanes past the kept ones: any (lane 0) */
      w->batch->perm_epi32[bits][t] = 0;
      w->batch->perm_pd[bits][2 * t] = 0;
      w->batch->perm_pd[bits][2 * t + 1] = 1;
    }
    for (t = 4; t < 8; t++) w->batch->perm_epi32[bits][t] = 0;
  }
  for (int j = 0; j < m; j++) {
    w->cosj[j] = cos(j * w->dphi);
    w->sinj[j] = sin(j * w->dphi);
  }
  w->cosj[m] = w->cosj[0];
  w->sinj[m] = w->sinj[0];
  for (int j = 0; j < m; j++) {
    w->batch->trig4[j][0] = w->cosj[j];
    w->batch->trig4[j][1] = w->sinj[j];
    w->batch->trig4[j][2] = w->cosj[j + 1];
    w->batch->trig4[j][3] = w->sinj[j + 1];
  }
  /* cone_half[i] >= acos(g) m / (2 pi) for every g >= -1 + 2 i / BINS (acos decreases), with a
   * margin far above the float rounding of the index and of the value */
  for (int i = 0; i <= EPI_CIL_CONE_BINS; i++) {
    double g = -1.0 + 2.0 * i / EPI_CIL_CONE_BINS;
    w->cone_half[i] = (float)(acos(g < 1 ? g : 1) * w->inv_dphi * (1 + 1e-6) + 1e-3);
  }
  return w;
}

void epi_cil_free(epi_cil *w)
{
  if (!w) return;
  free(w->cosj);
  free(w->sinj);
  free(w->pmax);
  free(w->pmin);
  free(w->sx);
  free(w->sy);
  free(w->sp);
  free(w->cone_half);
  free(w->copied);
  free(w->batch);
  epi_cell_grid_free(w->grid);
  free(w);
}

/* atan2 in [0, 2 pi) to ~1e-5 rad: only a first guess of the sector, corrected exactly by
 * cross products in epi_cil_sector, so its error only has to be well below 2 pi / m. */
static inline double fast_angle(double x, double y)
{
  double ax = fabs(x), ay = fabs(y);
  double mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  if (mx == 0) return 0;
  double a = mn / mx, s = a * a;
  double r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
  if (ay > ax) r = M_PI_2 - r;
  if (x < 0) r = M_PI - r;
  if (y < 0) r = 2.0 * M_PI - r;
  return r;
}

/* First guess from the fast angle, then the exact cross-product fix-up (a step at most for
 * the guess's error; bounded for safety). */
static inline int sector_of(const epi_cil *w, double dx, double dy)
{
  const int m = w->m;
  const double *c = w->cosj, *sn = w->sinj;
  int k = (int)(fast_angle(dx, dy) * w->inv_dphi);
  if (k >= m) k = m - 1;
  for (int it = 0; it < m; it++) {
    if (c[k] * dy - sn[k] * dx < 0) {
      k = k == 0 ? m - 1 : k - 1;
    } else if (c[k + 1] * dy - sn[k + 1] * dx >= 0) {
      k = k == m - 1 ? 0 : k + 1;
    } else {
      break;
    }
  }
  return k;
}

int epi_cil_sector(const epi_cil *w, double dx, double dy) { return sector_of(w, dx, dy); }

double epi_cil_angle_guess(double x, double y) { return fast_angle(x, y); }

/* Side of the outer edge tip_k -> tip_k+1 of sector k: > 0 strictly inside.  Written as
 * cross(e, d) - cross(e, w_k) with cross(e, w_k) = -P_k P_k+1 sin(dphi). */
static inline double edge_side(const epi_cil *w, const double *P, int k, double dx, double dy)
{
  int k1 = k + 1 == w->m ? 0 : k + 1;
  double pk = P[k], pk1 = P[k1];
  double ex = pk1 * w->cosj[k + 1] - pk * w->cosj[k];
  double ey = pk1 * w->sinj[k + 1] - pk * w->sinj[k];
  return ex * dy - ey * dx + pk * pk1 * w->sin_dphi;
}

int epi_cil_contains(const epi_cil *w, const double *P, double dx, double dy)
{
  return edge_side(w, P, sector_of(w, dx, dy), dx, dy) > 0;
}

/* The sector walk of epi_cil_retract, starting from the tip's sector k (cil_batch.h). */
double epi_cil_retract_from(const epi_cil *w, const double *PB, double Dx, double Dy, int j,
                            double len, int k)
{
  const int m = w->m;
  /* Path q(s) = d + s v, s in [0, 1], from the tip d (relative to B) back to A's centre. */
  const double vx = -len * w->cosj[j], vy = -len * w->sinj[j];
  const double dx = Dx - vx, dy = Dy - vy;
  const double sdp = w->sin_dphi;
  double s = 0; /* current position on the path */
  for (int it = 0; it < 2 * m + 2; it++) {
    int k1 = k + 1 == m ? 0 : k + 1;
    double pk = PB[k], pk1 = PB[k1];
    double ck = w->cosj[k], sk = w->sinj[k], ck1 = w->cosj[k + 1], sk1 = w->sinj[k + 1];
    double ex = pk1 * ck1 - pk * ck, ey = pk1 * sk1 - pk * sk;
    /* outer edge: f(s) = f0 + s f1, inside while f > 0 */
    double f0 = ex * dy - ey * dx + pk * pk1 * sdp, f1 = ex * vy - ey * vx;
    double s_edge = f1 < 0 ? -f0 / f1 : INFINITY;
    /* lower side (ray k): g = cross(u_k, q) >= 0 inside; upper side (ray k+1): h < 0 */
    double g0 = ck * dy - sk * dx, g1 = ck * vy - sk * vx;
    double h0 = ck1 * dy - sk1 * dx, h1 = ck1 * vy - sk1 * vx;
    double s_lo = g1 < 0 ? -g0 / g1 : INFINITY;
    double s_hi = h1 > 0 ? -h0 / h1 : INFINITY;
    if (s_edge <= s_lo && s_edge <= s_hi) {
      if (s_edge < s) s_edge = s; /* round-off: the point was already on the edge */
      if (s_edge >= 1) return 0;
      double L = len * (1 - s_edge);
      return L < 0 ? 0 : (L > len ? len : L);
    }
    double s_side = s_lo < s_hi ? s_lo : s_hi;
    if (s_side >= 1) return 0; /* A's centre is inside B's contour */
    if (s_side > s) s = s_side;
    double qx = dx + s * vx, qy = dy + s * vy;
    if (qx * qx + qy * qy <= 1e-24 * (dx * dx + dy * dy + len * len)) {
      /* the path runs through B's centre: continue in the sector the path heads into */
      k = sector_of(w, vx, vy);
    } else if (s_lo < s_hi) {
      k = k == 0 ? m - 1 : k - 1;
    } else {
      k = k1;
    }
  }
  return len * (1 - s); /* not reached for valid contours */
}

double epi_cil_retract(const epi_cil *w, const double *PB, double Dx, double Dy, int j,
                       double len)
{
  double dx = Dx + len * w->cosj[j], dy = Dy + len * w->sinj[j];
  return epi_cil_retract_from(w, PB, Dx, Dy, j, len, sector_of(w, dx, dy));
}

/* The direction of (x, y) in units of rays, in [0, m), in single precision (fast_angle's
 * polynomial; float division and no unpredictable branches): error ~1e-5 rad, so only a
 * guess of a sector (sector_exact confirms it with the double-precision cross products) or
 * the centre of a cone (epi_cil_pair_cone keeps a ray of margin). */
static inline float direction_f(float x, float y, float inv_dphi)
{
  float ax = fabsf(x), ay = fabsf(y);
  float mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  float a = mn / (mx > 0 ? mx : 1.0f), s = a * a;
  float r = ((-0.0464964749f * s + 0.15931422f) * s - 0.327622764f) * s * a + a;
  r = ay > ax ? (float)M_PI_2 - r : r;
  r = x < 0 ? (float)M_PI - r : r;
  r = y < 0 ? 2.0f * (float)M_PI - r : r;
  return r * inv_dphi;
}

float epi_cil_direction(const epi_cil *w, double x, double y)
{
  return direction_f((float)x, (float)y, (float)w->inv_dphi);
}


/* The sector of d given a guess k: the guess if the cross products confirm it, else
 * sector_of.  Both give the same sector: away from d = 0 the predicates cross(u_k, d) >= 0
 * hold for one contiguous run of k (only the two ends of the run can be misjudged by
 * rounding, which moves an end, never splits the run), so exactly one k has
 * cross(u_k, d) >= 0 > cross(u_k+1, d), and the walk of sector_of ends on it from any
 * start.  Near d = 0 (all products round to ~0) sector_of decides, as before. */
static inline int sector_exact(const epi_cil *w, double dx, double dy, int k)
{
  const double *c = w->cosj, *sn = w->sinj;
  int ok = (c[k] * dy - sn[k] * dx >= 0) & (c[k + 1] * dy - sn[k + 1] * dx < 0) &
           (dx * dx + dy * dy > 1e-200);
  return ok ? k : sector_of(w, dx, dy);
}

int epi_cil_cone(const epi_cil *w, double pa, double la, double pb, double Dx, double Dy,
                 double D2, int *j0, int *nj)
{
  /* A tip at length L is within B's reach pb iff cos(angle between u and -D) > g(L) =
   * (D^2 + L^2 - pb^2) / (2 L |D|); the cone's half-angle is acos of the smallest g over A's
   * ray lengths [la, pa] (g is convex in L, least at L = sqrt(D^2 - pb^2) when that exists,
   * else at la).  One ray of margin on each side absorbs the rounding of the index range. */
  const int m = w->m;
  const double pb2 = pb * pb, D = sqrt(D2);
  *j0 = 0;
  *nj = m;
  double L = D2 > pb2 ? sqrt(D2 - pb2) : la;
  L = L < la ? la : (L > pa ? pa : L);
  double gmin = (D2 + L * L - pb2) / (2 * L * D);
  if (gmin >= 1) return 0;
  if (gmin > -1) {
    double half = fast_angle(gmin, sqrt(1 - gmin * gmin)) * w->inv_dphi;
    double jc = fast_angle(-Dx, -Dy) * w->inv_dphi;
    int lo = (int)floor(jc - half) - 1, hi = (int)ceil(jc + half) + 1;
    if (hi - lo + 1 < m) {
      int j = lo;
      while (j < 0) j += m;
      while (j >= m) j -= m;
      *j0 = j;
      *nj = hi - lo + 1;
    }
  }
  return 1;
}

int epi_cil_pair_cone(const epi_cil *w, double pa, double la, double pb, double D2,
                      double D, float jc, int *j0, int *nj)
{
  /* epi_cil_cone's bound, without its two polynomial angles and a square root: the
   * half-angle acos(gmin) from the table (an upper bound, rounded up), the centre given. */
  const int m = w->m;
  const double pb2 = pb * pb;
  *j0 = 0;
  *nj = m;
  double L = D2 > pb2 ? sqrt(D2 - pb2) : la;
  L = L < la ? la : (L > pa ? pa : L);
  double gmin = (D2 + L * L - pb2) / (2 * L * D);
  if (gmin >= 1) return 0;
  if (gmin > -1) {
    const float half = w->cone_half[(int)((gmin + 1) * (0.5 * EPI_CIL_CONE_BINS))];
    /* floor and ceil by truncation of positive numbers: |jc| < m, half <= m / 2 */
    int lo = (int)(jc - half + (float)m) - m - 1;
    int hi = 2 * m - (int)(2.0f * (float)m - (jc + half)) + 1;
    if (hi - lo + 1 < m) {
      *j0 = lo < 0 ? lo + m : lo;
      *nj = hi - lo + 1;
    }
  }
  return 1;
}

/* Grow the per-cell arrays to nc cells. */
static int reserve(epi_cil *w, size_t nc)
{
  if (nc <= w->nc_cap) return EPI_OK;
  double **arr[5] = {&w->pmax, &w->pmin, &w->sx, &w->sy, &w->sp};
  for (int i = 0; i < 5; i++) {
    double *pm = realloc(*arr[i], nc * sizeof *pm);
    if (!pm) return EPI_ENOMEM;
    *arr[i] = pm;
  }
  uint8_t *cp = realloc(w->copied, nc);
  if (!cp) return EPI_ENOMEM;
  w->copied = cp;
  w->nc_cap = nc;
  return EPI_OK;
}

static int cell_reaches(epi_cil *w, size_t nc, const double *P_in, double *pall)
{
  const int m = w->m;
  if (reserve(w, nc)) return EPI_ENOMEM;
  *pall = 0;
  for (size_t c = 0; c < nc; c++) {
    const double *P = P_in + c * m;
    double pm = 0, pn = INFINITY;
    for (int j = 0; j < m; j++) {
      pm = P[j] > pm ? P[j] : pm;
      pn = P[j] > 0 && P[j] < pn ? P[j] : pn;
    }
    if (!isfinite(pm)) return EPI_EINVAL;
    w->pmax[c] = pm;
    w->pmin[c] = pn;
    *pall = pm > *pall ? pm : *pall;
  }
  return EPI_OK;
}

/* The batch is flushed before it could exceed this many candidates (~16 cells' turns at
 * m = 50; 256 and 4000 measured slower, docs/performance.md), or EPI_CIL_BATCH when 2 m
 * rays do not fit. */
#define CIL_FLUSH 1024
/* Counts of one call, kept in registers while the pairs are processed. */
typedef struct {
  size_t pairs, inside, retracted, walks_scalar;
} cil_counts;

/* Stage 1 of a way, branch-free: the rays of X's cone (largest ray px, shortest non-zero lx)
 * whose tips are within py (Y's largest ray) of Y's centre, with the tips relative to Y
 * (zero rays have their tips at X's centre, never strictly inside Y: skipped).  |D|^2 = D2
 * < (px + py)^2.  The batch has room for m more candidates. */
static void way_candidates(const epi_cil *w, epi_cil_batch *bt, const double *PX,
                           const double *PY, double py, double Dx, double Dy, int j0, int nj,
                           double *out)
{
  const int m = w->m;
  const double *cs = w->cosj, *sn = w->sinj;
  const double py2 = py * py;
  const int g = bt->nways;
  const ptrdiff_t yo = PY - bt->P;
  int n = bt->n;
  for (int q = 0, j = j0; q < nj; q++, j = j + 1 == m ? 0 : j + 1) {
    double L = PX[j];
    double dx = Dx + L * cs[j], dy = Dy + L * sn[j];
    bt->cj[n] = j;
    bt->cw[n] = g;
    bt->yo[n] = yo;
    bt->tx[n] = dx;
    bt->ty[n] = dy;
    n += (dx * dx + dy * dy < py2) & (L > 0);
  }
  if (n == bt->n) return;
  bt->n = n;
  bt->way[g] = (cil_way){PX, PY, out, Dx, Dy};
  bt->nways = g + 1;
}



static void batch_sectors_base(const epi_cil *w, epi_cil_batch *bt)
{
  batch_sectors_body(w, bt);
}


/* Stages 2 and 3 of the batch: each candidate's sector in Y and the inside test
 * (batch_sectors_*), the tips inside kept in order (branch-free); then their retractions,
 * a tip inside several contours keeping the shortest length.  Empties the batch. */
static void batch_flush(const epi_cil *w, epi_cil_batch *bt, cil_counts *n)
{
  const int nb = bt->n;
  int *kin = bt->kin, *cj = bt->cj, *cw = bt->cw, *flag = bt->flag;
  const double *tx = bt->tx, *ty = bt->ty, *P = bt->P;
  const ptrdiff_t *yo = bt->yo;
#if EPI_CIL_HAVE_AVX2
  if (w->simd)
    epi_cil_batch_sectors_avx2(w, bt);
  else
#endif
    batch_sectors_base(w, bt);
  int ni = 0;
  for (int q = 0; q < nb; q++) {
    int k = kin[q], in = flag[q];
    if (in == 2) { /* sector_exact's fallback */
      k = sector_of(w, tx[q], ty[q]);
      in = edge_side(w, P + yo[q], k, tx[q], ty[q]) > 0;
    }
    kin[q] = k;
    bt->idx[ni] = q; /* the tips inside, by their index in the batch */
    ni += in;
  }
  n->inside += (size_t)ni;
#if EPI_CIL_HAVE_AVX2
  if (w->simd) epi_cil_batch_walks_avx2(w, bt, ni, &n->walks_scalar);
#endif
  for (int i = 0; i < ni; i++) {
    const int q = bt->idx[i];
    const cil_way *wy = &bt->way[cw[q]];
    const int j = cj[q];
    const double L = wy->PX[j];
#if EPI_CIL_HAVE_AVX2
    double Ln = w->simd ? bt->res[i] : epi_cil_retract_from(w, wy->PY, wy->Dx, wy->Dy, j, L, kin[q]);
#else
    double Ln = epi_cil_retract_from(w, wy->PY, wy->Dx, wy->Dy, j, L, kin[q]);
#endif
    if (Ln < wy->out[j]) {
      n->retracted += wy->out[j] == L;
      wy->out[j] = Ln;
    }
  }
  bt->n = bt->nways = 0;
}

/* epi_cil_prepare, with P_out filled from P_in (copy) or left for the caller to fill. */
static int prepare(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                   const double *cy, const double *P_in, double *P_out, int copy, int *busy)
{
  const int m = w->m;
  const size_t nr = nc * (size_t)m;
  *busy = 0;
  w->n_pairs = w->n_inside = w->n_retracted = w->n_walks_scalar = 0;
  if (P_in < P_out + nr && P_out < P_in + nr && nr > 0) return EPI_EINVAL;
  double pall;
  int rc = cell_reaches(w, nc, P_in, &pall);
  if (rc) return rc;
  if (copy || pall == 0 || nc < 2) memcpy(P_out, P_in, nr * sizeof *P_out);
  if (pall == 0 || nc < 2) return EPI_OK;
  rc = epi_cell_grid_build(w->grid, box, nc, cx, cy, 2.0 * pall);
  if (rc) return rc;
  const epi_cell_grid *g = w->grid;
  /* centres and reaches in bin order, so the candidate loop reads contiguous memory */
  for (size_t t = 0; t < nc; t++) {
    int32_t c = g->item[t];
    w->sx[t] = cx[c];
    w->sy[t] = cy[c];
    w->sp[t] = w->pmax[c];
  }
  *busy = 1;
  return EPI_OK;
}

int epi_cil_prepare(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                    const double *cy, const double *P_in, double *P_out, int *busy)
{
  return prepare(w, box, nc, cx, cy, P_in, P_out, 1, busy);
}

/* The np pairs of cell A (largest ray pa) listed by epi_cil_apply's neighbour scan (bt->pt,
 * pdx, pdy, pd2: B's place in bin order, D = A - B and |D|^2), both ways of each: first
 * every cone (chains of dependent operations, independent from pair to pair), then the
 * candidates of each way. */
static void cell_pairs(epi_cil *w, epi_cil_batch *bt, cil_counts *n, const double *P_in,
                       double *P_out, size_t a, double pa, int np, int flush_at)
{
  const int m = w->m;
  const epi_cell_grid *g = w->grid;
  uint8_t *copied = w->copied;
  for (int i = 0; i < np; i++) {
    const int32_t t = bt->pt[i];
    const double Dx = bt->pdx[i], Dy = bt->pdy[i], D2 = bt->pd2[i], pb = w->sp[t];
    const size_t b = (size_t)g->item[t];
    if (!copied[b]) {
      memcpy(P_out + b * m, P_in + b * m, (size_t)m * sizeof *P_out);
      copied[b] = 1;
    }
    /* shared by the two ways: |D|, and the cones' centres (the direction of -D from A, and
     * half a turn from it, the direction of D, from B) */
    const double D = sqrt(D2);
    const float jca = direction_f((float)-Dx, (float)-Dy, (float)w->inv_dphi);
    const float jcb = jca + 0.5f * (float)m < (float)m ? jca + 0.5f * (float)m
                                                        : jca - 0.5f * (float)m;
    int *c = bt->pc + 4 * i; /* A's cone j0, nj, then B's (nj = 0: none) */
    if (!epi_cil_pair_cone(w, pa, w->pmin[a], pb, D2, D, jca, c, c + 1)) c[1] = 0;
    if (!epi_cil_pair_cone(w, pb, w->pmin[b], pa, D2, D, jcb, c + 2, c + 3)) c[3] = 0;
  }
  n->pairs += 2 * (size_t)np;
  const double *PA = P_in + a * m;
  double *outa = P_out + a * m;
  for (int i = 0; i < np; i++) {
    const size_t b = (size_t)g->item[bt->pt[i]];
    const double Dx = bt->pdx[i], Dy = bt->pdy[i], pb = w->sp[bt->pt[i]];
    const int *c = bt->pc + 4 * i;
    if (bt->n + 2 * m > flush_at) batch_flush(w, bt, n);
#if EPI_CIL_HAVE_AVX2
    if (w->simd) {
      epi_cil_way_candidates_avx2(w, bt, PA, P_in + b * m, pb, Dx, Dy, c[0], c[1], outa);
      epi_cil_way_candidates_avx2(w, bt, P_in + b * m, PA, pa, -Dx, -Dy, c[2], c[3], P_out + b * m);
      continue;
    }
#endif
    way_candidates(w, bt, PA, P_in + b * m, pb, Dx, Dy, c[0], c[1], outa);
    way_candidates(w, bt, P_in + b * m, PA, pa, -Dx, -Dy, c[2], c[3], P_out + b * m);
  }
}

int epi_cil_apply(epi_cil *w, const epi_box *box, size_t nc, const double *cx,
                  const double *cy, const double *P_in, double *P_out)
{
  const int m = w->m;
  int busy, rc = prepare(w, box, nc, cx, cy, P_in, P_out, 0, &busy);
  if (rc || !busy) return rc;
  const epi_cell_grid *g = w->grid;
  /* P_out's rows are copied from P_in when first needed, while P_in's row is in cache
   * anyway (at A's turn, or as a B before it), not in a pass of their own over memory:
   * every cell has its turn as A, so every row is copied before the sweep ends. */
  uint8_t *copied = w->copied;
  memset(copied, 0, nc);
  /* Each pair of cells once, from the one earlier in bin order (the blocks are symmetric:
   * B is in A's block iff A is in B's), both ways: A's rays against B's contour and B's
   * against A's, with D(B, A) = -D(A, B) exactly (subtraction and the minimum image are odd
   * functions in floating point). */
  cil_counts n = {0, 0, 0, 0};
  epi_cil_batch *bt = w->batch;
  bt->n = bt->nways = 0;
  bt->P = P_in;
  /* room for the two ways of a pair (2 m candidates, and as many ways at most) */
  const int flush_at = CIL_FLUSH > 2 * m ? CIL_FLUSH : EPI_CIL_BATCH;
  for (size_t ta = 0; ta < nc; ta++) { /* A in bin order too: neighbours stay in cache */
    const size_t a = (size_t)g->item[ta];
    if (!copied[a]) {
      memcpy(P_out + a * m, P_in + a * m, (size_t)m * sizeof *P_out);
      copied[a] = 1;
    }
    const double pa = w->sp[ta];
    if (pa == 0) continue;
    const double ax = w->sx[ta], ay = w->sy[ta];
    int32_t bins[9];
    int nb = epi_cell_grid_block(g, a, bins);
    int np = 0;
    for (int q = 0; q < nb; q++) {
      /* only the cells after A in bin order (each bin is a run of that order); the pairs
       * whose contours can overlap listed without a branch on the (unpredictable) test */
      const int32_t t0 = g->start[bins[q]] > (int32_t)ta ? g->start[bins[q]] : (int32_t)ta + 1;
      for (int32_t t = t0; t < g->start[bins[q] + 1]; t++) {
        const double pb = w->sp[t];
        double Dx = ax - w->sx[t], Dy = ay - w->sy[t];
        epi_box_minimg(box, &Dx, &Dy);
        const double reach = pa + pb, D2 = Dx * Dx + Dy * Dy;
        bt->pt[np] = t;
        bt->pdx[np] = Dx;
        bt->pdy[np] = Dy;
        bt->pd2[np] = D2;
        np += (pb != 0) & (D2 < reach * reach);
        if (np == CIL_PAIRS) {
          cell_pairs(w, bt, &n, P_in, P_out, a, pa, np, flush_at);
          np = 0;
        }
      }
    }
    cell_pairs(w, bt, &n, P_in, P_out, a, pa, np, flush_at);
  }
  batch_flush(w, bt, &n);
  w->n_pairs = n.pairs;
  w->n_inside = n.inside;
  w->n_retracted = n.retracted;
  w->n_walks_scalar = n.walks_scalar;
  return EPI_OK;
}
