/* libemd engine, cubic splines: the second-derivative solve (not-a-knot or
 * natural), the piecewise cursors cur_* and spline_sub_half, and the linear
 * interpolation cursor lin_*.  Uses util_tmpl.h only. */

/* w[j] = 1 / (t[j+1] - t[j]) for j < k-1: a loop the compiler vectorises,
 * so the divisions run two (SSE2) or more at a time */
static void
recip_steps(const R *t, R *w, size_t k)
{
    for (size_t j = 0; j + 1 < k; j++)
        w[j] = (R)1 / (t[j + 1] - t[j]);
}

/* Second derivatives M[0..k-1] of the interpolating cubic through (t, z).
 * w[k] is scratch and holds the reciprocal interval lengths on return (used
 * by the evaluation).  k = 1: constant; 2: line; 3: parabola (not-a-knot) or
 * natural; k >= 4: not-a-knot or natural, tridiagonal (Thomas) solve. */
static void
spline_solve(const R *t, const R *z, R *M, R *w, size_t k, int natural, int small_natural)
{
    natural = EMD_WITH_PYEMD && natural; /* left out of the build: not-a-knot only */
    small_natural = EMD_WITH_PYEMD && small_natural;
    if (k <= 2) {
        for (size_t i = 0; i < k; i++)
            M[i] = (R)0;
        recip_steps(t, w, k);
        return;
    }
    if (k == 3) {
        R h0 = t[1] - t[0], h1 = t[2] - t[1];
        R dd = ((z[2] - z[1]) / h1 - (z[1] - z[0]) / h0);
        if (natural || small_natural) {
            M[0] = M[2] = (R)0;
            M[1] = (R)3 * dd / (h0 + h1);
        } else {
            M[0] = M[1] = M[2] = (R)2 * dd / (h0 + h1);
        }
        recip_steps(t, w, k);
        return;
    }
    size_t last = k - 2; /* unknowns M[1..last] */
    recip_steps(t, w, k);
    R hp = t[1] - t[0];
    R sp = (z[1] - z[0]) * w[0];
    R cprev = (R)0, dprev = (R)0;
    for (size_t i = 1; i <= last; i++) {
        R hi = t[i + 1] - t[i];
#if EMD_R_IS_F32
        R si = (z[i + 1] - z[i]) / hi; /* float: keep the correctly rounded slope */
#else
        R si = (z[i + 1] - z[i]) * w[i];
#endif
        R sub = hp, dia = (R)2 * (hp + hi), sup = hi, rhs = (R)6 * (si - sp);
        if (!natural && (i == 1 || i == last)) {
            if (i == 1) {
                dia = (hp + hi) * (hp + (R)2 * hi) / hi;
                sup = (hi * hi - hp * hp) / hi;
            }
            if (i == last) {
                dia = (hp + hi) * ((R)2 * hp + hi) / hp;
                sub = (hp * hp - hi * hi) / hp;
            }
        }
        if (i == 1)
            sub = (R)0;
        if (i == last)
            sup = (R)0;
        R rd = (R)1 / (dia - sub * cprev);
        cprev = sup * rd;
        dprev = (rhs - sub * dprev) * rd;
        w[i] = cprev; /* the reciprocal at i has been used */
        M[i] = dprev;
        hp = hi;
        sp = si;
    }
    for (size_t i = last; i-- > 1;)
        M[i] -= w[i] * M[i + 1];
    if (natural) {
        M[0] = M[k - 1] = (R)0;
    } else {
        R h0 = t[1] - t[0], h1 = t[2] - t[1];
        M[0] = ((h0 + h1) * M[1] - h0 * M[2]) / h1;
        R ha = t[k - 2] - t[k - 3], hb = t[k - 1] - t[k - 2];
        M[k - 1] = ((ha + hb) * M[k - 2] - hb * M[k - 3]) / ha;
    }
    recip_steps(t, w, k);
}

