/* libemd engine, extrema and zero crossings: plateau placement, the extrema
 * scan with parabolic refinement, count_zc, the merge of the max/min lists, the
 * knot deduplication and scan_into (the scan into the context's knot regions).
 * Uses util_tmpl.h and ctx_tmpl.h. */

typedef struct scanres {
    size_t nM, nm, nzc;
} scanres;

/* Where a flat extremum x[a] = ... = x[b] is placed (opts.plateau CENTER or
 * ROUND; DROP is the caller's): scan() and the lean walk. */
static R
plateau_pos(size_t a, size_t b, int plat)
{
    if (EMD_WITH_PYEMD && plat == EMD_PLATEAU_ROUND) {
        size_t q = a + b, f = q / 2; /* round q/2 half to even */
        if ((q & 1u) && (f & 1u))
            f++;
        return (R)f;
    }
    return (R)0.5 * (R)(a + b);
}

/* Zero crossings of x[0..L-1]: sign changes between non-zero samples
 * (scan() and the lean walk). */
static size_t
count_zc(const R *x, size_t L)
{
    size_t nzc = 0;
    int zs = 0;
    for (size_t k = 0; k < L; k++) {
        int sg = (x[k] > (R)0) - (x[k] < (R)0);
        nzc += (size_t)((sg != 0) & (zs != 0) & (sg != zs));
        zs = sg != 0 ? sg : zs;
    }
    return nzc;
}

#if EMDI_SIMD && !EMD_R_IS_F32
typedef double scan_v4d __attribute__((vector_size(32)));
typedef int64_t scan_v4l __attribute__((vector_size(32)));
typedef float scan_v8f __attribute__((vector_size(32)));
typedef int32_t scan_v8i __attribute__((vector_size(32)));
/* the lanes (as pairs of 32-bit halves) of the set bits of a 4-bit mask,
 * first: a compress by vpermps */
static const int32_t scan_lut_avx2[16][8] = {
    {0, 0, 0, 0, 0, 0, 0, 0}, {0, 1, 0, 0, 0, 0, 0, 0}, {2, 3, 0, 0, 0, 0, 0, 0},
    {0, 1, 2, 3, 0, 0, 0, 0}, {4, 5, 0, 0, 0, 0, 0, 0}, {0, 1, 4, 5, 0, 0, 0, 0},
    {2, 3, 4, 5, 0, 0, 0, 0}, {0, 1, 2, 3, 4, 5, 0, 0}, {6, 7, 0, 0, 0, 0, 0, 0},
    {0, 1, 6, 7, 0, 0, 0, 0}, {2, 3, 6, 7, 0, 0, 0, 0}, {0, 1, 2, 3, 6, 7, 0, 0},
    {4, 5, 6, 7, 0, 0, 0, 0}, {0, 1, 4, 5, 6, 7, 0, 0}, {2, 3, 4, 5, 6, 7, 0, 0},
    {0, 1, 2, 3, 4, 5, 6, 7}};

/* scan()'s first pass, AVX2 (f64): four steps at a time while none of them is
 * flat.  Step q goes from x[i+q] to x[i+q+1]; it turns where its direction
 * differs from the one before (up: the direction of the step ending at i),
 * and the positions i+q where it turns are stored compressed at s1 + ne (four
 * lanes stored, ne advanced by their count: no branch per extremum).  The
 * same positions, in the same order, as the scalar steps.  Returns at a block
 * with a flat step or when fewer than 4 steps are left. */
static __attribute__((target("avx2"))) inline void
scan_p1_avx2(const R *x, size_t L, size_t *pi, size_t *pup, size_t *pne, R *s1)
{
    size_t i = *pi, up = *pup, ne = *pne;
    const scan_v4d lane = {0.0, 1.0, 2.0, 3.0};
    while (i + 5 <= L) {
        scan_v4d a, b;
        __builtin_memcpy(&a, x + i, sizeof a);
        __builtin_memcpy(&b, x + i + 1, sizeof b);
        scan_v4l eq = a == b;
        if (__builtin_ia32_movmskpd256((scan_v4d)eq) != 0)
            break;
        scan_v4l gt = b > a;
        unsigned u = (unsigned)__builtin_ia32_movmskpd256((scan_v4d)gt);
        unsigned turn = (u ^ ((u << 1) | (unsigned)up)) & 15u;
        scan_v4d pos = ridx(i) + lane;
        scan_v8i sel;
        __builtin_memcpy(&sel, scan_lut_avx2[turn], sizeof sel);
        scan_v8f pk = __builtin_ia32_permvarsf256((scan_v8f)pos, sel);
        __builtin_memcpy(s1 + ne, &pk, sizeof pk);
        ne += (size_t)((UINT64_C(0x4332322132212110) >> (4u * turn)) & 15u);
        up = (u >> 3) & 1u;
        i += 4;
    }
    *pi = i;
    *pup = up;
    *pne = ne;
}
#endif

