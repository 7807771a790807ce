/* libemd Hilbert spectral analysis (NHT + direct quadrature) and IMF
 * metrics in the real type R: included by emd_f32.c / emd_f64.c (emd_inst.h)
 * after the engine (extrema_tmpl.h: scan, merge_lists, dedupe; spline_tmpl.h:
 * spline_solve, cur_*) and emd_math_tmpl.h (emdi_sqrt, emdi_atan2).
 *
 * emd_hht_*: normalised Hilbert transform + direct quadrature (Huang et al.
 * 2009, "On instantaneous frequency"), float-only in the f32 instantiation
 * (no double arithmetic: Cortex-M4F).  The metrics: double accumulation in
 * f64, float-only compensated sums in f32 (see "IMF metrics" below). */
#ifndef FN
#error "hht_tmpl.h is included by emd_f32.c / emd_f64.c only"
#endif

/* defined in hht_common.c */

/* ------------------------------------------------------------------------ */
/* workspace: six arrays of reals                                           */
/*   F[n]   the carrier, c divided by the envelopes                          */
/*   E[n]   the product of the envelopes (the amplitude)                     */
/*   A[cap] maxima positions | minima positions  -> spline M -> increments   */
/*   B[cap] maxima values    | minima values     -> spline scratch           */
/*   P[cap] scan scratch     -> knot positions                              */
/*   V[cap] scan scratch     -> knot values                                 */
/* ------------------------------------------------------------------------ */

enum { FN(hhti_pad) = 2 }; /* free slots before the extrema: a left end vertex, the end knot */

static size_t
FN(hhti_cap)(size_t n)
{
    size_t cap = n + 8u; /* n - 2 sample extrema, 2 end vertices, 2 end knots, pad */
    return cap + (cap & 1u);
}

static size_t
FN(hhti_reals)(size_t n)
{
    if (n < EMD_MIN_SAMPLES)
        return 0;
#if EMD_R_IS_F32
    if (n > ((size_t)1 << 24))
        return 0; /* sample positions must stay exact in float */
#endif
    if (n > (SIZE_MAX / sizeof(R) - 64u) / 6u - 16u)
        return 0;
    return 2u * n + 4u * FN(hhti_cap)(n);
}

EMD_API size_t
FN(emd_hht_workspace_size)(size_t n)
{
    size_t r = FN(hhti_reals)(n);
    return r == 0 ? 0 : emdi_align_up(r * sizeof(R));
}

typedef struct FN(hhti) {
    R *F, *E, *A, *B, *P, *V;
    size_t n, half;
    const emd_opts *so; /* extrema detection: centred plateaus, parabolic refinement */
    R knot_tol;
} FN(hhti);

/* |amplitude| of the sinusoid A cos(w k + b) through (-1, ym), (0, y0),
 * (1, yp): cos w = (ym + yp) / (2 y0) = 1 - u, A^2 = y0^2 + ((yp - ym) / 2)^2
 * / sin^2 w.  Exact on a sampled sinusoid, where the parabola through the
 * three samples is biased (by 1e-4 at 20 samples per period); |alt| when
 * the three samples do not fit a sinusoid centred on zero (u outside (0, 2)). */
static R
FN(hhti_sinamp)(R ym, R y0, R yp, R alt)
{
    R d2 = ym - (R)2 * y0 + yp;
    if (y0 != (R)0) {
        R u = -d2 / ((R)2 * y0);
        if (u > (R)0 && u < (R)2) {
            R h = (R)0.5 * (yp - ym);
            return FN(emdi_sqrt)(y0 * y0 + h * h / (u * ((R)2 - u)));
        }
    }
    return rabs(alt);
}

/* An extremum inside the first (left) or last sample interval, which the
 * sample scan cannot see: the three end samples are strictly monotone and
 * the parabola through them has its vertex strictly between the end sample
 * and its neighbour.  Returns 1 with its position, its value (the
 * sinusoid's amplitude through the three samples, signed) and its kind. */
