/* Suite emd_ens: the ensembles of libemd (EEMD, CEEMDAN) and their
 * counter-based noise, through the public API: noise statistics and
 * purity, EEMD = EMD for one noiseless member, the member-order sums that
 * threaded drivers rely on, residual noise, exact CEEMDAN reconstruction,
 * a two-tone physics check, relocation, every error path, and EEMD against
 * PyEMD's EMD on the same noise (golden file).  Over 800 lines: one suite
 * per library module (one CTest test, one valgrind run), its cases sharing
 * the signal and reference helpers at the top. */
#include <check.h>
#include <float.h>
#include <stddef.h>
#include <stdio.h>

#include "../support/trun.h"
#include "../support/tsupport.h"

#ifndef VTC_DATA_DIR
#define VTC_DATA_DIR "data"
#endif

/* EMD_TEST_VERBOSE=1 prints the measured values (docs/libemd.md quotes them) */
#define REPORT(...)                       \
    do {                                  \
        if (getenv("EMD_TEST_VERBOSE")) { \
            fprintf(stderr, __VA_ARGS__); \
            fputc('\n', stderr);          \
        }                                 \
    } while (0)

/* ---------------------------------------------------------------- helpers */

static double *
sines(size_t n)
{
    /* docs/emd-peers.md §2a */
    double *x = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / (double)n;
        x[i] = sin(2 * M_PI * 5 * t) + 0.5 * sin(2 * M_PI * 40 * t) + 0.2 * sin(2 * M_PI * 200 * t);
    }
    return x;
}

static double *
gnoise(size_t n, uint64_t seed)
{
    ts_rng r = ts_seed(seed);
    double *x = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++)
        x[i] = ts_gauss(&r);
    return x;
}

static float *
to_f32(const double *x, size_t n)
{
    float *y = malloc(n * sizeof(float));
    for (size_t i = 0; i < n; i++)
        y[i] = (float)x[i];
    return y;
}

static void *
ws_alloc(size_t bytes)
{
    return aligned_alloc(EMD_ALIGN, (bytes + EMD_ALIGN - 1) / EMD_ALIGN * EMD_ALIGN + EMD_ALIGN);
}

static emd_ens_opts
ens_opts(int32_t method, uint32_t members, double noise, uint64_t seed)
{
    emd_ens_opts e;
    emd_ens_opts_init(&e);
    e.method = method;
    e.members = members;
    e.noise = noise;
    e.seed = seed;
    return e;
}

/* an initialised f64 ensemble workspace (*mem to free) */
static emd_ens_f64 *
ens64(size_t n, const emd_opts *o, const emd_ens_opts *e, void **mem)
{
    size_t sz = emd_ens_workspace_size_f64(n, o, e);
    ck_assert_uint_gt(sz, 0);
    *mem = ws_alloc(sz);
    emd_ens_f64 *st = NULL;
    ck_assert_int_eq(emd_ens_init_f64(&st, *mem, sz, n, o, e), EMD_OK);
    return st;
}

static emd_ens_f32 *
ens32(size_t n, const emd_opts *o, const emd_ens_opts *e, void **mem)
{
    size_t sz = emd_ens_workspace_size_f32(n, o, e);
    ck_assert_uint_gt(sz, 0);
    *mem = ws_alloc(sz);
    emd_ens_f32 *st = NULL;
    ck_assert_int_eq(emd_ens_init_f32(&st, *mem, sz, n, o, e), EMD_OK);
    return st;
}

/* the whole ensemble into a new M x n array */
static double *
dec64(const double *x, size_t n, const emd_opts *o, const emd_ens_opts *e, size_t *M)
{
    void *mem;
    emd_ens_f64 *st = ens64(n, o, e, &mem);
    *M = emd_ens_rows(n, e);
    double *rows = malloc(*M * n * sizeof(double));
    size_t nr = *M;
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n, &nr), EMD_OK);
    ck_assert_uint_eq(nr, *M);
    free(mem);
    return rows;
}

static float *
dec32(const float *x, size_t n, const emd_opts *o, const emd_ens_opts *e, size_t *M)
{
    void *mem;
    emd_ens_f32 *st = ens32(n, o, e, &mem);
    *M = emd_ens_rows(n, e);
    float *rows = malloc(*M * n * sizeof(float));
    size_t nr = *M;
    ck_assert_int_eq(emd_ens_decompose_f32(st, x, rows, n, &nr), EMD_OK);
    ck_assert_uint_eq(nr, *M);
    free(mem);
    return rows;
}

/* max |sum of the M rows - x| / max |x| */
static double
recon64(const double *rows, size_t M, const double *x, size_t n)
{
    double e = 0, m = 0;
    for (size_t i = 0; i < n; i++) {
        double s = 0;
        for (size_t k = 0; k < M; k++)
            s += rows[k * n + i];
        e = fmax(e, fabs(s - x[i]));
        m = fmax(m, fabs(x[i]));
    }
    return e / m;
}

static double
recon32(const float *rows, size_t M, const float *x, size_t n)
{
    double e = 0, m = 0;
    for (size_t i = 0; i < n; i++) {
        double s = 0;
        for (size_t k = 0; k < M; k++)
            s += (double)rows[k * n + i];
        e = fmax(e, fabs(s - (double)x[i]));
        m = fmax(m, fabs((double)x[i]));
    }
    return e / m;
}

static double
pstd(const double *x, size_t n)
{
    double m = 0, v = 0;
    for (size_t i = 0; i < n; i++)
        m += x[i];
    m /= (double)n;
    for (size_t i = 0; i < n; i++)
        v += (x[i] - m) * (x[i] - m);
    return sqrt(v / (double)n);
}

/* ---------------------------------------------------------------- noise */

#define NN 1000000 /* noise samples of the statistical tests */

