/* Suite emd_hht: Hilbert spectral analysis in the core (normalised Hilbert
 * transform + direct quadrature, emd_hht_*) and the IMF metrics
 * (emd_energy_*, emd_orthogonality_*, emd_end_effect_*), through the public
 * API.  EMD_TEST_VERBOSE=1 prints the measured accuracies (docs/libemd.md,
 * "Hilbert spectral analysis and metrics", quotes them).  Over 800 lines:
 * one suite per library module (one CTest test, one valgrind run), its cases
 * sharing the signal and tolerance helpers at the top. */
#include <check.h>
#include <float.h>
#include <stddef.h>
#include <stdio.h>

#include "../support/trun.h"
#include "../support/tsupport.h"

#define REPORT(...)                       \
    do {                                  \
        if (getenv("EMD_TEST_VERBOSE")) { \
            fprintf(stderr, __VA_ARGS__); \
            fputc('\n', stderr);          \
        }                                 \
    } while (0)

#define NS 4000 /* the record length of the accuracy tests */

static const double phases[] = {0.0, 0.3, 1.1, 2.0, 3.0, 4.4, 5.9};
#define NPH (sizeof phases / sizeof phases[0])

static void *
ws_alloc(size_t bytes)
{
    return aligned_alloc(EMD_ALIGN, (bytes + EMD_ALIGN - 1) / EMD_ALIGN * EMD_ALIGN + EMD_ALIGN);
}

static emd_hht_opts
hopts(double dx)
{
    emd_hht_opts o;
    emd_hht_opts_init(&o);
    o.dx = dx;
    return o;
}

static int
hht64(const double *c, size_t n, double dx, double *amp, double *freq, double *phase)
{
    emd_hht_opts o = hopts(dx);
    size_t b = emd_hht_workspace_size_f64(n);
    void *m = ws_alloc(b);
    int rc = emd_hht_f64(&o, m, b, c, n, amp, freq, phase);
    free(m);
    return rc;
}

/* f32 on the float copy of c; outputs widened to double */
static int
hht32(const double *c, size_t n, double dx, double *amp, double *freq, double *phase)
{
    emd_hht_opts o = hopts(dx);
    size_t b = emd_hht_workspace_size_f32(n);
    void *m = ws_alloc(b);
    float *x = malloc(n * sizeof(float)), *a = malloc(n * sizeof(float));
    float *f = malloc(n * sizeof(float)), *p = malloc(n * sizeof(float));
    for (size_t i = 0; i < n; i++)
        x[i] = (float)c[i];
    int rc = emd_hht_f32(&o, m, b, x, n, a, f, p);
    for (size_t i = 0; i < n; i++) {
        if (amp)
            amp[i] = a[i];
        if (freq)
            freq[i] = f[i];
        if (phase)
            phase[i] = p[i];
    }
    free(x);
    free(a);
    free(f);
    free(p);
    free(m);
    return rc;
}

/* max |got/want - 1|: over the interior [lo, n - hi), over the first `lo`
 * samples and over the last `hi` samples */
typedef struct errs {
    double in, first, last;
} errs;

static errs
rel_errs(const double *got, const double *want, size_t n, size_t lo, size_t hi)
{
    errs e = {0, 0, 0};
    for (size_t i = 0; i < n; i++) {
        double r = fabs(got[i] / want[i] - 1.0);
        if (i < lo)
            e.first = r > e.first ? r : e.first;
        else if (i >= n - hi)
            e.last = r > e.last ? r : e.last;
        else
            e.in = r > e.in ? r : e.in;
    }
    return e;
}

static double
max_rel_diff(const double *a, const double *b, size_t n, size_t lo, size_t hi)
{
    double m = 0;
    for (size_t i = lo; i < n - hi; i++) {
        double d = fabs(a[i] - b[i]) / fabs(b[i]);
        m = d > m ? d : m;
    }
    return m;
}

/* the three test signals of the brief; want_f in cycles per sample */
enum { SIG_TONE, SIG_CHIRP, SIG_AM };

static void
make_signal(int sig, double ph, double *x, double *want_f, double *want_a)
{
    for (size_t i = 0; i < NS; i++) {
        double t = (double)i;
        switch (sig) {
        case SIG_TONE:
            x[i] = cos(2 * M_PI * 0.02 * t + ph);
            want_f[i] = 0.02;
            want_a[i] = 1.0;
            break;
        case SIG_CHIRP: { /* f from 0.01 to 0.05 cycles/sample */
            double k = 0.04 / (double)(NS - 1);
            x[i] = cos(2 * M_PI * (0.01 * t + 0.5 * k * t * t) + ph);
            want_f[i] = 0.01 + k * t;
            want_a[i] = 1.0;
            break;
        }
        default:
            want_a[i] = 1.0 + 0.5 * cos(2 * M_PI * 0.001 * t);
            x[i] = want_a[i] * cos(2 * M_PI * 0.03 * t + ph);
            want_f[i] = 0.03;
            break;
        }
    }
}

/* two periods at each end (of the local period at that end) */
static void
signal_ends(int sig, size_t *lo, size_t *hi)
{
    *lo = sig == SIG_TONE ? 100 : sig == SIG_CHIRP ? 200 : 67;
    *hi = sig == SIG_TONE ? 100 : sig == SIG_CHIRP ? 40 : 67;
}

typedef struct acc {
    errs f, a;         /* worst over the phases */
    errs f1;           /* IF: the first and the last period alone */
    double d32f, d32a; /* f32 vs f64, interior */
} acc;

