/*
 * The lean workspace (EMD_F_LEAN; classic EMD with the envelope mean): about
 * 2 reals per sample instead of 6 to 9.  Included by the instantiating file
 * (emd_inst.h) right after the engine (api_tmpl.h), whose building blocks
 * it shares; the engine never calls into it.
 *
 * emd_decompose_*() sifts IMF k in the caller's row k and uses row k + 1
 * (which is free until it receives the residue) for the upper envelope.  The
 * envelopes are built one at a time in four knot arrays of about n/2 reals
 * (positions, values, second derivatives, spline scratch): the extrema of
 * one kind are listed by walking h, with the first and last few extrema of
 * the other kind that the end conditions need.  The residue is not stored:
 * row k starts as x - rows 0..k-1, formed in the order of the full engine's
 * running residue (host code: from a copy of row k - 1's residue in the last
 * row while that row is free, one subtraction; and the densest IMFs' lower
 * knots in row k + 2 while it is free, so that their two solves overlap).
 * Every operation is the full engine's, in its order, so
 * the rows are identical bit for bit (tests/emd/check_lean.c).
 */

/* Counts of one walk and the other kind's extrema near the two ends. */
typedef struct lscan {
    size_t nM, nm, nzc; /* as scanres */
    size_t nk;          /* extrema of the wanted kind written */
    size_t nf, nl;      /* other kind: first nf and last nl (<= K) kept */
    size_t ring;        /* next slot of the last-K ring */
} lscan;

/* The lean arrays of a workspace: four knot arrays of cap reals and the
 * other kind's first/last K positions and values. */
typedef struct lean {
    R *t, *z, *M, *w;
    R *fp, *fv, *lp, *lv, *dd;
    size_t cap, K, pad;
#if EMDI_HOST_FAST
    int knots_only; /* lean_env: the knots, no solve (lean_fixed1) */
    R *row2;        /* NULL or a free row of n reals for this IMF (lean_fixed1) */
#endif
} lean;

static void
lean_load(lean *q, ST *st)
{
    const emdi_hdr *h = &st->h;
    q->cap = (size_t)h->cap_k;
    q->K = (size_t)h->o.mirror_n + 2u;
    q->pad = (size_t)h->o.mirror_n + 2u;
    q->t = PTR(st, h->off_k[0]);
    q->z = q->t + q->cap;
    q->M = q->z + q->cap;
    q->w = q->M + q->cap;
    q->fp = q->w + q->cap;
    q->fv = q->fp + q->K;
    q->lp = q->fv + q->K;
    q->lv = q->lp + q->K;
    q->dd = q->lv + q->K;
#if EMDI_HOST_FAST
    q->knots_only = 0;
    q->row2 = NULL;
#endif
}

/* reverse v[a..b) */
static void
lean_rev(R *v, size_t a, size_t b)
{
    while (a + 1 < b) {
        R s = v[a];
        v[a] = v[b - 1];
        v[b - 1] = s;
        a++;
        b--;
    }
}

/* the last-K ring of the walk in order: rotate so that the oldest comes
 * first */
static inline void
lean_ring_order(const lean *q, const lscan *s)
{
    if (s->nl == q->K && s->ring != 0) {
        lean_rev(q->lp, 0, s->ring);
        lean_rev(q->lp, s->ring, q->K);
        lean_rev(q->lp, 0, q->K);
        lean_rev(q->lv, 0, s->ring);
        lean_rev(q->lv, s->ring, q->K);
        lean_rev(q->lv, 0, q->K);
    }
}

#if EMDI_HOST_FAST
/* scan()'s value and parabolic refinement of the extremum at *p, the same
 * operations in the same order: *p refined, *v its value */
static void
lean_ref(const R *x, const emd_opts *o, R *pp, R *vv)
{
    R p = *pp, v = x[(size_t)p];
    if (o->refine) {
        size_t k = (size_t)p;
        if ((R)k == p && x[k - 1] != x[k] && x[k + 1] != x[k]) {
            R n1 = (R)0.5 * (x[k - 1] - x[k + 1]);
            R d1 = x[k - 1] - (R)2 * x[k] + x[k + 1];
            if (d1 != (R)0 && rabs(n1) < (R)0.5 * rabs(d1)) {
                R f = n1 / d1;
                p = (R)k + f;
                v = x[k] - (R)0.5 * n1 * f;
            }
        }
    }
    *pp = p;
    *vv = v;
}

/* One extremum (position p, kind ismax) found by the walk, host code
 * (inline in the walk).  The other kind's ring keeps the raw positions;
 * lean_walk refines the last K at its end (a pure function of x and p: the
 * same values, one refinement per kept extremum instead of one per
 * extremum). */
