/*
 * libemd real-type template: EMD and IEMD (generalized IMF) sifting.
 *
 * Included once by emd_f32.c and once by emd_f64.c with
 *   R      the real type (float, double)
 *   FN(x)  x##_f32 / x##_f64
 *   ST     emd_f32 / emd_f64
 *   MAGIC  EMDI_MAGIC_F32 / EMDI_MAGIC_F64
 *   R_EPS  FLT_EPSILON / DBL_EPSILON,  R_MIN  FLT_MIN / DBL_MIN
 *
 * Algorithm: docs/emd-algorithms.md; implementation record: docs/libemd.md.
 * No recursion, no VLAs, no allocation, no hosted headers.
 *
 * Over 800 lines: the whole sifting engine (scan, splines, ends, means,
 * segmentation, stop rules, the public calls) in one template for now; it is
 * split by concern (one template each, one include list) together with the
 * rework of the default IEMD method (README, "Coming next"), which changes
 * the same code.
 */

struct ST {
    emdi_hdr h;
};

#define PTR(st, off)  ((R *)(void *)((unsigned char *)(st) + (size_t)(off)))
#define CPTR(st, off) ((const R *)(const void *)((const unsigned char *)(st) + (size_t)(off)))

/* ------------------------------------------------------------------------ */
/* small helpers                                                            */
/* ------------------------------------------------------------------------ */

static R
rabs(R v)
{
    return v < (R)0 ? -v : v;
}

static int
rfinite(R v)
{
    return v == v && rabs(v) <= R_MAX;
}

/* first integer index >= t (0 for t <= 0) */
static size_t
ceil_idx(R t)
{
    if (t <= (R)0)
        return 0;
    size_t f = (size_t)t;
    if ((R)f < t)
        f++;
    return f;
}

/* k-th smallest of v[0..n-1] (reorders v): iterative three-way quickselect;
 * afterwards every v[i], i < k, is <= the result. */
static R
select_kth(R *v, size_t n, size_t k)
{
    size_t lo = 0, hi = n;
    while (hi - lo > 1) {
        R piv = v[lo + (hi - lo) / 2];
        size_t lt = lo, i = lo, gt = hi;
        while (i < gt) {
            R t = v[i];
            if (t < piv) {
                v[i] = v[lt];
                v[lt] = t;
                lt++;
                i++;
            } else if (t > piv) {
                gt--;
                v[i] = v[gt];
                v[gt] = t;
            } else {
                i++;
            }
        }
        if (k < lt)
            hi = lt;
        else if (k >= gt)
            lo = gt;
        else
            return piv;
    }
    return v[lo];
}

/* median as numpy: mean of the two middle values for even n (reorders v) */
static R
median(R *v, size_t n)
{
    if (n == 0)
        return (R)0;
    size_t k = n / 2;
    R hi = select_kth(v, n, k);
    if (n & 1u)
        return hi;
    R lo = v[0];
    for (size_t i = 1; i < k; i++)
        if (v[i] > lo)
            lo = v[i];
    return (R)0.5 * (lo + hi);
}

/* ------------------------------------------------------------------------ */
/* working context (pointers derived from the offsets for one call)         */
/* ------------------------------------------------------------------------ */

/* The real-typed options and run state: ROPT(c, name) is option `name` as R
 * (f32: the float copy made by emd_init; f64: the double option itself),
 * RRUN(h, name) a real of the run state in the header. */
#if EMD_R_IS_F32
#define ROPT(c, name) ((c)->hd->f_##name)
#define RRUN(h, name) ((h)->f_##name)
#else
#define ROPT(c, name) ((c)->hd->o.name)
#define RRUN(h, name) ((h)->name)
#endif

typedef struct ctx {
    size_t n;
    const emd_opts *o;
    const emdi_hdr *hd;
    R *r, *h, *m, *a, *k[5];
    uint32_t *seg;
    uint32_t seg1[2]; /* the single segment when there is no segment array */
    size_t nseg, cap_k, cap_seg, half;
    R knot_tol;
    R tiny; /* residue_tol * max|x|: smaller residues and candidates are negligible */
} ctx;

static void
ctx_load(ctx *c, ST *st)
{
    emdi_hdr *h = &st->h;
    c->n = (size_t)h->n;
    c->o = &h->o;
    c->hd = h;
    c->r = PTR(st, h->off_r);
    c->h = PTR(st, h->off_h);
    c->m = h->off_m ? PTR(st, h->off_m) : NULL;
    c->a = h->off_a ? PTR(st, h->off_a) : NULL;
    for (int i = 0; i < 5; i++)
        c->k[i] = h->off_k[i] ? PTR(st, h->off_k[i]) : NULL;
    c->seg = h->off_seg ? (uint32_t *)(void *)((unsigned char *)st + (size_t)h->off_seg) : c->seg1;
    c->cap_k = (size_t)h->cap_k;
    c->cap_seg = (size_t)h->cap_seg;
    c->half = c->cap_k / 2;
    c->nseg = 1;
    R tol = ROPT(c, residue_tol);
#if EMD_R_IS_F32
    if (tol < (R)1e-5)
        tol = (R)1e-5;
#endif
    c->tiny = tol * RRUN(h, xmax);
    /* knots closer than this are merged (docs/emd-algorithms.md §3.4) */
#if EMD_R_IS_F32
    c->knot_tol = (R)1e-4 + (R)c->n * (R)4 * FLT_EPSILON;
#else
    c->knot_tol = (R)1e-9 * (R)c->n;
#endif
}

/* ------------------------------------------------------------------------ */
/* extrema and zero crossings                                               */
/* ------------------------------------------------------------------------ */

typedef struct scanres {
    size_t nM, nm, nzc;
} scanres;

/* Where a flat extremum x[a] = ... = x[b] is placed (opts.plateau CENTER or
 * ROUND; DROP is the caller's): scan() and the lean walk. */
static R
plateau_pos(size_t a, size_t b, int plat)
{
    if (plat == EMD_PLATEAU_ROUND) {
        size_t q = a + b, f = q / 2; /* round q/2 half to even */
        if ((q & 1u) && (f & 1u))
            f++;
        return (R)f;
    }
    return (R)0.5 * (R)(a + b);
}

/* Extrema of x[0..L-1]: maxima to (pM, vM), minima to (pm, vm).
 * An extremum lies between consecutive non-zero steps of opposite sign; a
 * flat top x[a..b] is placed by opts.plateau; plateaus touching an end are
 * not extrema.  Strict extrema are refined by a parabola when opts.refine.
 * Zero crossings: sign changes between non-zero samples (when want_zc).
 * The strict-extremum loop is branch-free (stores are unconditional, the
 * counts advance by the predicate); plateaus take a slow path. */