#if EMDI_HOST_FAST
/* Two splines solved together (the two envelopes of a sift): each one is
 * exactly spline_solve's sequence of operations, but the forward and the back
 * sweeps of both run in one loop, so that the two chains of divisions (the
 * Thomas solve is bound by their latency) overlap.  Same bits as two
 * spline_solve calls. */
typedef struct thomas {
    const R *t, *z;
    R *M, *w;
    size_t k, last;
    int natural;
    R hp, sp, cprev, dprev;
} thomas;

static void
thomas_init(thomas *s, const R *t, const R *z, R *M, R *w, size_t k, int natural)
{
    s->t = t;
    s->z = z;
    s->M = M;
    s->w = w;
    s->k = k;
    s->last = k - 2;
    s->natural = natural;
    recip_steps(t, w, k);
    s->hp = t[1] - t[0];
    s->sp = (z[1] - z[0]) * w[0];
    s->cprev = (R)0;
    s->dprev = (R)0;
}

static inline void
thomas_fwd(thomas *s, size_t i)
{
    const R *t = s->t, *z = s->z;
    R hp = s->hp, hi = t[i + 1] - t[i];
#if EMD_R_IS_F32
    R si = (z[i + 1] - z[i]) / hi;
#else
    R si = (z[i + 1] - z[i]) * s->w[i];
#endif
    R sub = hp, dia = (R)2 * (hp + hi), sup = hi, rhs = (R)6 * (si - s->sp);
    size_t last = s->last;
    if (!s->natural && (i == 1 || i == last)) {
        if (i == 1) {
            dia = (hp + hi) * (hp + (R)2 * hi) / hi;
            sup = (hi * hi - hp * hp) / hi;
        }
        if (i == last) {
            dia = (hp + hi) * ((R)2 * hp + hi) / hp;
            sub = (hp * hp - hi * hi) / hp;
        }
    }
    if (i == 1)
        sub = (R)0;
    if (i == last)
        sup = (R)0;
    R rd = (R)1 / (dia - sub * s->cprev);
    s->cprev = sup * rd;
    s->dprev = (rhs - sub * s->dprev) * rd;
    s->w[i] = s->cprev;
    s->M[i] = s->dprev;
    s->hp = hi;
    s->sp = si;
}

static void
thomas_ends(thomas *s)
{
    const R *t = s->t;
    R *M = s->M;
    size_t k = s->k;
    if (s->natural) {
        M[0] = M[k - 1] = (R)0;
    } else {
        R h0 = t[1] - t[0], h1 = t[2] - t[1];
        M[0] = ((h0 + h1) * M[1] - h0 * M[2]) / h1;
        R ha = t[k - 2] - t[k - 3], hb = t[k - 1] - t[k - 2];
        M[k - 1] = ((ha + hb) * M[k - 2] - hb * M[k - 3]) / ha;
    }
    recip_steps(t, s->w, k);
}

static EMDI_HOT void
spline_solve2(const R *tA, const R *zA, R *MA, R *wA, size_t kA, const R *tB, const R *zB, R *MB,
              R *wB, size_t kB, int natural, int small_natural)
{
    if (kA < 4 || kB < 4) {
        spline_solve(tA, zA, MA, wA, kA, natural, small_natural);
        spline_solve(tB, zB, MB, wB, kB, natural, small_natural);
        return;
    }
    thomas a, b;
    thomas_init(&a, tA, zA, MA, wA, kA, natural);
    thomas_init(&b, tB, zB, MB, wB, kB, natural);
    size_t i = 1, lo = a.last < b.last ? a.last : b.last;
    for (; i <= lo; i++) {
        thomas_fwd(&a, i);
        thomas_fwd(&b, i);
    }
    for (; i <= a.last; i++)
        thomas_fwd(&a, i);
    for (; i <= b.last; i++)
        thomas_fwd(&b, i);
    size_t ia = a.last, ib = b.last;
    for (; ia > 1 && ib > 1; ia--, ib--) {
        MA[ia - 1] -= wA[ia - 1] * MA[ia];
        MB[ib - 1] -= wB[ib - 1] * MB[ib];
    }
    for (; ia > 1; ia--)
        MA[ia - 1] -= wA[ia - 1] * MA[ia];
    for (; ib > 1; ib--)
        MB[ib - 1] -= wB[ib - 1] * MB[ib];
    thomas_ends(&a);
    thomas_ends(&b);
}
#else
/* the small code: one spline after the other */
static void
spline_solve2(const R *tA, const R *zA, R *MA, R *wA, size_t kA, const R *tB, const R *zB, R *MB,
              R *wB, size_t kB, int natural, int small_natural)
{
    spline_solve(tA, zA, MA, wA, kA, natural, small_natural);
    spline_solve(tB, zB, MB, wB, kB, natural, small_natural);
}
#endif