#if EMDI_AVX512 && !EMD_R_IS_F32
typedef double scan_v8d __attribute__((vector_size(64)));

/* scan_p1_avx2 with AVX-512 (f64): eight steps at a time while none of them
 * is flat; the masks of the compares (vcmppd into a mask register) give the
 * turns as scan_p1_avx2's, and vcompresspd (register form) packs the
 * positions i+q of the turning steps into the low lanes, eight lanes stored
 * at s1 + ne (ne < i and i + 9 <= L: below s1 + L - 2, within the scratch
 * of both callers, scan_into's knot region and the lean M/w pair).  The same
 * positions, in the same order, as the scalar steps.  Returns at a block with
 * a flat step or when fewer than 8 steps are left. */
static __attribute__((target("avx2,avx512f,avx512vl,avx512bw,avx512dq,no-fma"))) inline void
scan_p1_avx512(const R *x, size_t L, size_t *pi, size_t *pup, size_t *pne, R *s1)
{
    size_t i = *pi, up = *pup, ne = *pne;
    const scan_v8d lane = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0}, zero = {0.0};
    while (i + 9 <= L) {
        scan_v8d a, b;
        __builtin_memcpy(&a, x + i, sizeof a);
        __builtin_memcpy(&b, x + i + 1, sizeof b);
        /* predicates 0: EQ_OQ, 0x1e: GT_OQ; 4: the current rounding */
        unsigned eq = __builtin_ia32_cmppd512_mask(a, b, 0, (unsigned char)0xff, 4);
        if (eq != 0)
            break;
        unsigned u = __builtin_ia32_cmppd512_mask(b, a, 0x1e, (unsigned char)0xff, 4);
        unsigned turn = (u ^ ((u << 1) | (unsigned)up)) & 255u;
        scan_v8d pos = ridx(i) + lane;
        scan_v8d pk = __builtin_ia32_compressdf512_mask(pos, zero, (unsigned char)turn);
        __builtin_memcpy(s1 + ne, &pk, sizeof pk);
        ne += (size_t)__builtin_popcount(turn);
        up = (u >> 7) & 1u;
        i += 8;
    }
    *pi = i;
    *pup = up;
    *pne = ne;
}
#endif

#if EMDI_AVX512 && !EMD_R_IS_F32
typedef long long scan_v8l __attribute__((vector_size(64))); /* as the builtins' */

/* where m, a, else b (m: lanes of all ones or zeros) */
static __attribute__((target("avx2,avx512f,avx512vl,avx512bw,avx512dq,no-fma"))) inline scan_v8d
scan_sel8(scan_v8l m, scan_v8d a, scan_v8d b)
{
    return (scan_v8d)(((scan_v8l)a & m) | ((scan_v8l)b & ~m));
}

/* scan()'s second pass with AVX-512 (f64) over the turning points s1[*pj..),
 * sixteen at a time while a block holds no marker (a block with one stops
 * it): the even entries to (pa, va), the odd ones to (pb, vb), the values
 * by gathers, *pna and *pnb advanced by 8; the same stores as scan()'s loop
 * (a position p >= 0 reads x[idxr(p)]).  *pj: the first entry not done. */