static acc
measure(int sig, double dx)
{
    acc r;
    memset(&r, 0, sizeof r);
    double *x = malloc(NS * sizeof(double)), *wf = malloc(NS * sizeof(double));
    double *wa = malloc(NS * sizeof(double)), *a = malloc(NS * sizeof(double));
    double *f = malloc(NS * sizeof(double)), *a32 = malloc(NS * sizeof(double));
    double *f32 = malloc(NS * sizeof(double));
    size_t lo, hi;
    signal_ends(sig, &lo, &hi);
    for (size_t k = 0; k < NPH; k++) {
        make_signal(sig, phases[k], x, wf, wa);
        for (size_t i = 0; i < NS; i++)
            wf[i] /= dx;
        ck_assert_int_eq(hht64(x, NS, dx, a, f, NULL), EMD_OK);
        ck_assert_int_eq(hht32(x, NS, dx, a32, f32, NULL), EMD_OK);
        errs ef = rel_errs(f, wf, NS, lo, hi), ea = rel_errs(a, wa, NS, lo, hi);
        errs e1 = rel_errs(f, wf, NS, lo / 2, hi / 2);
        r.f1.first = fmax(r.f1.first, e1.first);
        r.f1.last = fmax(r.f1.last, e1.last);
        r.f.in = fmax(r.f.in, ef.in);
        r.f.first = fmax(r.f.first, ef.first);
        r.f.last = fmax(r.f.last, ef.last);
        r.a.in = fmax(r.a.in, ea.in);
        r.a.first = fmax(r.a.first, ea.first);
        r.a.last = fmax(r.a.last, ea.last);
        r.d32f = fmax(r.d32f, max_rel_diff(f32, f, NS, lo, hi));
        r.d32a = fmax(r.d32a, max_rel_diff(a32, a, NS, lo, hi));
    }
    free(x);
    free(wf);
    free(wa);
    free(a);
    free(f);
    free(a32);
    free(f32);
    return r;
}

static void
report(const char *name, const acc *r)
{
    REPORT("%s (%zu phases, worst): IF interior %.2e, first / last period %.2e / %.2e, first / "
           "last 2 periods %.2e / %.2e; amplitude interior %.2e, first / last 2 periods %.2e / "
           "%.2e; f32 vs f64 IF %.2e, amplitude %.2e",
           name, NPH, r->f.in, r->f1.first, r->f1.last, r->f.first, r->f.last, r->a.in, r->a.first,
           r->a.last, r->d32f, r->d32a);
}

/* ---------------------------------------------------------------- HHT */

START_TEST(test_tone_frequency)
{
    /* 0.02 cycles/sample, dx = 0.05: f = 0.4 per axis unit */
    acc r = measure(SIG_TONE, 0.05);
    report("tone 0.02", &r);
    ck_assert_msg(r.f.in <= 1e-9, "interior IF error %g (measured 2e-13)", r.f.in);
    ck_assert_msg(r.f.first <= 1e-6 && r.f.last <= 1e-6, "end IF %g %g", r.f.first, r.f.last);
    ck_assert_msg(r.a.in <= 1e-9 && r.a.first <= 1e-9 && r.a.last <= 1e-9, "amplitude");
    ck_assert_msg(r.d32f <= 5e-5, "f32 vs f64 IF %g (measured 6e-6)", r.d32f);
}
END_TEST

START_TEST(test_chirp_frequency)
{
    acc r = measure(SIG_CHIRP, 1.0);
    report("chirp 0.01-0.05", &r);
    ck_assert_msg(r.f.in <= 1e-3, "interior IF error %g (measured 2.2e-4)", r.f.in);
    ck_assert_msg(r.f.first <= 2e-2 && r.f.last <= 2e-2, "end IF %g %g", r.f.first, r.f.last);
    ck_assert_msg(r.a.in <= 1e-4, "amplitude %g", r.a.in);
    ck_assert_msg(r.d32f <= 3e-4, "f32 vs f64 IF %g", r.d32f);
}
END_TEST

START_TEST(test_am_amplitude)
{
    acc r = measure(SIG_AM, 1.0);
    report("AM (1 + 0.5 cos 2pi 0.001 t) cos 2pi 0.03 t", &r);
    ck_assert_msg(r.a.in <= 1e-4, "interior amplitude error %g (measured 5e-6)", r.a.in);
    ck_assert_msg(r.f.in <= 1e-4, "interior IF error %g (measured 6e-6)", r.f.in);
    ck_assert_msg(r.a.first <= 2e-2 && r.a.last <= 2e-2, "end amplitude %g %g", r.a.first,
                  r.a.last);
    ck_assert_msg(r.f.first <= 1e-1 && r.f.last <= 1e-1, "end IF %g %g", r.f.first, r.f.last);
    ck_assert_msg(r.d32f <= 3e-4 && r.d32a <= 3e-4, "f32 vs f64 IF %g, amplitude %g", r.d32f,
                  r.d32a);
}
END_TEST

static int
cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

START_TEST(test_end_survey)
{
    /* the end behaviour over AM tones: carrier 0.01, 0.03, 0.08
     * cycles/sample, modulation 0.001 cycles/sample of depth 0, 0.2, 0.4,
     * 0.6 and varied phases; per record the worst error in the first and
     * the last period (IF and amplitude), in the second period and in the
     * interior beyond two periods; medians and maxima over the records */
    enum { NC = 12, NN = 3000 };
    const double fc[3] = {0.01, 0.03, 0.08};
    double *x = malloc(NN * sizeof(double)), *at = malloc(NN * sizeof(double));
    double *a = malloc(NN * sizeof(double)), *f = malloc(NN * sizeof(double));
    for (int c = 0; c < 3; c++) {
        double e1[NC], e2[NC], ei[NC], a1[NC], ai[NC];
        size_t P = (size_t)(1.0 / fc[c] + 0.5);
        for (int k = 0; k < NC; k++) {
            double ph = 0.53 * k, mph = 1.37 * k, dep = (k % 4) * 0.2;
            for (size_t i = 0; i < NN; i++) {
                double t = (double)i;
                at[i] = 1 + dep * cos(2 * M_PI * 0.001 * t + mph);
                x[i] = at[i] * cos(2 * M_PI * fc[c] * t + ph);
            }
            ck_assert_int_eq(hht64(x, NN, 1.0, a, f, NULL), EMD_OK);
            e1[k] = e2[k] = ei[k] = a1[k] = ai[k] = 0;
            for (size_t i = 0; i < NN; i++) {
                size_t d = i < NN - 1 - i ? i : NN - 1 - i;
                double ef = fabs(f[i] / fc[c] - 1), ea = fabs(a[i] / at[i] - 1);
                if (d < P) {
                    e1[k] = fmax(e1[k], ef);
                    a1[k] = fmax(a1[k], ea);
                } else if (d < 2 * P) {
                    e2[k] = fmax(e2[k], ef);
                } else {
                    ei[k] = fmax(ei[k], ef);
                    ai[k] = fmax(ai[k], ea);
                }
            }
        }
        double *v[5] = {e1, e2, ei, a1, ai}, med[5], mx[5];
        for (int q = 0; q < 5; q++) {
            qsort(v[q], NC, sizeof(double), cmp_dbl);
            med[q] = 0.5 * (v[q][NC / 2 - 1] + v[q][NC / 2]);
            mx[q] = v[q][NC - 1];
        }
        REPORT("AM survey, carrier %.2f (%d records, median / max): IF first or last period "
               "%.2e / %.2e, second period %.2e / %.2e, interior %.2e / %.2e; amplitude first "
               "or last period %.2e / %.2e, interior %.2e / %.2e",
               fc[c], NC, med[0], mx[0], med[1], mx[1], med[2], mx[2], med[3], mx[3], med[4],
               mx[4]);
        ck_assert_msg(med[0] <= 0.05 && mx[1] <= 0.02 && mx[2] <= 5e-3, "carrier %g", fc[c]);
        ck_assert_msg(med[3] <= 0.02 && mx[4] <= 5e-3, "carrier %g", fc[c]);
    }
    free(x);
    free(at);
    free(a);
    free(f);
}
END_TEST