static int
FN(hhti_end_vertex)(const R *x, size_t n, int left, R *pos, R *val, int *is_max)
{
    size_t q = left ? 1u : n - 2u;
    R ym = x[q - 1], y0 = x[q], yp = x[q + 1];
    int rise = y0 > ym && yp > y0, fall = y0 < ym && yp < y0;
    if (!rise && !fall)
        return 0;
    R num = (R)0.5 * (ym - yp), den = ym - (R)2 * y0 + yp;
    if (den == (R)0)
        return 0;
    R d = num / den; /* vertex at q + d */
    if (left ? !(d > (R)-1 && d < (R)0) : !(d > (R)0 && d < (R)1))
        return 0;
    /* left: rising away from the vertex = a minimum; right: rising into it */
    *is_max = left ? fall : rise;
    *pos = (R)q + d;
    R v = FN(hhti_sinamp)(ym, y0, yp, y0 - (R)0.5 * num * d);
    *val = *is_max ? v : -v;
    return 1;
}

/* Extrema of F in position order: the sample extrema of scan() (refined),
 * and an extremum inside either end interval (hhti_end_vertex).  Positions
 * at *t[0..K), values (when want_v: the sinusoid amplitude through the
 * extremum sample and its neighbours, plateaus keep their value) at *z;
 * *first_max the kind of the first (kinds alternate).  At least one free
 * slot stays before *t / *z and after the last one. */
static size_t
FN(hhti_extrema)(FN(hhti) * w, int want_v, R **t, R **z, int *first_max)
{
    scanres sr;
    size_t pad = (size_t)FN(hhti_pad), n = w->n;
    const R *F = w->F;
    R *A = w->A, *B = w->B, *P = w->P + pad, *V = w->V + pad;
    scan(F, n, w->so, 0, A, B, A + w->half, B + w->half, w->P, w->V, &sr);
    size_t K = merge_lists(A, B, sr.nM, A + w->half, B + w->half, sr.nm, P, V, first_max);
    if (want_v) {
        for (size_t j = 0; j < K; j++) {
            /* the extremum sample: floor or ceil of the refined position */
            int is_max = (*first_max != 0) == ((j & 1u) == 0);
            size_t a = (size_t)P[j];
            int done = 0;
            for (size_t q = a; q <= a + 1u && !done; q++) {
                if (q < 1 || q + 1 >= n)
                    continue;
                R ym = F[q - 1], y0 = F[q], yp = F[q + 1];
                if (is_max ? (y0 > ym && y0 > yp) : (y0 < ym && y0 < yp)) {
                    V[j] = FN(hhti_sinamp)(ym, y0, yp, V[j]);
                    done = 1;
                }
            }
            /* a flat top of exactly two samples F[a] = F[a+1], centre a + 1/2
             * (a sinusoid sampled symmetrically about its extremum): y0 = A
             * cos(w/2), ym = A cos(3w/2) give cos^2(w/2) = (ym/y0 + 3)/4 */
            if (done || (R)a + (R)0.5 != P[j] || a < 1 || a + 2 >= n || F[a] != F[a + 1] ||
                F[a - 1] == F[a] || F[a + 2] == F[a])
                continue;
            R r = (F[a - 1] + F[a + 2]) / ((R)2 * F[a]), c2 = (r + (R)3) * (R)0.25;
            if (c2 > (R)0 && c2 < (R)1)
                V[j] = rabs(F[a]) / FN(emdi_sqrt)(c2);
        }
    }
    R pos, val;
    int km;
    if (FN(hhti_end_vertex)(F, n, 0, &pos, &val, &km)) {
        P[K] = pos;
        V[K] = val;
        if (K == 0)
            *first_max = km;
        K++;
    }
    if (FN(hhti_end_vertex)(F, n, 1, &pos, &val, &km)) {
        P--;
        V--;
        P[0] = pos;
        V[0] = val;
        *first_max = km;
        K++;
    }
    *t = P;
    *z = V;
    return K;
}