static __attribute__((target("avx2,avx512f,avx512vl,avx512bw,avx512dq,no-fma"))) inline void
scan_split_avx512(const R *x, const R *s1, size_t ne, R *pa, R *va, R *pb, R *vb, size_t *pj,
                  size_t *pna, size_t *pnb)
{
    const scan_v8d zero = {0.0};
    const scan_v8l ev = {0, 2, 4, 6, 8, 10, 12, 14}, od = ev + 1, lz = {0};
    size_t j = *pj, na = *pna, nb = *pnb;
    for (; j + 16 <= ne; j += 16) {
        scan_v8d lo, hi;
        __builtin_memcpy(&lo, s1 + j, sizeof lo);
        __builtin_memcpy(&hi, s1 + j + 8, sizeof hi);
        /* predicate 0x11: LT_OQ; 4: the current rounding */
        unsigned neg = __builtin_ia32_cmppd512_mask(lo, zero, 0x11, (unsigned char)0xff, 4) |
                       __builtin_ia32_cmppd512_mask(hi, zero, 0x11, (unsigned char)0xff, 4);
        if (neg != 0)
            break;
        scan_v8d p = __builtin_shuffle(lo, hi, ev), q = __builtin_shuffle(lo, hi, od);
        scan_v8l ip = __builtin_ia32_cvttpd2qq512_mask(p, lz, -1, 4);
        scan_v8l iq = __builtin_ia32_cvttpd2qq512_mask(q, lz, -1, 4);
        scan_v8d xp = __builtin_ia32_gatherdiv8df(zero, x, ip, -1, 8);
        scan_v8d xq = __builtin_ia32_gatherdiv8df(zero, x, iq, -1, 8);
        __builtin_memcpy(pa + na, &p, sizeof p);
        __builtin_memcpy(va + na, &xp, sizeof xp);
        __builtin_memcpy(pb + nb, &q, sizeof q);
        __builtin_memcpy(vb + nb, &xq, sizeof xq);
        na += 8;
        nb += 8;
    }
    *pj = j;
    *pna = na;
    *pnb = nb;
}

/* scan()'s parabolic refinement of the extrema (pp, vv)[0..cnt) with
 * AVX-512 (f64), eight at a time: the three samples by gathers, then
 * scan()'s operations lane by lane (the same tests, the quotient num/den,
 * the same position and value where num != 0); *pj: the first extremum not
 * done (fewer than eight left).  Every position lies in [1, L-2]. */
static __attribute__((target("avx2,avx512f,avx512vl,avx512bw,avx512dq,no-fma"))) inline void
scan_refine_avx512(const R *x, R *pp, R *vv, size_t cnt, size_t *pj)
{
    const scan_v8d zero = {0.0}, half = zero + 0.5, one = zero + 1.0, two = zero + 2.0;
    const scan_v8l lz = {0}, mag = lz + 0x7fffffffffffffffLL, l1 = lz + 1;
    size_t j = 0;
    for (; j + 8 <= cnt; j += 8) {
        scan_v8d p, v;
        __builtin_memcpy(&p, pp + j, sizeof p);
        __builtin_memcpy(&v, vv + j, sizeof v);
        /* 4: the current rounding; 8: the scale of the gathers */
        scan_v8l q = __builtin_ia32_cvttpd2qq512_mask(p, lz, -1, 4);
        scan_v8d pq = __builtin_ia32_cvtqq2pd512_mask(q, zero, -1, 4);
        scan_v8d xm = __builtin_ia32_gatherdiv8df(zero, x, q - l1, -1, 8);
        scan_v8d x0 = __builtin_ia32_gatherdiv8df(zero, x, q, -1, 8);
        scan_v8d xp = __builtin_ia32_gatherdiv8df(zero, x, q + l1, -1, 8);
        scan_v8d n1 = half * (xm - xp);
        scan_v8d d1 = xm - two * x0 + xp;
        scan_v8d an = (scan_v8d)((scan_v8l)n1 & mag), ad = (scan_v8d)((scan_v8l)d1 & mag);
        scan_v8l ok = (pq == p) & (xm != x0) & (xp != x0) & (d1 != zero) & (an < half * ad);
        scan_v8d num = scan_sel8(ok, n1, zero), den = scan_sel8(ok, d1, one);
        scan_v8d quot = num / den;
        scan_v8l on = num != zero;
        p = scan_sel8(on, pq + quot, p);
        v = scan_sel8(on, x0 - half * num * quot, v);
        __builtin_memcpy(pp + j, &p, sizeof p);
        __builtin_memcpy(vv + j, &v, sizeof v);
    }
    *pj = j;
}
#endif