START_TEST(test_phase_unwrapped)
{
    /* phase = 2 pi f t + phi0 (mod nothing): unwrapped, non-decreasing, and
     * the increments are those of the tone */
    double *x = malloc(NS * sizeof(double)), *p = malloc(NS * sizeof(double));
    double *p32 = malloc(NS * sizeof(double));
    for (size_t k = 0; k < NPH; k++) {
        for (size_t i = 0; i < NS; i++)
            x[i] = 2.5 * cos(2 * M_PI * 0.02 * (double)i + phases[k]);
        ck_assert_int_eq(hht64(x, NS, 1.0, NULL, NULL, p), EMD_OK);
        ck_assert_int_eq(hht32(x, NS, 1.0, NULL, NULL, p32), EMD_OK);
        double wrap = atan2(sin(phases[k]), cos(phases[k])); /* the start, in (-pi, pi] */
        double worst = 0, worst32 = 0;
        for (size_t i = 0; i < NS; i++) {
            double want = wrap + 2 * M_PI * 0.02 * (double)i;
            worst = fmax(worst, fabs(p[i] - want));
            worst32 = fmax(worst32, fabs(p32[i] - want) / fmax(1.0, fabs(want)));
            if (i > 0) {
                ck_assert_double_ge(p[i], p[i - 1]);
                ck_assert_double_ge(p32[i], p32[i - 1]);
            }
        }
        ck_assert_msg(worst <= 1e-9, "phase %g: error %g rad", phases[k], worst);
        ck_assert_msg(worst32 <= 1e-5, "phase %g: f32 error %g", phases[k], worst32);
    }
    free(x);
    free(p);
    free(p32);
}
END_TEST

START_TEST(test_dx_scales_frequency)
{
    double *x = malloc(NS * sizeof(double)), *f1 = malloc(NS * sizeof(double));
    double *f2 = malloc(NS * sizeof(double)), *wf = malloc(NS * sizeof(double));
    double *wa = malloc(NS * sizeof(double));
    make_signal(SIG_CHIRP, 0.7, x, wf, wa);
    ck_assert_int_eq(hht64(x, NS, 1.0, NULL, f1, NULL), EMD_OK);
    ck_assert_int_eq(hht64(x, NS, 0.125, NULL, f2, NULL), EMD_OK); /* a power of 2: exact */
    for (size_t i = 0; i < NS; i++)
        ck_assert_double_eq(f2[i], 8.0 * f1[i]);
    free(x);
    free(f1);
    free(f2);
    free(wf);
    free(wa);
}
END_TEST

START_TEST(test_null_outputs_and_alias)
{
    /* any output may be NULL; each output is the same alone; the outputs
     * may alias the input */
    size_t n = 1500;
    double *x = malloc(n * sizeof(double)), *a = malloc(n * sizeof(double));
    double *f = malloc(n * sizeof(double)), *p = malloc(n * sizeof(double));
    double *y = malloc(n * sizeof(double));
    ts_rng r = ts_seed(42);
    for (size_t i = 0; i < n; i++) /* AM-FM with a little noise */
        x[i] =
            (1 + 0.3 * sin(0.004 * (double)i)) * cos(0.2 * (double)i + 3 * sin(0.003 * (double)i)) +
            1e-3 * ts_gauss(&r);
    ck_assert_int_eq(hht64(x, n, 1.0, a, f, p), EMD_OK);
    ck_assert_int_eq(hht64(x, n, 1.0, NULL, NULL, NULL), EMD_OK);
    memcpy(y, x, n * sizeof(double));
    ck_assert_int_eq(hht64(y, n, 1.0, y, NULL, NULL), EMD_OK);
    ck_assert_mem_eq(y, a, n * sizeof(double));
    memcpy(y, x, n * sizeof(double));
    ck_assert_int_eq(hht64(y, n, 1.0, NULL, y, NULL), EMD_OK);
    ck_assert_mem_eq(y, f, n * sizeof(double));
    memcpy(y, x, n * sizeof(double));
    ck_assert_int_eq(hht64(y, n, 1.0, NULL, NULL, y), EMD_OK);
    ck_assert_mem_eq(y, p, n * sizeof(double));
    free(x);
    free(a);
    free(f);
    free(p);
    free(y);
}
END_TEST