START_TEST(test_noise_moments)
{
    /* standard normal: mean, variance, kurtosis and two tail masses within
     * 5 standard errors for N = 1e6 (4 members x 250000) */
    const size_t per = NN / 4;
    double *w = malloc(per * sizeof(double));
    double s1 = 0, s2 = 0, s4 = 0, in1 = 0, out3 = 0;
    for (uint32_t m = 0; m < 4; m++) {
        emd_noise_f64(12345, m, w, per);
        for (size_t i = 0; i < per; i++) {
            double g = w[i];
            s1 += g;
            s2 += g * g;
            s4 += g * g * g * g;
            in1 += fabs(g) < 1.0;
            out3 += fabs(g) > 3.0;
        }
    }
    const double N = NN, mean = s1 / N, var = s2 / N - mean * mean, kurt = s4 / N / (var * var);
    ck_assert_msg(fabs(mean) < 5 / sqrt(N), "mean %g", mean);
    ck_assert_msg(fabs(var - 1) < 5 * sqrt(2 / N), "variance %.6f", var);
    ck_assert_msg(fabs(kurt - 3) < 5 * sqrt(96 / N), "kurtosis %.4f", kurt); /* var(m4) = 96 */
    const double p1 = 0.682689492137086, p3 = 0.002699796063260;
    REPORT("noise N = 1e6: mean %.2e (5 se %.1e), var - 1 %.2e (5 se %.1e), kurtosis %.4f, "
           "P(|g|<1) %.5f (%.5f), P(|g|>3) %.6f (%.6f)",
           mean, 5 / sqrt(N), var - 1, 5 * sqrt(2 / N), kurt, in1 / N, p1, out3 / N, p3);
    ck_assert_msg(fabs(in1 / N - p1) < 5 * sqrt(p1 * (1 - p1) / N), "P(|g| < 1) %.6f", in1 / N);
    ck_assert_msg(fabs(out3 / N - p3) < 5 * sqrt(p3 * (1 - p3) / N), "P(|g| > 3) %.6f", out3 / N);
    free(w);
}
END_TEST

static double
corr_plain(const double *a, const double *b, size_t n)
{
    /* zero-mean, unit-variance inputs: sum ab / n is the correlation */
    return ts_dot(a, b, n) / (double)n;
}

START_TEST(test_noise_independence)
{
    /* members, seeds, and neighbouring samples (the cosine and sine of one
     * Box-Muller pair, and the next pair) uncorrelated: |rho| < 5 / sqrt(N) */
    const size_t n = NN / 2;
    double *a = malloc(n * sizeof(double)), *b = malloc(n * sizeof(double));
    const double lim = 5 / sqrt((double)n);
    emd_noise_f64(7, 0, a, n);
    emd_noise_f64(7, 1, b, n);
    ck_assert_msg(fabs(corr_plain(a, b, n)) < lim, "members 0/1: %g", corr_plain(a, b, n));
    emd_noise_f64(8, 0, b, n);
    ck_assert_msg(fabs(corr_plain(a, b, n)) < lim, "seeds 7/8: %g", corr_plain(a, b, n));
    emd_noise_f64(7, 0x7fffffffu, b, n);
    ck_assert_msg(fabs(corr_plain(a, b, n)) < lim, "members 0/2^31-1");
    for (size_t lag = 1; lag <= 3; lag++) {
        double s = ts_dot(a, a + lag, n - lag) / (double)(n - lag);
        ck_assert_msg(fabs(s) < lim, "lag %zu: %g", lag, s);
    }
    /* even (cosine) and odd (sine) samples of the pairs */
    double c = 0;
    for (size_t i = 0; i + 1 < n; i += 2)
        c += a[i] * a[i + 1];
    c /= (double)(n / 2);
    ck_assert_msg(fabs(c) < 5 / sqrt((double)(n / 2)), "cos/sin of a pair: %g", c);
    free(a);
    free(b);
}
END_TEST

START_TEST(test_noise_pure_function)
{
    /* a function of (seed, member, index) only: repeatable, prefix-stable,
     * odd lengths are prefixes too; distinct members differ */
    const size_t n = 4097;
    double *a = malloc(n * sizeof(double)), *b = malloc(n * sizeof(double));
    emd_noise_f64(99, 3, a, n);
    emd_noise_f64(99, 3, b, n);
    ck_assert_int_eq(memcmp(a, b, n * sizeof(double)), 0);
    for (size_t m = 1; m < 40; m += 7) {
        emd_noise_f64(99, 3, b, m);
        ck_assert_int_eq(memcmp(a, b, m * sizeof(double)), 0);
    }
    emd_noise_f64(99, 4, b, n);
    size_t same = 0;
    for (size_t i = 0; i < n; i++)
        same += a[i] == b[i];
    ck_assert_uint_eq(same, 0);
    float *f = malloc(n * sizeof(float)), *g = malloc(n * sizeof(float));
    emd_noise_f32(99, 3, f, n);
    emd_noise_f32(99, 3, g, n);
    ck_assert_int_eq(memcmp(f, g, n * sizeof(float)), 0);
    emd_noise_f64(99, 3, NULL, n); /* no-op */
    emd_noise_f32(99, 3, NULL, n);
    /* the specification (docs/libemd.md, "Ensembles"), evaluated with libm:
     * sample 2p and 2p + 1 of member m from splitmix64 outputs */
    for (uint32_t m = 0; m < 3; m++) {
        emd_noise_f64(0xC0FFEEull, m * 1000u, a, 64);
        for (size_t p = 0; p < 32; p++) {
            ts_rng r = ts_seed(0xC0FFEEull + (((uint64_t)(m * 1000u) << 33) | ((uint64_t)p << 1)) *
                                                 0x9e3779b97f4a7c15ull);
            uint64_t h0 = ts_next(&r), h1 = ts_next(&r);
            double u1 = (double)((h0 >> 11) | 1) * 0x1p-53, u2 = (double)(h1 >> 11) * 0x1p-53;
            double rad = sqrt(-2 * log(u1));
            double g0 = rad * cos(2 * M_PI * u2), g1 = rad * sin(2 * M_PI * u2);
            ck_assert_msg(fabs(a[2 * p] - g0) <= 4e-15 * fmax(1, rad), "m %u p %zu: %.17g / %.17g",
                          m, p, a[2 * p], g0);
            ck_assert_msg(fabs(a[2 * p + 1] - g1) <= 4e-15 * fmax(1, rad), "m %u p %zu (sin)", m,
                          p);
        }
    }
    free(a);
    free(b);
    free(f);
    free(g);
}
END_TEST

START_TEST(test_noise_f32_close_to_f64)
{
    /* the f32 noise is the same formula in float, from the same uniforms
     * rounded to float: within 1e-6 of f64 relative to the pair's radius
     * sqrt(-2 ln u1) (>= 1: the float result itself has ulp 5e-7 at |g| = 4) */
    const size_t n = NN / 4;
    double *a = malloc(n * sizeof(double));
    float *f = malloc(n * sizeof(float));
    double worst = 0;
    for (uint32_t m = 0; m < 4; m++) {
        emd_noise_f64(2024, m, a, n);
        emd_noise_f32(2024, m, f, n);
        for (size_t i = 0; i + 1 < n; i += 2) {
            double rad = fmax(1, hypot(a[i], a[i + 1]));
            worst = fmax(worst, fabs((double)f[i] - a[i]) / rad);
            worst = fmax(worst, fabs((double)f[i + 1] - a[i + 1]) / rad);
        }
    }
    REPORT("noise f32 vs f64: max |f32 - f64| / max(1, radius) = %.2e", worst);
    ck_assert_msg(worst < 1e-6, "max |f32 - f64| / max(1, radius) = %g", worst);
    free(a);
    free(f);
}
END_TEST