#if EMDI_SIMD && EMD_R_IS_F32
typedef float scan_v8f __attribute__((vector_size(32)));
typedef int32_t scan_v8i __attribute__((vector_size(32)));
typedef float scan_v4f __attribute__((vector_size(16)));
typedef int32_t scan_v4i __attribute__((vector_size(16)));
/* the lanes of the set bits of a 4-bit mask, first: a compress by vpermilps */
static const int32_t scan_lut4_avx2[16][4] = {
    {0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0},
    {1, 2, 0, 0}, {0, 1, 2, 0}, {3, 0, 0, 0}, {0, 3, 0, 0}, {1, 3, 0, 0}, {0, 1, 3, 0},
    {2, 3, 0, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}, {0, 1, 2, 3}};

/* scan()'s first pass, AVX2 (f32): eight steps at a time while none of them
 * is flat, as the f64 twin's four; the positions i+q are the conversions of
 * the integers i+q (as ridx: exact below 2^24, the same rounding above), and
 * the turning ones are stored compressed, four lanes at a time.  Returns at a
 * block with a flat step or when fewer than 8 steps are left. */
static __attribute__((target("avx2"))) inline void
scan_p1_avx2(const R *x, size_t L, size_t *pi, size_t *pup, size_t *pne, R *s1)
{
    size_t i = *pi, up = *pup, ne = *pne;
    const scan_v8i lane = {0, 1, 2, 3, 4, 5, 6, 7};
    if (L >= (size_t)INT32_MAX)
        return;
    while (i + 9 <= L) {
        scan_v8f a, b;
        __builtin_memcpy(&a, x + i, sizeof a);
        __builtin_memcpy(&b, x + i + 1, sizeof b);
        scan_v8i eq = a == b;
        if (__builtin_ia32_movmskps256((scan_v8f)eq) != 0)
            break;
        scan_v8i gt = b > a;
        unsigned u = (unsigned)__builtin_ia32_movmskps256((scan_v8f)gt);
        unsigned turn = (u ^ ((u << 1) | (unsigned)up)) & 255u;
        scan_v8f pos = __builtin_convertvector((int32_t)i + lane, scan_v8f);
        scan_v4f lo = {pos[0], pos[1], pos[2], pos[3]}, hi = {pos[4], pos[5], pos[6], pos[7]};
        scan_v4i sl, sh;
        __builtin_memcpy(&sl, scan_lut4_avx2[turn & 15u], sizeof sl);
        __builtin_memcpy(&sh, scan_lut4_avx2[turn >> 4], sizeof sh);
        scan_v4f pl = __builtin_ia32_vpermilvarps(lo, sl), ph = __builtin_ia32_vpermilvarps(hi, sh);
        __builtin_memcpy(s1 + ne, &pl, sizeof pl);
        ne += (size_t)__builtin_popcount(turn & 15u);
        __builtin_memcpy(s1 + ne, &ph, sizeof ph);
        ne += (size_t)__builtin_popcount(turn >> 4);
        up = (u >> 7) & 1u;
        i += 8;
    }
    *pi = i;
    *pup = up;
    *pne = ne;
}
#endif

/* scan()'s first pass: the positions of the turning points of x[0..L-1] in
 * order into s1 (their kinds alternate; a dropped plateau stores the marker
 * -1 so that the parity still holds), *first_up_out: the first one's kind
 * (1: a maximum); returns their count.  avx2 (host code, f64): four steps
 * at a time (scan_p1_avx2). */