/* Cursor over the intervals of one spline for increasing integer samples. */
typedef struct cur {
    const R *t, *z, *M, *ih; /* ih: reciprocal interval lengths (spline_solve's w) */
    size_t k, j, next;
    R t0, c0, c1, c2, c3;
} cur;

static void
cur_set(cur *c, size_t j)
{
    c->j = j;
    if (c->k == 1) {
        c->t0 = c->t[0];
        c->c0 = c->z[0];
        c->c1 = c->c2 = c->c3 = (R)0;
        c->next = SIZE_MAX;
        return;
    }
    R h = c->t[j + 1] - c->t[j], ih = c->ih[j];
    c->t0 = c->t[j];
    c->c0 = c->z[j];
    c->c1 = (c->z[j + 1] - c->z[j]) * ih - h * ((R)2 * c->M[j] + c->M[j + 1]) * (R)(1.0 / 6.0);
    c->c2 = (R)0.5 * c->M[j];
    c->c3 = (c->M[j + 1] - c->M[j]) * ih * (R)(1.0 / 6.0);
    c->next = (j + 2 < c->k) ? ceil_idx(c->t[j + 1]) : SIZE_MAX;
}

static void
cur_init(cur *c, const R *t, const R *z, const R *M, const R *ih, size_t k, size_t i0)
{
    c->t = t;
    c->z = z;
    c->M = M;
    c->ih = ih;
    c->k = k;
    size_t j = 0;
    while (j + 2 < k && t[j + 1] <= (R)i0)
        j++;
    cur_set(c, j);
}

#if EMDI_HOST_FAST
/* spline_half_blk's x -= y for one block of cnt intervals from sample i (its
 * halved coefficients b0..b3, knots bt, ends bn): the values y of the
 * intervals of at most W samples go to yb first, in W lanes that the next
 * interval overwrites (stores only: no load waits for an overlapping
 * store), and x[ib..i) -= yb once per block or before a longer interval,
 * which goes to x itself.  Returns the next sample. */
static inline size_t
blk_sub(const R *b0, const R *b1, const R *b2, const R *b3, const R *bt, const size_t *bn,
        size_t cnt, R *x, size_t i, size_t L, R *yb, int32_t W)
{
    size_t ib = i;
    for (size_t q = 0; q < cnt && i < L; q++) {
        size_t e = bn[q] < L ? bn[q] : L;
        const R c0 = b0[q], c1 = b1[q], c2 = b2[q], c3 = b3[q];
        const R d0 = ridx(i) - bt[q];
        const int32_t m = (int32_t)(e - i);
        if (m <= W) {
            R *yq = yb + (i - ib);
            for (int32_t p = 0; p < W; p++) {
                R d = d0 + (R)p;
                yq[p] = c0 + d * (c1 + d * (c2 + d * c3));
            }
        } else {
            R *xb = x + ib;
            for (size_t p = 0; p < i - ib; p++)
                xb[p] -= yb[p];
            R *xi = x + i;
            for (int32_t p = 0; p < m; p++) {
                R d = d0 + (R)p;
                xi[p] -= c0 + d * (c1 + d * (c2 + d * c3));
            }
            ib = e;
        }
        i = e;
    }
    R *xb = x + ib;
    for (size_t p = 0; p < i - ib; p++)
        xb[p] -= yb[p];
    return i;
}