static inline void
lean_emit(const R *x, const emd_opts *o, R p, int ismax, int want_max, const lean *q, lscan *s)
{
    if (ismax)
        s->nM++;
    else
        s->nm++;
    if (ismax == want_max) {
        R v;
        lean_ref(x, o, &p, &v);
        q->t[q->pad + s->nk] = p;
        q->z[q->pad + s->nk] = v;
        s->nk++;
        return;
    }
    if (s->nf < q->K) {
        q->fp[s->nf] = p;
        lean_ref(x, o, &q->fp[s->nf], &q->fv[s->nf]);
        s->nf++;
    }
    q->lp[s->ring] = p;
    s->ring = s->ring + 1 == q->K ? 0 : s->ring + 1;
    if (s->nl < q->K)
        s->nl++;
}
#else
/* One extremum (position p, kind ismax) found by the walk: scan()'s value
 * and parabolic refinement, the same operations in the same order. */
static EMDI_NOINLINE void
lean_emit(const R *x, const emd_opts *o, R p, int ismax, int want_max, const lean *q, lscan *s)
{
    R v = x[(size_t)p];
    if (o->refine) {
        size_t k = (size_t)p;
        if ((R)k == p && x[k - 1] != x[k] && x[k + 1] != x[k]) {
            R n1 = (R)0.5 * (x[k - 1] - x[k + 1]);
            R d1 = x[k - 1] - (R)2 * x[k] + x[k + 1];
            if (d1 != (R)0 && rabs(n1) < (R)0.5 * rabs(d1)) {
                R f = n1 / d1;
                p = (R)k + f;
                v = x[k] - (R)0.5 * n1 * f;
            }
        }
    }
    if (ismax)
        s->nM++;
    else
        s->nm++;
    if (ismax == want_max) {
        q->t[q->pad + s->nk] = p;
        q->z[q->pad + s->nk] = v;
        s->nk++;
        return;
    }
    if (s->nf < q->K) {
        q->fp[s->nf] = p;
        q->fv[s->nf] = v;
        s->nf++;
    }
    q->lp[s->ring] = p;
    q->lv[s->ring] = v;
    s->ring = s->ring + 1 == q->K ? 0 : s->ring + 1;
    if (s->nl < q->K)
        s->nl++;
}
#endif

#if !EMDI_SIMD /* host code with the twins: lean_walk_x */
/* The extrema of x[0..L-1] of one kind (want_max) into q->t/z from q->pad
 * on, in order, by scan()'s rules; the other kind's first and last K into
 * q->fp/fv and q->lp/lv (in order); counts and zero crossings into *s. */
static EMDI_NOINLINE void
lean_walk(const R *x, size_t L, const emd_opts *o, int want_zc, int want_max, const lean *q,
          lscan *s)
{
    memset(s, 0, sizeof(*s));
    const int plat = o->plateau;
    size_t i = 1, ne = 0;
    while (i < L && x[i] == x[i - 1])
        i++;
    size_t up = i < L ? (size_t)(x[i] > x[i - 1]) : 0;
    R xi = i < L ? x[i] : (R)0;
    const size_t first_up = up; /* the first extremum is a maximum */
    while (i + 1 < L) {
        R xn = x[i + 1];
        if (xn != xi) {
            size_t up1 = (size_t)(xn > xi);
            if (up ^ up1) {
                lean_emit(x, o, (R)i, (int)((ne & 1u) ? !first_up : first_up), want_max, q, s);
                ne++;
            }
            up = up1;
            xi = xn;
            i++;
            continue;
        }
        size_t a = i, b = i + 1;
        while (b + 1 < L && x[b + 1] == x[b])
            b++;
        if (b + 1 >= L)
            break;
        size_t up2 = (size_t)(x[b + 1] > x[b]);
        if (up != up2 && plat == EMD_PLATEAU_DROP) {
            ne++; /* keeps the alternation, not an extremum */
        } else if (up != up2) {
            lean_emit(x, o, plateau_pos(a, b, plat), (int)((ne & 1u) ? !first_up : first_up),
                      want_max, q, s);
            ne++;
        }
        up = up2;
        i = b + 1;
        xi = x[i];
    }
#if EMDI_HOST_FAST
    /* the last K of the other kind: refined now */
    for (size_t k = 0; k < s->nl; k++)
        lean_ref(x, o, &q->lp[k], &q->lv[k]);
#endif
    lean_ring_order(q, s);
    if (want_zc)
        s->nzc = count_zc(x, L);
}
#endif

#if EMDI_SIMD
/* lean_walk(), host code: scan()'s first pass (scan_p1: no branch per step;
 * four steps at a time when avx2) lists every turning point into the scratch
 * q->M (M and w: 2 cap >= n + 2 reals, free whenever a walk runs), then they
 * are emitted in order by lean_emit: the same lists and counts as
 * lean_walk. */