#if EMDI_SIMD
static inline __attribute__((always_inline)) size_t
#else
static inline size_t
#endif
scan_p1(const R *x, size_t L, int plat, R *s1, size_t *first_up_out, int avx2)
{
    (void)avx2;
    size_t ne = 0;
    /* pass 1: one store per sample into s1, the positions of the extrema in
     * order; their kinds alternate (a dropped plateau stores the marker -1 so
     * that the parity still holds); first_up: the first extremum's kind */
    size_t i = 1;
    while (i < L && x[i] == x[i - 1])
        i++;
    /* up: the last non-zero step (ending at sample i) rises */
    size_t up = i < L ? (size_t)(x[i] > x[i - 1]) : 0;
    R xi = i < L ? x[i] : (R)0;
    *first_up_out = up;
#if EMDI_HOST_FAST
    /* host code: eight steps at a time that neither turn nor are flat are
     * skipped (their stores would be overwritten: ne does not move); after
     * a block that does turn, 8 single steps, doubling up to 56 while the
     * blocks keep turning (dense extrema: one check per 64 steps) */
    size_t slow = 0, miss = 8;
#endif
    while (i + 1 < L) {
#if EMDI_SIMD
        if (avx2) {
#if EMDI_AVX512 && !EMD_R_IS_F32
            if (avx2 == 2)
                scan_p1_avx512(x, L, &i, &up, &ne, s1);
            else
#endif
                scan_p1_avx2(x, L, &i, &up, &ne, s1);
            if (i + 1 >= L)
                break;
            xi = x[i];
            slow = 1; /* one scalar step, then the vector blocks again */
        }
#endif
#if EMDI_HOST_FAST
        if (slow == 0 && i + 9 <= L) {
            /* x is finite: b - a is > 0 exactly when b > a, < 0 exactly
             * when b < a (a min / max the compiler vectorises) */
            R lo = x[i + 1] - x[i], hi = lo;
            for (size_t q = 1; q < 8; q++) {
                R d = x[i + q + 1] - x[i + q];
                lo = d < lo ? d : lo;
                hi = d > hi ? d : hi;
            }
            unsigned any = up ? !(lo > (R)0) : !(hi < (R)0);
            if (!any) {
                i += 8;
                xi = x[i];
                miss = 8;
                continue;
            }
            slow = miss;
            miss = miss < 56 ? 2 * miss : 56;
        }
        if (slow)
            slow--;
#endif
        R xn = x[i + 1];
        if (xn != xi) {
            size_t up1 = (size_t)(xn > xi);
            s1[ne] = ridx(i);
            ne += up ^ up1;
            up = up1;
            xi = xn;
            i++;
            continue;
        }
        size_t a = i, b = i + 1; /* x[a..b] flat */
        while (b + 1 < L && x[b + 1] == x[b])
            b++;
        if (b + 1 >= L)
            break; /* touches the end */
        size_t up2 = (size_t)(x[b + 1] > x[b]);
        if (up != up2 && EMD_WITH_PYEMD && plat == EMD_PLATEAU_DROP) {
            s1[ne++] = (R)-1;
        } else if (up != up2) {
            s1[ne++] = plateau_pos(a, b, plat);
        }
        up = up2;
        i = b + 1;
        xi = x[i];
    }
    return ne;
}

/* Extrema of x[0..L-1]: maxima to (pM, vM), minima to (pm, vm).
 * An extremum lies between consecutive non-zero steps of opposite sign; a
 * flat top x[a..b] is placed by opts.plateau; plateaus touching an end are
 * not extrema.  Strict extrema are refined by a parabola when opts.refine.
 * Zero crossings: sign changes between non-zero samples (when want_zc).
 * The strict-extremum loop is branch-free (stores are unconditional, the
 * counts advance by the predicate); plateaus take a slow path. */
#if EMDI_SIMD
/* avx2 = 1: the first pass in scan_p1_avx2 (only in scan_avx2, below); 2: in
 * scan_p1_avx512 (f64; only in scan_avx512) */
static inline __attribute__((always_inline)) void
scan_x(const R *x, size_t L, const emd_opts *o, int want_zc, R *pM, R *vM, R *pm, R *vm, R *s1,
       R *s2, scanres *res, int avx2)
#else
static void
scan(const R *x, size_t L, const emd_opts *o, int want_zc, R *pM, R *vM, R *pm, R *vm, R *s1, R *s2,
     scanres *res)
