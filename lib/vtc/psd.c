/* libvtc: random vertical track profiles from one-sided PSDs
 * (docs/vtc-model.md §10.4): the German, FRA and Chinese spectra and a
 * user's table, and the profile synthesised as a fixed sum of random-phase
 * cosines, one per logarithmic bin of the band.  The random numbers come
 * from splitmix64 indexed by (seed, term), so the profile is the same on
 * every machine, its cost per point is O(n_waves) and its memory does not
 * grow with the run. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_psd.h"

/* no fused multiply-add: the same rounding on every target (GCC in ISO C
 * mode does not contract; clang does unless told) */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static const double two_pi = 6.283185307179586476925286766559;

struct vtc_psd_profile {
    size_t n;
    double *f;             /* frequencies, cycles/m */
    double *p;             /* phases, turns in [0, 1) */
    double *a;             /* amplitudes, m (rms scaling included) */
    double from, to;       /* window */
    double taper0, taper1; /* ramp lengths at from and to (0 = none) */
};

/* ---- spectra ---- */

/* German high-speed (ORE B176 form): S = A Oc^2 / ((O^2 + Or^2)(O^2 + Oc^2)),
 * m^2/(rad/m) */
static double
german(double A, double w)
{
    const double wc = 0.8246, wr = 0.0206;
    double w2 = w * w;
    return A * wc * wc / ((w2 + wr * wr) * (w2 + wc * wc));
}

/* FRA vertical profile: S = k A Oc^2 / (O^2 (O^2 + Oc^2)), A in cm^2 rad/m,
 * k = 0.25; converted to m^2/(rad/m) */
static const double fra_Av[6] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};

static double
fra(int cls, double w)
{
    const double wc = 0.8245, k = 0.25;
    double w2 = w * w;
    return 1e-4 * k * fra_Av[cls - 1] * wc * wc / (w2 * (w2 + wc * wc));
}

/* TB/T 3352 vertical: S_f = A / f^n mm^2/(1/m), f in 1/m, four segments */
static double
china(double w)
{
    static const double A[4] = {1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4};
    static const double n[4] = {3.3891, 1.9271, 1.3643, 3.4516};
    static const double brk[3] = {0.0187, 0.0474, 0.1533};
    double f = w / two_pi;
    int i = 0;
    while (i < 3 && f >= brk[i])
        i++;
    /* mm^2/(1/m) -> m^2/(1/m) -> m^2/(rad/m) (S_O = S_f / 2 pi) */
    return 1e-6 * A[i] * pow(f, -n[i]) / two_pi;
}