static inline __attribute__((always_inline)) void
lean_walk_x(const R *x, size_t L, const emd_opts *o, int want_zc, int want_max, const lean *q,
            lscan *s, int avx2)
{
    memset(s, 0, sizeof(*s));
    R *scr = q->M;
    size_t first_up;
    size_t ne = scan_p1(x, L, o->plateau, scr, &first_up, avx2);
    for (size_t j = 0; j < ne; j++) {
        R p = scr[j];
        if (p < (R)0) /* a dropped plateau */
            continue;
        lean_emit(x, o, p, (int)((j & 1u) ? !first_up : first_up), want_max, q, s);
    }
    for (size_t k = 0; k < s->nl; k++)
        lean_ref(x, o, &q->lp[k], &q->lv[k]);
    lean_ring_order(q, s);
    if (want_zc)
        s->nzc = count_zc(x, L);
}

static EMDI_TWIN_BASE void
lean_walk_base(const R *x, size_t L, const emd_opts *o, int want_zc, int want_max, const lean *q,
               lscan *s)
{
    lean_walk_x(x, L, o, want_zc, want_max, q, s, 0);
}

static EMDI_TWIN_AVX2 void
lean_walk_avx2(const R *x, size_t L, const emd_opts *o, int want_zc, int want_max, const lean *q,
               lscan *s)
{
    lean_walk_x(x, L, o, want_zc, want_max, q, s, 1);
}

/* lean_walk() through the context's twin */
#define LEAN_WALK(c, ...) ((c)->avx2 ? lean_walk_avx2(__VA_ARGS__) : lean_walk_base(__VA_ARGS__))
#else
#define LEAN_WALK(c, ...) lean_walk(__VA_ARGS__)
#endif

/* The spline of one envelope after lean_walk: virtual knots at both ends as
 * env_knots() places them, deduplication, second derivatives.  *sp: the
 * spline (knots from q->t + lo). */
static EMDI_NOINLINE void
lean_env(ctx *c, const R *x, size_t L, int want_max, const lean *q, const lscan *s, spl *sp)
{
    const emd_opts *o = c->o;
    size_t nb = o->mirror_n, pad = q->pad;
    size_t lo = pad, hi = pad + s->nk;
    R *dum = q->dd; /* the other envelope's virtual knots (unused): 2 K reals */
    const size_t dn = q->K;
    for (int left = 1; left >= 0; left--) {
        /* the other kind as seen from this end: its first (left) or last
         * (right) K extrema, enough for every rule (mirror_side reads at
         * most mirror_n + 1 of them; simple_side none) */
        const R *op = left ? q->fp : q->lp, *ov = left ? q->fv : q->lv;
        size_t on = left ? s->nf : s->nl;
        const R *pw = q->t + pad, *vw = q->z + pad;
        side sd;
        if (want_max) {
            side v = {pw, vw, op, ov, s->nk, on, left, left ? (R)0 : (R)(L - 1)};
            sd = v;
        } else {
            side v = {op, ov, pw, vw, on, s->nk, left, left ? (R)0 : (R)(L - 1)};
            sd = v;
        }
        int e = o->ends;
        size_t iw = left ? lo - 1 : hi;
        ptrdiff_t st = left ? -1 : 1;
        R *dD = left ? dum + dn - 1 : dum, *dz = left ? dum + 2 * dn - 1 : dum + dn;
        size_t cnt, cdum;
        if (e == EMD_ENDS_MIRROR || e == EMD_ENDS_MIRROR_TREND) {
            int tr = e == EMD_ENDS_MIRROR_TREND;
            if (want_max)
                mirror_side(&sd, x, L, (uint32_t)nb, q->t + iw, q->z + iw, &cnt, dD, dz, &cdum, st,
                            tr);
            else
                mirror_side(&sd, x, L, (uint32_t)nb, dD, dz, &cdum, q->t + iw, q->z + iw, &cnt, st,
                            tr);
        } else {
            cnt = simple_side(e, &sd, x, L, want_max, q->t + iw, q->z + iw);
        }
        place_side(q->t, &lo, &hi, cnt, left, L);
    }
    R mid = (R)0.5 * (R)(L - 1);
    size_t k = dedupe(q->t + lo, q->z + lo, NULL, hi - lo, c->knot_tol, mid);
    int nat = o->spline == EMD_SPLINE_NATURAL;
    int snat = (o->flags & EMD_F_SMALL_NATURAL) != 0;
#if EMDI_HOST_FAST
    if (!q->knots_only)
#endif
        SPLINE_SOLVE(c, q->t + lo, q->z + lo, q->M + lo, q->w, k, nat, snat);
    sp->t = q->t + lo;
    sp->z = q->z + lo;
    sp->M = q->M + lo;
    sp->ih = q->w;
    sp->k = k;
}

/* dst[i] = S(i) / 2 with spline_sub_half()'s arithmetic (halved
 * coefficients, d = (i - t0) + q), so that x - dst equals its result */