#endif
{
#if EMDI_SIMD
    (void)avx2;
#endif
    size_t nzc = 0, first_up;
    const int plat = o->plateau;
#if EMDI_SIMD
    size_t ne = scan_p1(x, L, plat, s1, &first_up, avx2);
#else
    size_t ne = scan_p1(x, L, plat, s1, &first_up, 0);
#endif
    /* pass 2: split by kind, fill the values */
    size_t nM = 0, nm = 0;
    R *pa = first_up ? pM : pm, *va = first_up ? vM : vm;
    R *pb = first_up ? pm : pM, *vb = first_up ? vm : vM;
    size_t na = 0, nb = 0, js = 0;
    /* (size_t) of a half-integer plateau centre is a sample of the plateau;
     * a marker reads x[0] and is not counted */
#if EMDI_AVX512 && !EMD_R_IS_F32
    if (avx2 == 2)
        scan_split_avx512(x, s1, ne, pa, va, pb, vb, &js, &na, &nb);
#endif
    for (size_t j = js; j + 1 < ne; j += 2) {
        R p = s1[j], q = s1[j + 1];
        pa[na] = p;
        va[na] = x[idxr(p > (R)0 ? p : (R)0)];
        na += p >= (R)0;
        pb[nb] = q;
        vb[nb] = x[idxr(q > (R)0 ? q : (R)0)];
        nb += q >= (R)0;
    }
    if (ne & 1u) {
        R p = s1[ne - 1];
        pa[na] = p;
        va[na] = x[idxr(p > (R)0 ? p : (R)0)];
        na += p >= (R)0;
    }
    nM = first_up ? na : nb;
    nm = first_up ? nb : na;
    if (o->refine) {
        /* strict extrema only (integer position, both neighbours differ):
         * offset num/den of the parabola through the three samples.  The
         * quotients are formed in a separate, vectorisable loop over the
         * scratch arrays s1 (num) and s2 (den; 1 where not refined). */
        for (int kind = 0; kind < 2; kind++) {
            R *pp = kind ? pm : pM, *vv = kind ? vm : vM;
            size_t cnt = kind ? nm : nM, j0 = 0;
#if EMDI_AVX512 && !EMD_R_IS_F32
            if (avx2 == 2)
                scan_refine_avx512(x, pp, vv, cnt, &j0);
#endif
            for (size_t j = j0; j < cnt; j++) {
                size_t q = idxr(pp[j]);
                R num = (R)0, den = (R)1;
                if (ridx(q) == pp[j] && x[q - 1] != x[q] && x[q + 1] != x[q]) {
                    R n1 = (R)0.5 * (x[q - 1] - x[q + 1]);
                    R d1 = x[q - 1] - (R)2 * x[q] + x[q + 1];
                    if (d1 != (R)0 && rabs(n1) < (R)0.5 * rabs(d1)) {
                        num = n1;
                        den = d1;
                    }
                }
                s1[j] = num;
                s2[j] = den;
            }
            for (size_t j = j0; j < cnt; j++)
                s2[j] = s1[j] / s2[j];
            for (size_t j = j0; j < cnt; j++) {
                if (s1[j] != (R)0) {
                    size_t q = idxr(pp[j]);
                    pp[j] = ridx(q) + s2[j];
                    vv[j] = x[q] - (R)0.5 * s1[j] * s2[j];
                }
            }
        }
    }
    if (want_zc)
        nzc = count_zc(x, L);
    res->nM = nM;
    res->nm = nm;
    res->nzc = nzc;
}

#if EMDI_SIMD
static void
scan(const R *x, size_t L, const emd_opts *o, int want_zc, R *pM, R *vM, R *pm, R *vm, R *s1, R *s2,
     scanres *res)
{
    scan_x(x, L, o, want_zc, pM, vM, pm, vm, s1, s2, res, 0);
}
#endif

#if EMDI_HOST_FAST
/* scan()'s test for no further IMF, host code: 1 when x[0..L-1] has no
 * maximum, no minimum or fewer than 3 extrema by scan()'s rules (its first
 * pass: the kinds alternate, a dropped plateau keeps the alternation and is
 * not counted), with an early exit as soon as it has 3 of both kinds: a
 * residue that still oscillates is not walked to its end. */
static int
few_extrema(const R *x, size_t L, int plat)
{
    size_t c[2] = {0, 0}, ne = 0;
    size_t i = 1;
    while (i < L && x[i] == x[i - 1])
        i++;
    size_t up = i < L ? (size_t)(x[i] > x[i - 1]) : 0;
    R xi = i < L ? x[i] : (R)0;
    while (i + 1 < L) {
        R xn = x[i + 1];
        if (xn != xi) {
            size_t up1 = (size_t)(xn > xi);
            if (up ^ up1) {
                c[ne & 1u]++;
                ne++;
                if (c[0] >= 1 && c[1] >= 1 && c[0] + c[1] >= 3)
                    return 0;
            }
            up = up1;
            xi = xn;
            i++;
            continue;
        }
        size_t b = i + 1; /* x[i..b] flat */
        while (b + 1 < L && x[b + 1] == x[b])
            b++;
        if (b + 1 >= L)
            break; /* touches the end */
        size_t up2 = (size_t)(x[b + 1] > x[b]);
        if (up != up2) {
            if (plat != EMD_PLATEAU_DROP)
                c[ne & 1u]++;
            ne++;
            if (c[0] >= 1 && c[1] >= 1 && c[0] + c[1] >= 3)
                return 0;
        }
        up = up2;
        i = b + 1;
        xi = x[i];
    }
    return !(c[0] >= 1 && c[1] >= 1 && c[0] + c[1] >= 3);
}
#endif

