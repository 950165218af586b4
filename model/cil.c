#include "cil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h" /* error codes */

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define EPI_CIL_HAVE_AVX2 1
#else
#define EPI_CIL_HAVE_AVX2 0
#endif
#if EPI_CIL_HAVE_AVX2
#include <immintrin.h>
#endif
/* Pairs of a cell listed before their ways are processed (epi_cil_apply) */
#define CIL_PAIRS 256
/* A vector's lanes: the arrays that the AVX2 code stores or reads whole vectors of have this
 * many entries more */
#define EPI_CIL_WALK_PAD 4

/* One way of a pair of cells: cell X's rays PX against cell Y's contour PY, with X's centre
 * at (Dx, Dy) from Y's; out is X's output row. */
typedef struct {
  const double *PX, *PY;
  double *out;
  double Dx, Dy;
} cil_way;

/* The state of the retractions' walks still going: the tip d and the path v back to X's
 * centre (relative to Y's centre), the ray's length, the position s on the path, Y's sector k
 * and row yo, and the tip's index q in the list of tips inside. */
#define CIL_N (EPI_CIL_BATCH + EPI_CIL_WALK_PAD)
typedef struct {
  double dx[CIL_N], dy[CIL_N], vx[CIL_N], vy[CIL_N], len[CIL_N], s[CIL_N];
  int64_t yo[CIL_N];
  int32_t k[CIL_N], q[CIL_N];
} cil_walks;

/* The candidates of many ways (the pairs of several cells' turns, until CIL_FLUSH), so that
 * the sector tests and the retractions run as long loops instead of a few iterations per
 * pair (the branches that end short loops mispredict, and the vectorised guesses need many).
 * About 1 MB, once per workspace (a flush touches the first ~1100 entries of each array). */
struct epi_cil_batch {
  int n, nways;
  cil_way way[EPI_CIL_BATCH];
  const double *P;    /* P_in: every PY is P + a multiple of m */
  /* (EPI_CIL_WALK_PAD more: way_candidates_avx2 stores whole vectors) */
  int cj[EPI_CIL_BATCH + EPI_CIL_WALK_PAD], cw[EPI_CIL_BATCH + EPI_CIL_WALK_PAD];
  int kin[EPI_CIL_BATCH], flag[EPI_CIL_BATCH];
  ptrdiff_t yo[EPI_CIL_BATCH + EPI_CIL_WALK_PAD]; /* PY - P of the candidate's way */
  double tx[EPI_CIL_BATCH + EPI_CIL_WALK_PAD], ty[EPI_CIL_BATCH + EPI_CIL_WALK_PAD];
  /* The retractions' sector walks, one step of every walk at a time (walk_pass_avx2): the
   * walks still going (two buffers: each step reads one, writes the other), the walks
   * finished (rq: which, rv: length), the walks left to retract_from (fb), and each tip's
   * length by its index in the list of tips inside (res). */
  cil_walks walk[2];
  int32_t rq[CIL_N], fb[EPI_CIL_BATCH], idx[EPI_CIL_BATCH];
  double rv[CIL_N];
  double res[EPI_CIL_BATCH];
  /* Which lanes of 4 to keep, by the mask of the lanes kept: the lanes' indices in order, as
   * pairs of 32-bit halves (doubles) and as 32-bit lanes (the AVX2 code's permutations; set
   * by epi_cil_alloc) */
  int32_t perm_pd[16][8], perm_epi32[16][8];
  /* sector k's directions cos phi_k, sin phi_k, cos phi_k+1, sin phi_k+1 in one row (the
   * AVX2 walks read a row a lane instead of gathering; set by epi_cil_alloc) */
  double trig4[EPI_CIL_MAX_M][4];
  /* epi_cil_apply's pairs of the current cell A (cell_pairs) and their cones */
  int32_t pt[CIL_PAIRS];
  double pdx[CIL_PAIRS], pdy[CIL_PAIRS], pd2[CIL_PAIRS];
  int pc[4 * CIL_PAIRS];
};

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