static EMDI_NOINLINE void
lean_half(const spl *sp, R *dst, size_t L)
{
#if EMDI_HOST_FAST
    if (sp->k >= 2) {
        spline_half_blk(sp->t, sp->z, sp->M, sp->ih, sp->k, dst, L, 1);
        return;
    }
#endif
    cur c;
    cur_init(&c, sp->t, sp->z, sp->M, sp->ih, sp->k, 0);
    size_t i = 0;
    while (i < L) {
        size_t e = c.next < L ? c.next : L;
        const R c0 = (R)0.5 * c.c0, c1 = (R)0.5 * c.c1, c2 = (R)0.5 * c.c2, c3 = (R)0.5 * c.c3;
        const R d0 = (R)i - c.t0;
        R *xi = dst + i;
        const int32_t m = (int32_t)(e - i);
        for (int32_t qq = 0; qq < m; qq++) {
            R d = d0 + (R)qq;
            xi[qq] = c0 + d * (c1 + d * (c2 + d * c3));
        }
        i = e;
        if (i < L)
            cur_set(&c, c.j + 1);
    }
}

/* dst[i] = S(i) with env_eval()'s cursor arithmetic */
static EMDI_NOINLINE void
lean_full(const spl *sp, R *dst, size_t L)
{
    cur c;
    cur_init(&c, sp->t, sp->z, sp->M, sp->ih, sp->k, 0);
    size_t i = 0;
    while (i < L) {
        if (c.next <= i) {
            cur_set(&c, c.j + 1);
            continue;
        }
        size_t e = c.next < L ? c.next : L;
        for (; i < e; i++)
            dst[i] = cur_val(&c, i);
    }
}

/* The second pass over the lower envelope l with u[] (the upper one, full
 * values) stored: what = 0: h -= (u + l)/2 with the sums of the SD rule;
 * 1: Rilling's counts of sigma = |m| / a only (h untouched); 2: h -= m. */
typedef struct lacc {
    R mm, hh;
    size_t big, cnt, tot;
} lacc;

static EMDI_NOINLINE void
lean_pair(const spl *sl, const R *u, R *h, size_t L, int what, R t1, R t2, lacc *acc)
{
    cur c;
    cur_init(&c, sl->t, sl->z, sl->M, sl->ih, sl->k, 0);
    R smm = (R)0, shh = (R)0;
    size_t big = 0, cnt = 0;
    size_t i = 0;
    while (i < L) {
        if (c.next <= i) {
            cur_set(&c, c.j + 1);
            continue;
        }
        size_t e = c.next < L ? c.next : L;
        if (what == 0) {
            for (; i < e; i++) {
                R mv = (R)0.5 * (u[i] + cur_val(&c, i));
                R hv = h[i];
                smm += mv * mv;
                shh += hv * hv;
                h[i] = hv - mv;
            }
        } else if (what == 1) {
            for (; i < e; i++) {
                R uv = u[i], lv = cur_val(&c, i);
                R mv = (R)0.5 * (uv + lv), av = (R)0.5 * rabs(uv - lv);
                R den = av > R_MIN ? av : R_MIN;
                R sg = rabs(mv) / den;
                big += sg > t2;
                cnt += sg > t1;
            }
        } else {
            for (; i < e; i++)
                h[i] -= (R)0.5 * (u[i] + cur_val(&c, i));
        }
    }
    acc->mm += smm;
    acc->hh += shh;
    acc->big += big;
    acc->cnt += cnt;
    acc->tot += what == 1 ? L : 0;
}

#if EMDI_HOST_FAST
/* lean_pair()'s what = 1 (Rilling's counts) that also leaves the mean
 * m = (u + l) / 2 in u, host code: a sift that goes on is then h -= u, with
 * no second evaluation of l (lean_pair's what = 2 computes the same m).
 * The values of a block of PB samples by the cursor, as lean_pair, then
 * sigma in a loop the compiler vectorises (the divisions several at a
 * time): the same operations on every sample, the same counts. */
static inline __attribute__((always_inline)) void
lean_pair_m_x(const spl *sl, R *u, size_t L, R t1, R t2, lacc *acc)
{
    enum { PB = 256 };
    R mb[PB], ab[PB];
    cur c;
    cur_init(&c, sl->t, sl->z, sl->M, sl->ih, sl->k, 0);
    size_t big = 0, cnt = 0, i = 0;
    while (i < L) {
        size_t i0 = i, ie = L - i < PB ? L : i + PB;
        while (i < ie) {
            if (c.next <= i) {
                cur_set(&c, c.j + 1);
                continue;
            }
            size_t e = c.next < ie ? c.next : ie;
            for (; i < e; i++) {
                R uv = u[i], lv = cur_val(&c, i);
                mb[i - i0] = (R)0.5 * (uv + lv);
                ab[i - i0] = (R)0.5 * rabs(uv - lv);
            }
        }
        R *ub = u + i0;
        for (size_t p = 0; p < ie - i0; p++) {
            R av = ab[p], mv = mb[p];
            R den = av > R_MIN ? av : R_MIN;
            R sg = rabs(mv) / den;
            big += sg > t2;
            cnt += sg > t1;
            ub[p] = mv;
        }
    }
    acc->big += big;
    acc->cnt += cnt;
    acc->tot += L;
}