/* x[i] -= S(i) / 2 (store = 0: spline_sub_half) or x[i] = S(i) / 2 (store =
 * 1: lean_half) for k >= 2 knots, host code: the halved coefficients of
 * blocks of 32 intervals first (cur_set's expressions, in a loop the
 * compiler vectorises), then the samples; intervals of at most 4 samples
 * (dense extrema) in four fixed lanes, the lanes beyond the interval keeping
 * x, instead of a loop whose length changes from interval to interval.  The
 * same operations on every sample as the cursor: the same bits. */
static inline void
spline_half_blk(const R *t, const R *z, const R *M, const R *ih, size_t k, R *x, size_t L,
                int store)
{
    enum { BLK = 32 };
    R b0[BLK], b1[BLK], b2[BLK], b3[BLK], bt[BLK];
    size_t bn[BLK];
    R yb[8 * BLK + 8];
    size_t j = 0, i = 0;
    while (j + 2 < k && t[j + 1] <= (R)0) /* cur_init(.., 0) */
        j++;
    while (i < L && j + 1 < k) {
        size_t cnt = k - 1 - j;
        if (cnt > BLK)
            cnt = BLK;
        for (size_t q = 0; q < cnt; q++) {
            size_t a = j + q;
            R h = t[a + 1] - t[a], w = ih[a];
            R c1 = (z[a + 1] - z[a]) * w - h * ((R)2 * M[a] + M[a + 1]) * (R)(1.0 / 6.0);
            R c2 = (R)0.5 * M[a];
            R c3 = (M[a + 1] - M[a]) * w * (R)(1.0 / 6.0);
            b0[q] = (R)0.5 * z[a];
            b1[q] = (R)0.5 * c1;
            b2[q] = (R)0.5 * c2;
            b3[q] = (R)0.5 * c3;
            bt[q] = t[a];
        }
        for (size_t q = 0; q < cnt; q++)
            bn[q] = j + q + 2 < k ? ceil_idx(t[j + q + 1]) : SIZE_MAX;
        if (!store) {
            /* short intervals in 4 lanes, or in 8 where the block's
             * intervals are longer than 3 samples on average (fewer long
             * ones, whose loop length changes at random) */
            size_t span = (bn[cnt - 1] < L ? bn[cnt - 1] : L) - i;
            if (span > 3u * cnt)
                i = blk_sub(b0, b1, b2, b3, bt, bn, cnt, x, i, L, yb, 8);
            else
                i = blk_sub(b0, b1, b2, b3, bt, bn, cnt, x, i, L, yb, 4);
            j += cnt;
            continue;
        }
        for (size_t q = 0; q < cnt && i < L; q++) {
            size_t e = bn[q] < L ? bn[q] : L;
            const R c0 = b0[q], c1 = b1[q], c2 = b2[q], c3 = b3[q];
            const R d0 = ridx(i) - bt[q];
            R *xi = x + i;
            const int32_t m = (int32_t)(e - i);
            if (m <= 4 && i + 4 <= L) {
                R v[4];
                for (int32_t p = 0; p < 4; p++) {
                    R d = d0 + (R)p;
                    R y = c0 + d * (c1 + d * (c2 + d * c3));
                    if (!store)
                        y = xi[p] - y;
                    v[p] = p < m ? y : xi[p];
                }
                for (int32_t p = 0; p < 4; p++)
                    xi[p] = v[p];
            } else if (store) {
                for (int32_t p = 0; p < m; p++) {
                    R d = d0 + (R)p;
                    xi[p] = c0 + d * (c1 + d * (c2 + d * c3));
                }
            } else {
                for (int32_t p = 0; p < m; p++) {
                    R d = d0 + (R)p;
                    xi[p] -= c0 + d * (c1 + d * (c2 + d * c3));
                }
            }
            i = e;
        }
        j += cnt;
    }
}