/* ---------------------------------------------------------------- options */

START_TEST(test_ens_opts_and_rows)
{
    emd_ens_opts e;
    emd_ens_opts_init(&e);
    ck_assert_uint_eq(e.size, sizeof(emd_ens_opts));
    ck_assert_int_eq(e.method, EMD_ENS_EEMD);
    ck_assert_uint_eq(e.members, 100);
    ck_assert_uint_eq(e.rows, 0);
    ck_assert_double_eq(e.noise, 0.2);
    ck_assert_int_eq(emd_ens_opts_check(&e), EMD_OK);
    emd_ens_opts_init(NULL); /* no-op */
    ck_assert_int_eq(emd_ens_opts_check(NULL), EMD_EINVAL);
    /* rows: floor(log2 n) */
    ck_assert_uint_eq(emd_ens_rows(4, &e), 2);
    ck_assert_uint_eq(emd_ens_rows(7, &e), 2);
    ck_assert_uint_eq(emd_ens_rows(8, &e), 3);
    ck_assert_uint_eq(emd_ens_rows(1000, &e), 9);
    ck_assert_uint_eq(emd_ens_rows(1024, &e), 10);
    ck_assert_uint_eq(emd_ens_rows(10000, &e), 13);
    ck_assert_uint_eq(emd_ens_rows(3, &e), 0);
    ck_assert_uint_eq(emd_ens_rows(100, NULL), 0);
    e.rows = 5;
    ck_assert_uint_eq(emd_ens_rows(1000, &e), 5);
    e.rows = 2;
    ck_assert_uint_eq(emd_ens_rows(1000, &e), 2);
    /* bad values */
#define BAD(stmt)                                                       \
    do {                                                                \
        emd_ens_opts_init(&e);                                          \
        stmt;                                                           \
        ck_assert_int_eq(emd_ens_opts_check(&e), EMD_EINVAL);           \
        ck_assert_uint_eq(emd_ens_rows(1000, &e), 0);                   \
        emd_opts o = ts_preset(EMD_PRESET_EEMD);                        \
        ck_assert_uint_eq(emd_ens_workspace_size_f64(1000, &o, &e), 0); \
        ck_assert_uint_eq(emd_ens_workspace_size_f32(1000, &o, &e), 0); \
    } while (0)
    BAD(e.members = 0);
    BAD(e.members = 0x80000001u);
    BAD(e.rows = 1);
    BAD(e.noise = -0.1);
    BAD(e.noise = NAN);
    BAD(e.noise = INFINITY);
    BAD(e.method = 2);
    BAD(e.method = -1);
    BAD(e.size = 2);
#undef BAD
    emd_ens_opts_init(&e);
    e.members = 0x80000000u; /* 2^31: the largest */
    ck_assert_int_eq(emd_ens_opts_check(&e), EMD_OK);
    /* append-only: a caller whose struct ends before `noise` gets 0.2 */
    emd_ens_opts_init(&e);
    e.size = (uint32_t)offsetof(emd_ens_opts, noise);
    e.noise = -5;
    ck_assert_int_eq(emd_ens_opts_check(&e), EMD_OK);
    /* invalid inner options */
    emd_ens_opts_init(&e);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    o.mirror_n = 0;
    ck_assert_uint_eq(emd_ens_workspace_size_f64(1000, &o, &e), 0);
    ck_assert_uint_eq(emd_ens_workspace_size_f64(1000, NULL, &e), 0);
    ck_assert_uint_eq(emd_ens_workspace_size_f64(3, &o, &e), 0);
}
END_TEST

START_TEST(test_workspace_independent_of_members)
{
    /* O(n) memory: the size depends on n and the inner options only */
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    for (int32_t meth = 0; meth < 2; meth++) {
        emd_ens_opts e1 = ens_opts(meth, 1, 0.2, 0), e2 = ens_opts(meth, 1000, 0.2, 0);
        e2.rows = 40;
        for (size_t n = 4; n <= 100000; n *= 5) {
            size_t a = emd_ens_workspace_size_f64(n, &o, &e1);
            ck_assert_uint_gt(a, 0);
            ck_assert_uint_eq(a, emd_ens_workspace_size_f64(n, &o, &e2));
            ck_assert_uint_eq(emd_ens_workspace_size_f32(n, &o, &e1),
                              emd_ens_workspace_size_f32(n, &o, &e2));
        }
    }
    /* the inner workspace plus two vectors: <= 8.1 reals per sample for
     * EMD_PRESET_EEMD at n = 1e5 */
    emd_ens_opts e = ens_opts(EMD_ENS_CEEMDAN, 100, 0.2, 0);
    size_t n = 100000;
    double r = (double)emd_ens_workspace_size_f64(n, &o, &e) / (double)(n * sizeof(double));
    ck_assert_msg(r <= 8.1, "%.3f reals per sample", r);
    ck_assert_uint_ge(emd_ens_workspace_size_f64(n, &o, &e),
                      emd_workspace_size_f64(n, &o) + 2 * n * sizeof(double));
}
END_TEST

/* ---------------------------------------------------------------- EEMD */

/* EMD of x with max_imfs = M - 1 laid out as the ensemble rows (zero rows,
 * residue last) */
static double *
emd_rows64(const double *x, size_t n, emd_opts o, size_t M)
{
    o.max_imfs = (uint32_t)(M - 1);
    size_t sz = emd_workspace_size_f64(n, &o);
    void *mem = ws_alloc(sz);
    emd_f64 *st;
    ck_assert_int_eq(emd_init_f64(&st, mem, sz, n, &o), EMD_OK);
    double *tmp = malloc(M * n * sizeof(double)), *rows = calloc(M * n, sizeof(double));
    size_t nr = M;
    ck_assert_int_ge(emd_decompose_f64(st, x, tmp, n, &nr, NULL), 0);
    memcpy(rows, tmp, (nr - 1) * n * sizeof(double));
    memcpy(rows + (M - 1) * n, tmp + (nr - 1) * n, n * sizeof(double));
    free(tmp);
    free(mem);
    return rows;
}