/* x - 2 pi k in (-pi, pi] for |x| < 3 pi */
static R
FN(hhti_wrap)(R x)
{
    const R pi = (R)3.14159265358979323846, twopi = (R)6.28318530717958647692;
    if (x > pi)
        return x - twopi;
    if (x <= -pi)
        return x + twopi;
    return x;
}

/* F /= e, E *= e with e the spline sp at the samples, raised to |F|/2 and
 * to floor; returns max |e - 1|.  Out of line with its cursor: small
 * frames on an MCU. */
static EMDI_NOINLINE R
FN(hhti_apply)(const spl *sp, R *F, R *E, size_t n, R floor)
{
    cur cu;
    cur_init(&cu, sp->t, sp->z, sp->M, sp->ih, sp->k, 0);
    R dm = (R)0;
    for (size_t i = 0; i < n; i++) {
        while (cu.next <= i)
            cur_set(&cu, cu.j + 1);
        R e = cur_val(&cu, i), af = rabs(F[i]);
        if (e < (R)0.5 * af)
            e = (R)0.5 * af;
        if (e < floor)
            e = floor;
        F[i] /= e;
        E[i] *= e;
        if (rabs(e - (R)1) > dm)
            dm = rabs(e - (R)1);
    }
    return dm;
}

/* One normalisation pass: e = cubic spline (not-a-knot) through |F| at the
 * extrema of F, with one knot at each end sample holding the value of the
 * outermost extremum (raised to |F| at the end sample when that is larger);
 * F /= e, E *= e.  Returns 0 (nothing done) when F has < 2 extrema, else 1
 * with max |e - 1| in *dev. */
static EMDI_NOINLINE int
FN(hhti_pass)(FN(hhti) * w, R *dev)
{
    size_t n = w->n;
    int first_max;
    R *t, *z;
    size_t K = FN(hhti_extrema)(w, 1, &t, &z, &first_max);
    if (K < 2)
        return 0;
    R *F = w->F, *E = w->E;
    t--; /* the left end knot */
    z--;
    R zmax = (R)0;
    for (size_t j = 1; j <= K; j++) {
        z[j] = rabs(z[j]);
        if (z[j] > zmax)
            zmax = z[j];
    }
    R f0 = rabs(F[0]), f1 = rabs(F[n - 1]);
    t[0] = (R)0;
    t[K + 1] = (R)(n - 1);
    /* end knots: the line through the two outermost extrema, within a
     * factor 2 of the outermost one, raised to |F| at the end sample */
    z[0] = z[1] + (z[2] - z[1]) * (t[0] - t[1]) / (t[2] - t[1]);
    z[K + 1] = z[K] + (z[K] - z[K - 1]) * (t[K + 1] - t[K]) / (t[K] - t[K - 1]);
    for (int e = 0; e < 2; e++) {
        R *ze = e ? &z[K + 1] : &z[0], zo = e ? z[K] : z[1], fe = e ? f1 : f0;
        if (*ze > (R)2 * zo)
            *ze = (R)2 * zo;
        if (*ze < (R)0.5 * zo)
            *ze = (R)0.5 * zo;
        if (*ze < fe)
            *ze = fe;
    }
    size_t k = dedupe(t, z, NULL, K + 2u, w->knot_tol, (R)0.5 * (R)(n - 1));
    R *M = w->A, *ih = w->B; /* the extrema lists are consumed */
    spline_solve(t, z, M, ih, k, 0, 0);
    /* e >= |F|/2 keeps |F| <= 2 and the sign of F where the spline
     * undershoots; e >= 1e-6 max knot keeps it positive */
    R floor = (R)1e-6 * zmax;
    if (!(floor >= R_MIN))
        floor = R_MIN;
    spl sp = {t, z, M, ih, k};
    *dev = FN(hhti_apply)(&sp, F, E, n, floor);
    return 1;
}

