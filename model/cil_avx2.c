/* cil_avx2.c - the AVX2 paths of contact inhibition (model/cil.c): a way's candidates 4
 * rays at a time, the batch's sector tests 4 candidates at a time, and the retractions'
 * sector walks one step of every walk at a time.  Each does the scalar code's IEEE
 * operations in its order, lane by lane, so the retracted lengths are the same bits
 * (tests/test_cil_equivalence.c, tests/test_cil_walks.c).  Compiled for baseline x86-64
 * with target("avx2") on each function; cil.c calls them only when the processor has AVX2
 * (epi_cil.simd, set by epi_cil_alloc). */
#include "cil_batch.h"

#if EPI_CIL_HAVE_AVX2
#include <immintrin.h>
#include <math.h>

/* way_candidates with AVX2, the cone (j0, nj) given: 4 rays of it at a time (each run up to
 * the wrap at ray m read with masked loads), the kept lanes packed by a permutation from the
 * batch's perm_* tables; the same IEEE operations as way_candidates, so the same candidates
 * with the same tips.  Stores whole vectors (the batch's padding). */
__attribute__((target("avx2"))) void epi_cil_way_candidates_avx2(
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

/* The same for processors with AVX2 (w->simd): 4 doubles a lane, and gathers for the
 * sectors' table entries and rays, which baseline x86-64 (SSE2) lacks, so GCC leaves the
 * second loop scalar there. */
__attribute__((target("avx2"))) void epi_cil_batch_sectors_avx2(const epi_cil *w,
                                                                 epi_cil_batch *bt)
{
  batch_sectors_body(w, bt);
}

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

/* The retractions of the ni tips inside (cj, cw, kin, yo, tx, ty [0, ni)) into bt->res, by
 * passes of walk_pass_avx2 over the walks still going (compacted after each pass); a walk
 * still going after a few passes, or through B's centre, is left to retract_from from its
 * start (the walks are deterministic: the same result). */
#define CIL_WALK_PASSES 6
__attribute__((target("avx2"))) void epi_cil_batch_walks_avx2(const epi_cil *w,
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
    bt->res[i] = epi_cil_retract_from(w, wy->PY, wy->Dx, wy->Dy, j, wy->PX[j], bt->kin[q]);
  }
}
#endif