/* Merge the max and min lists into one position-ordered list (p, v, ismax). */
static size_t
merge_lists(const R *pM, const R *vM, size_t nM, const R *pm, const R *vm, size_t nm, R *p, R *v,
            int *first_max)
{
    size_t i = 0, j = 0, k = 0;
    *first_max = (nM > 0 && (nm == 0 || pM[0] < pm[0]));
    while (i < nM || j < nm) {
        if (j >= nm || (i < nM && pM[i] < pm[j])) {
            p[k] = pM[i];
            if (v)
                v[k] = vM[i];
            i++;
        } else {
            p[k] = pm[j];
            if (v)
                v[k] = vm[j];
            j++;
        }
        k++;
    }
    return k;
}

/* Remove knots closer than tol to their neighbour (keep the inner one). */
static size_t
dedupe(R *t, R *z, R *w, size_t k, R tol, R mid)
{
    if (k < 2)
        return k;
#if EMDI_HOST_FAST
    /* host code: the knots before the first close pair stay where they are */
    size_t o = fast_first_close(t, k, tol);
    if (o == k)
        return k;
    for (size_t i = o; i < k; i++) {
#else
    size_t o = 0;
    for (size_t i = 0; i < k; i++) {
#endif
        if (o > 0 && t[i] - t[o - 1] <= tol) {
            if (t[i] < mid) { /* left half: the later one is inner */
                t[o - 1] = t[i];
                z[o - 1] = z[i];
                if (w)
                    w[o - 1] = w[i];
            }
            continue;
        }
        t[o] = t[i];
        z[o] = z[i];
        if (w)
            w[o] = w[i];
        o++;
    }
    return o;
}

#if EMDI_SIMD
static EMDI_TWIN_BASE void
scan_base(const R *x, size_t L, const emd_opts *o, int want_zc, R *pM, R *vM, R *pm, R *vm, R *s1,
          R *s2, scanres *res)
{
    scan_x(x, L, o, want_zc, pM, vM, pm, vm, s1, s2, res, 0);
}

static EMDI_TWIN_AVX2 void
scan_avx2(const R *x, size_t L, const emd_opts *o, int want_zc, R *pM, R *vM, R *pm, R *vm, R *s1,
          R *s2, scanres *res)
{
    scan_x(x, L, o, want_zc, pM, vM, pm, vm, s1, s2, res, 1);
}

#if EMDI_AVX512 && !EMD_R_IS_F32
static EMDI_TWIN_AVX512 void
scan_avx512(const R *x, size_t L, const emd_opts *o, int want_zc, R *pM, R *vM, R *pm, R *vm, R *s1,
            R *s2, scanres *res)
{
    scan_x(x, L, o, want_zc, pM, vM, pm, vm, s1, s2, res, 2);
}

/* scan() through the context's twin */
#define SCAN(c, ...)                             \
    ((c)->avx2 == 2   ? scan_avx512(__VA_ARGS__) \
     : (c)->avx2 == 1 ? scan_avx2(__VA_ARGS__)   \
                      : scan_base(__VA_ARGS__))
#else
/* scan() through the context's twin */
#define SCAN(c, ...) ((c)->avx2 ? scan_avx2(__VA_ARGS__) : scan_base(__VA_ARGS__))
#endif
#else
#define SCAN(c, ...) scan(__VA_ARGS__)
#endif

static void
scan_into(ctx *c, const R *x, size_t L, int want_zc, scanres *sr)
{
    size_t pad = (size_t)c->o->mirror_n + 2u;
    SCAN(c, x, L, c->o, want_zc, c->k[0] + pad, c->k[1] + pad, c->k[0] + c->half + pad,
         c->k[1] + c->half + pad, c->k[2], c->k[3], sr);
}