#if EMDI_SIMD
static EMDI_TWIN_BASE void
lean_pair_m_base(const spl *sl, R *u, size_t L, R t1, R t2, lacc *acc)
{
    lean_pair_m_x(sl, u, L, t1, t2, acc);
}

static EMDI_TWIN_AVX2 void
lean_pair_m_avx2(const spl *sl, R *u, size_t L, R t1, R t2, lacc *acc)
{
    lean_pair_m_x(sl, u, L, t1, t2, acc);
}
#define LEAN_PAIR_M(c, ...) \
    ((c)->avx2 ? lean_pair_m_avx2(__VA_ARGS__) : lean_pair_m_base(__VA_ARGS__))
#else
static EMDI_NOINLINE void
lean_pair_m(const spl *sl, R *u, size_t L, R t1, R t2, lacc *acc)
{
    lean_pair_m_x(sl, u, L, t1, t2, acc);
}
#define LEAN_PAIR_M(c, ...) lean_pair_m(__VA_ARGS__)
#endif
#endif

/* One sift of h (classic EMD, one segment) with u = the spare row, after
 * lean_walk() listed the maxima of h into q (*s, >= 3 extrema of both
 * kinds).  Returns 1 after the sift, 2 when Rilling's rule says h is an IMF
 * (h untouched). */
static EMDI_NOINLINE int
lean_sift1(ctx *c, const lean *q, R *h, R *u, int it, int cnt_ok, const lscan *s, lacc *acc)
{
    const emd_opts *o = c->o;
    size_t n = c->n;
    spl su, sl;
    lean_env(c, h, n, 1, q, s, &su);
    if (o->stop != EMD_STOP_RILLING && o->stop != EMD_STOP_SD) {
        lean_half(&su, u, n);
        lscan s2;
        LEAN_WALK(c, h, n, o, 0, 0, q, &s2);
        lean_env(c, h, n, 0, q, &s2, &sl);
        for (size_t i = 0; i < n; i++)
            h[i] -= u[i];
        spline_sub_half(sl.t, sl.z, sl.M, sl.ih, sl.k, h, n);
        return 1;
    }
    lean_full(&su, u, n);
    lscan s2;
    LEAN_WALK(c, h, n, o, 0, 0, q, &s2);
    lean_env(c, h, n, 0, q, &s2, &sl);
    if (o->stop == EMD_STOP_SD) {
        lean_pair(&sl, u, h, n, 0, (R)0, (R)0, acc);
        return 1;
    }
    if (it > 0 && cnt_ok) {
        lacc r = {(R)0, (R)0, 0, 0, 0};
#if EMDI_HOST_FAST
        LEAN_PAIR_M(c, &sl, u, n, ROPT(c, rilling_t1), ROPT(c, rilling_t2), &r);
#else
        lean_pair(&sl, u, h, n, 1, ROPT(c, rilling_t1), ROPT(c, rilling_t2), &r);
#endif
        size_t allowed = (o->flags & EMD_F_CLASSIC) ? 0u : r.tot / 1000u;
        if (r.big <= allowed && (R)r.cnt <= ROPT(c, rilling_alpha) * (R)r.tot)
            return 2;
#if EMDI_HOST_FAST
        for (size_t i = 0; i < n; i++) /* u holds m: lean_pair's what = 2 */
            h[i] -= u[i];
        return 1;
#endif
    }
    lean_pair(&sl, u, h, n, 2, (R)0, (R)0, acc);
    return 1;
}

#if EMDI_HOST_FAST
/* One sift of the fixed-sift rule (EMD_STOP_FIXED), host code: the full
 * engine's sift in the lean arrays.  scan() lists both kinds at once
 * (branch-free, as the full engine: no second walk over h), the maxima
 * into q->t/z, the minima into u (the spare row, free until it receives the
 * residue: at most n/2 of a kind), its first pass and the refinement in
 * q->M/w; then the two envelopes one after the other, each subtracted from
 * h in place by spline_sub_half (mean_env's MODE_SUB: h - U/2 - L/2, no
 * stored U/2 and no pass h -= u).  The lower envelope's end rules read h[0]
 * and h[n-1] as they were before the upper one was subtracted (put back
 * for lean_env, then the subtracted values again).  The same operations in
 * the same order as sift(): the same bits.  0 when h has too few extrema
 * (h untouched). */