START_TEST(test_imf_of_noise)
{
    /* IMFs of white noise (EMD): finite, amplitude > 0, frequency >= 0 and
     * below Nyquist, phase non-decreasing; the amplitude bounds |c| */
    size_t n = 2048;
    double *x = malloc(n * sizeof(double)), *a = malloc(n * sizeof(double));
    double *f = malloc(n * sizeof(double)), *p = malloc(n * sizeof(double));
    ts_rng r = ts_seed(7);
    for (size_t i = 0; i < n; i++)
        x[i] = ts_gauss(&r);
    emd_opts o = ts_preset(EMD_PRESET_EMD);
    ts_dec d = ts_decompose(x, n, &o);
    ck_assert_int_eq(d.rc, EMD_OK);
    ck_assert_uint_ge(d.nimf, 4);
    for (size_t k = 0; k < d.nimf; k++) {
        const double *c = d.imf + k * n;
        ck_assert_int_eq(hht64(c, n, 1.0, a, f, p), EMD_OK);
        double mean_f = 0;
        for (size_t i = 0; i < n; i++) {
            ck_assert(isfinite(a[i]) && isfinite(f[i]) && isfinite(p[i]));
            ck_assert_double_gt(a[i], 0.0);
            ck_assert_double_ge(f[i], 0.0);
            ck_assert_double_le(f[i], 0.5 + 1e-9);
            ck_assert_double_le(fabs(c[i]), 2.0 * a[i]); /* e >= |F|/2 */
            if (i > 0)
                ck_assert_double_ge(p[i], p[i - 1]);
            mean_f += f[i] / (double)n;
        }
        /* the mean frequency follows the mean period (zero crossings) */
        double T = ts_mean_period(c, n);
        REPORT("noise IMF %zu: mean IF %.4f, 1 / mean period %.4f", k + 1, mean_f,
               T > 0 ? 1.0 / T : 0.0);
        if (k < 4 && T > 0)
            ck_assert_msg(fabs(mean_f * T - 1.0) < 0.3, "IMF %zu: %g vs %g", k + 1, mean_f,
                          1.0 / T);
    }
    ts_free(&d);
    free(x);
    free(a);
    free(f);
    free(p);
}
END_TEST

START_TEST(test_fewer_than_two_extrema)
{
    /* no oscillation: amplitude max |c|, frequency 0, phase 0 */
    size_t n = 64;
    double x[64], a[64], f[64], p[64];
    for (size_t i = 0; i < n; i++)
        x[i] = -3.0 + 0.01 * (double)i; /* monotone */
    ck_assert_int_eq(hht64(x, n, 1.0, a, f, p), EMD_OK);
    for (size_t i = 0; i < n; i++) {
        ck_assert_double_eq(a[i], 3.0);
        ck_assert_double_eq(f[i], 0.0);
        ck_assert_double_eq(p[i], 0.0);
    }
    for (size_t i = 0; i < n; i++) /* one hump (a single extremum) */
        x[i] = -pow((double)i - 40.0, 2);
    ck_assert_int_eq(hht64(x, n, 1.0, a, f, p), EMD_OK);
    ck_assert_double_eq(a[0], 1600.0);
    ck_assert_double_eq(f[10], 0.0);
    for (size_t i = 0; i < n; i++) /* zero */
        x[i] = 0.0;
    ck_assert_int_eq(hht64(x, n, 1.0, a, f, p), EMD_OK);
    ck_assert_double_eq(a[5], 0.0);
    /* the shortest record: 4 samples */
    double y[4] = {0.0, 1.0, -1.0, 0.0};
    ck_assert_int_eq(hht64(y, 4, 1.0, a, f, p), EMD_OK);
    for (size_t i = 0; i < 4; i++)
        ck_assert(isfinite(a[i]) && isfinite(f[i]) && f[i] >= 0.0);
}
END_TEST

START_TEST(test_workspace)
{
    ck_assert_uint_eq(emd_hht_workspace_size_f64(0), 0);
    ck_assert_uint_eq(emd_hht_workspace_size_f64(EMD_MIN_SAMPLES - 1), 0);
    ck_assert_uint_gt(emd_hht_workspace_size_f64(EMD_MIN_SAMPLES), 0);
    ck_assert_uint_eq(emd_hht_workspace_size_f32((size_t)1 << 24 | 1u), 0);
    ck_assert_uint_eq(emd_hht_workspace_size_f64(SIZE_MAX / 2), 0);
    size_t sizes[] = {4, 5, 100, 1001, 100000};
    for (size_t k = 0; k < 5; k++) {
        size_t n = sizes[k], b64 = emd_hht_workspace_size_f64(n);
        size_t b32 = emd_hht_workspace_size_f32(n);
        ck_assert_uint_eq(b64 % EMD_ALIGN, 0);
        ck_assert_uint_eq(b32 % EMD_ALIGN, 0);
        double per = (double)b64 / (double)(n * sizeof(double));
        REPORT("hht workspace n = %zu: %.2f reals per sample", n, per);
        if (n >= 1000)
            ck_assert_double_le(per, 6.1);
    }
    /* exactly the reported bytes, a canary behind them */
    size_t n = 1001, b = emd_hht_workspace_size_f64(n);
    unsigned char *m = ws_alloc(b + 64);
    memset(m, 0xA5, b + 64);
    double *x = malloc(n * sizeof(double)), *a = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++)
        x[i] = cos(0.9 * (double)i) + 0.5 * cos(2.7 * (double)i); /* dense extrema */
    emd_hht_opts o = hopts(1.0);
    ck_assert_int_eq(emd_hht_f64(&o, m, b, x, n, a, NULL, NULL), EMD_OK);
    for (size_t i = b; i < b + 64; i++)
        ck_assert_uint_eq(m[i], 0xA5);
    free(m);
    free(x);
    free(a);
}
END_TEST