EMD_API int
FN(emd_hht)(const emd_hht_opts *h, void *mem, size_t bytes, const R *c, size_t n, R *amp, R *freq,
            R *phase)
{
    static const R pi = (R)3.14159265358979323846, twopi = (R)6.28318530717958647692;
#if EMD_R_IS_F32
    static const R conv = (R)2e-6; /* the envelope moved F by less: converged */
#else
    static const R conv = (R)1e-10;
#endif
    emd_hht_opts o;
    if (h == NULL || mem == NULL || c == NULL)
        return EMD_EINVAL;
    if (emdi_hht_opts_load(&o, h) != EMD_OK)
        return EMD_EINVAL;
#if EMD_R_IS_F32
    R dx = emdi_hht_dx_f32(&o); /* the one conversion of an option */
#else
    R dx = o.dx;
#endif
    if (!(dx > (R)0) || !rfinite(dx))
        return EMD_EINVAL;
    R fscale = (R)1 / (twopi * dx); /* rad per sample -> cycles per axis unit */
    if (!rfinite(fscale))
        return EMD_EINVAL;
    if (n < EMD_MIN_SAMPLES)
        return EMD_ESHORT;
    size_t need = FN(emd_hht_workspace_size)(n);
    if (need == 0)
        return EMD_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (bytes < need)
        return EMD_ESPACE;
    R cmax = (R)0;
    for (size_t i = 0; i < n; i++) {
        if (!rfinite(c[i]))
            return EMD_ENONFINITE;
        if (rabs(c[i]) > cmax)
            cmax = rabs(c[i]);
    }
    if (amp == NULL && freq == NULL && phase == NULL)
        return EMD_OK;

    FN(hhti) w;
    size_t cap = FN(hhti_cap)(n);
    w.n = n;
    w.half = cap / 2u;
    w.F = (R *)mem;
    w.E = w.F + n;
    w.A = w.E + n;
    w.B = w.A + cap;
    w.P = w.B + cap;
    w.V = w.P + cap;
    /* scan() reads only plateau and refine; a constant, not a copy on the
     * stack (small frames on an MCU) */
    static const emd_opts so = {
        .size = sizeof(emd_opts), .plateau = EMD_PLATEAU_CENTER, .refine = 1};
    w.so = &so;
#if EMD_R_IS_F32
    w.knot_tol = (R)1e-4 + (R)n * (R)4 * FLT_EPSILON; /* as the sifting (ctx_tmpl.h) */
#else
    w.knot_tol = (R)1e-9 * (R)n;
#endif
    /* c is read only here: the outputs may alias it */
    for (size_t i = 0; i < n; i++) {
        w.F[i] = c[i];
        w.E[i] = (R)1;
    }
    int normalised = 0;
    for (uint32_t p = 0; p < o.max_norm; p++) {
        R dev;
        if (!FN(hhti_pass)(&w, &dev))
            break;
        normalised = 1;
        if (dev <= conv)
            break;
    }
    if (!normalised) { /* < 2 extrema: no oscillation to measure */
        for (size_t i = 0; i < n; i++) {
            if (amp)
                amp[i] = cmax;
            if (freq)
                freq[i] = (R)0;
            if (phase)
                phase[i] = (R)0;
        }
        return EMD_OK;
    }
    if (amp)
        for (size_t i = 0; i < n; i++)
            amp[i] = w.E[i];
    if (freq == NULL && phase == NULL)
        return EMD_OK;

    /* direct quadrature: phi = atan2(q, F), q = s sqrt(1 - F^2), s = +1
     * where F falls (after a maximum of F, before the next minimum), -1 where
     * it rises; the kinds of the (refined) extrema of F give s, which stays
     * right next to the extrema where the slope of F cannot.  At a sample
     * extremum, where sqrt(1 - F^2) amplifies the errors of F most (by 1/q,
     * q -> 0), q comes from the neighbours instead: the sinusoid through
     * F[i-1], F[i], F[i+1] gives q = (F[i-1] - F[i+1]) / (2 sin w) with cos w
     * = (F[i-1] + F[i+1]) / (2 F[i]).  The raw phase goes to `ph`. */
    const R *F = w.F;
    int first_max;
    R *pe, *pv;
    size_t K = FN(hhti_extrema)(&w, 0, &pe, &pv, &first_max);
    R *ph = w.A; /* raw phase, then its increments (the extrema lists are consumed) */
    size_t j = 0;
    for (size_t i = 0; i < n; i++) {
        R f = F[i], q = (R)0;
        while (j < K && pe[j] <= (R)i)
            j++;
        int local = 0;
        if (i > 0 && i + 1 < n) {
            R fm = F[i - 1], fp = F[i + 1];
            if ((f > fm && f > fp) || (f < fm && f < fp)) { /* a sample extremum */
                R u = -(fm - (R)2 * f + fp) / ((R)2 * f);
                if (u > (R)0 && u < (R)2) {
                    q = (fm - fp) / ((R)2 * FN(emdi_sqrt)(u * ((R)2 - u)));
                    local = 1;
                }
            }
        }
        if (!local) {
            /* F falls after a maximum (extremum j - 1); before the first
             * extremum it moves towards it */
            int falls;
            if (K == 0)
                falls = 1;
            else if (j == 0)
                falls = !first_max;
            else
                falls = (first_max != 0) == (((j - 1) & 1u) == 0);
            if (f > (R)1)
                f = (R)1;
            if (f < (R)-1)
                f = (R)-1;
            q = FN(emdi_sqrt)(((R)1 - f) * ((R)1 + f));
            if (!falls)
                q = -q;
        }
        ph[i] = FN(emdi_atan2)(q, f);
    }
    /* an end sample near an extremum has no neighbour for the local
     * quadrature: its phase continues the next increment */
    if (rabs(F[0]) > (R)0.9)
        ph[0] = ph[1] - FN(hhti_wrap)(ph[2] - ph[1]);
    if (rabs(F[n - 1]) > (R)0.9)
        ph[n - 1] = ph[n - 2] + FN(hhti_wrap)(ph[n - 2] - ph[n - 3]);
    /* unwrap to a non-decreasing phase: d = the wrapped increment of the raw
     * phase; D = how far the running maximum lies above the unwrapped raw
     * phase; the increments (small numbers, accurate in float) replace ph */
    R prev = ph[0], top = ph[0], D = (R)0;
    long wraps = 0;
    if (phase)
        phase[0] = top;
    ph[0] = (R)0;
    for (size_t i = 1; i < n; i++) {
        R raw = ph[i], d = raw - prev;
        if (d > pi) {
            d -= twopi;
            wraps--;
        } else if (d <= -pi) {
            d += twopi;
            wraps++;
        }
        R Dn = D - d;
        if (Dn < (R)0)
            Dn = (R)0;
        ph[i] = d + Dn - D;
        D = Dn;
        R u = raw + (R)wraps * twopi;
        if (u > top)
            top = u;
        if (phase)
            phase[i] = top;
        prev = raw;
    }
    const R *inc = ph;
    if (freq) {
        /* central differences of the phase; second-order one-sided at the
         * ends, within [0, Nyquist] */
        R h2 = (R)0.5 * fscale;
        for (size_t i = 1; i + 1 < n; i++)
            freq[i] = (inc[i] + inc[i + 1]) * h2;
        R f0 = ((R)3 * inc[1] - inc[2]) * h2, f1 = ((R)3 * inc[n - 1] - inc[n - 2]) * h2;
        R nyq = pi * fscale;
        freq[0] = f0 > (R)0 ? (f0 < nyq ? f0 : nyq) : (R)0;
        freq[n - 1] = f1 > (R)0 ? (f1 < nyq ? f1 : nyq) : (R)0;
    }
    return EMD_OK;
}