static EMDI_HOT void
spline_sub_half_blk(const R *t, const R *z, const R *M, const R *ih, size_t k, R *x, size_t L)
{
    spline_half_blk(t, z, M, ih, k, x, L, 0);
}
#endif

/* x[i] -= S(i) / 2 for i in [0, L): one cursor, no per-sample tests */
static void
spline_sub_half(const R *t, const R *z, const R *M, const R *ih, size_t k, R *x, size_t L)
{
#if EMDI_HOST_FAST
    /* dense knots (intervals shorter than 32 samples on average): the
     * blocks; long intervals run faster through the cursor's loop */
    if (k >= 2 && k * 32 > L) {
        spline_sub_half_blk(t, z, M, ih, k, x, L);
        return;
    }
#endif
    cur c;
    cur_init(&c, t, z, M, ih, k, 0);
    size_t i = 0;
    while (i < L) {
        size_t e = c.next < L ? c.next : L;
        /* halving is exact in binary floating point */
        const R c0 = (R)0.5 * c.c0, c1 = (R)0.5 * c.c1, c2 = (R)0.5 * c.c2, c3 = (R)0.5 * c.c3;
        const R d0 = ridx(i) - c.t0; /* exact; d0 + q below is exact too */
        R *xi = x + i;
        /* an integer counter lets the compiler vectorise this loop */
        const int32_t m = (int32_t)(e - i);
        for (int32_t q = 0; q < m; q++) {
            R d = d0 + (R)q;
            xi[q] -= c0 + d * (c1 + d * (c2 + d * c3));
        }
        i = e;
        if (i < L)
            cur_set(&c, c.j + 1);
    }
}

#if EMDI_SIMD
static EMDI_TWIN_BASE void
spline_solve2_base(const R *tA, const R *zA, R *MA, R *wA, size_t kA, const R *tB, const R *zB,
                   R *MB, R *wB, size_t kB, int natural, int small_natural)
{
    spline_solve2(tA, zA, MA, wA, kA, tB, zB, MB, wB, kB, natural, small_natural);
}

static EMDI_TWIN_AVX2 void
spline_solve2_avx2(const R *tA, const R *zA, R *MA, R *wA, size_t kA, const R *tB, const R *zB,
                   R *MB, R *wB, size_t kB, int natural, int small_natural)
{
    spline_solve2(tA, zA, MA, wA, kA, tB, zB, MB, wB, kB, natural, small_natural);
}

static EMDI_TWIN_BASE void
spline_solve_base(const R *t, const R *z, R *M, R *w, size_t k, int natural, int small_natural)
{
    spline_solve(t, z, M, w, k, natural, small_natural);
}

static EMDI_TWIN_AVX2 void
spline_solve_avx2(const R *t, const R *z, R *M, R *w, size_t k, int natural, int small_natural)
{
    spline_solve(t, z, M, w, k, natural, small_natural);
}

static EMDI_TWIN_BASE void
spline_sub_half_base(const R *t, const R *z, const R *M, const R *ih, size_t k, R *x, size_t L)
{
    spline_sub_half(t, z, M, ih, k, x, L);
}

static EMDI_TWIN_AVX2 void
spline_sub_half_avx2(const R *t, const R *z, const R *M, const R *ih, size_t k, R *x, size_t L)
{
    spline_sub_half(t, z, M, ih, k, x, L);
}

#if EMDI_AVX512 && !EMD_R_IS_F32
static EMDI_TWIN_AVX512 void
spline_solve2_avx512(const R *tA, const R *zA, R *MA, R *wA, size_t kA, const R *tB, const R *zB,
                     R *MB, R *wB, size_t kB, int natural, int small_natural)
{
    spline_solve2(tA, zA, MA, wA, kA, tB, zB, MB, wB, kB, natural, small_natural);
}