/* The sector walk of epi_cil_retract, starting from the tip's sector k. */
static double retract_from(const epi_cil *w, const double *PB, double Dx, double Dy, int j,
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
  return retract_from(w, PB, Dx, Dy, j, len, sector_of(w, dx, dy));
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

/* The guess of a sector as a float in [0, m - 1/2] (truncate it): direction_f's polynomial
 * with every choice an arithmetic select (no control flow, so that GCC vectorises the loop
 * over a pair's candidates: 4 at a time in SSE2); any sector is a valid guess. */
static inline float sector_guess_f(float x, float y, float inv_dphi, float kmax)
{
  float ax = fabsf(x), ay = fabsf(y);
  float mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  float a = mn / (mx + 1e-30f), s = a * a;
  float r = ((-0.0464964749f * s + 0.15931422f) * s - 0.327622764f) * s * a + a;
  float sw = ay > ax ? 1.0f : 0.0f, nx = x < 0 ? 1.0f : 0.0f, ny = y < 0 ? 1.0f : 0.0f;
  r = r + sw * ((float)M_PI_2 - 2 * r);
  r = r + nx * ((float)M_PI - 2 * r);
  r = r + ny * (2.0f * (float)M_PI - 2 * r);
  float k = r * inv_dphi;
  k = k < kmax ? k : kmax;
  return k > 0 ? k : 0;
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

#if EPI_CIL_HAVE_AVX2
/* way_candidates with AVX2, the cone (j0, nj) given: 4 rays of it at a time (each run up to
 * the wrap at ray m read with masked loads), the kept lanes packed by a permutation from the
 * batch's perm_* tables; the same IEEE operations as way_candidates, so the same candidates
 * with the same tips.  Stores whole vectors (the batch's padding). */
__attribute__((target("avx2"))) static void way_candidates_avx2(
    const epi_cil *w, epi_cil_batch *bt, const double *PX, const double *PY, double py,
    double Dx, double Dy, int j0, int nj, double *out)
{
  const int m = w->m;
  const int g = bt->nways;
  const ptrdiff_t yo = PY - bt->P;
  int n = bt->n;
  const __m256d vDx = _mm256_set1_pd(Dx), vDy = _mm256_set1_pd(Dy);
  const __m256d vpy2 = _mm256_set1_pd(py * py), zero = _mm256_setzero_pd();
  const __m256i lane = _mm256_setr_epi64x(0, 1, 2, 3);
  const __m128i lane32 = _mm_setr_epi32(0, 1, 2, 3);
  const __m128i vg = _mm_set1_epi32(g);
  const __m256i vyo = _mm256_set1_epi64x((long long)yo);
  for (int j = j0, left = nj; left > 0; j = 0) {
    const int run = m - j < left ? m - j : left; /* rays j .. j + run - 1, no wrap */
    left -= run;
    for (int o = j; o < j + run; o += 4) {
      const __m256i lm = _mm256_cmpgt_epi64(_mm256_set1_epi64x(j + run - o), lane);
      const __m256d L = _mm256_maskload_pd(PX + o, lm);
      const __m256d c = _mm256_maskload_pd(w->cosj + o, lm);
      const __m256d sn = _mm256_maskload_pd(w->sinj + o, lm);
      const __m256d dx = _mm256_add_pd(vDx, _mm256_mul_pd(L, c));
      const __m256d dy = _mm256_add_pd(vDy, _mm256_mul_pd(L, sn));
      const __m256d r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
      /* lanes past the run have L = 0: never kept */
      const __m256d keep = _mm256_and_pd(_mm256_cmp_pd(r2, vpy2, _CMP_LT_OQ),
                                         _mm256_cmp_pd(L, zero, _CMP_GT_OQ));
      const int bits = _mm256_movemask_pd(keep);
      const __m256i pd = _mm256_loadu_si256((const __m256i *)bt->perm_pd[bits]);
      const __m256i p32 = _mm256_loadu_si256((const __m256i *)bt->perm_epi32[bits]);
      _mm256_storeu_pd(bt->tx + n, _mm256_castps_pd(_mm256_permutevar8x32_ps(
                                       _mm256_castpd_ps(dx), pd)));
      _mm256_storeu_pd(bt->ty + n, _mm256_castps_pd(_mm256_permutevar8x32_ps(
                                       _mm256_castpd_ps(dy), pd)));
      const __m256i jv = _mm256_castsi128_si256(_mm_add_epi32(_mm_set1_epi32(o), lane32));
      _mm_storeu_si128((__m128i *)(bt->cj + n),
                       _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(jv, p32)));
      _mm_storeu_si128((__m128i *)(bt->cw + n), vg);
      _mm256_storeu_si256((__m256i *)(bt->yo + n), vyo);
      n += __builtin_popcount((unsigned)bits);
    }
  }
  if (n == bt->n) return;
  bt->n = n;
  bt->way[g] = (cil_way){PX, PY, out, Dx, Dy};
  bt->nways = g + 1;
}
#endif

/* Stage 2 of the batch, without control flow so that GCC vectorises both loops: each
 * candidate's sector guessed (kin) and confirmed, and the inside test in it (flag 1 inside,
 * 0 outside, 2 the guess not confirmed: rare, batch_flush decides).  Every lane does the
 * scalar code's IEEE operations in the same order (no contraction into FMA: ISO C mode
 * has -ffp-contract=off, and AVX2 does not enable FMA), so both builds below give the same
 * bits. */
static inline __attribute__((always_inline)) void batch_sectors_body(const epi_cil *w,
                                                                     epi_cil_batch *bt)
{
  const int m = w->m, nb = bt->n;
  const float inv_f = (float)w->inv_dphi;
  const float kmax = (float)m - 0.5f; /* truncates to m - 1 */
  int *kin = bt->kin, *flag = bt->flag;
  const double *tx = bt->tx, *ty = bt->ty;
  for (int q = 0; q < nb; q++) kin[q] = (int)sector_guess_f((float)tx[q], (float)ty[q], inv_f, kmax);
  const double *c = w->cosj, *sn = w->sinj, *P = bt->P;
  const double sdp = w->sin_dphi;
  const ptrdiff_t *yo = bt->yo;
  for (int q = 0; q < nb; q++) {
    const double dx = tx[q], dy = ty[q];
    const int k = kin[q], k1 = k + 1 - m * (k + 1 == m);
    const double c0 = c[k], s0 = sn[k], c1 = c[k + 1], s1 = sn[k + 1];
    /* sector_exact's test, then edge_side's expressions */
    const int ok = (c0 * dy - s0 * dx >= 0) & (c1 * dy - s1 * dx < 0) &
                   (dx * dx + dy * dy > 1e-200);
    const double pk = P[yo[q] + k], pk1 = P[yo[q] + k1];
    const double ex = pk1 * c1 - pk * c0, ey = pk1 * s1 - pk * s0;
    const int in = ex * dy - ey * dx + pk * pk1 * sdp > 0;
    flag[q] = ok * in + 2 * (1 - ok);
  }
}

static void batch_sectors_base(const epi_cil *w, epi_cil_batch *bt)
{
  batch_sectors_body(w, bt);
}

#if EPI_CIL_HAVE_AVX2
/* The same for processors with AVX2 (w->simd): 4 doubles a lane, and gathers for the
 * sectors' table entries and rays, which baseline x86-64 (SSE2) lacks, so GCC leaves the
 * second loop scalar there. */
__attribute__((target("avx2"))) static void batch_sectors_avx2(const epi_cil *w,
                                                               epi_cil_batch *bt)
{
  batch_sectors_body(w, bt);
}
#endif

#if EPI_CIL_HAVE_AVX2
#define CIL_AVX2_INLINE static inline __attribute__((target("avx2"), always_inline))
/* v's lanes kept by perm (a row of epi_cil_batch.perm_*) stored from dst on, a whole vector */
CIL_AVX2_INLINE void keep_pd(double *dst, __m256d v, __m256i perm)
{
  _mm256_storeu_pd(dst, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), perm)));
}
CIL_AVX2_INLINE void keep_epi64(int64_t *dst, __m256i v, __m256i perm)
{
  _mm256_storeu_si256((__m256i *)dst, _mm256_permutevar8x32_epi32(v, perm));
}
CIL_AVX2_INLINE void keep_epi32(int32_t *dst, __m128i v, __m256i perm32)
{
  _mm_storeu_si128((__m128i *)dst, _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(
                                       _mm256_castsi128_si256(v), perm32)));
}