static EMDI_NOINLINE int
lean_fixed1(ctx *c, const lean *q, R *h, R *u)
{
    const emd_opts *o = c->o;
    size_t n = c->n, pad = q->pad, K = q->K;
    R *pm = u, *vm = u + n / 2u;
    scanres sr;
    SCAN(c, h, n, o, 0, q->t + pad, q->z + pad, pm, vm, q->M, q->w, &sr);
    if (sr.nM == 0 || sr.nm == 0 || sr.nM + sr.nm < 3)
        return 0;
    size_t nM = sr.nM, nm = sr.nm;
    size_t kM = nM < K ? nM : K, km = nm < K ? nm : K;
    /* the maxima nearest to the two ends, kept for the lower envelope (the
     * upper one's knots replace them); the minima's for the upper one */
    R fpM[EMDI_MAX_MIRROR + 2u], fvM[EMDI_MAX_MIRROR + 2u];
    R lpM[EMDI_MAX_MIRROR + 2u], lvM[EMDI_MAX_MIRROR + 2u];
    const R *tM = q->t + pad, *zM = q->z + pad;
    for (size_t j = 0; j < kM; j++) {
        fpM[j] = tM[j];
        fvM[j] = zM[j];
        lpM[j] = tM[nM - kM + j];
        lvM[j] = zM[nM - kM + j];
    }
    for (size_t j = 0; j < km; j++) {
        q->fp[j] = pm[j];
        q->fv[j] = vm[j];
        q->lp[j] = pm[nm - km + j];
        q->lv[j] = vm[nm - km + j];
    }
    lscan s = {nM, nm, 0, nM, km, km, 0};
    spl sp;
    int fit = nM + nm + 4u * pad <= q->cap;
    if (fit || (q->row2 != NULL && nm + 2u * pad <= n / 2u)) {
        /* both knot sets fit in the lean arrays (the lower one's t, z, M, w
         * after the upper one's 2 pad + nM reals of each), or the lower one
         * fits in a free row (t, z) and the spare row (M, w: the minima
         * listed there are copied out first): both envelopes' knots from h
         * as it is, the two solves in one (spline_solve2: the two chains of
         * divisions overlap), then the two subtractions: the full engine's
         * order and operations */
        size_t off = nM + 2u * pad;
        lean qb = *q;
        if (fit) {
            qb.t = q->t + off;
            qb.z = q->z + off;
            qb.M = q->M + off;
            qb.w = q->w + off;
        } else { /* the densest IMFs */
            qb.t = q->row2;
            qb.z = q->row2 + n / 2u;
            qb.M = u;
            qb.w = u + n / 2u;
        }
        qb.fp = fpM;
        qb.fv = fvM;
        qb.lp = lpM;
        qb.lv = lvM;
        qb.knots_only = 1;
        memcpy(qb.t + pad, pm, nm * sizeof(R));
        memcpy(qb.z + pad, vm, nm * sizeof(R));
        lean qa = *q;
        qa.knots_only = 1;
        spl sa, sb;
        lean_env(c, h, n, 1, &qa, &s, &sa);
        lscan sB = {nM, nm, 0, nm, kM, kM, 0};
        lean_env(c, h, n, 0, &qb, &sB, &sb);
        int nat = o->spline == EMD_SPLINE_NATURAL;
        int snat = (o->flags & EMD_F_SMALL_NATURAL) != 0;
        size_t la = (size_t)(sa.t - qa.t), lb = (size_t)(sb.t - qb.t); /* the first knots */
        SPLINE_SOLVE2(c, sa.t, sa.z, qa.M + la, qa.w, sa.k, sb.t, sb.z, qb.M + lb, qb.w, sb.k, nat,
                      snat);
        SPLINE_SUB_HALF(c, sa.t, sa.z, sa.M, sa.ih, sa.k, h, n);
        SPLINE_SUB_HALF(c, sb.t, sb.z, sb.M, sb.ih, sb.k, h, n);
        return 1;
    }
    lean_env(c, h, n, 1, q, &s, &sp);
    R h0 = h[0], h1 = h[n - 1];
    SPLINE_SUB_HALF(c, sp.t, sp.z, sp.M, sp.ih, sp.k, h, n);
    R g0 = h[0], g1 = h[n - 1];
    h[0] = h0;
    h[n - 1] = h1;
    memcpy(q->t + pad, pm, nm * sizeof(R));
    memcpy(q->z + pad, vm, nm * sizeof(R));
    for (size_t j = 0; j < kM; j++) {
        q->fp[j] = fpM[j];
        q->fv[j] = fvM[j];
        q->lp[j] = lpM[j];
        q->lv[j] = lvM[j];
    }
    lscan s2 = {nM, nm, 0, nm, kM, kM, 0};
    lean_env(c, h, n, 0, q, &s2, &sp);
    h[0] = g0;
    h[n - 1] = g1;
    SPLINE_SUB_HALF(c, sp.t, sp.z, sp.M, sp.ih, sp.k, h, n);
    return 1;
}
#endif

/* sift() for the lean workspace: h holds r on entry and the candidate on a
 * return of 1. */