START_TEST(test_hht_opts)
{
    emd_hht_opts o;
    emd_hht_opts_init(&o);
    ck_assert_uint_eq(o.size, sizeof o);
    ck_assert_int_eq(o.method, EMD_HHT_NHT_DQ);
    ck_assert_uint_eq(o.max_norm, 10);
    ck_assert_double_eq(o.dx, 1.0);
    ck_assert_int_eq(emd_hht_opts_check(&o), EMD_OK);
    ck_assert_int_eq(emd_hht_opts_check(NULL), EMD_EINVAL);
    emd_hht_opts_init(NULL); /* no crash */
    emd_hht_opts b = o;
    b.method = 1;
    ck_assert_int_eq(emd_hht_opts_check(&b), EMD_EINVAL);
    b = o;
    b.max_norm = 0;
    ck_assert_int_eq(emd_hht_opts_check(&b), EMD_EINVAL);
    b.max_norm = 1001;
    ck_assert_int_eq(emd_hht_opts_check(&b), EMD_EINVAL);
    b = o;
    b.reserved = 1;
    ck_assert_int_eq(emd_hht_opts_check(&b), EMD_EINVAL);
    double bad_dx[] = {0.0, -1.0, NAN, INFINITY};
    for (int i = 0; i < 4; i++) {
        b = o;
        b.dx = bad_dx[i];
        ck_assert_int_eq(emd_hht_opts_check(&b), EMD_EINVAL);
    }
    b = o;
    b.size = 2;
    ck_assert_int_eq(emd_hht_opts_check(&b), EMD_EINVAL);
    /* append-only: a caller that knows only the fields before dx gets dx = 1 */
    b = o;
    b.dx = -5.0;
    b.size = (uint32_t)offsetof(emd_hht_opts, dx);
    ck_assert_int_eq(emd_hht_opts_check(&b), EMD_OK);
    /* max_norm = 1: one pass, still a valid result */
    size_t n = 500;
    double x[500], f[500], a1[500], a10[500];
    for (size_t i = 0; i < n; i++)
        x[i] = (1 + 0.5 * cos(0.01 * (double)i)) * cos(0.3 * (double)i);
    size_t bytes = emd_hht_workspace_size_f64(n);
    void *m = ws_alloc(bytes);
    b = o;
    b.max_norm = 1;
    ck_assert_int_eq(emd_hht_f64(&b, m, bytes, x, n, a1, f, NULL), EMD_OK);
    ck_assert_int_eq(emd_hht_f64(&o, m, bytes, x, n, a10, f, NULL), EMD_OK);
    double d = 0;
    for (size_t i = 50; i < n - 50; i++)
        d = fmax(d, fabs(a1[i] / a10[i] - 1));
    REPORT("one normalisation pass vs converged: amplitude differs by %.2e", d);
    ck_assert_double_gt(d, 0.0);
    ck_assert_double_lt(d, 1e-2);
    free(m);
}
END_TEST