static void
scan(const R *x, size_t L, const emd_opts *o, int want_zc, R *pM, R *vM, R *pm, R *vm, R *s1, R *s2,
     scanres *res)
{
    size_t ne = 0, nzc = 0;
    const int plat = o->plateau;
    /* pass 1: one store per sample into s1, the positions of the extrema in
     * order; their kinds alternate (a dropped plateau stores the marker -1 so
     * that the parity still holds); first_up: the first extremum's kind */
    size_t i = 1;
    while (i < L && x[i] == x[i - 1])
        i++;
    /* up: the last non-zero step (ending at sample i) rises */
    size_t up = i < L ? (size_t)(x[i] > x[i - 1]) : 0;
    R xi = i < L ? x[i] : (R)0;
    size_t first_up = up;
    while (i + 1 < L) {
        R xn = x[i + 1];
        if (xn != xi) {
            size_t up1 = (size_t)(xn > xi);
            s1[ne] = (R)i;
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
        if (up != up2 && plat == EMD_PLATEAU_DROP) {
            s1[ne++] = (R)-1;
        } else if (up != up2) {
            s1[ne++] = plateau_pos(a, b, plat);
        }
        up = up2;
        i = b + 1;
        xi = x[i];
    }
    /* pass 2: split by kind, fill the values */
    size_t nM = 0, nm = 0;
    R *pa = first_up ? pM : pm, *va = first_up ? vM : vm;
    R *pb = first_up ? pm : pM, *vb = first_up ? vm : vM;
    size_t na = 0, nb = 0;
    /* (size_t) of a half-integer plateau centre is a sample of the plateau;
     * a marker reads x[0] and is not counted */
    for (size_t j = 0; j + 1 < ne; j += 2) {
        R p = s1[j], q = s1[j + 1];
        pa[na] = p;
        va[na] = x[(size_t)(p > (R)0 ? p : (R)0)];
        na += p >= (R)0;
        pb[nb] = q;
        vb[nb] = x[(size_t)(q > (R)0 ? q : (R)0)];
        nb += q >= (R)0;
    }
    if (ne & 1u) {
        R p = s1[ne - 1];
        pa[na] = p;
        va[na] = x[(size_t)(p > (R)0 ? p : (R)0)];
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
            size_t cnt = kind ? nm : nM;
            for (size_t j = 0; j < cnt; j++) {
                size_t q = (size_t)pp[j];
                R num = (R)0, den = (R)1;
                if ((R)q == pp[j] && x[q - 1] != x[q] && x[q + 1] != x[q]) {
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
            for (size_t j = 0; j < cnt; j++)
                s2[j] = s1[j] / s2[j];
            for (size_t j = 0; j < cnt; j++) {
                if (s1[j] != (R)0) {
                    size_t q = (size_t)pp[j];
                    pp[j] = (R)q + s2[j];
                    vv[j] = x[q] - (R)0.5 * s1[j] * s2[j];
                }
            }
        }
    }
    if (want_zc) {
        int zs = 0;
        for (size_t k = 0; k < L; k++) {
            int sg = (x[k] > (R)0) - (x[k] < (R)0);
            nzc += (size_t)((sg != 0) & (zs != 0) & (sg != zs));
            zs = sg != 0 ? sg : zs;
        }
    }
    res->nM = nM;
    res->nm = nm;
    res->nzc = nzc;
}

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

/* ------------------------------------------------------------------------ */
/* cubic spline: second derivatives, then piecewise evaluation             */
/* ------------------------------------------------------------------------ */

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

/* x[i] -= S(i) / 2 for i in [0, L): one cursor, no per-sample tests */
static void
spline_sub_half(const R *t, const R *z, const R *M, const R *ih, size_t k, R *x, size_t L)
{
    cur c;
    cur_init(&c, t, z, M, ih, k, 0);
    size_t i = 0;
    while (i < L) {
        size_t e = c.next < L ? c.next : L;
        /* halving is exact in binary floating point */
        const R c0 = (R)0.5 * c.c0, c1 = (R)0.5 * c.c1, c2 = (R)0.5 * c.c2, c3 = (R)0.5 * c.c3;
        const R d0 = (R)i - c.t0; /* exact; d0 + q below is exact too */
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

static R
cur_val(const cur *c, size_t i)
{
    R d = (R)i - c->t0;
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

/* Remove knots closer than tol to their neighbour (keep the inner one). */
static size_t
dedupe(R *t, R *z, R *w, size_t k, R tol, R mid)
{
    if (k < 2)
        return k;
    size_t o = 0;
    for (size_t i = 0; i < k; i++) {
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

/* ------------------------------------------------------------------------ */
/* end conditions for the envelopes                                         */
/* ------------------------------------------------------------------------ */

/* Side view of the extrema lists: element j is the j-th nearest to the end,
 * at distance d(j) >= 0 from the end sample. */
typedef struct side {
    const R *pA, *vA, *pB, *vB; /* A = maxima, B = minima */
    size_t nA, nB;
    int left;
    R tend;
} side;

static R
sd_dA(const side *s, size_t j)
{
    return s->left ? s->pA[j] - s->tend : s->tend - s->pA[s->nA - 1 - j];
}
static R
sd_dB(const side *s, size_t j)
{
    return s->left ? s->pB[j] - s->tend : s->tend - s->pB[s->nB - 1 - j];
}
static R
sd_vA(const side *s, size_t j)
{
    return s->left ? s->vA[j] : s->vA[s->nA - 1 - j];
}
static R
sd_vB(const side *s, size_t j)
{
    return s->left ? s->vB[j] : s->vB[s->nB - 1 - j];
}

typedef struct sel {
    size_t from, count; /* range of list elements */
    int add_end;        /* the end sample joins the list (distance 0) */
} sel;

static R
sel_min_mirror(const sel *q, R ds, const side *s, int isA)
{
    /* smallest mirrored distance 2 ds - d over the selection */
    R mn = (R)0;
    int have = 0;
    if (q->add_end) {
        mn = (R)2 * ds;
        have = 1;
    }
    if (q->count > 0) {
        size_t jf = q->from + q->count - 1; /* farthest */
        R v = (R)2 * ds - (isA ? sd_dA(s, jf) : sd_dB(s, jf));
        if (!have || v < mn)
            mn = v;
    }
    return mn;
}

/* Rilling/PyEMD mirror rule at one end.  Writes the virtual knots of both
 * envelopes as (mirrored distance D, value), nearest to the end first. */
static void
mirror_side(const side *s, const R *x, size_t L, uint32_t nb, R *DA, R *zA, size_t *cA, R *DB,
            R *zB, size_t *cB, ptrdiff_t st)
{
    R xend = s->left ? x[0] : x[L - 1];
    sel qa, qb;
    R ds;
    size_t nA = s->nA, nB = s->nB;
    int a_first = sd_dA(s, 0) < sd_dB(s, 0);
    size_t nb1 = nb + 1;
    if (a_first) {
        if (xend > sd_vB(s, 0)) { /* mirror about the first maximum */
            qa.from = 1;
            qa.count = (nA < nb1 ? nA : nb1) - 1;
            qa.add_end = 0;
            qb.from = 0;
            qb.count = nB < nb ? nB : nb;
            qb.add_end = 0;
            ds = sd_dA(s, 0);
        } else { /* mirror about the end sample, which becomes a minimum */
            qa.from = 0;
            qa.count = nA < nb ? nA : nb;
            qa.add_end = 0;
            qb.from = 0;
            qb.count = nB < nb - 1 ? nB : nb - 1;
            qb.add_end = 1;
            ds = (R)0;
        }
    } else {
        if (xend < sd_vA(s, 0)) { /* mirror about the first minimum */
            qa.from = 0;
            qa.count = nA < nb ? nA : nb;
            qa.add_end = 0;
            qb.from = 1;
            qb.count = (nB < nb1 ? nB : nb1) - 1;
            qb.add_end = 0;
            ds = sd_dB(s, 0);
        } else { /* the end sample becomes a maximum */
            qa.from = 0;
            qa.count = nA < nb - 1 ? nA : nb - 1;
            qa.add_end = 1;
            qb.from = 0;
            qb.count = nB < nb ? nB : nb;
            qb.add_end = 0;
            ds = (R)0;
        }
    }
    /* an empty selection falls back to the whole list (PyEMD) */
    if (qa.count == 0 && !qa.add_end) {
        qa.from = 0;
        qa.count = nA;
    }
    if (qb.count == 0 && !qb.add_end) {
        qb.from = 0;
        qb.count = nB;
    }
    /* mirrored knots must reach beyond the end, else mirror about the end */
    if (ds > (R)0 &&
        (sel_min_mirror(&qb, ds, s, 0) > (R)0 || sel_min_mirror(&qa, ds, s, 1) > (R)0)) {
        if (a_first) {
            qa.from = 0;
            qa.count = nA < nb ? nA : nb;
        } else {
            qb.from = 0;
            qb.count = nB < nb ? nB : nb;
        }
        ds = (R)0;
    }
    ptrdiff_t c = 0; /* output index times st */
    if (qa.add_end) {
        DA[c] = (R)2 * ds;
        zA[c] = xend;
        c += st;
    }
    for (size_t j = qa.from; j < qa.from + qa.count; j++) {
        DA[c] = (R)2 * ds - sd_dA(s, j);
        zA[c] = sd_vA(s, j);
        c += st;
    }
    *cA = (size_t)(c / st);
    c = 0;
    if (qb.add_end) {
        DB[c] = (R)2 * ds;
        zB[c] = xend;
        c += st;
    }
    for (size_t j = qb.from; j < qb.from + qb.count; j++) {
        DB[c] = (R)2 * ds - sd_dB(s, j);
        zB[c] = sd_vB(s, j);
        c += st;
    }
    *cB = (size_t)(c / st);
}

/* Virtual knots of one envelope side for the non-mirror conditions. */
static size_t
simple_side(int ends, const side *s, const R *x, size_t L, int isA, R *D, R *z)
{
    R xend = s->left ? x[0] : x[L - 1];
    if (ends == EMD_ENDS_NONE)
        return 0;
    D[0] = (R)0;
    z[0] = xend;
    if (ends == EMD_ENDS_WU_HUANG) {
        size_t n = isA ? s->nA : s->nB;
        if (n >= 2) {
            R d0 = isA ? sd_dA(s, 0) : sd_dB(s, 0), d1 = isA ? sd_dA(s, 1) : sd_dB(s, 1);
            R v0 = isA ? sd_vA(s, 0) : sd_vB(s, 0), v1 = isA ? sd_vA(s, 1) : sd_vB(s, 1);
            R e = v0 + (v1 - v0) * ((R)0 - d0) / (d1 - d0);
            if (isA ? e > xend : e < xend)
                z[0] = e;
        }
    }
    return 1;
}

/* ------------------------------------------------------------------------ */
/* local mean operators on one segment h[0..L-1]                           */
/* ------------------------------------------------------------------------ */

/* MODE_SUB: h -= mean; MODE_SUBSUM: also sums of m^2 and h^2 (SD rule);
 * MODE_STORE: m and amplitude to arrays (Rilling rule, segments) */
enum { MODE_SUB = 0, MODE_STORE = 1, MODE_SUBSUM = 2 };

typedef struct sums {
    R mm, hh; /* sum of m^2 and of h^2 (before subtraction) */
} sums;

/* The c virtual knots of one side were written in place, nearest to the end
 * first: before *lo (left end, as mirrored distances = positions) or from
 * *hi on (right end, as mirrored distances D: position L - 1 - D). */
static void
place_side(R *t, size_t *lo, size_t *hi, size_t c, int left, size_t L)
{
    if (left) {
        *lo -= c;
        return;
    }
    for (size_t j = 0; j < c; j++)
        t[*hi + j] = (R)(L - 1) - t[*hi + j];
    *hi += c;
}

/* Build the knots of one envelope: left virtual + real + right virtual, in
 * place in (t, z) around the real extrema at offset pad.  Returns start and
 * count. */
static EMDI_NOINLINE void
env_knots(ctx *c, const R *x, size_t L, int endL, int endR, R *tA, R *zA, size_t nA, R *tB, R *zB,
          size_t nB, size_t pad, size_t *sA, size_t *kA, size_t *sB, size_t *kB)
{
    /* the virtual knots go straight into the pad regions of (t, z): at most
     * mirror_n + 1 < pad per side, nearest to the end first */
    size_t cA, cB;
    const R *pA = tA + pad, *vA = zA + pad, *pB = tB + pad, *vB = zB + pad;
    size_t lo_A = pad, lo_B = pad, hi_A = pad + nA, hi_B = pad + nB;
    for (int left = 1; left >= 0; left--) {
        side s = {pA, vA, pB, vB, nA, nB, left, left ? (R)0 : (R)(L - 1)};
        int e = left ? endL : endR;
        size_t iA = left ? lo_A - 1 : hi_A, iB = left ? lo_B - 1 : hi_B;
        ptrdiff_t st = left ? -1 : 1;
        if (e == EMD_ENDS_MIRROR) {
            mirror_side(&s, x, L, c->o->mirror_n, tA + iA, zA + iA, &cA, tB + iB, zB + iB, &cB, st);
        } else {
            cA = simple_side(e, &s, x, L, 1, tA + iA, zA + iA);
            cB = simple_side(e, &s, x, L, 0, tB + iB, zB + iB);
        }
        place_side(tA, &lo_A, &hi_A, cA, left, L);
        place_side(tB, &lo_B, &hi_B, cB, left, L);
    }
    R mid = (R)0.5 * (R)(L - 1);
    *sA = lo_A;
    *kA = dedupe(tA + lo_A, zA + lo_A, NULL, hi_A - lo_A, c->knot_tol, mid);
    *sB = lo_B;
    *kB = dedupe(tB + lo_B, zB + lo_B, NULL, hi_B - lo_B, c->knot_tol, mid);
}

/* One spline of an envelope: knots (t, z), second derivatives M, reciprocal
 * interval lengths ih (spline_solve's w), k knots. */
typedef struct spl {
    const R *t, *z, *M, *ih;
    size_t k;
} spl;

/* The envelope mean (u + l) / 2 of the splines u and l on x[0..L-1]: MODE_SUBSUM
 * (subtract it, sums of m^2 and h^2) or MODE_STORE (mean and amplitude to ms,
 * as).  Out of line with its two cursors: small frames on an MCU. */
static EMDI_NOINLINE void
env_eval(const spl *u, const spl *l, R *x, size_t L, int mode, R *ms, R *as, sums *sm)
{
    cur cu, cl;
    cur_init(&cu, u->t, u->z, u->M, u->ih, u->k, 0);
    cur_init(&cl, l->t, l->z, l->M, l->ih, l->k, 0);
    R smm = (R)0, shh = (R)0;
    size_t i = 0;
    while (i < L) {
        if (cu.next <= i) {
            cur_set(&cu, cu.j + 1);
            continue;
        }
        if (cl.next <= i) {
            cur_set(&cl, cl.j + 1);
            continue;
        }
        size_t e = L;
        if (cu.next < e)
            e = cu.next;
        if (cl.next < e)
            e = cl.next;
        if (mode == MODE_SUBSUM) {
            for (; i < e; i++) {
                R mv = (R)0.5 * (cur_val(&cu, i) + cur_val(&cl, i));
                R hv = x[i];
                smm += mv * mv;
                shh += hv * hv;
                x[i] = hv - mv;
            }
        } else {
            for (; i < e; i++) {
                R uv = cur_val(&cu, i), lv = cur_val(&cl, i);
                ms[i] = (R)0.5 * (uv + lv);
                as[i] = (R)0.5 * rabs(uv - lv);
            }
        }
    }
    if (sm) {
        sm->mm += smm;
        sm->hh += shh;
    }
}

/* Envelope mean (ENV) on h[0..L-1]; extrema are in the U/L regions of k0/k1. */
static EMDI_NOINLINE void
mean_env(ctx *c, R *x, size_t L, const scanres *sr, int endL, int endR, int mode, R *ms, R *as,
         sums *sm)
{
    size_t pad = (size_t)c->o->mirror_n + 2u;
    R *tA = c->k[0], *zA = c->k[1], *tB = c->k[0] + c->half, *zB = c->k[1] + c->half;
    R *MA = c->k[2], *MB = c->k[2] + c->half, *wA = c->k[3], *wB = c->k[3] + c->half;
    size_t sA, kA, sB, kB;
    env_knots(c, x, L, endL, endR, tA, zA, sr->nM, tB, zB, sr->nm, pad, &sA, &kA, &sB, &kB);
    int nat = c->o->spline == EMD_SPLINE_NATURAL;
    int snat = (c->o->flags & EMD_F_SMALL_NATURAL) != 0;
    spline_solve(tA + sA, zA + sA, MA + sA, wA, kA, nat, snat);
    spline_solve(tB + sB, zB + sB, MB + sB, wB, kB, nat, snat);
    if (mode == MODE_SUB) { /* h - u/2 - l/2: two single-cursor passes */
        spline_sub_half(tA + sA, zA + sA, MA + sA, wA, kA, x, L);
        spline_sub_half(tB + sB, zB + sB, MB + sB, wB, kB, x, L);
        return;
    }
    spl su = {tA + sA, zA + sA, MA + sA, wA, kA}, sl = {tB + sB, zB + sB, MB + sB, wB, kB};
    env_eval(&su, &sl, x, L, mode, ms, as, sm);
}

/* integral of the linear interpolant of x between real positions pa < pb */
static R
field_integral(const R *x, size_t L, R pa, R pb)
{
    size_t ia = (size_t)pa, ib = (size_t)pb;
    if (ia > L - 2)
        ia = L - 2;
    if (ib > L - 2)
        ib = L - 2;
    R fa = pa - (R)ia, fb = pb - (R)ib;
    R s = (R)0;
    for (size_t k = ia; k < ib; k++)
        s += (R)0.5 * (x[k] + x[k + 1]);
    s += fb * x[ib] + (R)0.5 * fb * fb * (x[ib + 1] - x[ib]);
    s -= fa * x[ia] + (R)0.5 * fa * fa * (x[ia + 1] - x[ia]);
    return s;
}

/* Rilling's choice of mirror centre at one end for the field mean:
 * 1 = the outermost extremum, 0 = the end sample. */
static int
efm_sym_is_extremum(const R *v, size_t K, int end_first_is_max, R xend, int left)
{
    if (K < 2)
        return 0;
    R vnext = left ? v[1] : v[K - 2];
    return end_first_is_max ? (xend > vnext) : (xend < vnext);
}

/* The knots of the extremum-field mean on h[0..L-1]: the fields of the
 * half-waves and their virtual knots at both ends, positions in k2, field
 * means in k4, amplitudes in k3, from index *lo on.  Returns the count
 * before the deduplication, 0 when there is no mean. */
static EMDI_NOINLINE size_t
efm_knots(ctx *c, const R *x, size_t L, const scanres *sr, int endL, int endR, size_t *lo_out)
{
    size_t nb = c->o->mirror_n;
    size_t pad = nb + 2u;
    R *tU = c->k[0], *zU = c->k[1], *tL = c->k[0] + c->half, *zL = c->k[1] + c->half;
    R *P = c->k[2], *V = c->k[3], *MU = c->k[4];
    size_t b0 = nb + 4u;
    int first_max;
    size_t K = merge_lists(tU + pad, zU + pad, sr->nM, tL + pad, zL + pad, sr->nm, P + b0, V + b0,
                           &first_max);
    if (K < 2)
        return 0;
    int last_max = ((K & 1u) != 0) == (first_max != 0);
    /* with EMD_PLATEAU_DROP the kinds may not alternate: recover them */
    if (c->o->plateau == EMD_PLATEAU_DROP) {
        last_max = sr->nM > 0 && (sr->nm == 0 || tU[pad + sr->nM - 1] > tL[pad + sr->nm - 1]);
    }
    size_t s = b0, e = b0 + K; /* extended extrema list [s, e) */
    R symL = P[b0], symR = P[b0 + K - 1];
    if (endL == EMD_ENDS_ENDPOINTS ||
        (endL == EMD_ENDS_MIRROR && !efm_sym_is_extremum(V + b0, K, first_max, x[0], 1))) {
        s--;
        P[s] = (R)0;
        V[s] = x[0];
        symL = (R)0;
    }
    if (endR == EMD_ENDS_ENDPOINTS ||
        (endR == EMD_ENDS_MIRROR && !efm_sym_is_extremum(V + b0, K, last_max, x[L - 1], 0))) {
        P[e] = (R)(L - 1);
        V[e] = x[L - 1];
        e++;
        symR = (R)(L - 1);
    }
    /* fields in place: tau -> P, alpha -> V, mu -> MU */
    size_t f = s;
    R pprev = P[s], vprev = V[s];
    for (size_t i = s + 1; i < e; i++) {
        R pi = P[i], vi = V[i];
        R len = pi - pprev;
        if (len >= (R)1e-6) {
            R mu = field_integral(x, L, pprev, pi) / len;
            P[f] = (R)0.5 * (pprev + pi);
            V[f] = (R)0.5 * rabs(vi - vprev);
            MU[f] = mu;
            f++;
        }
        pprev = pi;
        vprev = vi;
    }
    size_t F = f - s;
    if (F == 0)
        return 0;
    size_t lo = s, hi = f;
    /* left virtual knots */
    if (endL == EMD_ENDS_MIRROR) {
        size_t k = nb + 1 < F ? nb + 1 : F;
        for (size_t j = 0; j < k; j++) {
            lo--;
            P[lo] = (R)2 * symL - P[s + j];
            V[lo] = V[s + j];
            MU[lo] = MU[s + j];
        }
    } else if (endL == EMD_ENDS_WU_HUANG && F >= 2) {
        R t0 = P[s], t1 = P[s + 1];
        lo--;
        MU[lo] = MU[s] + (MU[s + 1] - MU[s]) * ((R)0 - t0) / (t1 - t0);
        V[lo] = V[s];
        P[lo] = (R)0;
    }
    if (endR == EMD_ENDS_MIRROR) {
        size_t k = nb + 1 < F ? nb + 1 : F;
        for (size_t j = 0; j < k; j++) {
            size_t q = f - 1 - j;
            P[hi] = (R)2 * symR - P[q];
            V[hi] = V[q];
            MU[hi] = MU[q];
            hi++;
        }
    } else if (endR == EMD_ENDS_WU_HUANG && F >= 2) {
        R t0 = P[f - 2], t1 = P[f - 1];
        MU[hi] = MU[f - 1] + (MU[f - 1] - MU[f - 2]) * ((R)(L - 1) - t1) / (t1 - t0);
        V[hi] = V[f - 1];
        P[hi] = (R)(L - 1);
        hi++;
    }
    *lo_out = lo;
    return hi - lo;
}

/* The field-mean spline (t, mu, knots k; M and w from spline_solve) on
 * h[0..L-1]: subtracted (with the sums for MODE_SUBSUM), or the mean to ms
 * and the linear amplitude through (t, al) to as (MODE_STORE). */
static EMDI_NOINLINE void
efm_eval(const spl *f, const R *al, R *x, size_t L, int mode, R *ms, R *as, sums *sm)
{
    const R *t = f->t, *mu = f->z, *M = f->M, *w = f->ih;
    size_t k = f->k;
    cur cu;
    cur_init(&cu, t, mu, M, w, k, 0);
    R smm = (R)0, shh = (R)0;
    if (mode != MODE_STORE) {
        size_t i = 0;
        while (i < L) {
            if (cu.next <= i) {
                cur_set(&cu, cu.j + 1);
                continue;
            }
            size_t en = cu.next < L ? cu.next : L;
            for (; i < en; i++) {
                R mv = cur_val(&cu, i), hv = x[i];
                smm += mv * mv;
                shh += hv * hv;
                x[i] = hv - mv;
            }
        }
        if (sm) {
            sm->mm += smm;
            sm->hh += shh;
        }
    } else {
        lin la;
        lin_init(&la, t, al, k, 0);
        for (size_t i = 0; i < L; i++) {
            while (cu.next <= i)
                cur_set(&cu, cu.j + 1);
            while (la.next <= i)
                lin_adv(&la);
            ms[i] = cur_val(&cu, i);
            as[i] = lin_val(&la, i);
        }
    }
}

/* Extremum-field mean (EFM) on h[0..L-1]. */
static EMDI_NOINLINE int
mean_efm(ctx *c, R *x, size_t L, const scanres *sr, int endL, int endR, int mode, R *ms, R *as,
         sums *sm)
{
    size_t lo;
    size_t nk = efm_knots(c, x, L, sr, endL, endR, &lo);
    if (nk == 0)
        return 0;
    R *t = c->k[2] + lo, *mu = c->k[4] + lo, *al = c->k[3] + lo;
    size_t k = dedupe(t, mu, al, nk, c->knot_tol, (R)0.5 * (R)(L - 1));
    /* spline of the field means: M in k0, scratch in k1 (extrema consumed) */
    R *M = c->k[0], *w = c->k[1];
    spline_solve(t, mu, M, w, k, c->o->spline == EMD_SPLINE_NATURAL,
                 (c->o->flags & EMD_F_SMALL_NATURAL) != 0);
    spl f = {t, mu, M, w, k};
    efm_eval(&f, al, x, L, mode, ms, as, sm);
    return 1;
}

/* Local mean of segment x[0..L-1] after scan() filled the extrema regions.
 * Returns 0 when the segment has too few extrema for a mean. */
static int
local_mean(ctx *c, R *x, size_t L, const scanres *sr, int endL, int endR, int mode, R *ms, R *as,
           sums *sm)
{
    if (sr->nM == 0 || sr->nm == 0 || sr->nM + sr->nm < 3)
        return 0;
    if (c->o->mean == EMD_MEAN_EFM)
        return mean_efm(c, x, L, sr, endL, endR, mode, ms, as, sm);
    mean_env(c, x, L, sr, endL, endR, mode, ms, as, sm);
    return 1;
}

static void
scan_into(ctx *c, const R *x, size_t L, int want_zc, scanres *sr)
{
    size_t pad = (size_t)c->o->mirror_n + 2u;
    scan(x, L, c->o, want_zc, c->k[0] + pad, c->k[1] + pad, c->k[0] + c->half + pad,
         c->k[1] + c->half + pad, c->k[2], c->k[3], sr);
}

/* ------------------------------------------------------------------------ */
/* generalized-IMF segmentation (docs/emd-algorithms.md §3.6)               */
/* ------------------------------------------------------------------------ */

/* in-mode neighbours' median (up to 3 each side of half-waves [i0, j0]);
 * out of line, as edge_gap: small frames on an MCU */
static EMDI_NOINLINE R
nb_median(const R *d, size_t nd, size_t i0, size_t j0, R T, int use_before, int use_after,
          size_t *cnt)
{
    R v[6];
    size_t q = 0;
    if (use_before)
        for (size_t i = (i0 >= 3 ? i0 - 3 : 0); i < i0; i++)
            if (d[i] <= T)
                v[q++] = d[i];
    if (use_after)
        for (size_t i = j0 + 1; i < nd && i <= j0 + 3; i++)
            if (d[i] <= T)
                v[q++] = d[i];
    *cnt = q;
    return median(v, q);
}

/* A lead (trail) of len samples before the first (after the last) extremum
 * is a gap when it exceeds rho and gf rho times the median of the in-mode
 * half-waves among d[from..to) (the first or last three). */
static EMDI_NOINLINE int
edge_gap(const R *d, size_t from, size_t to, R T, R rho, R gf, R len)
{
    R v[3];
    size_t q = 0;
    for (size_t i = from; i < to; i++)
        if (d[i] <= T)
            v[q++] = d[i];
    R m = median(v, q);
    return q > 0 && len > rho * m && len >= gf * rho * m;
}

/* Segments of the finest mode of r; one segment [0, n-1] when no gap. */
static EMDI_NOINLINE void
segment(ctx *c, int first)
{
    const emd_opts *o = c->o;
    size_t n = c->n;
    c->nseg = 1;
    c->seg[0] = 0;
    c->seg[1] = (uint32_t)(n - 1);
    if (o->method != EMD_METHOD_IEMD)
        return;
    scanres sr;
    scan_into(c, c->r, n, 0, &sr);
    size_t pad = (size_t)o->mirror_n + 2u;
    R *p = c->k[2], *d = c->k[3];
    int fm;
    size_t K =
        merge_lists(c->k[0] + pad, NULL, sr.nM, c->k[0] + c->half + pad, NULL, sr.nm, p, NULL, &fm);
    size_t mseg = o->min_seg_halfwaves;
    if (K < 2 * mseg)
        return;
    size_t nd = K - 1;
    for (size_t i = 0; i < nd; i++)
        d[i] = p[i + 1] - p[i];
    R *scr = c->m;
    R rho = ROPT(c, rho), gf = ROPT(c, gap_factor), T, s0 = (R)0;
    int fixed = first && ROPT(c, fixed_period) > (R)0;
    if (fixed) {
        T = ROPT(c, fixed_period);
    } else {
        for (size_t i = 0; i < nd; i++)
            scr[i] = d[i];
        s0 = median(scr, nd);
        for (int it = 0; it < 5; it++) {
            size_t q = 0;
            for (size_t i = 0; i < nd; i++)
                if (d[i] <= rho * s0)
                    scr[q++] = d[i];
            if (q < mseg)
                break;
            R sn = median(scr, q);
            if (sn == s0)
                break;
            s0 = sn;
        }
        T = rho * s0;
    }
    /* candidate gaps: runs of out-of-mode half-waves; flags in a[] */
    R *gap = c->a;
    int any_gap = 0;
    for (size_t i = 0; i < nd; i++)
        gap[i] = (R)0;
    for (size_t i = 0; i < nd;) {
        if (!(d[i] > T)) {
            i++;
            continue;
        }
        size_t j = i;
        while (j + 1 < nd && d[j + 1] > T)
            j++;
        R len = p[j + 1] - p[i];
        int keep = len >= gf * T;
        if (keep && !fixed) {
            size_t cnt;
            R snb = nb_median(d, nd, i, j, T, 1, 1, &cnt);
            R dmin = d[i];
            for (size_t q = i + 1; q <= j; q++)
                if (d[q] < dmin)
                    dmin = d[q];
            keep = cnt > 0 && dmin > rho * snb && len >= gf * rho * snb;
        }
        if (keep) {
            for (size_t q = i; q <= j; q++)
                gap[q] = (R)1;
            any_gap = 1;
        }
        i = j + 1;
    }
    R lead = p[0], trail = (R)(n - 1) - p[K - 1];
    int lead_gap = lead >= gf * T, trail_gap = trail >= gf * T;
    if (!fixed) {
        if (lead_gap) /* the first three half-waves */
            lead_gap = edge_gap(d, 0, nd < 3 ? nd : 3, T, rho, gf, lead);
        if (trail_gap) /* the last three */
            trail_gap = edge_gap(d, nd >= 3 ? nd - 3 : 0, nd, T, rho, gf, trail);
    }
    if (!any_gap && !lead_gap && !trail_gap)
        return;
    /* mode segments: runs of non-gap half-waves with >= mseg members */
    size_t ns = 0;
    uint32_t prev_hi = 0;
    for (size_t i = 0; i < nd;) {
        if (gap[i] != (R)0) {
            i++;
            continue;
        }
        size_t j = i;
        while (j + 1 < nd && gap[j + 1] == (R)0)
            j++;
        int consistent = 1;
        if (!fixed && j - i + 1 >= mseg) {
            /* the spec's definition 2 (iii): a segment's own scale (median
             * in-mode half-wave) lies within rho_merge of s0 */
            size_t q = 0;
            for (size_t k = i; k <= j; k++)
                if (d[k] <= T)
                    scr[q++] = d[k];
            R sseg = median(scr, q), rm = ROPT(c, rho_merge);
            consistent = q > 0 && sseg * rm >= s0 && sseg <= rm * s0;
        }
        if (j - i + 1 >= mseg && consistent && ns < c->cap_seg) {
            R a = p[i] - (R)0.5 * d[i], b = p[j + 1] + (R)0.5 * d[j];
            if (i == 0 && !lead_gap)
                a = (R)0;
            if (j == nd - 1 && !trail_gap)
                b = (R)(n - 1);
            size_t ai = a <= (R)0 ? 0 : (size_t)a;
            size_t bi = ceil_idx(b);
            if (bi > n - 1)
                bi = n - 1;
            if (ns > 0 && ai <= prev_hi)
                ai = (size_t)prev_hi + 1u;
            if (ai + 3 <= bi) {
                c->seg[2 * ns] = (uint32_t)ai;
                c->seg[2 * ns + 1] = (uint32_t)bi;
                prev_hi = (uint32_t)bi;
                ns++;
            }
        }
        i = j + 1;
    }
    if (ns == 0) {
        c->nseg = 1;
        c->seg[0] = 0;
        c->seg[1] = (uint32_t)(n - 1);
        return;
    }
    c->nseg = ns;
}

static int
is_full_segment(const ctx *c)
{
    return c->nseg == 1 && c->seg[0] == 0 && (size_t)c->seg[1] == c->n - 1;
}

/* ------------------------------------------------------------------------ */
/* sifting one candidate                                                    */
/* ------------------------------------------------------------------------ */

static int
rilling_ok(const R *m, const R *a, size_t n, const emd_opts *o, R athr, const ctx *c, int seg)
{
    R t1 = ROPT(c, rilling_t1), t2 = ROPT(c, rilling_t2);
    size_t cnt = 0, tot = 0, big = 0;
    size_t si = 0;
    for (size_t i = 0; i < n; i++) {
        if (seg) {
            while (si < c->nseg && i > (size_t)c->seg[2 * si + 1])
                si++;
            if (si >= c->nseg || i < (size_t)c->seg[2 * si])
                continue;
            if (a[i] < athr)
                continue;
        }
        R den = a[i] > R_MIN ? a[i] : R_MIN;
        R sg = rabs(m[i]) / den;
        big += sg > t2;
        cnt += sg > t1;
        tot++;
    }
    if (tot == 0)
        return 1;
    /* sigma <= theta2 everywhere (EMD_F_CLASSIC), else at all but 1 sample in
     * 1000: the maximum of a long record grows with its length */
    size_t allowed = (o->flags & EMD_F_CLASSIC) ? 0u : tot / 1000u;
    return big <= allowed && (R)cnt <= ROPT(c, rilling_alpha) * (R)tot;
}

static size_t
absdiff(size_t a, size_t b)
{
    return a > b ? a - b : b - a;
}

/* |N_ext - N_zc| <= 1, plus 1 per 1000 extrema unless EMD_F_CLASSIC: the IMF
 * count condition made length-invariant (a record of 1e6 samples need not be
 * a perfect IMF at every one of its ~6e5 extrema) */
static int
count_ok(size_t E, size_t Z, const emd_opts *o)
{
    size_t tol = (o->flags & EMD_F_CLASSIC) ? 1u : 1u + E / 1000u;
    return absdiff(E, Z) <= tol;
}

/* The stop rules that need only the counts (S-number, SD with the last
 * sift's ratio), tested before the mean of sift it: 1 = stop. */
typedef struct cstop {
    uint32_t s_cnt;
    size_t prevE, prevZ;
} cstop;

static int
count_stop(const ctx *c, cstop *q, uint32_t it, size_t E, size_t Z, int cnt_ok, R sd_last)
{
    const emd_opts *o = c->o;
    if (o->stop == EMD_STOP_SNUMBER) {
        if (it > 0 && E == q->prevE && Z == q->prevZ && cnt_ok) {
            if (++q->s_cnt >= o->s_number)
                return 1;
        } else {
            q->s_cnt = 0;
        }
        q->prevE = E;
        q->prevZ = Z;
    }
    return o->stop == EMD_STOP_SD && it > 0 && sd_last < ROPT(c, sd_tol) && cnt_ok;
}

/* A candidate at the rounding level is not an IMF: the residue is a fixed
 * point of the mean operator and cannot be decomposed further. */
static int
candidate_ok(const ctx *c, const R *h)
{
    R hm = (R)0;
    for (size_t i = 0; i < c->n; i++)
        if (rabs(h[i]) > hm)
            hm = rabs(h[i]);
    return hm > c->tiny && hm > (R)0;
}

/* Sift r into h.  Returns 1 with an IMF candidate in h, 0 if there is none
 * (r or the sifted h has fewer than 3 extrema, or h vanished). */
static int
sift(ctx *c, uint32_t *n_sift, uint32_t *maxhit)
{
    const emd_opts *o = c->o;
    size_t n = c->n;
    R *h = c->h;
    memcpy(h, c->r, n * sizeof(R));
    uint32_t it = 0, s_cnt = 0;
    size_t prevE = SIZE_MAX, prevZ = SIZE_MAX;
    R sd_last = (R)0;
    int segmented = !is_full_segment(c);
    int want_zc = o->stop != EMD_STOP_FIXED;
    *maxhit = 0;
    for (;;) {
        if (o->stop == EMD_STOP_FIXED && it >= o->fixed_sifts)
            break;
        if (it >= o->max_sifts) {
            *maxhit = 1;
            break;
        }
        size_t E = 0, Z = 0;
        int cnt_ok = 1;
        sums sm = {(R)0, (R)0};
        if (!segmented) {
            scanres sr;
            scan_into(c, h, n, want_zc, &sr);
            if (sr.nM == 0 || sr.nm == 0 || sr.nM + sr.nm < 3) {
                *n_sift = it;
                return 0;
            }
            E = sr.nM + sr.nm;
            Z = sr.nzc;
            cnt_ok = count_ok(E, Z, o);
            cstop q = {s_cnt, prevE, prevZ};
            int stop_now = count_stop(c, &q, it, E, Z, cnt_ok, sd_last);
            s_cnt = q.s_cnt;
            prevE = q.prevE;
            prevZ = q.prevZ;
            if (stop_now)
                break;
            if (o->stop == EMD_STOP_RILLING) {
                if (!local_mean(c, h, n, &sr, o->ends, o->ends, MODE_STORE, c->m, c->a, NULL)) {
                    *n_sift = it;
                    return 0;
                }
                if (it > 0 && cnt_ok && rilling_ok(c->m, c->a, n, o, (R)0, c, 0))
                    break;
                for (size_t i = 0; i < n; i++)
                    h[i] -= c->m[i];
            } else {
                int mode = o->stop == EMD_STOP_SD ? MODE_SUBSUM : MODE_SUB;
                if (!local_mean(c, h, n, &sr, o->ends, o->ends, mode, NULL, NULL, &sm)) {
                    *n_sift = it;
                    return 0;
                }
                sd_last = sm.hh > (R)0 ? sm.mm / sm.hh : (R)0;
            }
        } else {
            R *m = c->m, *a = c->a;
            for (size_t i = 0; i < n; i++) {
                m[i] = h[i];
                a[i] = (R)0;
            }
            int any = 0;
            for (size_t s = 0; s < c->nseg; s++) {
                size_t lo = c->seg[2 * s], hi = c->seg[2 * s + 1], L = hi - lo + 1;
                scanres sr;
                scan_into(c, h + lo, L, 1, &sr);
                int eL = lo == 0 ? o->ends : EMD_ENDS_MIRROR;
                int eR = hi == n - 1 ? o->ends : EMD_ENDS_MIRROR;
                if (!local_mean(c, h + lo, L, &sr, eL, eR, MODE_STORE, m + lo, a + lo, NULL))
                    continue;
                any = 1;
                E += sr.nM + sr.nm;
                Z += sr.nzc;
                if (!count_ok(sr.nM + sr.nm, sr.nzc, o))
                    cnt_ok = 0;
            }
            if (!any) {
                *n_sift = it;
                if (it == 0)
                    return 0;
                break;
            }
            for (size_t i = 0; i < n; i++) {
                sm.mm += m[i] * m[i];
                sm.hh += h[i] * h[i];
            }
            int stop = 0;
            if (o->stop == EMD_STOP_SNUMBER) {
                if (it > 0 && E == prevE && Z == prevZ && count_ok(E, Z, o))
                    stop = ++s_cnt >= o->s_number;
                else
                    s_cnt = 0;
                prevE = E;
                prevZ = Z;
            } else if (o->stop == EMD_STOP_SD) {
                stop = it > 0 && sd_last < ROPT(c, sd_tol) && cnt_ok;
            } else if (o->stop == EMD_STOP_RILLING && it > 0 && cnt_ok) {
                /* evaluate where amp >= 0.1 median(amp) over the support */
                R *scr = c->k[0];
                size_t q = 0;
                for (size_t s = 0; s < c->nseg; s++)
                    for (size_t i = c->seg[2 * s]; i <= (size_t)c->seg[2 * s + 1]; i++)
                        scr[q++] = a[i];
                R athr = (R)0.1 * median(scr, q);
                stop = rilling_ok(m, a, n, o, athr, c, 1);
            }
            if (stop)
                break;
            sd_last = sm.hh > (R)0 ? sm.mm / sm.hh : (R)0;
            for (size_t i = 0; i < n; i++)
                h[i] -= m[i];
        }
        it++;
    }
    *n_sift = it;
    return candidate_ok(c, h);
}

/* median half-wave length of h on the current support (<= 0: undefined) */
static EMDI_NOINLINE R
imf_scale(ctx *c)
{
    size_t n = c->n;
    scanres sr;
    scan_into(c, c->h, n, 0, &sr);
    size_t pad = (size_t)c->o->mirror_n + 2u;
    R *p = c->k[2], *v = c->k[3];
    int fm;
    size_t K =
        merge_lists(c->k[0] + pad, NULL, sr.nM, c->k[0] + c->half + pad, NULL, sr.nm, p, NULL, &fm);
    if (K < 3)
        return (R)0;
    size_t q = 0, si = 0;
    for (size_t i = 0; i + 1 < K; i++) {
        size_t mid = (size_t)((R)0.5 * (p[i] + p[i + 1]));
        while (si < c->nseg && mid > (size_t)c->seg[2 * si + 1])
            si++;
        if (si < c->nseg && mid >= (size_t)c->seg[2 * si])
            v[q++] = p[i + 1] - p[i];
    }
    if (q < 2)
        return (R)0;
    return median(v, q);
}

/* ------------------------------------------------------------------------ */
/* public API                                                               */
/* ------------------------------------------------------------------------ */

static int
check_handle(const ST *st)
{
    if (st == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)(const void *)st & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (st->h.magic != MAGIC || st->h.abi != EMDI_ABI || st->h.elem != sizeof(R))
        return EMD_ESTATE;
    if (st->h.state < EMDI_READY || st->h.state > EMDI_FINISHED)
        return EMD_ESTATE;
    return EMD_OK;
}

EMD_API size_t
FN(emd_workspace_size)(size_t n, const emd_opts *o)
{
    emd_opts c;
    if (emdi_opts_load(&c, o) != EMD_OK)
        return 0;
    return emdi_layout(n, &c, sizeof(R), NULL);
}

EMD_API int
FN(emd_init)(ST **out, void *mem, size_t bytes, size_t n, const emd_opts *o)
{
    if (out == NULL || mem == NULL || o == NULL)
        return EMD_EINVAL;
    emd_opts c;
    if (emdi_opts_load(&c, o) != EMD_OK)
        return EMD_EINVAL;
    if (n < EMD_MIN_SAMPLES)
        return EMD_ESHORT;
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    /* the header is built in place once every check has passed (nothing
     * is written otherwise), not in a local copy: small frames on an MCU */
    size_t need = emdi_layout(n, &c, sizeof(R), NULL);
    if (need == 0)
        return EMD_EINVAL;
    if (bytes < need)
        return EMD_ESPACE;
    ST *st = (ST *)mem;
    memset(&st->h, 0, sizeof(st->h));
    (void)emdi_layout(n, &c, sizeof(R), &st->h);
    st->h.magic = MAGIC;
    st->h.abi = EMDI_ABI;
    st->h.elem = (uint32_t)sizeof(R);
    st->h.state = EMDI_READY;
    st->h.n = (uint64_t)n;
    st->h.bytes = (uint64_t)need;
    st->h.o = c;
    emdi_hdr_round(&st->h);
    *out = st;
    return EMD_OK;
}

EMD_API int
FN(emd_attach)(ST **out, void *mem, size_t bytes)
{
    if (out == NULL || mem == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (bytes < sizeof(emdi_hdr))
        return EMD_ESPACE;
    ST *st = (ST *)mem;
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (st->h.o.size != sizeof(emd_opts) || emd_opts_check(&st->h.o) != EMD_OK)
        return EMD_ESTATE;
    size_t need = emdi_layout_check(&st->h);
    if (need == 0)
        return EMD_ESTATE;
    if (bytes < need)
        return EMD_ESPACE;
    *out = st;
    return EMD_OK;
}

EMD_API size_t
FN(emd_length)(const ST *st)
{
    return check_handle(st) == EMD_OK ? (size_t)st->h.n : 0;
}

EMD_API int
FN(emd_begin)(ST *st, const R *x)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL)
        return EMD_EINVAL;
    size_t n = (size_t)st->h.n;
    R mx = (R)0;
    for (size_t i = 0; i < n; i++) {
        if (!rfinite(x[i]))
            return EMD_ENONFINITE;
        if (rabs(x[i]) > mx)
            mx = rabs(x[i]);
    }
    if (!(st->h.o.flags & EMD_F_LEAN)) /* lean: x is copied into the rows */
        memcpy(PTR(st, st->h.off_r), x, n * sizeof(R));
    RRUN(&st->h, xmax) = mx;
    st->h.n_imfs = 0;
    st->h.n_extract = 0;
    st->h.pending = 0;
    st->h.truncated = 0;
    st->h.exhausted = 0;
    RRUN(&st->h, prev_scale) = (R)0;
    st->h.state = EMDI_RUNNING;
    return EMD_OK;
}

/* residue small or without 3 extrema: no further candidate */
static int
residue_done(ctx *c, const ST *st)
{
    (void)st;
    R thr = c->tiny;
    R mx = (R)0;
    for (size_t i = 0; i < c->n; i++)
        if (rabs(c->r[i]) > mx)
            mx = rabs(c->r[i]);
    if (mx <= thr)
        return 1;
    scanres sr;
    scan_into(c, c->r, c->n, 0, &sr);
    return sr.nM == 0 || sr.nm == 0 || sr.nM + sr.nm < 3;
}

/* one candidate: segmentation + sifting; 1 = candidate in h */
static int
extract(ctx *c, ST *st, uint32_t *sifts, uint32_t *nseg, uint32_t *maxhit, R *scale)
{
    if (residue_done(c, st))
        return 0;
    segment(c, st->h.n_extract == 0);
    int got = sift(c, sifts, maxhit);
    if (!got && !is_full_segment(c)) {
        /* the generalized candidate vanished (every segment too poor for a
         * mean): extract this one as a classic IMF; the residue oscillates */
        c->nseg = 1;
        c->seg[0] = 0;
        c->seg[1] = (uint32_t)(c->n - 1);
        got = sift(c, sifts, maxhit);
    }
    *nseg = (uint32_t)c->nseg;
    *scale = (R)0;
    if (got && c->o->method == EMD_METHOD_IEMD)
        *scale = imf_scale(c);
    return got;
}

/* info->size (set by the caller) bounds what is written */
static void
fill_info(emd_imf_info *info, size_t sz, uint32_t sifts, uint32_t nseg, uint32_t merged,
          uint32_t maxhit, double scale)
{
    if (info == NULL)
        return;
    emd_imf_info v;
    memset(&v, 0, sizeof(v));
    v.size = (uint32_t)sz;
    v.sifts = sifts;
    v.n_segments = nseg;
    v.n_merged = merged;
    v.max_sift_hit = maxhit;
    v.scale = scale;
    memcpy(info, &v, sz < sizeof(v) ? sz : sizeof(v));
}

static int
info_size(const emd_imf_info *info, size_t *sz)
{
    *sz = 0;
    if (info == NULL)
        return EMD_OK;
    if (info->size < 2u * sizeof(uint32_t) || (info->size & 3u) != 0)
        return EMD_EINVAL;
    *sz = info->size;
    return EMD_OK;
}

EMD_API int
FN(emd_next)(ST *st, R *imf, emd_imf_info *info)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (st->h.o.flags & EMD_F_LEAN) /* no residue or sifting buffer of its own */
        return EMD_ESTATE;
    size_t isz;
    if (imf == NULL || info_size(info, &isz) != EMD_OK)
        return EMD_EINVAL;
    if (st->h.state == EMDI_FINISHED)
        return st->h.truncated ? EMD_TRUNCATED : EMD_DONE;
    if (st->h.state != EMDI_RUNNING)
        return EMD_ESTATE;
    ctx c;
    ctx_load(&c, st);
    const emd_opts *o = c.o;
    size_t n = c.n;
    size_t cap = emd_max_rows(n, o) - 1u; /* IMF count limit */
    uint32_t sifts, nseg, maxhit;
    R scale;
    if (!st->h.pending) {
        if (st->h.exhausted) {
            st->h.state = EMDI_FINISHED;
            return EMD_DONE;
        }
        if (st->h.n_imfs >= cap) {
            st->h.truncated = !residue_done(&c, st);
            st->h.state = EMDI_FINISHED;
            return st->h.truncated ? EMD_TRUNCATED : EMD_DONE;
        }
        if (!extract(&c, st, &sifts, &nseg, &maxhit, &scale)) {
            st->h.state = EMDI_FINISHED;
            return EMD_DONE;
        }
    } else if (st->h.n_imfs >= cap) {
        st->h.truncated = 1; /* a candidate is waiting: more IMFs were possible */
        st->h.state = EMDI_FINISHED;
        return EMD_TRUNCATED;
    } else {
        sifts = st->h.pend_sifts;
        nseg = st->h.pend_segments;
        maxhit = st->h.pend_maxhit;
        scale = RRUN(&st->h, pend_scale);
        st->h.pending = 0;
    }
    if (maxhit && (o->flags & EMD_F_STRICT)) {
        st->h.state = EMDI_FINISHED;
        return EMD_EMAXSIFT;
    }
    for (size_t i = 0; i < n; i++) {
        imf[i] = c.h[i];
        c.r[i] -= c.h[i];
    }
    st->h.n_extract++;
    uint32_t merged = 0;
    R cur_scale = scale;
    if (o->method == EMD_METHOD_IEMD && o->merge && st->h.n_imfs + 1u < cap) {
        while (merged < 8u) {
            uint32_t s2, g2, mh2;
            R sc2;
            if (!extract(&c, st, &s2, &g2, &mh2, &sc2)) {
                st->h.exhausted = 1; /* the next call returns EMD_DONE */
                break;
            }
            if (mh2 && (o->flags & EMD_F_STRICT)) {
                st->h.state = EMDI_FINISHED;
                return EMD_EMAXSIFT;
            }
            if (cur_scale > (R)0 && sc2 > (R)0 && sc2 < ROPT(&c, rho_merge) * cur_scale) {
                for (size_t i = 0; i < n; i++) {
                    imf[i] += c.h[i];
                    c.r[i] -= c.h[i];
                }
                st->h.n_extract++;
                sifts += s2;
                maxhit |= mh2;
                if (g2 > nseg)
                    nseg = g2;
                merged++;
                continue;
            }
            st->h.pending = 1;
            st->h.pend_sifts = s2;
            st->h.pend_segments = g2;
            st->h.pend_maxhit = mh2;
            RRUN(&st->h, pend_scale) = sc2;
            break;
        }
    }
    RRUN(&st->h, prev_scale) = cur_scale;
    st->h.n_imfs++;
#if EMD_R_IS_F32
    fill_info(info, isz, sifts, nseg, merged, maxhit, emdi_f2d(cur_scale)); /* exact */
#else
    fill_info(info, isz, sifts, nseg, merged, maxhit, cur_scale);
#endif
    return EMD_OK;
}

EMD_API int
FN(emd_residual)(const ST *st, R *res)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (st->h.o.flags & EMD_F_LEAN)
        return EMD_ESTATE;
    if (res == NULL)
        return EMD_EINVAL;
    if (st->h.state == EMDI_READY)
        return EMD_ESTATE;
    memcpy(res, CPTR(st, st->h.off_r), (size_t)st->h.n * sizeof(R));
    return EMD_OK;
}

/* The argument checks of emd_decompose and emd_decompose_lean: lean = the
 * workspace kind the function takes (want_lean; EMD_ESTATE for the other); *isz: the
 * info stride. */
static int
decompose_args(const ST *st, const R *x, const R *rows, size_t ld, const size_t *n_rows,
               const emd_imf_info *info, int want_lean, size_t *isz)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL || rows == NULL || n_rows == NULL || info_size(info, isz) != EMD_OK)
        return EMD_EINVAL;
    size_t n = (size_t)st->h.n, cap = *n_rows;
    if (ld < n || cap < 1)
        return EMD_EINVAL;
    if (cap > 1 && ld > SIZE_MAX / cap)
        return EMD_EINVAL;
    if (((st->h.o.flags & EMD_F_LEAN) != 0) != (want_lean != 0))
        return EMD_ESTATE;
    return EMD_OK;
}

EMD_API int
FN(emd_decompose)(ST *st, const R *x, R *rows, size_t ld, size_t *n_rows, emd_imf_info *info)
{
    size_t isz;
    int rc = decompose_args(st, x, rows, ld, n_rows, info, 0, &isz);
    if (rc != EMD_OK)
        return rc;
    size_t n = (size_t)st->h.n, cap = *n_rows;
    rc = FN(emd_begin)(st, x);
    if (rc != EMD_OK)
        return rc;
    size_t k = 0;
    int status = EMD_OK;
    for (;;) {
        if (k + 1 >= cap) {
            ctx c;
            ctx_load(&c, st);
            if (st->h.pending || !residue_done(&c, st))
                status = EMD_TRUNCATED;
            break;
        }
        emd_imf_info *ik = NULL;
        if (info != NULL) { /* stride = info[0].size; each entry gets the size */
            ik = (emd_imf_info *)(void *)((unsigned char *)info + k * isz);
            ik->size = (uint32_t)isz;
        }
        rc = FN(emd_next)(st, rows + k * ld, ik);
        if (rc == EMD_DONE || rc == EMD_TRUNCATED)
            break;
        if (rc != EMD_OK) {
            *n_rows = k;
            return rc;
        }
        k++;
    }
    if (st->h.truncated)
        status = EMD_TRUNCATED;
    memcpy(rows + k * ld, CPTR(st, st->h.off_r), n * sizeof(R));
    *n_rows = k + 1;
    return status;
}

/* The layout macros above (ROPT, RRUN, PTR, CPTR) stay defined for lean_tmpl.h,
 * which the instantiating file includes next and which undefines them. */