static double
table(const vtc_psd_spec *s, double w)
{
    size_t n = s->table_n;
    const double *fq = s->table_freq, *S = s->table_psd;
    double u = s->table_unit == VTC_PSD_CYCLES_M ? w / two_pi : w;
    if (u < fq[0] || u > fq[n - 1])
        return 0.0;
    size_t lo = 0, hi = n - 1; /* fq[lo] <= u <= fq[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (fq[mid] <= u)
            lo = mid;
        else
            hi = mid;
    }
    double t = log(u / fq[lo]) / log(fq[hi] / fq[lo]);
    double v = exp((1.0 - t) * log(S[lo]) + t * log(S[hi]));
    return s->table_unit == VTC_PSD_CYCLES_M ? v / two_pi : v;
}

static double
spectrum(const vtc_psd_spec *s, double w)
{
    switch (s->spectrum) {
    case VTC_PSD_GERMAN_LOW:
        return german(4.032e-7, w);
    case VTC_PSD_GERMAN_HIGH:
        return german(10.80e-7, w);
    case VTC_PSD_FRA:
        return fra(s->fra_class, w);
    case VTC_PSD_CHINA_HS:
        return china(w);
    default:
        return table(s, w);
    }
}

/* ---- spec ---- */

void
vtc_psd_spec_init(vtc_psd_spec *s)
{
    if (!s)
        return;
    memset(s, 0, sizeof *s);
    s->size = sizeof *s;
    s->spectrum = VTC_PSD_GERMAN_LOW;
    s->fra_class = 6;
    s->seed = 1;
    s->from_m = -HUGE_VAL;
    s->to_m = HUGE_VAL;
    s->taper_m = -1.0;
}

int
vtci_psd_spec_copy(const vtc_psd_spec *in, vtc_psd_spec *out)
{
    if (!in || !out || in->size < offsetof(vtc_psd_spec, lambda_min_m) || in->size > sizeof *out)
        return VTC_EINVAL;
    vtc_psd_spec_init(out);
    memcpy(out, in, in->size);
    out->size = sizeof *out;
    return VTC_OK;
}

/* The spec checked, with the band resolved (in rad/m: w0 < w1). */
static int
check(const vtc_psd_spec *in, vtc_psd_spec *s, double *w0, double *w1, double *lam)
{
    int rc = vtci_psd_spec_copy(in, s);
    if (rc)
        return rc;
    if (s->spectrum < VTC_PSD_GERMAN_LOW || s->spectrum > VTC_PSD_TABLE)
        return VTC_EINVAL;
    if (s->spectrum == VTC_PSD_FRA && (s->fra_class < 1 || s->fra_class > 6))
        return VTC_ERANGE;
    if (s->n_waves != 0 && (s->n_waves < 16 || s->n_waves > 65536))
        return VTC_ERANGE;
    if (!isfinite(s->lambda_min_m) || !isfinite(s->lambda_max_m) || !isfinite(s->rms_m) ||
        !isfinite(s->taper_m) || isnan(s->from_m) || isnan(s->to_m))
        return VTC_ENONFINITE;
    if (s->lambda_min_m < 0.0 || s->lambda_max_m < 0.0 || s->rms_m < 0.0 ||
        !(s->from_m < s->to_m) || s->from_m == HUGE_VAL || s->to_m == -HUGE_VAL)
        return VTC_ERANGE;
    double lmin, lmax; /* defaults */
    switch (s->spectrum) {
    case VTC_PSD_GERMAN_LOW:
    case VTC_PSD_GERMAN_HIGH:
        lmin = 1.0;
        lmax = 80.0;
        break;
    case VTC_PSD_FRA:
        lmin = 1.524; /* 5 ft to 1000 ft */
        lmax = 304.8;
        break;
    case VTC_PSD_CHINA_HS:
        lmin = 2.0;
        lmax = 200.0;
        break;
    default:
        if (!s->table_freq || !s->table_psd)
            return VTC_EINVAL;
        if (s->table_n < 2 || (s->table_unit != VTC_PSD_RAD_M && s->table_unit != VTC_PSD_CYCLES_M))
            return VTC_ERANGE;
        for (size_t i = 0; i < s->table_n; i++) {
            if (!isfinite(s->table_freq[i]) || !isfinite(s->table_psd[i]))
                return VTC_ENONFINITE;
            if (!(s->table_freq[i] > 0.0) || !(s->table_psd[i] > 0.0) ||
                (i && !(s->table_freq[i] > s->table_freq[i - 1])))
                return VTC_ERANGE;
        }
        {
            double c = s->table_unit == VTC_PSD_CYCLES_M ? 1.0 : two_pi;
            lmin = c / s->table_freq[s->table_n - 1];
            lmax = c / s->table_freq[0];
        }
        break;
    }
    if (s->lambda_min_m > 0.0)
        lmin = s->lambda_min_m;
    if (s->lambda_max_m > 0.0)
        lmax = s->lambda_max_m;
    /* 1 cm .. 100 km keeps the phase f x (turns) of |x| <= 1e12 m exact enough */
    if (!(lmin < lmax) || lmin < 0.01 || lmax > 1e5)
        return VTC_ERANGE;
    *w0 = two_pi / lmax;
    *w1 = two_pi / lmin;
    if (lam) {
        lam[0] = lmin;
        lam[1] = lmax;
    }
    if (s->spectrum == VTC_PSD_TABLE) {
        double c = s->table_unit == VTC_PSD_CYCLES_M ? two_pi : 1.0;
        /* the band inside the table (a relative slack of 1e-12 for the
         * default band, computed from the table's ends) */
        if (*w0 < c * s->table_freq[0] * (1.0 - 1e-12) ||
            *w1 > c * s->table_freq[s->table_n - 1] * (1.0 + 1e-12))
            return VTC_ERANGE;
    }
    if (s->n_waves == 0)
        s->n_waves = 256;
    return VTC_OK;
}

int
vtc_psd_eval(const vtc_psd_spec *in, double w, double *S)
{
    vtc_psd_spec s;
    double w0, w1;
    if (!S)
        return VTC_EINVAL;
    int rc = check(in, &s, &w0, &w1, NULL);
    if (rc)
        return rc;
    if (!isfinite(w))
        return VTC_ENONFINITE;
    if (!(w > 0.0))
        return VTC_ERANGE;
    *S = spectrum(&s, w);
    return VTC_OK;
}

/* The bins: equal steps du of u = ln(w + ws) from w0 to w1, ws = 4 w0
 * (log-spaced above a few w0, nearly even below, so that the lines at the
 * bottom of the band are not much denser than 0.07 w0). */
typedef struct grid {
    double ws, u0, du;
} grid;

static grid
make_grid(double w0, double w1, size_t n)
{
    grid g;
    g.ws = 4.0 * w0;
    g.u0 = log(w0 + g.ws);
    g.du = (log(w1 + g.ws) - g.u0) / (double)n;
    return g;
}

/* w at position t (0..1) of bin k */
static double
grid_w(const grid *g, size_t k, double t)
{
    return exp(g->u0 + ((double)k + t) * g->du) - g->ws;
}

/* integral of S over bin k by 4-point Gauss-Legendre in u:
 * integral of S(e^u - ws) e^u du */
static double
bin_integral(const vtc_psd_spec *s, const grid *g, size_t k)
{
    static const double x[4] = {-0.86113631159405257522, -0.33998104358485626480,
                                0.33998104358485626480, 0.86113631159405257522};
    static const double gw[4] = {0.34785484513745385737, 0.65214515486254614263,
                                 0.65214515486254614263, 0.34785484513745385737};
    double acc = 0.0;
    for (int i = 0; i < 4; i++) {
        double t = 0.5 + 0.5 * x[i], e = exp(g->u0 + ((double)k + t) * g->du);
        acc += gw[i] * spectrum(s, e - g->ws) * e;
    }
    return 0.5 * g->du * acc;
}

int
vtc_psd_band(const vtc_psd_spec *in, double *lmin, double *lmax, double *var)
{
    vtc_psd_spec s;
    double w0, w1, lam[2];
    int rc = check(in, &s, &w0, &w1, lam);
    if (rc)
        return rc;
    if (lmin)
        *lmin = lam[0];
    if (lmax)
        *lmax = lam[1];
    if (var) {
        size_t n = (size_t)s.n_waves;
        grid g = make_grid(w0, w1, n);
        double v = 0.0;
        for (size_t k = 0; k < n; k++)
            v += bin_integral(&s, &g, k);
        *var = v;
    }
    return VTC_OK;
}

/* ---- random numbers: splitmix64 (Steele, Lea, Flood 2014) read at any
 * position i of the stream started at seed ---- */
static double
uniform(uint64_t seed, uint64_t i)
{
    uint64_t z = seed + (i + 1u) * UINT64_C(0x9E3779B97F4A7C15);
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0); /* [0, 1) */
}