/* ------------------------------------------------------------------------ */
/* IMF metrics                                                              */
/*   f64: double accumulation, the rows scaled by 1 / max|sample|.          */
/*   f32: float arithmetic only (no soft-float double on a Cortex-M4F): the */
/*   rows scaled by a power of two (exact) to a maximum in [1, 2), sums of  */
/*   exact products (Dekker) in a compensated float pair (Dot2, Ogita-      */
/*   Rump-Oishi), so each sum is about as accurate as in twice the float    */
/*   precision; the results are float-rounded (quotients with the full      */
/*   double exponent range) and widened exactly (emdi_f2d, _scaled).        */
/* ------------------------------------------------------------------------ */

/* rows[n_rows][ld]: arguments valid, every sample finite; *s = max |sample| */
static int
FN(hhti_rows_scan)(const R *rows, size_t n_rows, size_t n, size_t ld, R *s)
{
    if (rows == NULL || n_rows == 0 || n == 0 || ld < n)
        return EMD_EINVAL;
    if (n_rows > 1 && ld > SIZE_MAX / sizeof(R) / n_rows)
        return EMD_EINVAL;
    R m = (R)0;
    for (size_t k = 0; k < n_rows; k++) {
        const R *r = rows + k * ld;
        for (size_t t = 0; t < n; t++) {
            if (!rfinite(r[t]))
                return EMD_ENONFINITE;
            R a = rabs(r[t]);
            if (a > m)
                m = a;
        }
    }
    *s = m;
    return EMD_OK;
}