static EMDI_NOINLINE int
lean_sift(ctx *c, const lean *q, R *h, R *u, uint32_t *n_sift, uint32_t *maxhit)
{
    const emd_opts *o = c->o;
    size_t n = c->n;
    uint32_t it = 0;
    cstop cs = {0, SIZE_MAX, SIZE_MAX};
    R sd_last = (R)0;
    *maxhit = 0;
    for (;;) {
        if (o->stop == EMD_STOP_FIXED && it >= o->fixed_sifts)
            break;
        if (it >= o->max_sifts) {
            *maxhit = 1;
            break;
        }
#if EMDI_HOST_FAST
        if (o->stop == EMD_STOP_FIXED) { /* no count rule to test */
            if (!lean_fixed1(c, q, h, u)) {
                *n_sift = it;
                return 0;
            }
            it++;
            continue;
        }
#endif
        /* one walk: the counts (the stop tests that need only them come
         * before the mean, as in sift()) and the maxima for the envelope */
        lscan s;
        LEAN_WALK(c, h, n, o, o->stop != EMD_STOP_FIXED, 1, q, &s);
        if (s.nM == 0 || s.nm == 0 || s.nM + s.nm < 3) {
            *n_sift = it;
            return 0;
        }
        size_t E = s.nM + s.nm, Z = s.nzc;
        int cnt_ok = count_ok(E, Z, o);
        if (count_stop(c, &cs, it, E, Z, cnt_ok, sd_last))
            break;
        lacc acc = {(R)0, (R)0, 0, 0, 0};
        int rc = lean_sift1(c, q, h, u, (int)it, cnt_ok, &s, &acc);
        if (rc == 2)
            break;
        if (o->stop == EMD_STOP_SD)
            sd_last = acc.hh > (R)0 ? acc.mm / acc.hh : (R)0;
        it++;
    }
    *n_sift = it;
    return candidate_ok(c, h);
}

#if EMDI_HOST_FAST
/* lean_residue's block of m samples from i0, host code: row by row (the
 * same subtractions in the same order for every sample, in loops the
 * compiler vectorises; the block stays in the L1 cache) */
static inline void
lean_res_blk(const R *restrict x, const R *restrict rows, size_t ld, size_t k, size_t i0, size_t m,
             R *restrict dst)
{
    for (size_t p = 0; p < m; p++)
        dst[p] = x[i0 + p];
    for (size_t j = 0; j < k; j++) {
        const R *restrict rj = rows + j * ld + i0;
        for (size_t p = 0; p < m; p++)
            dst[p] -= rj[p];
    }
}
#endif

#if EMDI_HOST_FAST
/* host code, the running residue after an IMF: dst = src - imf (the last
 * subtraction of lean_residue's sum, src holding the sum before it), also
 * into keep when keep is not NULL; keep is src or a separate row */
static void
lean_next(const R *src, const R *restrict imf, R *restrict dst, R *keep, size_t n)
{
    if (keep == NULL) {
        for (size_t i = 0; i < n; i++)
            dst[i] = src[i] - imf[i];
    } else if (keep == src) {
        for (size_t i = 0; i < n; i++) {
            keep[i] -= imf[i];
            dst[i] = keep[i];
        }
    } else {
        const R *restrict s = src;
        R *restrict kk = keep;
        for (size_t i = 0; i < n; i++) {
            R v = s[i] - imf[i];
            dst[i] = v;
            kk[i] = v;
        }
    }
}
#endif

/* row = x - rows[0] - ... - rows[k-1], in the full engine's order */
static void
lean_residue(const R *x, const R *rows, size_t ld, size_t k, size_t n, R *row)
{
#if EMDI_HOST_FAST
    /* host code: blocks of 256 samples, one row after the other (the rows
     * are ld apart: a sample at a time reads k cache lines) */
    enum { RB = 256 };
    for (size_t i0 = 0; i0 < n; i0 += RB)
        lean_res_blk(x, rows, ld, k, i0, n - i0 < RB ? n - i0 : RB, row + i0);
#else
    for (size_t i = 0; i < n; i++) {
        R v = x[i];
        for (size_t j = 0; j < k; j++)
            v -= rows[j * ld + i];
        row[i] = v;
    }
#endif
}

/* residue_done() on r */
static int
lean_residue_done(ctx *c, const lean *q, const R *r)
{
#if EMDI_HOST_FAST
    if (fast_max_abs(r, c->n) <= c->tiny)
        return 1;
    (void)q;
    return few_extrema(r, c->n, c->o->plateau);
#else
    R mx = (R)0;
    for (size_t i = 0; i < c->n; i++)
        if (rabs(r[i]) > mx)
            mx = rabs(r[i]);
    if (mx <= c->tiny)
        return 1;
    lscan s;
    lean_walk(r, c->n, c->o, 0, 1, q, &s);
    return s.nM == 0 || s.nm == 0 || s.nM + s.nm < 3;
#endif
}

/* The IMF loop of lean_decompose: *k_out IMFs written, the residue in row
 * *k_out; returns the status. */