/* ---- profile ---- */

int
vtci_psd_create(vtc_psd_profile **out, const vtc_psd_spec *in)
{
    vtc_psd_spec s;
    double w0, w1;
    if (!out)
        return VTC_EINVAL;
    *out = NULL;
    int rc = check(in, &s, &w0, &w1, NULL);
    if (rc)
        return rc;
    size_t n = (size_t)s.n_waves;
    vtc_psd_profile *p = calloc(1, sizeof *p);
    if (!p)
        return VTC_ENOMEM;
    p->n = n;
    p->f = malloc(n * sizeof *p->f);
    p->p = malloc(n * sizeof *p->p);
    p->a = malloc(n * sizeof *p->a);
    if (!p->f || !p->p || !p->a) {
        vtci_psd_free(p);
        return VTC_ENOMEM;
    }
    grid g = make_grid(w0, w1, n);
    double var = 0.0;
    for (size_t k = 0; k < n; k++) {
        double I = bin_integral(&s, &g, k);
        var += I;
        p->a[k] = sqrt(2.0 * I);
        /* stream positions 2k (frequency in the bin) and 2k + 1 (phase) */
        p->f[k] = grid_w(&g, k, uniform(s.seed, 2u * k)) / two_pi;
        p->p[k] = uniform(s.seed, 2u * k + 1u);
    }
    if (!(var > 0.0) || !isfinite(var)) {
        vtci_psd_free(p);
        return VTC_ERANGE;
    }
    if (s.rms_m > 0.0) {
        double c = s.rms_m / sqrt(var);
        for (size_t k = 0; k < n; k++)
            p->a[k] *= c;
    }
    p->from = s.from_m;
    p->to = s.to_m;
    double T = s.taper_m;
    if (T < 0.0) {
        /* ten shortest wavelengths (the ramp's own spectrum then lies at
         * wavelengths above about 2 T, inside the band), at most the longest */
        T = 10.0 * two_pi / w1;
        if (T > two_pi / w0)
            T = two_pi / w0;
        if (isfinite(s.from_m) && isfinite(s.to_m) && T > 0.25 * (s.to_m - s.from_m))
            T = 0.25 * (s.to_m - s.from_m);
    }
    if (isfinite(s.from_m) && isfinite(s.to_m) && 2.0 * T > s.to_m - s.from_m) {
        vtci_psd_free(p);
        return VTC_ERANGE;
    }
    p->taper0 = isfinite(s.from_m) ? T : 0.0;
    p->taper1 = isfinite(s.to_m) ? T : 0.0;
    *out = p;
    return VTC_OK;
}