START_TEST(test_hht_errors)
{
    size_t n = 100;
    double x[100], a[100];
    float xf[100], af[100];
    for (size_t i = 0; i < n; i++) {
        x[i] = cos(0.3 * (double)i);
        xf[i] = (float)x[i];
    }
    emd_hht_opts o = hopts(1.0);
    size_t b = emd_hht_workspace_size_f64(n), bf = emd_hht_workspace_size_f32(n);
    unsigned char *m = ws_alloc(b + 16);
    ck_assert_int_eq(emd_hht_f64(NULL, m, b, x, n, a, NULL, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_hht_f64(&o, NULL, b, x, n, a, NULL, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_hht_f64(&o, m, b, NULL, n, a, NULL, NULL), EMD_EINVAL);
    emd_hht_opts bad = o;
    bad.max_norm = 0;
    ck_assert_int_eq(emd_hht_f64(&bad, m, b, x, n, a, NULL, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_hht_f64(&o, m, b, x, 3, a, NULL, NULL), EMD_ESHORT);
    ck_assert_int_eq(emd_hht_f64(&o, m, b, x, 0, a, NULL, NULL), EMD_ESHORT);
    ck_assert_int_eq(emd_hht_f64(&o, m + 4, b, x, n, a, NULL, NULL), EMD_EALIGN);
    ck_assert_int_eq(emd_hht_f64(&o, m, b - 1, x, n, a, NULL, NULL), EMD_ESPACE);
    ck_assert_int_eq(emd_hht_f64(&o, m, b, x, n, a, NULL, NULL), EMD_OK);
    double keep = x[40];
    x[40] = NAN;
    ck_assert_int_eq(emd_hht_f64(&o, m, b, x, n, a, NULL, NULL), EMD_ENONFINITE);
    x[40] = -INFINITY;
    ck_assert_int_eq(emd_hht_f64(&o, m, b, x, n, NULL, NULL, NULL), EMD_ENONFINITE);
    x[40] = keep;
    /* f32: the same, and a dx that float cannot hold */
    ck_assert_int_eq(emd_hht_f32(NULL, m, bf, xf, n, af, NULL, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_hht_f32(&o, m, bf, xf, 2, af, NULL, NULL), EMD_ESHORT);
    ck_assert_int_eq(emd_hht_f32(&o, m + 4, bf, xf, n, af, NULL, NULL), EMD_EALIGN);
    ck_assert_int_eq(emd_hht_f32(&o, m, bf - 1, xf, n, af, NULL, NULL), EMD_ESPACE);
    ck_assert_int_eq(emd_hht_f32(&o, m, bf, xf, n, af, NULL, NULL), EMD_OK);
    bad = o;
    bad.dx = 1e-300; /* 0 in float */
    ck_assert_int_eq(emd_hht_f32(&bad, m, bf, xf, n, af, NULL, NULL), EMD_EINVAL);
    bad.dx = 1e300; /* inf in float */
    ck_assert_int_eq(emd_hht_f32(&bad, m, bf, xf, n, af, NULL, NULL), EMD_EINVAL);
    bad.dx = 1e-300; /* fine in double */
    ck_assert_int_eq(emd_hht_f64(&bad, m, b, x, n, a, NULL, NULL), EMD_OK);
    xf[7] = NAN;
    ck_assert_int_eq(emd_hht_f32(&o, m, bf, xf, n, af, NULL, NULL), EMD_ENONFINITE);
    free(m);
}
END_TEST

/* ---------------------------------------------------------------- metrics */

START_TEST(test_energy_two_tones)
{
    /* rows a1 cos, a2 cos: shares a1^2 / (a1^2 + a2^2); exact for whole periods */
    size_t n = 1000, ld = 1003;
    double *rows = calloc(3 * ld, sizeof(double));
    float *rf = calloc(3 * ld, sizeof(float));
    double pct[3], pf[3];
    const double a1 = 2.0, a2 = 0.7;
    double want = 100.0 * a1 * a1 / (a1 * a1 + a2 * a2);
    /* whole periods: 40 and 7 cycles in n */
    for (size_t i = 0; i < n; i++) {
        rows[i] = a1 * cos(2 * M_PI * 40.0 * (double)i / (double)n + 0.4);
        rows[ld + i] = a2 * cos(2 * M_PI * 7.0 * (double)i / (double)n + 1.3);
    }
    ck_assert_int_eq(emd_energy_f64(rows, 2, n, ld, pct), EMD_OK);
    REPORT("energy, whole periods: %.12f %.12f (want %.12f)", pct[0], pct[1], want);
    ck_assert_double_eq_tol(pct[0], want, 1e-10);
    ck_assert_double_eq_tol(pct[1], 100.0 - want, 1e-10);
    ck_assert_double_eq_tol(pct[0] + pct[1], 100.0, 1e-12);
    /* non-whole periods (0.0123 and 0.0031 cycles/sample) */
    for (size_t i = 0; i < n; i++) {
        rows[i] = a1 * cos(2 * M_PI * 0.0123 * (double)i + 0.4);
        rows[ld + i] = a2 * cos(2 * M_PI * 0.0031 * (double)i + 1.3);
        rf[i] = (float)rows[i];
        rf[ld + i] = (float)rows[ld + i];
    }
    ck_assert_int_eq(emd_energy_f64(rows, 2, n, ld, pct), EMD_OK);
    ck_assert_int_eq(emd_energy_f32(rf, 2, n, ld, pf), EMD_OK);
    REPORT("energy, fractional periods: %.4f %.4f (want %.4f); f32 %.6f", pct[0], pct[1], want,
           pf[0]);
    ck_assert_double_eq_tol(pct[0], want, 0.5);
    ck_assert_double_eq_tol(pf[0], pct[0], 1e-4);
    /* the residue is a component like the others */
    for (size_t i = 0; i < n; i++)
        rows[2 * ld + i] = 1.0; /* E = n */
    double e0 = 0, e1 = 0;
    for (size_t i = 0; i < n; i++) {
        e0 += rows[i] * rows[i];
        e1 += rows[ld + i] * rows[ld + i];
    }
    ck_assert_int_eq(emd_energy_f64(rows, 3, n, ld, pct), EMD_OK);
    ck_assert_double_eq_tol(pct[2], 100.0 * (double)n / (e0 + e1 + (double)n), 1e-10);
    /* scale-free and overflow-free */
    for (size_t i = 0; i < 3 * ld; i++)
        rows[i] *= 1e300;
    double big[3];
    ck_assert_int_eq(emd_energy_f64(rows, 3, n, ld, big), EMD_OK);
    for (int k = 0; k < 3; k++)
        ck_assert_double_eq_tol(big[k], pct[k], 1e-10);
    /* no energy: EMD_DONE, zeros */
    memset(rows, 0, 3 * ld * sizeof(double));
    pct[0] = pct[1] = pct[2] = 7.0;
    ck_assert_int_eq(emd_energy_f64(rows, 3, n, ld, pct), EMD_DONE);
    ck_assert_double_eq(pct[0] + pct[1] + pct[2], 0.0);
    free(rows);
    free(rf);
}
END_TEST

START_TEST(test_energy_of_decomposition)
{
    /* the rows of a decomposition (IMFs, residue last): the shares are the
     * rows' energies over their sum, which is 100; the tones' shares (whole
     * periods: 1 / 1.09 and 0.09 / 1.09) are found within the leakage */
    size_t n = 1024;
    double *x = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++)
        x[i] = cos(2 * M_PI * 50.0 * (double)i / (double)n) +
               0.3 * cos(2 * M_PI * 11.0 * (double)i / (double)n + 0.5);
    const int32_t presets[] = {EMD_PRESET_EMD, EMD_PRESET_IEMD_ENV, EMD_PRESET_IEMD_EFM};
    for (int p = 0; p < 3; p++) {
        emd_opts o = ts_preset(presets[p]);
        ts_dec d = ts_decompose(x, n, &o);
        ck_assert_int_eq(d.rc, EMD_OK);
        ck_assert_uint_ge(d.nimf, 2);
        size_t m = d.nimf + 1;
        double *rows = malloc(m * n * sizeof(double)), pct[128], tot = 0, e[128];
        memcpy(rows, d.imf, d.nimf * n * sizeof(double));
        memcpy(rows + d.nimf * n, d.res, n * sizeof(double));
        for (size_t k = 0; k < m; k++)
            tot += e[k] = ts_dot(rows + k * n, rows + k * n, n);
        ck_assert_int_eq(emd_energy_f64(rows, m, n, n, pct), EMD_OK);
        double sum = 0;
        for (size_t k = 0; k < m; k++) {
            ck_assert_double_eq_tol(pct[k], 100.0 * e[k] / tot, 1e-10);
            sum += pct[k];
        }
        ck_assert_double_eq_tol(sum, 100.0, 1e-10);
        double io;
        ck_assert_int_eq(emd_orthogonality_f64(rows, m, n, n, &io), EMD_OK);
        REPORT("preset %d, two tones (1 : 0.3, whole periods): IMF 1 %.3f %%, IMF 2 %.3f %% "
               "(analytic %.3f, %.3f), %zu rows, IO %.2e",
               (int)presets[p], pct[0], pct[1], 100 / 1.09, 9 / 1.09, m, io);
        ck_assert_double_eq_tol(pct[0], 100.0 / 1.09, 2.0);
        ck_assert_double_eq_tol(pct[1], 9.0 / 1.09, 2.0);
        ck_assert_double_lt(io, 0.05);
        ts_free(&d);
        free(rows);
    }
    free(x);
}
END_TEST

START_TEST(test_orthogonality)
{
    size_t n = 1000;
    double *rows = malloc(3 * n * sizeof(double));
    float *rf = malloc(3 * n * sizeof(float));
    double io, iof;
    /* two orthogonal tones (whole periods) */
    for (size_t i = 0; i < n; i++) {
        rows[i] = cos(2 * M_PI * 40.0 * (double)i / (double)n);
        rows[n + i] = 0.5 * cos(2 * M_PI * 7.0 * (double)i / (double)n + 0.2);
    }
    ck_assert_int_eq(emd_orthogonality_f64(rows, 2, n, n, &io), EMD_OK);
    REPORT("IO of orthogonal tones %.2e", io);
    ck_assert_double_lt(io, 1e-3);
    ck_assert_double_lt(io, 1e-12);
    /* identical rows: 0.5 * 2 <c,c> / <2c,2c> = 1/4, exactly */
    for (size_t i = 0; i < n; i++) {
        rows[n + i] = rows[i];
        rf[i] = rf[n + i] = (float)rows[i];
    }
    ck_assert_int_eq(emd_orthogonality_f64(rows, 2, n, n, &io), EMD_OK);
    ck_assert_double_eq(io, 0.25);
    ck_assert_int_eq(emd_orthogonality_f32(rf, 2, n, n, &iof), EMD_OK);
    ck_assert_double_eq(iof, 0.25);
    /* emd.m's definition on three random rows (abs of each cross product) */
    ts_rng r = ts_seed(3);
    for (size_t i = 0; i < 3 * n; i++)
        rows[i] = ts_gauss(&r) + (i < n ? 0.3 : 0.0);
    double s = 0, xx = 0;
    for (size_t a = 0; a < 3; a++)
        for (size_t b = 0; b < 3; b++)
            if (a != b)
                s += fabs(ts_dot(rows + a * n, rows + b * n, n));
    for (size_t i = 0; i < n; i++) {
        double x = rows[i] + rows[n + i] + rows[2 * n + i];
        xx += x * x;
    }
    ck_assert_int_eq(emd_orthogonality_f64(rows, 3, n, n, &io), EMD_OK);
    ck_assert_double_eq_tol(io, 0.5 * s / xx, 1e-12);
    /* one row: no pairs */
    ck_assert_int_eq(emd_orthogonality_f64(rows, 1, n, n, &io), EMD_OK);
    ck_assert_double_eq(io, 0.0);
    /* rows that cancel (x = 0): undefined, EMD_DONE with 0 */
    for (size_t i = 0; i < n; i++)
        rows[n + i] = -rows[i];
    ck_assert_int_eq(emd_orthogonality_f64(rows, 2, n, n, &io), EMD_DONE);
    ck_assert_double_eq(io, 0.0);
    memset(rows, 0, 3 * n * sizeof(double));
    ck_assert_int_eq(emd_orthogonality_f64(rows, 3, n, n, &io), EMD_DONE);
    free(rows);
    free(rf);
}
END_TEST

/* reference extremum values (the rules of the sifting's extrema finder:
 * flat tops centred, plateaus at an end not extrema, parabolic refinement) */
static size_t
ref_extrema(const double *x, size_t n, double *v)
{
    size_t k = 0, i = 1;
    while (i < n && x[i] == x[i - 1])
        i++;
    if (i >= n)
        return 0;
    int up = x[i] > x[i - 1];
    while (i + 1 < n) {
        if (x[i + 1] != x[i]) {
            int up1 = x[i + 1] > x[i];
            if (up1 != up) {
                double n1 = 0.5 * (x[i - 1] - x[i + 1]), d1 = x[i - 1] - 2 * x[i] + x[i + 1];
                v[k++] =
                    (d1 != 0 && fabs(n1) < 0.5 * fabs(d1)) ? x[i] - 0.5 * n1 * (n1 / d1) : x[i];
            }
            up = up1;
            i++;
            continue;
        }
        size_t b = i + 1;
        while (b + 1 < n && x[b + 1] == x[b])
            b++;
        if (b + 1 >= n)
            break;
        int up2 = x[b + 1] > x[b];
        if (up2 != up)
            v[k++] = x[i];
        up = up2;
        i = b + 1;
    }
    return k;
}

START_TEST(test_end_effect)
{
    size_t n = 1000;
    double *c = malloc(n * sizeof(double)), *v = malloc(n * sizeof(double)), ratio[2];
    float *cf = malloc(n * sizeof(float));
    /* cos with unit extrema on samples (period 50): ratio 1 exactly */
    for (size_t i = 0; i < n; i++)
        c[i] = cos(2 * M_PI * (double)i / 50.0);
    ck_assert_int_eq(emd_end_effect_f64(c, n, ratio), EMD_OK);
    ck_assert_double_eq_tol(ratio[0], 1.0, 1e-14);
    ck_assert_double_eq_tol(ratio[1], 1.0, 1e-14);
    /* any phase: the refined extrema are within the parabola's bias of 1 */
    for (size_t k = 0; k < NPH; k++) {
        for (size_t i = 0; i < n; i++) {
            c[i] = cos(2 * M_PI * (double)i / 37.3 + phases[k]);
            cf[i] = (float)c[i];
        }
        double rf[2];
        ck_assert_int_eq(emd_end_effect_f64(c, n, ratio), EMD_OK);
        ck_assert_int_eq(emd_end_effect_f32(cf, n, rf), EMD_OK);
        ck_assert_double_eq_tol(ratio[0], 1.0, 1e-3);
        ck_assert_double_eq_tol(ratio[1], 1.0, 1e-3);
        ck_assert_double_eq_tol(rf[0], ratio[0], 1e-5);
        ck_assert_double_eq_tol(rf[1], ratio[1], 1e-5);
    }
    /* the first extremum 1.29 x the second (the seed's EMD), the last 1.5 x
     * the one before: scale the first and last half-waves */
    for (size_t i = 0; i < n; i++) {
        c[i] = cos(2 * M_PI * (double)i / 50.0);
        if (i <= 37) /* up to the zero crossing after the first extremum (25) */
            c[i] *= 1.29;
        if (i >= 963) /* from the zero crossing before the last one (975) */
            c[i] *= 1.5;
    }
    ck_assert_int_eq(emd_end_effect_f64(c, n, ratio), EMD_OK);
    ck_assert_double_eq_tol(ratio[0], 1.29, 1e-12);
    ck_assert_double_eq_tol(ratio[1], 1.5, 1e-12);
    /* flat tops (a quantised IMF) and random signals: the reference finder */
    ts_rng r = ts_seed(11);
    for (int trial = 0; trial < 40; trial++) {
        size_t m = 20 + (size_t)(ts_unif(&r) * 300);
        for (size_t i = 0; i < m; i++) {
            double s = sin(0.3 * (double)i + (double)trial) + 0.3 * ts_gauss(&r);
            c[i] = trial % 2 ? floor(4 * s) / 4 : s;
        }
        size_t k = ref_extrema(c, m, v);
        int rc = emd_end_effect_f64(c, m, ratio);
        if (k < 2) {
            ck_assert_int_eq(rc, EMD_DONE);
            continue;
        }
        ck_assert_int_eq(rc, v[1] == 0 || v[k - 2] == 0 ? EMD_DONE : EMD_OK);
        if (v[1] != 0)
            ck_assert_double_eq_tol(ratio[0], fabs(v[0]) / fabs(v[1]), 1e-12);
        if (v[k - 2] != 0)
            ck_assert_double_eq_tol(ratio[1], fabs(v[k - 1]) / fabs(v[k - 2]), 1e-12);
    }
    /* fewer than 2 extrema: EMD_DONE, 0 */
    for (size_t i = 0; i < n; i++)
        c[i] = (double)i;
    ck_assert_int_eq(emd_end_effect_f64(c, n, ratio), EMD_DONE);
    ck_assert_double_eq(ratio[0], 0.0);
    ck_assert_double_eq(ratio[1], 0.0);
    for (size_t i = 0; i < n; i++)
        c[i] = -fabs((double)i - 300.5);
    ck_assert_int_eq(emd_end_effect_f64(c, n, ratio), EMD_DONE);
    double tiny[3] = {0, 1, 0};
    ck_assert_int_eq(emd_end_effect_f64(tiny, 3, ratio), EMD_DONE);
    free(c);
    free(cf);
    free(v);
}
END_TEST

START_TEST(test_metric_errors)
{
    double x[8] = {1, 2, 3, 4, 5, 6, 7, 8}, out[2], io, ratio[2];
    float xf[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    ck_assert_int_eq(emd_energy_f64(NULL, 2, 4, 4, out), EMD_EINVAL);
    ck_assert_int_eq(emd_energy_f64(x, 2, 4, 4, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_energy_f64(x, 0, 4, 4, out), EMD_EINVAL);
    ck_assert_int_eq(emd_energy_f64(x, 2, 0, 4, out), EMD_EINVAL);
    ck_assert_int_eq(emd_energy_f64(x, 2, 4, 3, out), EMD_EINVAL);
    ck_assert_int_eq(emd_energy_f64(x, 2, 4, SIZE_MAX / 2, out), EMD_EINVAL);
    ck_assert_int_eq(emd_energy_f32(NULL, 2, 4, 4, out), EMD_EINVAL);
    ck_assert_int_eq(emd_energy_f32(xf, 2, 4, 3, out), EMD_EINVAL);
    ck_assert_int_eq(emd_orthogonality_f64(NULL, 2, 4, 4, &io), EMD_EINVAL);
    ck_assert_int_eq(emd_orthogonality_f64(x, 2, 4, 4, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_orthogonality_f64(x, 0, 4, 4, &io), EMD_EINVAL);
    ck_assert_int_eq(emd_orthogonality_f64(x, 2, 4, 2, &io), EMD_EINVAL);
    ck_assert_int_eq(emd_orthogonality_f32(xf, 2, 0, 4, &io), EMD_EINVAL);
    ck_assert_int_eq(emd_end_effect_f64(NULL, 8, ratio), EMD_EINVAL);
    ck_assert_int_eq(emd_end_effect_f64(x, 8, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_end_effect_f64(x, 0, ratio), EMD_EINVAL);
    ck_assert_int_eq(emd_end_effect_f32(NULL, 8, ratio), EMD_EINVAL);
    /* ld > n: the samples between the rows are not read */
    double y[8] = {1, 1, NAN, NAN, 1, 1, NAN, NAN};
    ck_assert_int_eq(emd_energy_f64(y, 2, 2, 4, out), EMD_OK);
    ck_assert_double_eq(out[0], 50.0);
    x[5] = NAN;
    xf[5] = INFINITY;
    ck_assert_int_eq(emd_energy_f64(x, 2, 4, 4, out), EMD_ENONFINITE);
    ck_assert_int_eq(emd_energy_f32(xf, 2, 4, 4, out), EMD_ENONFINITE);
    ck_assert_int_eq(emd_orthogonality_f64(x, 2, 4, 4, &io), EMD_ENONFINITE);
    ck_assert_int_eq(emd_orthogonality_f32(xf, 2, 4, 4, &io), EMD_ENONFINITE);
    ck_assert_int_eq(emd_end_effect_f64(x, 8, ratio), EMD_ENONFINITE);
    ck_assert_int_eq(emd_end_effect_f32(xf, 8, ratio), EMD_ENONFINITE);
}
END_TEST

static Suite *
suite(void)
{
    Suite *s = suite_create("emd_hht");
    TCase *h = tcase_create("hht");
    tcase_set_timeout(h, 120);
    tcase_add_test(h, test_tone_frequency);
    tcase_add_test(h, test_chirp_frequency);
    tcase_add_test(h, test_am_amplitude);
    tcase_add_test(h, test_end_survey);
    tcase_add_test(h, test_phase_unwrapped);
    tcase_add_test(h, test_dx_scales_frequency);
    tcase_add_test(h, test_null_outputs_and_alias);
    tcase_add_test(h, test_imf_of_noise);
    tcase_add_test(h, test_fewer_than_two_extrema);
    tcase_add_test(h, test_workspace);
    tcase_add_test(h, test_hht_opts);
    tcase_add_test(h, test_hht_errors);
    suite_add_tcase(s, h);
    TCase *m = tcase_create("metrics");
    tcase_add_test(m, test_energy_two_tones);
    tcase_add_test(m, test_energy_of_decomposition);
    tcase_add_test(m, test_orthogonality);
    tcase_add_test(m, test_end_effect);
    tcase_add_test(m, test_metric_errors);
    suite_add_tcase(s, m);
    return s;
}

int
main(void)
{
    return ts_run_suite(suite());
}