/* One step of retract_from's sector walk for the n walks of S, 4 at a time: retract_from's
 * IEEE operations in its order, lane by lane (the divisions done for every lane and the
 * results selected, where retract_from divides only when it uses the quotient: the selected
 * values are the same).  The walks finished are appended to bt->rq, rv (*nr of them), those
 * through Y's centre (where retract_from looks the sector up again) to bt->fb (*nf), and the
 * others, a sector on, to D; returns how many.  S's entries [n, n + 3] are read (padding). */
__attribute__((target("avx2"))) static int walk_pass_avx2(const epi_cil *w, epi_cil_batch *bt,
                                                          const cil_walks *S, int n,
                                                          cil_walks *D, int *nr, int *nf)
{
  const int m = w->m;
  const double *P = bt->P;
  const __m256d sdp = _mm256_set1_pd(w->sin_dphi), zero = _mm256_setzero_pd();
  const __m256d one = _mm256_set1_pd(1.0), inf = _mm256_set1_pd(INFINITY);
  const __m256d tiny = _mm256_set1_pd(1e-24), sign = _mm256_set1_pd(-0.0);
  const __m128i vm = _mm_set1_epi32(m), vm1 = _mm_set1_epi32(m - 1), vone = _mm_set1_epi32(1);
  const __m128i vzero = _mm_setzero_si128();
  int nn = 0, r = *nr;
  for (int q = 0; q < n; q += 4) {
    const __m128i k = _mm_loadu_si128((const __m128i *)(S->k + q));
    const __m128i kp1 = _mm_add_epi32(k, vone);
    const __m128i k1 = _mm_andnot_si128(_mm_cmpeq_epi32(kp1, vm), kp1);
    const __m256i yo = _mm256_loadu_si256((const __m256i *)(S->yo + q));
    /* Y's rays k and k + 1 (mod m) and the sectors' directions (trig4), lane by lane:
     * plain loads, cheaper than gathers here */
    const int k_0 = _mm_extract_epi32(k, 0), k_1 = _mm_extract_epi32(k, 1);
    const int k_2 = _mm_extract_epi32(k, 2), k_3 = _mm_extract_epi32(k, 3);
    const double *y0 = P + S->yo[q], *y1 = P + S->yo[q + 1], *y2 = P + S->yo[q + 2],
                 *y3 = P + S->yo[q + 3];
    const __m256d a02 = _mm256_set_m128d(_mm_set_pd(y2[k_2 + 1 == m ? 0 : k_2 + 1], y2[k_2]),
                                         _mm_set_pd(y0[k_0 + 1 == m ? 0 : k_0 + 1], y0[k_0]));
    const __m256d a13 = _mm256_set_m128d(_mm_set_pd(y3[k_3 + 1 == m ? 0 : k_3 + 1], y3[k_3]),
                                         _mm_set_pd(y1[k_1 + 1 == m ? 0 : k_1 + 1], y1[k_1]));
    const __m256d pk = _mm256_unpacklo_pd(a02, a13), pk1 = _mm256_unpackhi_pd(a02, a13);
    const __m256d r0 = _mm256_loadu_pd(bt->trig4[k_0]);
    const __m256d r1 = _mm256_loadu_pd(bt->trig4[k_1]);
    const __m256d r2_ = _mm256_loadu_pd(bt->trig4[k_2]);
    const __m256d r3 = _mm256_loadu_pd(bt->trig4[k_3]);
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
    const __m256d t2 = _mm256_unpacklo_pd(r2_, r3), t3 = _mm256_unpackhi_pd(r2_, r3);
    const __m256d ck = _mm256_permute2f128_pd(t0, t2, 0x20);
    const __m256d ck1 = _mm256_permute2f128_pd(t0, t2, 0x31);
    const __m256d sk = _mm256_permute2f128_pd(t1, t3, 0x20);
    const __m256d sk1 = _mm256_permute2f128_pd(t1, t3, 0x31);
    const __m256d dx = _mm256_loadu_pd(S->dx + q), dy = _mm256_loadu_pd(S->dy + q);
    const __m256d vx = _mm256_loadu_pd(S->vx + q), vy = _mm256_loadu_pd(S->vy + q);
    const __m256d len = _mm256_loadu_pd(S->len + q), s = _mm256_loadu_pd(S->s + q);
    /* ex = pk1 ck1 - pk ck, ey = pk1 sk1 - pk sk */
    const __m256d ex = _mm256_sub_pd(_mm256_mul_pd(pk1, ck1), _mm256_mul_pd(pk, ck));
    const __m256d ey = _mm256_sub_pd(_mm256_mul_pd(pk1, sk1), _mm256_mul_pd(pk, sk));
    /* f0 = ex dy - ey dx + pk pk1 sdp, f1 = ex vy - ey vx */
    const __m256d f0 = _mm256_add_pd(_mm256_sub_pd(_mm256_mul_pd(ex, dy), _mm256_mul_pd(ey, dx)),
                                     _mm256_mul_pd(_mm256_mul_pd(pk, pk1), sdp));
    const __m256d f1 = _mm256_sub_pd(_mm256_mul_pd(ex, vy), _mm256_mul_pd(ey, vx));
    const __m256d s_edge = _mm256_blendv_pd(inf, _mm256_div_pd(_mm256_xor_pd(f0, sign), f1),
                                            _mm256_cmp_pd(f1, zero, _CMP_LT_OQ));
    /* g = cross(u_k, q), h = cross(u_k+1, q) */
    const __m256d g0 = _mm256_sub_pd(_mm256_mul_pd(ck, dy), _mm256_mul_pd(sk, dx));
    const __m256d g1 = _mm256_sub_pd(_mm256_mul_pd(ck, vy), _mm256_mul_pd(sk, vx));
    const __m256d h0 = _mm256_sub_pd(_mm256_mul_pd(ck1, dy), _mm256_mul_pd(sk1, dx));
    const __m256d h1 = _mm256_sub_pd(_mm256_mul_pd(ck1, vy), _mm256_mul_pd(sk1, vx));
    const __m256d s_lo = _mm256_blendv_pd(inf, _mm256_div_pd(_mm256_xor_pd(g0, sign), g1),
                                          _mm256_cmp_pd(g1, zero, _CMP_LT_OQ));
    const __m256d s_hi = _mm256_blendv_pd(inf, _mm256_div_pd(_mm256_xor_pd(h0, sign), h1),
                                          _mm256_cmp_pd(h1, zero, _CMP_GT_OQ));
    /* the edge first: the length, or 0 when the edge is beyond A's centre */
    const __m256d edge = _mm256_and_pd(_mm256_cmp_pd(s_edge, s_lo, _CMP_LE_OQ),
                                       _mm256_cmp_pd(s_edge, s_hi, _CMP_LE_OQ));
    const __m256d se = _mm256_blendv_pd(s_edge, s, _mm256_cmp_pd(s_edge, s, _CMP_LT_OQ));
    __m256d L = _mm256_mul_pd(len, _mm256_sub_pd(one, se));
    L = _mm256_blendv_pd(_mm256_blendv_pd(L, len, _mm256_cmp_pd(L, len, _CMP_GT_OQ)), zero,
                         _mm256_cmp_pd(L, zero, _CMP_LT_OQ));
    L = _mm256_blendv_pd(L, zero, _mm256_cmp_pd(se, one, _CMP_GE_OQ));
    /* else a side first: 0 when A's centre is inside, else on into the next sector */
    const __m256d lo_first = _mm256_cmp_pd(s_lo, s_hi, _CMP_LT_OQ);
    const __m256d s_side = _mm256_blendv_pd(s_hi, s_lo, lo_first);
    const __m256d out_side = _mm256_cmp_pd(s_side, one, _CMP_GE_OQ);
    const __m256d s_new = _mm256_blendv_pd(s, s_side, _mm256_cmp_pd(s_side, s, _CMP_GT_OQ));
    const __m256d qx = _mm256_add_pd(dx, _mm256_mul_pd(s_new, vx));
    const __m256d qy = _mm256_add_pd(dy, _mm256_mul_pd(s_new, vy));
    const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                     _mm256_mul_pd(len, len));
    const __m256d near = _mm256_cmp_pd(
        _mm256_add_pd(_mm256_mul_pd(qx, qx), _mm256_mul_pd(qy, qy)), _mm256_mul_pd(tiny, r2),
        _CMP_LE_OQ);
    const int valid = n - q >= 4 ? 15 : (1 << (n - q)) - 1;
    const int doneb = _mm256_movemask_pd(_mm256_or_pd(edge, out_side)) & valid;
    const int nearb = _mm256_movemask_pd(near) & valid & ~doneb;
    const int goon = valid & ~doneb & ~nearb;
    const __m128i qv = _mm_loadu_si128((const __m128i *)(S->q + q));
    /* the walks finished */
    keep_pd(bt->rv + r, _mm256_blendv_pd(zero, L, edge),
            _mm256_loadu_si256((const __m256i *)bt->perm_pd[doneb]));
    keep_epi32(bt->rq + r, qv, _mm256_loadu_si256((const __m256i *)bt->perm_epi32[doneb]));
    r += __builtin_popcount((unsigned)doneb);
    /* the walks going on, into the next sector */
    const __m128i lo32 = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(
        _mm256_castpd_si256(lo_first), _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6)));
    const __m128i kdown = _mm_blendv_epi8(_mm_sub_epi32(k, vone), vm1, _mm_cmpeq_epi32(k, vzero));
    const __m256i gp = _mm256_loadu_si256((const __m256i *)bt->perm_pd[goon]);
    const __m256i gp32 = _mm256_loadu_si256((const __m256i *)bt->perm_epi32[goon]);
    keep_pd(D->dx + nn, dx, gp);
    keep_pd(D->dy + nn, dy, gp);
    keep_pd(D->vx + nn, vx, gp);
    keep_pd(D->vy + nn, vy, gp);
    keep_pd(D->len + nn, len, gp);
    keep_pd(D->s + nn, s_new, gp);
    keep_epi64(D->yo + nn, yo, gp);
    keep_epi32(D->k + nn, _mm_blendv_epi8(k1, kdown, lo32), gp32);
    keep_epi32(D->q + nn, qv, gp32);
    nn += __builtin_popcount((unsigned)goon);
    if (__builtin_expect(nearb != 0, 0))
      for (int l = 0; l < 4; l++)
        if (nearb >> l & 1) bt->fb[(*nf)++] = S->q[q + l];
  }
  *nr = r;
  return nn;
}
#endif