void
vtci_psd_free(vtc_psd_profile *p)
{
    if (!p)
        return;
    free(p->f);
    free(p->p);
    free(p->a);
    free(p);
}

/* cos(2 pi t) from +, *, fabs only: r = t - nearest integer (|t| < 2^51),
 * cos(2 pi r) = sin(2 pi (1/4 - |r|)), an odd Taylor polynomial to y^15 on
 * |y| <= pi/2 (error below 6.1e-12). */
static double
cos_turns(double t)
{
    const double round = 6755399441055744.0; /* 1.5 * 2^52 */
    double r = t - ((t + round) - round);
    double y = two_pi * (0.25 - fabs(r)), y2 = y * y;
    return y * (1.0 + y2 * (-1.0 / 6.0 +
                            y2 * (1.0 / 120.0 +
                                  y2 * (-1.0 / 5040.0 +
                                        y2 * (1.0 / 362880.0 +
                                              y2 * (-1.0 / 39916800.0 +
                                                    y2 * (1.0 / 6227020800.0 +
                                                          y2 * (-1.0 / 1307674368000.0))))))));
}

double
vtci_psd_eval(const vtc_psd_profile *p, double x)
{
    if (x < p->from || x > p->to)
        return 0.0;
    double w = 1.0;
    if (p->taper0 > 0.0 && x < p->from + p->taper0)
        w = 0.5 * (1.0 - cos_turns(0.5 * (x - p->from) / p->taper0));
    else if (p->taper1 > 0.0 && x > p->to - p->taper1)
        w = 0.5 * (1.0 - cos_turns(0.5 * (p->to - x) / p->taper1));
    /* four partial sums in a fixed order: the same result everywhere */
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    const double *f = p->f, *ph = p->p, *a = p->a;
    size_t n = p->n, k = 0;
    for (; k + 4 <= n; k += 4) {
        s0 += a[k] * cos_turns(f[k] * x + ph[k]);
        s1 += a[k + 1] * cos_turns(f[k + 1] * x + ph[k + 1]);
        s2 += a[k + 2] * cos_turns(f[k + 2] * x + ph[k + 2]);
        s3 += a[k + 3] * cos_turns(f[k + 3] * x + ph[k + 3]);
    }
    for (; k < n; k++)
        s0 += a[k] * cos_turns(f[k] * x + ph[k]);
    return w * ((s0 + s1) + (s2 + s3));
}

int
vtc_psd_profile_create(vtc_psd_profile **out, const vtc_psd_spec *s)
{
    return vtci_psd_create(out, s);
}

void
vtc_psd_profile_free(vtc_psd_profile *p)
{
    vtci_psd_free(p);
}

int
vtc_psd_profile_eval(const vtc_psd_profile *p, const double *x, double *z, size_t n)
{
    if (!p || (n && (!x || !z)))
        return VTC_EINVAL;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]))
            return VTC_ENONFINITE;
        if (fabs(x[i]) > 1e12)
            return VTC_ERANGE;
    }
    for (size_t i = 0; i < n; i++)
        z[i] = vtci_psd_eval(p, x[i]);
    return VTC_OK;
}