static float *
emd_rows32(const float *x, size_t n, emd_opts o, size_t M)
{
    o.max_imfs = (uint32_t)(M - 1);
    size_t sz = emd_workspace_size_f32(n, &o);
    void *mem = ws_alloc(sz);
    emd_f32 *st;
    ck_assert_int_eq(emd_init_f32(&st, mem, sz, n, &o), EMD_OK);
    float *tmp = malloc(M * n * sizeof(float)), *rows = calloc(M * n, sizeof(float));
    size_t nr = M;
    ck_assert_int_ge(emd_decompose_f32(st, x, tmp, n, &nr, NULL), 0);
    memcpy(rows, tmp, (nr - 1) * n * sizeof(float));
    memcpy(rows + (M - 1) * n, tmp + (nr - 1) * n, n * sizeof(float));
    free(tmp);
    free(mem);
    return rows;
}

START_TEST(test_eemd_one_member_no_noise_is_emd)
{
    /* one member, noise 0: EMD with max_imfs = M - 1, bit for bit, for
     * several inner option sets, both real types, explicit and default M */
    const int32_t presets[] = {EMD_PRESET_EEMD, EMD_PRESET_EMD, EMD_PRESET_PYEMD,
                               EMD_PRESET_IEMD_EFM};
    const size_t n = 1000;
    double *xs[2] = {sines(n), gnoise(n, 5)};
    for (int s = 0; s < 2; s++)
        for (size_t p = 0; p < 4; p++)
            for (uint32_t rows = 0; rows <= 4; rows += 4) {
                emd_opts o = ts_preset(presets[p]);
                emd_ens_opts e = ens_opts(EMD_ENS_EEMD, 1, 0.0, 77);
                e.rows = rows;
                size_t M;
                double *a = dec64(xs[s], n, &o, &e, &M);
                double *b = emd_rows64(xs[s], n, o, M);
                ck_assert_msg(memcmp(a, b, M * n * sizeof(double)) == 0,
                              "f64 signal %d preset %d rows %u", s, presets[p], rows);
                float *xf = to_f32(xs[s], n);
                float *af = dec32(xf, n, &o, &e, &M);
                float *bf = emd_rows32(xf, n, o, M);
                ck_assert_msg(memcmp(af, bf, M * n * sizeof(float)) == 0,
                              "f32 signal %d preset %d rows %u", s, presets[p], rows);
                free(a);
                free(b);
                free(af);
                free(bf);
                free(xf);
            }
    free(xs[0]);
    free(xs[1]);
}
END_TEST

START_TEST(test_eemd_member_sums)
{
    /* emd_ens_decompose = (member-order sum of emd_eemd_member rows) /
     * members, bit for bit, also when the members are computed in reverse
     * order (what a threaded driver does); each member's rows add up to
     * x + noise std(x) w_i */
    const size_t n = 700, K = 8;
    double *x = sines(n);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_EEMD, (uint32_t)K, 0.3, 4242);
    size_t M;
    double *ref = dec64(x, n, &o, &e, &M);
    void *mem;
    emd_ens_f64 *st = ens64(n, &o, &e, &mem);
    double *mr = malloc(K * M * n * sizeof(double));
    double *w = malloc(n * sizeof(double));
    const double a = 0.3 * pstd(x, n);
    for (size_t i = K; i-- > 0;) { /* reverse order */
        double *r = mr + i * M * n;
        ck_assert_int_eq(emd_eemd_member_f64(st, x, (uint32_t)i, r, n), EMD_OK);
        emd_noise_f64(4242, (uint32_t)i, w, n);
        double err = 0;
        for (size_t t = 0; t < n; t++) {
            double s = 0;
            for (size_t k = 0; k < M; k++)
                s += r[k * n + t];
            err = fmax(err, fabs(s - (x[t] + a * w[t])));
        }
        ck_assert_msg(err < 1e-12, "member %zu: rows - y = %g", i, err);
    }
    double *acc = malloc(M * n * sizeof(double));
    memcpy(acc, mr, M * n * sizeof(double));
    for (size_t i = 1; i < K; i++)
        for (size_t j = 0; j < M * n; j++)
            acc[j] += mr[i * M * n + j];
    for (size_t j = 0; j < M * n; j++)
        acc[j] /= (double)K;
    ck_assert_int_eq(memcmp(acc, ref, M * n * sizeof(double)), 0);
    /* leading dimension > n: same values, padding untouched */
    size_t ld = n + 3;
    double *pad = malloc(M * ld * sizeof(double));
    for (size_t j = 0; j < M * ld; j++)
        pad[j] = -7.0;
    size_t nr = M + 2;
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, pad, ld, &nr), EMD_OK);
    ck_assert_uint_eq(nr, M);
    for (size_t k = 0; k < M; k++) {
        ck_assert_int_eq(memcmp(pad + k * ld, ref + k * n, n * sizeof(double)), 0);
        for (size_t t = n; t < ld; t++)
            ck_assert_double_eq(pad[k * ld + t], -7.0);
    }
    free(pad);
    free(acc);
    free(w);
    free(mr);
    free(mem);
    free(ref);
    free(x);
}
END_TEST

START_TEST(test_eemd_residual_noise)
{
    /* the rows of the mean add up to x + a mean_i(w_i), a = noise std(x):
     * exactly that (to rounding), and its RMS is within (0.5, 2) of the
     * expected a / sqrt(members) */
    const size_t n = 1000;
    const uint32_t K = 50;
    double *x = sines(n);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_EEMD, K, 0.2, 31);
    size_t M;
    double *rows = dec64(x, n, &o, &e, &M);
    double *w = malloc(n * sizeof(double)), *mw = calloc(n, sizeof(double));
    for (uint32_t i = 0; i < K; i++) {
        emd_noise_f64(31, i, w, n);
        for (size_t t = 0; t < n; t++)
            mw[t] += w[t] / K;
    }
    const double a = 0.2 * pstd(x, n);
    double ss = 0, err = 0;
    for (size_t t = 0; t < n; t++) {
        double s = 0;
        for (size_t k = 0; k < M; k++)
            s += rows[k * n + t];
        ss += (s - x[t]) * (s - x[t]);
        err = fmax(err, fabs(s - x[t] - a * mw[t]));
    }
    double rms = sqrt(ss / (double)n), expect = a / sqrt((double)K);
    REPORT("EEMD 50 members: RMS(rows - x) / (noise std(x) / sqrt(50)) = %.3f, "
           "|rows - x - a mean(w)| = %.1e",
           rms / expect, err);
    ck_assert_msg(err < 1e-12, "rows - x - a mean(w) = %g", err);
    ck_assert_msg(rms > 0.5 * expect && rms < 2 * expect, "RMS %g, expected %g", rms, expect);
    free(w);
    free(mw);
    free(rows);
    free(x);
}
END_TEST

