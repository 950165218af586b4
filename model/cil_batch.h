/* cil_batch.h - the batch of candidates of epi_cil_apply (model/cil.c): its layout, which
 * cil.c and its AVX2 paths (model/cil_avx2.c) share; the sector test's body, which both
 * builds compile (the same IEEE operations, so the same bits); and the AVX2 entry points,
 * called only when the processor has AVX2 (epi_cil.simd).  Internal to the contact
 * inhibition, not part of the public API (model/cil.h). */
#ifndef EPI_CIL_BATCH_H
#define EPI_CIL_BATCH_H

#include <stddef.h>
#include <stdint.h>

#include "cil.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define EPI_CIL_HAVE_AVX2 1
#else
#define EPI_CIL_HAVE_AVX2 0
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

/* The sector walk of epi_cil_retract from the tip's sector k (cil.c): the oracle of the
 * AVX2 walks, and their fallback for the walks they leave. */
double epi_cil_retract_from(const epi_cil *w, const double *PB, double Dx, double Dy, int j,
                            double len, int k);

#if EPI_CIL_HAVE_AVX2
/* cil_avx2.c: the candidates of one way (way_candidates in AVX2), the sector tests of the
 * batch (batch_sectors_body with AVX2), and the retractions of the ni tips inside into
 * bt->res (n_scalar: how many walks retract_from finished). */
void epi_cil_way_candidates_avx2(const epi_cil *w, epi_cil_batch *bt, const double *PX,
                                 const double *PY, double py, double Dx, double Dy, int j0,
                                 int nj, double *out);
void epi_cil_batch_sectors_avx2(const epi_cil *w, epi_cil_batch *bt);
void epi_cil_batch_walks_avx2(const epi_cil *w, epi_cil_batch *bt, int ni, size_t *n_scalar);
#endif

#endif