#if EMD_R_IS_F32

/* 2^k, -126 <= k <= 127 */
static float
hhtf_pow2(int k)
{
    uint32_t b = (uint32_t)(k + 127) << 23;
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

/* a = m 2^e with m in [1, 2) returned; a > 0 finite (subnormals too) */
static float
hhtf_frexp(float a, int *e)
{
    uint32_t b;
    int adj = 0;
    memcpy(&b, &a, sizeof b);
    if ((b & 0x7F800000u) == 0) {
        a *= hhtf_pow2(64); /* exact */
        memcpy(&b, &a, sizeof b);
        adj = 64;
    }
    *e = (int)((b >> 23) & 0xFFu) - 127 - adj;
    b = (b & 0x007FFFFFu) | (127u << 23);
    memcpy(&a, &b, sizeof a);
    return a;
}

/* The factors f[0] f[1] (powers of two, applied one after the other: exact
 * up to underflow) that bring the maximum s > 0 into [1, 2). */
static void
hhtf_scale(float s, float f[2])
{
    int e;
    (void)hhtf_frexp(s, &e);
    int k = -e, k1 = k / 2; /* k in [-127, 149]: both halves in range */
    f[0] = hhtf_pow2(k1);
    f[1] = hhtf_pow2(k - k1);
}

/* a / b, the float-rounded quotient, as a double with the full double
 * exponent range (no overflow or underflow): a >= 0, b > 0, finite */
static double
hhtf_ratio(float a, float b)
{
    if (a == 0.0f)
        return 0.0;
    int ea, eb;
    float ma = hhtf_frexp(a, &ea), mb = hhtf_frexp(b, &eb);
    return emdi_f2d_scaled(ma / mb, ea - eb);
}

/* a compensated sum: the value is s + c */
typedef struct hhtf_acc {
    float s, c;
} hhtf_acc;

/* q += x: s + x exactly as the rounded sum and its error (TwoSum) */
static void
hhtf_add(hhtf_acc *q, float x)
{
    float s = q->s + x, bv = s - q->s;
    q->c += (q->s - (s - bv)) + (x - bv);
    q->s = s;
}

/* q += a b: the product split exactly into p + e (Dekker, Veltkamp's
 * splitting; exact without fused multiply-adds, -ffp-contract=off) */
static void
hhtf_madd(hhtf_acc *q, float a, float b)
{
    const float sp = 4097.0f; /* 2^12 + 1 */
    float p = a * b;
    float t = sp * a, ah = t - (t - a), al = a - ah;
    t = sp * b;
    float bh = t - (t - b), bl = b - bh;
    float e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    hhtf_add(q, p);
    q->c += e;
}

static float
hhtf_val(const hhtf_acc *q)
{
    return q->s + q->c;
}

static float
hhtf_scaled(float v, const float f[2])
{
    return (v * f[0]) * f[1];
}

#endif

EMD_API int
FN(emd_energy)(const R *rows, size_t n_rows, size_t n, size_t ld, double *pct)
{
    R s;
    if (pct == NULL)
        return EMD_EINVAL;
    int rc = FN(hhti_rows_scan)(rows, n_rows, n, ld, &s);
    if (rc != EMD_OK)
        return rc;
    if (s == (R)0) { /* no energy: no shares */
        for (size_t k = 0; k < n_rows; k++)
            pct[k] = 0.0;
        return EMD_DONE;
    }
#if EMD_R_IS_F32
    /* scaled by a power of two: no overflow for any finite input */
    float f[2];
    hhtf_scale(s, f);
    hhtf_acc tot = {0.0f, 0.0f};
    for (size_t k = 0; k < n_rows; k++) {
        const R *r = rows + k * ld;
        hhtf_acc e = {0.0f, 0.0f};
        for (size_t t = 0; t < n; t++) {
            float v = hhtf_scaled(r[t], f);
            hhtf_madd(&e, v, v);
        }
        float ek = hhtf_val(&e);
        pct[k] = emdi_f2d(ek); /* exact; read back by emdi_d2f, exact too */
        hhtf_add(&tot, ek);
    }
    float tf = hhtf_val(&tot);
    for (size_t k = 0; k < n_rows; k++)
        pct[k] = emdi_f2d(100.0f * (emdi_d2f(pct[k]) / tf));
#else
    /* scaled by the largest sample: no overflow for any finite input */
    double inv = 1.0 / s, tot = 0.0;
    for (size_t k = 0; k < n_rows; k++) {
        const R *r = rows + k * ld;
        double e = 0.0;
        for (size_t t = 0; t < n; t++) {
            double v = (double)r[t] * inv;
            e += v * v;
        }
        pct[k] = e;
        tot += e;
    }
    for (size_t k = 0; k < n_rows; k++)
        pct[k] = 100.0 * (pct[k] / tot);
#endif
    return EMD_OK;
}

EMD_API int
FN(emd_orthogonality)(const R *rows, size_t n_rows, size_t n, size_t ld, double *io)
{
    R s;
    if (io == NULL)
        return EMD_EINVAL;
    int rc = FN(hhti_rows_scan)(rows, n_rows, n, ld, &s);
    if (rc != EMD_OK)
        return rc;
    *io = 0.0;
    if (s == (R)0)
        return EMD_DONE;
#if EMD_R_IS_F32
    float f[2];
    hhtf_scale(s, f);
    hhtf_acc xx = {0.0f, 0.0f}, cross = {0.0f, 0.0f};
    for (size_t t = 0; t < n; t++) { /* <x, x>, x = the sum of the rows */
        hhtf_acc x = {0.0f, 0.0f};
        for (size_t k = 0; k < n_rows; k++)
            hhtf_add(&x, hhtf_scaled(rows[k * ld + t], f));
        float xv = hhtf_val(&x);
        hhtf_madd(&xx, xv, xv);
    }
    /* 0.5 sum_{i != j} |<c_i, c_j>| = sum_{i < j} |<c_i, c_j>| */
    for (size_t i = 0; i + 1 < n_rows; i++) {
        const R *a = rows + i * ld;
        for (size_t k = i + 1; k < n_rows; k++) {
            const R *b = rows + k * ld;
            hhtf_acc d = {0.0f, 0.0f};
            for (size_t t = 0; t < n; t++)
                hhtf_madd(&d, hhtf_scaled(a[t], f), hhtf_scaled(b[t], f));
            hhtf_add(&cross, rabs(hhtf_val(&d)));
        }
    }
    float xf = hhtf_val(&xx), cf = hhtf_val(&cross);
    if (!(xf > 0.0f)) /* the rows cancel: undefined */
        return EMD_DONE;
    *io = hhtf_ratio(cf, xf);
#else
    double inv = 1.0 / s, xx = 0.0, cross = 0.0;
    for (size_t t = 0; t < n; t++) { /* <x, x>, x = the sum of the rows */
        double x = 0.0;
        for (size_t k = 0; k < n_rows; k++)
            x += (double)rows[k * ld + t] * inv;
        xx += x * x;
    }
    /* 0.5 sum_{i != j} |<c_i, c_j>| = sum_{i < j} |<c_i, c_j>| */
    for (size_t i = 0; i + 1 < n_rows; i++) {
        const R *a = rows + i * ld;
        for (size_t k = i + 1; k < n_rows; k++) {
            const R *b = rows + k * ld;
            double d = 0.0;
            for (size_t t = 0; t < n; t++)
                d += ((double)a[t] * inv) * ((double)b[t] * inv);
            cross += d < 0.0 ? -d : d;
        }
    }
    if (!(xx > 0.0)) /* the rows cancel: undefined */
        return EMD_DONE;
    *io = cross / xx;
#endif
    return EMD_OK;
}

/* Value of the first two extrema of c seen from one end (left: from c[0]),
 * with the rules of scan(): an extremum lies between non-zero steps of
 * opposite sign, a flat top is one extremum (its value), plateaus touching
 * the end are none, strict extrema take the value of the parabola through
 * the three samples.  A walk from the end, O(distance): the metric has no
 * workspace for scan().  Returns the count found (0..2). */
static size_t
FN(hhti_end_extrema)(const R *c, size_t n, int left, R v[2])
{
#define XV(q) (c[left ? (q) : n - 1 - (q)])
    size_t got = 0, i = 1;
    while (i < n && XV(i) == XV(i - 1))
        i++;
    if (i >= n)
        return 0;
    int up = XV(i) > XV(i - 1);
    while (i + 1 < n && got < 2) {
        R xi = XV(i), xn = XV(i + 1);
        if (xn != xi) {
            int up1 = xn > xi;
            if (up1 != up) {
                R xp = XV(i - 1), val = xi;
                R n1 = (R)0.5 * (xp - xn), d1 = xp - (R)2 * xi + xn;
                if (d1 != (R)0 && rabs(n1) < (R)0.5 * rabs(d1))
                    val = xi - (R)0.5 * n1 * (n1 / d1);
                v[got++] = val;
            }
            up = up1;
            i++;
            continue;
        }
        size_t b = i + 1;
        while (b + 1 < n && XV(b + 1) == XV(b))
            b++;
        if (b + 1 >= n)
            break; /* touches the other end */
        int up2 = XV(b + 1) > XV(b);
        if (up2 != up)
            v[got++] = xi;
        up = up2;
        i = b + 1;
    }
    return got;
#undef XV
}

EMD_API int
FN(emd_end_effect)(const R *c, size_t n, double ratio[2])
{
    if (c == NULL || ratio == NULL || n == 0)
        return EMD_EINVAL;
    for (size_t i = 0; i < n; i++)
        if (!rfinite(c[i]))
            return EMD_ENONFINITE;
    int rc = EMD_OK;
    for (int e = 0; e < 2; e++) {
        R v[2];
        ratio[e] = 0.0;
        if (FN(hhti_end_extrema)(c, n, e == 0, v) < 2 || v[1] == (R)0) {
            rc = EMD_DONE;
            continue;
        }
#if EMD_R_IS_F32
        ratio[e] = hhtf_ratio(rabs(v[0]), rabs(v[1])); /* float-rounded, any range */
#else
        ratio[e] = (double)rabs(v[0]) / (double)rabs(v[1]);
#endif
    }
    return rc;
}
