/* libemd engine, the local mean operators on one segment: the envelope mean
 * (two splines through the extrema) and the extremum-field mean, dispatched by
 * local_mean.  Uses util, ctx, extrema, spline and ends (emd_inst.h order). */

/* MODE_SUB: h -= mean; MODE_SUBSUM: also sums of m^2 and h^2 (SD rule);
 * MODE_STORE: m and amplitude to arrays (Rilling rule, segments) */
enum { MODE_SUB = 0, MODE_STORE = 1, MODE_SUBSUM = 2 };

typedef struct sums {
    R mm, hh; /* sum of m^2 and of h^2 (before subtraction) */
} sums;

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
        if (!EMD_WITH_SIMPLE_ENDS || e == EMD_ENDS_MIRROR || e == EMD_ENDS_MIRROR_TREND) {
            mirror_side(&s, x, L, c->o->mirror_n, tA + iA, zA + iA, &cA, tB + iB, zB + iB, &cB, st,
                        e == EMD_ENDS_MIRROR_TREND);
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
        if (EMD_WITH_COUNT_STOPS && mode == MODE_SUBSUM) {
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
    int nat = EMD_WITH_PYEMD && c->o->spline == EMD_SPLINE_NATURAL;
    int snat = EMD_WITH_PYEMD && (c->o->flags & EMD_F_SMALL_NATURAL) != 0;
    SPLINE_SOLVE2(c, tA + sA, zA + sA, MA + sA, wA, kA, tB + sB, zB + sB, MB + sB, wB, kB, nat,
                  snat);
    if (mode == MODE_SUB) { /* h - u/2 - l/2: two single-cursor passes */
        SPLINE_SUB_HALF(c, tA + sA, zA + sA, MA + sA, wA, kA, x, L);
        SPLINE_SUB_HALF(c, tB + sB, zB + sB, MB + sB, wB, kB, x, L);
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
    /* the field mean mirrors its field means: MIRROR_TREND acts as MIRROR */
    if (endL == EMD_ENDS_MIRROR_TREND)
        endL = EMD_ENDS_MIRROR;
    if (endR == EMD_ENDS_MIRROR_TREND)
        endR = EMD_ENDS_MIRROR;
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
    /* the virtual knots of each end, nearest to the end first: mirrored
     * fields, or Wu-Huang's field at the end sample (the line through the
     * two fields nearest to it); before s (left) or from f on (right) */
    size_t lo = s, hi = f, nk = nb + 1 < F ? nb + 1 : F;
    for (int left = 1; left >= 0; left--) {
        int rule = left ? endL : endR;
        size_t a = left ? s : f - 1, out = left ? lo - 1 : hi, cnt = 0;
        R sym = left ? symL : symR, tend = left ? (R)0 : (R)(L - 1);
        if (rule == EMD_ENDS_MIRROR) {
            for (size_t j = 0; j < nk; j++) {
                size_t q = left ? a + j : a - j, d = left ? out - j : out + j;
                P[d] = (R)2 * sym - P[q];
                V[d] = V[q];
                MU[d] = MU[q];
            }
            cnt = nk;
        } else if (rule == EMD_ENDS_WU_HUANG && F >= 2) {
            size_t i0 = left ? s : f - 2; /* the two fields nearest, in order */
            MU[out] = MU[a] + (MU[i0 + 1] - MU[i0]) * (tend - P[a]) / (P[i0 + 1] - P[i0]);
            V[out] = V[a];
            P[out] = tend;
            cnt = 1;
        }
        if (left)
            lo -= cnt;
        else
            hi += cnt;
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
    if (EMD_WITH_EFM && c->o->mean == EMD_MEAN_EFM)
        return mean_efm(c, x, L, sr, endL, endR, mode, ms, as, sm);
    mean_env(c, x, L, sr, endL, endR, mode, ms, as, sm);
    return 1;
}