/* x = sin(2 pi 25 t) + 0.5 sin(2 pi 6 t), n = 1000: periods 40 and 167
 * samples, each near the middle of one dyadic band of the ensembles */
static void
two_tones(size_t n, double *x, double *dom, double *weak)
{
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / (double)n;
        dom[i] = sin(2 * M_PI * 25 * t);
        weak[i] = 0.5 * sin(2 * M_PI * 6 * t);
        x[i] = dom[i] + weak[i];
    }
}

/* row of most energy among the IMF rows; its |corr| with s and its energy
 * over the energy of s */
static size_t
top_row(const double *rows, size_t M, size_t n, const double *s, double *rho, double *share)
{
    size_t best = 0;
    double be = -1;
    for (size_t k = 0; k + 1 < M; k++) {
        double en = ts_dot(rows + k * n, rows + k * n, n);
        if (en > be) {
            be = en;
            best = k;
        }
    }
    *rho = fabs(ts_corr(rows + best * n, s, n));
    *share = be / ts_dot(s, s, n);
    return best;
}

START_TEST(test_eemd_two_tones)
{
    /* 100 members, noise 0.2: the IMF of most energy is the dominant tone
     * (|rho| > 0.99, >= 75 % of its energy), and the weak tone has an IMF of
     * its own further down (|rho| > 0.9) */
    const size_t n = 1000;
    double *x = malloc(n * sizeof(double)), *d = malloc(n * sizeof(double)),
           *wk = malloc(n * sizeof(double));
    two_tones(n, x, d, wk);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_EEMD, 100, 0.2, 1);
    size_t M;
    double *rows = dec64(x, n, &o, &e, &M);
    double rho, share;
    size_t k = top_row(rows, M, n, d, &rho, &share);
    REPORT("EEMD two tones: IMF %zu rho %.4f energy %.3f", k + 1, rho, share);
    ck_assert_msg(rho > 0.99 && share > 0.75, "IMF %zu: rho %.4f, energy %.3f", k + 1, rho, share);
    double best = 0;
    size_t kb = 0;
    for (size_t j = k + 1; j + 1 < M; j++) {
        double r = fabs(ts_corr(rows + j * n, wk, n));
        if (r > best) {
            best = r;
            kb = j;
        }
    }
    REPORT("EEMD two tones: weak tone IMF %zu rho %.4f", kb + 1, best);
    ck_assert_msg(best > 0.9, "weak tone: best IMF %zu rho %.4f", kb + 1, best);
    /* the same in f32 */
    float *xf = to_f32(x, n);
    float *rf = dec32(xf, n, &o, &e, &M);
    double *rd = malloc(M * n * sizeof(double));
    for (size_t j = 0; j < M * n; j++)
        rd[j] = (double)rf[j];
    size_t k32 = top_row(rd, M, n, d, &rho, &share);
    ck_assert_uint_eq(k32, k);
    ck_assert_msg(rho > 0.99 && share > 0.75, "f32: rho %.4f, energy %.3f", rho, share);
    /* and close to f64: the noise agrees to 1e-6, the sifting amplifies it
     * little for a well-conditioned signal */
    double emax = 0;
    for (size_t j = 0; j < M * n; j++)
        emax = fmax(emax, fabs(rd[j] - rows[j]));
    REPORT("EEMD two tones: f32 IMF %zu rho %.4f, max |f32 - f64| = %.2e", k32 + 1, rho, emax);
    ck_assert_msg(emax < 1e-3, "max |f32 - f64| = %g", emax);
    free(rd);
    free(rf);
    free(xf);
    free(rows);
    free(x);
    free(d);
    free(wk);
}
END_TEST

/* ---------------------------------------------------------------- CEEMDAN */

START_TEST(test_ceemdan_reconstruction)
{
    /* the rows add up to x: <= 1e-12 relative in f64, <= 1e-5 in f32 */
    const size_t n = 1000;
    double *xs[2] = {sines(n), gnoise(n, 11)};
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_CEEMDAN, 20, 0.2, 3);
    for (int s = 0; s < 2; s++) {
        size_t M;
        double *rows = dec64(xs[s], n, &o, &e, &M);
        double re = recon64(rows, M, xs[s], n);
        REPORT("CEEMDAN 20 members signal %d: reconstruction f64 %.1e", s, re);
        ck_assert_msg(re <= 1e-12, "f64 signal %d: %g", s, re);
        size_t nz = 0; /* it is a decomposition: several non-zero modes */
        for (size_t k = 0; k + 1 < M; k++)
            nz += ts_dot(rows + k * n, rows + k * n, n) > 0;
        ck_assert_uint_ge(nz, 4);
        float *xf = to_f32(xs[s], n);
        float *rf = dec32(xf, n, &o, &e, &M);
        double re32 = recon32(rf, M, xf, n);
        REPORT("CEEMDAN 20 members signal %d: reconstruction f32 %.1e", s, re32);
        ck_assert_msg(re32 <= 1e-5, "f32 signal %d: %g", s, re32);
        free(rf);
        free(xf);
        free(rows);
        free(xs[s]);
    }
}
END_TEST

START_TEST(test_ceemdan_one_member_no_noise)
{
    /* one member, noise 0: stage k is IMF1 of the residue, the residue
     * update is EMD's; the first IMF equals EMD's bit for bit, and (measured
     * here) so do all later ones for the envelope-mean presets: the inner
     * EMD restarted on the residue sifts exactly as EMD continues */
    const int32_t presets[] = {EMD_PRESET_EEMD, EMD_PRESET_EMD, EMD_PRESET_PYEMD};
    const size_t n = 1000;
    double *xs[2] = {sines(n), gnoise(n, 5)};
    for (int s = 0; s < 2; s++)
        for (size_t p = 0; p < 3; p++) {
            emd_opts o = ts_preset(presets[p]);
            emd_ens_opts e = ens_opts(EMD_ENS_CEEMDAN, 1, 0.0, 0);
            size_t M;
            double *a = dec64(xs[s], n, &o, &e, &M);
            double *b = emd_rows64(xs[s], n, o, M);
            ck_assert_msg(memcmp(a, b, n * sizeof(double)) == 0, "IMF 1, signal %d preset %d", s,
                          presets[p]);
            ck_assert_msg(memcmp(a, b, M * n * sizeof(double)) == 0,
                          "all rows, signal %d preset %d", s, presets[p]);
            float *xf = to_f32(xs[s], n);
            float *af = dec32(xf, n, &o, &e, &M);
            float *bf = emd_rows32(xf, n, o, M);
            ck_assert_msg(memcmp(af, bf, n * sizeof(float)) == 0, "f32 IMF 1, signal %d preset %d",
                          s, presets[p]);
            free(a);
            free(b);
            free(af);
            free(bf);
            free(xf);
        }
    free(xs[0]);
    free(xs[1]);
}
END_TEST