static EMDI_NOINLINE int
lean_loop(ctx *c, const lean *q, const R *x, R *rows, size_t ld, size_t cap, emd_imf_info *info,
          size_t isz, size_t *k_out)
{
    size_t n = c->n, cap_imfs = emd_max_rows(n, c->o) - 1u, k = 0;
    int status = EMD_OK;
    memcpy(rows, x, n * sizeof(R));
#if EMDI_HOST_FAST
    /* host code: row k's residue before its sift (x for k = 0), kept in the
     * last row while that row is neither row k nor its spare (k + 2 < cap),
     * so that the next residue is one subtraction (NULL: the whole sum) */
    R *keep = rows + (cap - 1u) * ld;
    const R *prev = x;
#endif
    for (;;) {
        R *r = rows + k * ld;
        if (k + 1 >= cap || k >= cap_imfs) {
            if (!lean_residue_done(c, q, r))
                status = EMD_TRUNCATED;
            break;
        }
        if (lean_residue_done(c, q, r))
            break;
        uint32_t sifts = 0, maxhit = 0;
#if EMDI_HOST_FAST
        /* a row free during this IMF's sifts: k + 2, unless it is the last
         * one and holds the kept residue */
        lean qk = *q;
        qk.row2 = k + 2u < cap && rows + (k + 2u) * ld != prev ? rows + (k + 2u) * ld : NULL;
        int got = lean_sift(c, &qk, r, rows + (k + 1) * ld, &sifts, &maxhit);
#else
        int got = lean_sift(c, q, r, rows + (k + 1) * ld, &sifts, &maxhit);
#endif
        if (!got) { /* r was sifted in place */
#if EMDI_HOST_FAST
            if (prev != NULL)
                memcpy(r, prev, n * sizeof(R));
            else
#endif
                lean_residue(x, rows, ld, k, n, r);
            break;
        }
        if (maxhit && (c->o->flags & EMD_F_STRICT)) {
            status = EMD_EMAXSIFT;
            break;
        }
        if (info != NULL) {
            emd_imf_info *ik = (emd_imf_info *)(void *)((unsigned char *)info + k * isz);
            ik->size = (uint32_t)isz;
            fill_info(ik, isz, sifts, 1u, 0u, maxhit, 0.0);
        }
        k++;
#if EMDI_HOST_FAST
        if (prev != NULL) {
            R *kp = k + 2u < cap ? keep : NULL;
            lean_next(prev, r, rows + k * ld, kp, n);
            prev = kp;
            continue;
        }
#endif
        lean_residue(x, rows, ld, k, n, rows + k * ld);
    }
    *k_out = k;
    return status;
}

/* emd_decompose_*() on a lean workspace (x finite, checked by emd_begin;
 * x outside the rows). */
static EMDI_NOINLINE int
lean_decompose(ST *st, const R *x, R *rows, size_t ld, size_t *n_rows, emd_imf_info *info,
               size_t isz)
{
    ctx c;
    ctx_load(&c, st);
    lean q;
    lean_load(&q, st);
    size_t k = 0;
    int status = lean_loop(&c, &q, x, rows, ld, *n_rows, info, isz, &k);
    st->h.state = EMDI_FINISHED;
    if (status == EMD_EMAXSIFT) {
        *n_rows = k;
        return status;
    }
    st->h.n_imfs = (uint32_t)k;
    st->h.truncated = status == EMD_TRUNCATED;
    *n_rows = k + 1;
    return status;
}

EMD_API int
FN(emd_decompose_lean)(ST *st, const R *x, R *rows, size_t ld, size_t *n_rows, emd_imf_info *info)
{
    size_t isz;
    int rc = decompose_args(st, x, rows, ld, n_rows, info, 1, &isz);
    if (rc != EMD_OK)
        return rc;
    size_t n = (size_t)st->h.n, cap = *n_rows;
    /* the rows are the sifting memory: x must lie outside them */
    uintptr_t xa = (uintptr_t)(const void *)x, ra = (uintptr_t)(const void *)rows;
    uintptr_t xe = xa + n * sizeof(R), re = ra + ((cap - 1u) * ld + n) * sizeof(R);
    if (xa < re && ra < xe)
        return EMD_EINVAL;
    rc = FN(emd_begin)(st, x);
    if (rc != EMD_OK)
        return rc;
    rc = lean_decompose(st, x, rows, ld, n_rows, info, isz);
    if (rc == EMD_OK || rc == EMD_TRUNCATED)
        for (size_t j = 0; j < *n_rows; j++) /* an IMF or residue that overflowed */
#if EMDI_HOST_FAST
            if (!fast_all_finite(rows + j * ld, n))
                return EMD_ENONFINITE;
#else
            for (size_t i = 0; i < n; i++)
                if (!rfinite(rows[j * ld + i]))
                    return EMD_ENONFINITE;
#endif
    return rc;
}