/* The retractions of the ni tips inside (cj, cw, kin, yo, tx, ty [0, ni)) into bt->res, by
 * passes of walk_pass_avx2 over the walks still going (compacted after each pass); a walk
 * still going after a few passes, or through B's centre, is left to retract_from from its
 * start (the walks are deterministic: the same result). */
#if EPI_CIL_HAVE_AVX2
#define CIL_WALK_PASSES 6
__attribute__((target("avx2"))) static void batch_walks_avx2(const epi_cil *w,
                                                             epi_cil_batch *bt, int ni,
                                                             size_t *n_scalar)
{
  const double *c = w->cosj, *sn = w->sinj;
  cil_walks *W = &bt->walk[0];
  for (int i = 0; i < ni; i++) {
    const int q = bt->idx[i];
    const cil_way *wy = &bt->way[bt->cw[q]];
    const int j = bt->cj[q];
    const double len = wy->PX[j];
    W->dx[i] = bt->tx[q];
    W->dy[i] = bt->ty[q];
    W->vx[i] = -len * c[j];
    W->vy[i] = -len * sn[j];
    W->len[i] = len;
    W->s[i] = 0;
    W->k[i] = bt->kin[q];
    W->yo[i] = bt->yo[q];
    W->q[i] = i;
  }
  int n = ni, nf = 0, nr = 0;
  for (int pass = 0; pass < CIL_WALK_PASSES && n > 0; pass++) {
    cil_walks *S = &bt->walk[pass & 1];
    W = &bt->walk[(pass + 1) & 1];
    for (int q = n; q < n + EPI_CIL_WALK_PAD; q++) { /* the last vector's padding */
      S->dx[q] = S->dx[0];
      S->dy[q] = S->dy[0];
      S->vx[q] = S->vx[0];
      S->vy[q] = S->vy[0];
      S->len[q] = S->len[0];
      S->s[q] = S->s[0];
      S->k[q] = S->k[0];
      S->yo[q] = S->yo[0];
      S->q[q] = S->q[0];
    }
    n = walk_pass_avx2(w, bt, S, n, W, &nr, &nf);
  }
  for (int q = 0; q < n; q++) bt->fb[nf++] = W->q[q];
  for (int i = 0; i < nr; i++) bt->res[bt->rq[i]] = bt->rv[i];
  *n_scalar += (size_t)nf;
  for (int f = 0; f < nf; f++) {
    const int i = bt->fb[f], q = bt->idx[i];
    const cil_way *wy = &bt->way[bt->cw[q]];
    const int j = bt->cj[q];
    bt->res[i] = retract_from(w, wy->PY, wy->Dx, wy->Dy, j, wy->PX[j], bt->kin[q]);
  }
}
#endif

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
    batch_sectors_avx2(w, bt);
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
  if (w->simd) batch_walks_avx2(w, bt, ni, &n->walks_scalar);
#endif
  for (int i = 0; i < ni; i++) {
    const int q = bt->idx[i];
    const cil_way *wy = &bt->way[cw[q]];
    const int j = cj[q];
    const double L = wy->PX[j];
#if EPI_CIL_HAVE_AVX2
    double Ln = w->simd ? bt->res[i] : retract_from(w, wy->PY, wy->Dx, wy->Dy, j, L, kin[q]);
#else
    double Ln = retract_from(w, wy->PY, wy->Dx, wy->Dy, j, L, kin[q]);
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
      way_candidates_avx2(w, bt, PA, P_in + b * m, pb, Dx, Dy, c[0], c[1], outa);
      way_candidates_avx2(w, bt, P_in + b * m, PA, pa, -Dx, -Dy, c[2], c[3], P_out + b * m);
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