static EMDI_TWIN_AVX512 void
spline_solve_avx512(const R *t, const R *z, R *M, R *w, size_t k, int natural, int small_natural)
{
    spline_solve(t, z, M, w, k, natural, small_natural);
}

static EMDI_TWIN_AVX512 void
spline_sub_half_avx512(const R *t, const R *z, const R *M, const R *ih, size_t k, R *x, size_t L)
{
    spline_sub_half(t, z, M, ih, k, x, L);
}

/* spline_solve2(), spline_sub_half() and spline_solve() through the
 * context's twin */
#define EMDI_PICK3(c, f, ...)                   \
    ((c)->avx2 == 2   ? f##_avx512(__VA_ARGS__) \
     : (c)->avx2 == 1 ? f##_avx2(__VA_ARGS__)   \
                      : f##_base(__VA_ARGS__))
#define SPLINE_SOLVE2(c, ...)   EMDI_PICK3(c, spline_solve2, __VA_ARGS__)
#define SPLINE_SUB_HALF(c, ...) EMDI_PICK3(c, spline_sub_half, __VA_ARGS__)
#define SPLINE_SOLVE(c, ...)    EMDI_PICK3(c, spline_solve, __VA_ARGS__)
#else
/* spline_solve2() and spline_sub_half() through the context's twin */
#define SPLINE_SOLVE2(c, ...) \
    ((c)->avx2 ? spline_solve2_avx2(__VA_ARGS__) : spline_solve2_base(__VA_ARGS__))
#define SPLINE_SUB_HALF(c, ...) \
    ((c)->avx2 ? spline_sub_half_avx2(__VA_ARGS__) : spline_sub_half_base(__VA_ARGS__))
#define SPLINE_SOLVE(c, ...) \
    ((c)->avx2 ? spline_solve_avx2(__VA_ARGS__) : spline_solve_base(__VA_ARGS__))
#endif
#else
#define SPLINE_SOLVE(c, ...)    spline_solve(__VA_ARGS__)
#define SPLINE_SOLVE2(c, ...)   spline_solve2(__VA_ARGS__)
#define SPLINE_SUB_HALF(c, ...) spline_sub_half(__VA_ARGS__)
#endif

static R
cur_val(const cur *c, size_t i)
{
    R d = ridx(i) - c->t0;
    return c->c0 + d * (c->c1 + d * (c->c2 + d * c->c3));
}

/* Linear interpolation cursor (constant beyond the outer knots). */
typedef struct lin {
    const R *t, *z;
    size_t k, j, next;
    R t0, z0, sl;
} lin;

/* interval j lies between t[j-1] and t[j]; j = 0 is before t[0] and j = k
 * after t[k-1] (constant extrapolation) */
static void
lin_set(lin *c, size_t j)
{
    c->j = j;
    if (j == 0 || j >= c->k) {
        size_t q = (j == 0) ? 0 : c->k - 1;
        c->t0 = c->t[q];
        c->z0 = c->z[q];
        c->sl = (R)0;
        c->next = (j == 0) ? ceil_idx(c->t[0]) : SIZE_MAX;
        return;
    }
    c->t0 = c->t[j - 1];
    c->z0 = c->z[j - 1];
    c->sl = (c->z[j] - c->z[j - 1]) / (c->t[j] - c->t[j - 1]);
    c->next = ceil_idx(c->t[j]);
}

static void
lin_init(lin *c, const R *t, const R *z, size_t k, size_t i0)
{
    c->t = t;
    c->z = z;
    c->k = k;
    size_t j = 0;
    while (j < k && t[j] <= (R)i0)
        j++;
    lin_set(c, j);
}

static R
lin_val(const lin *c, size_t i)
{
    return c->z0 + c->sl * ((R)i - c->t0);
}

static void
lin_adv(lin *c)
{
    lin_set(c, c->j + 1);
}