START_TEST(test_ceemdan_manual_loop)
{
    /* emd_ens_decompose (CEEMDAN) = the loop over emd_ceemdan_more /
     * emd_ceemdan_member with member-order sums, bit for bit, also with the
     * members of each stage computed in reverse order */
    const size_t n = 600;
    const uint32_t K = 6;
    double *x = sines(n);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_CEEMDAN, K, 0.25, 99);
    size_t M;
    double *ref = dec64(x, n, &o, &e, &M);
    void *mem;
    emd_ens_f64 *st = ens64(n, &o, &e, &mem);
    double *rows = calloc(M * n, sizeof(double)), *r = malloc(n * sizeof(double));
    double *d = malloc(K * n * sizeof(double));
    memcpy(r, x, n * sizeof(double));
    size_t stages = 0;
    for (uint32_t k = 0; k + 1 < M; k++) {
        int more = emd_ceemdan_more_f64(st, x, r);
        ck_assert_int_ge(more, 0);
        if (!more)
            break;
        for (uint32_t i = K; i-- > 0;)
            ck_assert_int_eq(emd_ceemdan_member_f64(st, r, k, i, d + i * n), EMD_OK);
        double *row = rows + k * n;
        memcpy(row, d, n * sizeof(double));
        for (uint32_t i = 1; i < K; i++)
            for (size_t t = 0; t < n; t++)
                row[t] += d[i * n + t];
        for (size_t t = 0; t < n; t++) {
            row[t] /= (double)K;
            r[t] -= row[t];
        }
        stages++;
    }
    memcpy(rows + (M - 1) * n, r, n * sizeof(double));
    ck_assert_uint_ge(stages, 4);
    ck_assert_int_eq(memcmp(rows, ref, M * n * sizeof(double)), 0);
    free(d);
    free(r);
    free(rows);
    free(mem);
    free(ref);
    free(x);
}
END_TEST

START_TEST(test_ceemdan_more)
{
    const size_t n = 256;
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_CEEMDAN, 4, 0.2, 0);
    void *mem;
    emd_ens_f64 *st = ens64(n, &o, &e, &mem);
    double *x = sines(n), *r = malloc(n * sizeof(double));
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, x), 1);
    for (size_t i = 0; i < n; i++)
        r[i] = (double)i * (double)i; /* monotone: no extrema */
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, r), 0);
    for (size_t i = 0; i < n; i++)
        r[i] = sin(2 * M_PI * (double)i / 300.0); /* one maximum, one minimum */
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, r), 0);
    for (size_t i = 0; i < n; i++)
        r[i] = sin(2 * M_PI * (double)i / 200.0); /* max, min, max: 3 */
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, r), 1);
    for (size_t i = 0; i < n; i++)
        r[i] = 1e-11 * x[i]; /* negligible: <= residue_tol max|x| */
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, r), 0);
    free(r);
    free(x);
    free(mem);
}
END_TEST

START_TEST(test_ceemdan_two_tones)
{
    /* as for EEMD: the IMF of most energy is the dominant tone */
    const size_t n = 1000;
    double *x = malloc(n * sizeof(double)), *d = malloc(n * sizeof(double)),
           *wk = malloc(n * sizeof(double));
    two_tones(n, x, d, wk);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_CEEMDAN, 50, 0.2, 1);
    size_t M;
    double *rows = dec64(x, n, &o, &e, &M);
    double rho, share;
    size_t k = top_row(rows, M, n, d, &rho, &share);
    REPORT("CEEMDAN two tones: IMF %zu rho %.4f energy %.3f", k + 1, rho, share);
    ck_assert_msg(rho > 0.99 && share > 0.6, "IMF %zu: rho %.4f, energy %.3f", k + 1, rho, share);
    free(rows);
    free(x);
    free(d);
    free(wk);
}
END_TEST

START_TEST(test_relocatable)
{
    /* the workspace holds offsets only: moved with memcpy between member
     * calls, it continues with identical results */
    const size_t n = 500;
    double *x = sines(n);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    for (int32_t meth = 0; meth < 2; meth++) {
        emd_ens_opts e = ens_opts(meth, 3, 0.2, 5);
        size_t M;
        double *ref = dec64(x, n, &o, &e, &M);
        size_t sz = emd_ens_workspace_size_f64(n, &o, &e);
        void *m1 = ws_alloc(sz), *m2 = ws_alloc(sz);
        emd_ens_f64 *st;
        ck_assert_int_eq(emd_ens_init_f64(&st, m1, sz, n, &o, &e), EMD_OK);
        ck_assert_ptr_eq(st, m1);
        double *r1 = malloc(M * n * sizeof(double));
        ck_assert_int_eq(emd_eemd_member_f64(st, x, 0, r1, n), EMD_OK);
        memcpy(m2, m1, sz);
        memset(m1, 0xA5, sz);
        st = (emd_ens_f64 *)m2; /* the handle is the start of the memory */
        size_t nr = M;
        double *r2 = malloc(M * n * sizeof(double));
        ck_assert_int_eq(emd_ens_decompose_f64(st, x, r2, n, &nr), EMD_OK);
        ck_assert_int_eq(memcmp(r2, ref, M * n * sizeof(double)), 0);
        /* the scribbled old block is no workspace any more */
        ck_assert_int_eq(emd_ens_decompose_f64((emd_ens_f64 *)m1, x, r2, n, &nr), EMD_ESTATE);
        free(r1);
        free(r2);
        free(m1);
        free(m2);
        free(ref);
    }
    free(x);
}
END_TEST

/* ---------------------------------------------------------------- errors */

START_TEST(test_errors)
{
    const size_t n = 200;
    double *x = sines(n);
    emd_opts o = ts_preset(EMD_PRESET_EEMD);
    emd_ens_opts e = ens_opts(EMD_ENS_CEEMDAN, 3, 0.2, 0);
    size_t sz = emd_ens_workspace_size_f64(n, &o, &e), M = emd_ens_rows(n, &e);
    unsigned char *raw = ws_alloc(sz + 64);
    emd_ens_f64 *st = NULL;
    /* init */
    ck_assert_int_eq(emd_ens_init_f64(NULL, raw, sz, n, &o, &e), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_init_f64(&st, NULL, sz, n, &o, &e), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_init_f64(&st, raw, sz, n, NULL, &e), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_init_f64(&st, raw, sz, n, &o, NULL), EMD_EINVAL);
    emd_ens_opts bad = e;
    bad.members = 0;
    ck_assert_int_eq(emd_ens_init_f64(&st, raw, sz, n, &o, &bad), EMD_EINVAL);
    emd_opts obad = o;
    obad.stop = 9;
    ck_assert_int_eq(emd_ens_init_f64(&st, raw, sz, n, &obad, &e), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_init_f64(&st, raw, sz, 3, &o, &e), EMD_ESHORT);
    memset(raw, 0x5A, sz);
    ck_assert_int_eq(emd_ens_init_f64(&st, raw, sz - 1, n, &o, &e), EMD_ESPACE);
    ck_assert_int_eq(emd_ens_init_f64(&st, raw + 4, sz, n, &o, &e), EMD_EALIGN);
    for (size_t i = 0; i < sz; i++) /* nothing written by the failed calls */
        ck_assert_uint_eq(raw[i], 0x5A);
    ck_assert_ptr_null(st);
    ck_assert_int_eq(emd_ens_init_f64(&st, raw, sz, n, &o, &e), EMD_OK);
    /* f32: n > 2^24 has no workspace */
    ck_assert_uint_eq(emd_ens_workspace_size_f32(((size_t)1 << 24) + 1, &o, &e), 0);
    /* decompose */
    double *rows = malloc((M + 1) * (n + 1) * sizeof(double));
    size_t nr = M;
    ck_assert_int_eq(emd_ens_decompose_f64(NULL, x, rows, n, &nr), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_decompose_f64(st, NULL, rows, n, &nr), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, NULL, n, &nr), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n - 1, &nr), EMD_EINVAL);
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, SIZE_MAX / 2, &nr), EMD_EINVAL);
    nr = M - 1;
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n, &nr), EMD_ESPACE);
    ck_assert_uint_eq(nr, M - 1);
    nr = M;
    x[17] = NAN;
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n, &nr), EMD_ENONFINITE);
    ck_assert_int_eq(emd_eemd_member_f64(st, x, 0, rows, n), EMD_ENONFINITE);
    ck_assert_int_eq(emd_ceemdan_member_f64(st, x, 0, 0, rows), EMD_ENONFINITE);
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, rows), EMD_ENONFINITE);
    x[17] = INFINITY;
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n, &nr), EMD_ENONFINITE);
    x[17] = 0.5;
    /* building blocks */
    ck_assert_int_eq(emd_eemd_member_f64(st, x, 3, rows, n), EMD_EINVAL); /* member >= members */
    ck_assert_int_eq(emd_eemd_member_f64(st, x, 0, rows, n - 1), EMD_EINVAL);
    ck_assert_int_eq(emd_eemd_member_f64(st, NULL, 0, rows, n), EMD_EINVAL);
    ck_assert_int_eq(emd_eemd_member_f64(st, x, 0, NULL, n), EMD_EINVAL);
    ck_assert_int_eq(emd_ceemdan_member_f64(st, x, (uint32_t)(M - 2), 0, rows), EMD_OK);
    ck_assert_int_eq(emd_ceemdan_member_f64(st, x, (uint32_t)(M - 1), 0, rows), EMD_EINVAL);
    ck_assert_int_eq(emd_ceemdan_member_f64(st, x, 0, 3, rows), EMD_EINVAL);
    ck_assert_int_eq(emd_ceemdan_member_f64(st, NULL, 0, 0, rows), EMD_EINVAL);
    ck_assert_int_eq(emd_ceemdan_member_f64(st, x, 0, 0, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_ceemdan_more_f64(st, NULL, x), EMD_EINVAL);
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, NULL), EMD_EINVAL);
    ck_assert_int_eq(emd_ceemdan_more_f64(NULL, x, x), EMD_EINVAL);
    /* misaligned and corrupt handles */
    ck_assert_int_eq(emd_ens_decompose_f64((emd_ens_f64 *)(void *)(raw + 4), x, rows, n, &nr),
                     EMD_EALIGN);
    ck_assert_int_eq(emd_ceemdan_more_f64((const emd_ens_f64 *)(void *)(raw + 4), x, x),
                     EMD_EALIGN);
    raw[0] ^= 1;
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n, &nr), EMD_ESTATE);
    ck_assert_int_eq(emd_eemd_member_f64(st, x, 0, rows, n), EMD_ESTATE);
    ck_assert_int_eq(emd_ceemdan_member_f64(st, x, 0, 0, rows), EMD_ESTATE);
    ck_assert_int_eq(emd_ceemdan_more_f64(st, x, x), EMD_ESTATE);
    raw[0] ^= 1;
    ck_assert_int_eq(emd_ens_decompose_f64(st, x, rows, n, &nr), EMD_OK);
    /* an f32 workspace is no f64 one */
    void *m32;
    emd_ens_f32 *s32 = ens32(n, &o, &e, &m32);
    ck_assert_int_eq(emd_ens_decompose_f64((emd_ens_f64 *)(void *)s32, x, rows, n, &nr),
                     EMD_ESTATE);
    float *xf = to_f32(x, n), *rf = malloc(M * n * sizeof(float));
    xf[3] = NAN;
    nr = M;
    ck_assert_int_eq(emd_ens_decompose_f32(s32, xf, rf, n, &nr), EMD_ENONFINITE);
    nr = 1;
    ck_assert_int_eq(emd_ens_decompose_f32(s32, xf, rf, n, &nr), EMD_ESPACE);
    free(xf);
    free(rf);
    free(m32);
    free(rows);
    free(raw);
    free(x);
}
END_TEST

START_TEST(test_constant_and_short)
{
    /* a constant signal: no noise scale (std 0), every IMF row 0, the
     * residue is x; n = EMD_MIN_SAMPLES works */
    for (int32_t meth = 0; meth < 2; meth++) {
        const size_t n = 64;
        double *x = malloc(n * sizeof(double));
        for (size_t i = 0; i < n; i++)
            x[i] = 3.25;
        emd_opts o = ts_preset(EMD_PRESET_EEMD);
        emd_ens_opts e = ens_opts(meth, 5, 0.2, 0);
        size_t M;
        double *rows = dec64(x, n, &o, &e, &M);
        for (size_t k = 0; k + 1 < M; k++)
            for (size_t i = 0; i < n; i++)
                ck_assert_double_eq(rows[k * n + i], 0.0);
        for (size_t i = 0; i < n; i++)
            ck_assert_double_eq(rows[(M - 1) * n + i], 3.25);
        free(rows);
        double y[4] = {0, 1, -1, 0.5};
        rows = dec64(y, 4, &o, &e, &M);
        ck_assert_uint_eq(M, 2);
        ck_assert_double_lt(recon64(rows, M, y, 4), meth == 1 ? 1e-15 : 1.0);
        free(rows);
        free(x);
    }
}
END_TEST

/* ------------------------------------------------------- PyEMD golden */

/* data/golden/emd/ens_pyemd_<case>.csv (data/gen/ens_pyemd_golden.py):
 * comment lines '# key: value' (n, members, noise, seed, rows), a header,
 * then the columns x, w0 (our noise of member 0, evaluated by the generator
 * in numpy from the specification) and the M rows of the mean of PyEMD's
 * EMD on x + noise std(x) w_i, laid out as ours */
typedef struct golden {
    size_t n, cols;
    uint32_t members;
    double noise;
    uint64_t seed;
    double *v; /* n x cols, row-major */
} golden;

static int
golden_read(const char *path, golden *g)
{
    memset(g, 0, sizeof *g);
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return 0;
    char line[65536];
    size_t cap = 0, rows = 0;
    while (fgets(line, sizeof line, f) != NULL) {
        if (line[0] == '#') {
            unsigned long long u;
            double d;
            if (sscanf(line, "# members: %llu", &u) == 1)
                g->members = (uint32_t)u;
            else if (sscanf(line, "# seed: %llu", &u) == 1)
                g->seed = u;
            else if (sscanf(line, "# noise: %lf", &d) == 1)
                g->noise = d;
            continue;
        }
        if (g->cols == 0) { /* the header line */
            g->cols = 1;
            for (const char *p = line; *p; p++)
                g->cols += *p == ',';
            continue;
        }
        if (rows == cap) {
            cap = cap ? 2 * cap : 1024;
            g->v = realloc(g->v, cap * g->cols * sizeof(double));
        }
        char *p = line;
        for (size_t c = 0; c < g->cols; c++) {
            g->v[rows * g->cols + c] = strtod(p, &p);
            if (*p == ',')
                p++;
        }
        rows++;
    }
    fclose(f);
    g->n = rows;
    return rows > 0 && g->members > 0;
}

START_TEST(test_eemd_matches_pyemd_on_the_same_noise)
{
    /* EEMD with the PyEMD inner preset against the mean of PyEMD 1.10
     * EMD(FIXE=10) on x + noise std(x) w_i, w_i our noise regenerated in
     * numpy from the specification: the noise itself to 1e-13, the rows
     * to 1e-12 absolute (measured: 1.7e-15 and 1.2e-15; EMD_PRESET_PYEMD
     * reproduces PyEMD's EMD to 1e-15, the noise is libm vs emdi_*) */
    const char *cases[] = {"sines_1000", "noise_1000"};
    for (size_t c = 0; c < 2; c++) {
        char path[512];
        snprintf(path, sizeof path, "%s/golden/emd/ens_pyemd_%s.csv", VTC_DATA_DIR, cases[c]);
        golden g;
        ck_assert_msg(golden_read(path, &g), "cannot read %s", path);
        size_t n = g.n, C = g.cols;
        double *x = malloc(n * sizeof(double)), *w = malloc(n * sizeof(double));
        for (size_t i = 0; i < n; i++)
            x[i] = g.v[i * C];
        emd_noise_f64(g.seed, 0, w, n);
        for (size_t i = 0; i < n; i++)
            ck_assert_msg(fabs(w[i] - g.v[i * C + 1]) <= 1e-13,
                          "%s: noise sample %zu: %.17g vs %.17g", cases[c], i, w[i],
                          g.v[i * C + 1]);
        emd_opts o = ts_preset(EMD_PRESET_PYEMD);
        emd_ens_opts e = ens_opts(EMD_ENS_EEMD, g.members, g.noise, g.seed);
        size_t M;
        double *rows = dec64(x, n, &o, &e, &M);
        ck_assert_uint_eq(C - 2, M); /* the golden rows in our layout */
        double emax = 0;
        for (size_t k = 0; k < M; k++)
            for (size_t i = 0; i < n; i++)
                emax = fmax(emax, fabs(rows[k * n + i] - g.v[i * C + 2 + k]));
        double wmax = 0;
        for (size_t i = 0; i < n; i++)
            wmax = fmax(wmax, fabs(w[i] - g.v[i * C + 1]));
        REPORT("PyEMD %s: noise %.1e, rows %.1e", cases[c], wmax, emax);
        ck_assert_msg(emax <= 1e-12, "%s: max |libemd - PyEMD| = %g", cases[c], emax);
        free(rows);
        free(x);
        free(w);
        free(g.v);
    }
}
END_TEST

static Suite *
suite(void)
{
    Suite *s = suite_create("emd_ens");
    TCase *nz = tcase_create("noise");
    tcase_set_timeout(nz, 120);
    tcase_add_test(nz, test_noise_moments);
    tcase_add_test(nz, test_noise_independence);
    tcase_add_test(nz, test_noise_pure_function);
    tcase_add_test(nz, test_noise_f32_close_to_f64);
    suite_add_tcase(s, nz);
    TCase *core = tcase_create("core");
    tcase_set_timeout(core, 300);
    tcase_add_test(core, test_ens_opts_and_rows);
    tcase_add_test(core, test_workspace_independent_of_members);
    tcase_add_test(core, test_eemd_one_member_no_noise_is_emd);
    tcase_add_test(core, test_eemd_member_sums);
    tcase_add_test(core, test_eemd_residual_noise);
    tcase_add_test(core, test_eemd_two_tones);
    tcase_add_test(core, test_ceemdan_reconstruction);
    tcase_add_test(core, test_ceemdan_one_member_no_noise);
    tcase_add_test(core, test_ceemdan_manual_loop);
    tcase_add_test(core, test_ceemdan_more);
    tcase_add_test(core, test_ceemdan_two_tones);
    tcase_add_test(core, test_relocatable);
    tcase_add_test(core, test_constant_and_short);
    tcase_add_test(core, test_eemd_matches_pyemd_on_the_same_noise);
    suite_add_tcase(s, core);
    TCase *err = tcase_create("errors");
    tcase_add_test(err, test_errors);
    suite_add_tcase(s, err);
    return s;
}

int
main(void)
{
    return ts_run_suite(suite());
}
