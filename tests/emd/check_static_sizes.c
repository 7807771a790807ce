/* Suite emd_static_sizes: the compile-time sizes of include/emd/emd_static.h
 * against the run-time functions of the library, byte for byte:
 *   - the preset macros == emd_workspace_size_f32 / _f64 for every preset,
 *     the general macro == the function for random valid options, and
 *     EMD_WORKSPACE_MAX_* >= the function (== for the largest layout);
 *   - a buffer of exactly the macro's size passes emd_init_* (one byte less
 *     gives EMD_ESPACE) and a whole decomposition;
 *   - the same for emd_hht_workspace_size_*, emd_ens_workspace_size_*,
 *     emd_max_rows and emd_ens_rows.
 * N: 0..300, the powers of two and their neighbours up to 2^20, random N up
 * to 2^24 (and just beyond, where f32 gives 0).  The header numbers of
 * emd_static.h are also checked at compile time (lib/emd/emd_static_check.h).
 * EMD_TEST_VERBOSE=1 prints the bytes per sample of each preset (slope and
 * constant of the layout, for docs/libemd.md). */
#include <check.h>
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "emd/emd_static.h"
#include "emd_static_check.h" /* compile-time: header bytes, option limits */

#include "../support/trun.h"
#include "../support/tsupport.h"

#define REPORT(...)                       \
    do {                                  \
        if (getenv("EMD_TEST_VERBOSE")) { \
            fprintf(stderr, __VA_ARGS__); \
            fputc('\n', stderr);          \
        }                                 \
    } while (0)

/* The macros are constant expressions: file-scope arrays sized with them. */
#define NSTATIC 1000
static uint64_t static_ws32[EMD_WORDS(EMD_WORKSPACE_F32_IEMD_ENV(NSTATIC))];
static double static_ws64[EMD_WORDS(EMD_WORKSPACE_MAX_F64(NSTATIC))];
static uint64_t static_hht[EMD_WORDS(EMD_HHT_WORKSPACE_F32(NSTATIC))];
static uint64_t static_ens[EMD_WORDS(EMD_ENS_WORKSPACE_F32_EEMD(NSTATIC))];
static float static_rows[EMD_MAX_ROWS(NSTATIC, 0) * NSTATIC];
typedef char static_log2_check[EMD_STATIC_FLOOR_LOG2(NSTATIC) == 9 ? 1 : -1];
typedef char static_zero_check[EMD_WORKSPACE_F32_EMD(3) == 0 ? 1 : -1];

static const int32_t presets[] = {EMD_PRESET_IEMD, EMD_PRESET_IEMD_EFM, EMD_PRESET_IEMD_ENV,
                                  EMD_PRESET_EMD,  EMD_PRESET_PYEMD,    EMD_PRESET_EEMD};
static const char *const preset_name[] = {"IEMD", "IEMD-EFM", "IEMD-ENV", "EMD", "PYEMD", "EEMD"};
#define NPRESET (sizeof presets / sizeof presets[0])

/* the preset macro for (preset, n, elem) */
static size_t
preset_macro(int32_t p, size_t n, int f64)
{
    switch (p) {
    case EMD_PRESET_IEMD:
        return f64 ? EMD_WORKSPACE_F64_IEMD(n) : EMD_WORKSPACE_F32_IEMD(n);
    case EMD_PRESET_IEMD_EFM:
        return f64 ? EMD_WORKSPACE_F64_IEMD_EFM(n) : EMD_WORKSPACE_F32_IEMD_EFM(n);
    case EMD_PRESET_IEMD_ENV:
        return f64 ? EMD_WORKSPACE_F64_IEMD_ENV(n) : EMD_WORKSPACE_F32_IEMD_ENV(n);
    case EMD_PRESET_EMD:
        return f64 ? EMD_WORKSPACE_F64_EMD(n) : EMD_WORKSPACE_F32_EMD(n);
    case EMD_PRESET_PYEMD:
        return f64 ? EMD_WORKSPACE_F64_PYEMD(n) : EMD_WORKSPACE_F32_PYEMD(n);
    case EMD_PRESET_EEMD:
        return f64 ? EMD_WORKSPACE_F64_EEMD(n) : EMD_WORKSPACE_F32_EEMD(n);
    default:
        return 0;
    }
}

static size_t
general_macro(const emd_opts *o, size_t n, int f64)
{
    if (f64)
        return EMD_WORKSPACE_BYTES_F64(n, o->method, o->mean, o->stop, o->mirror_n,
                                       o->min_seg_halfwaves);
    return EMD_WORKSPACE_BYTES_F32(n, o->method, o->mean, o->stop, o->mirror_n,
                                   o->min_seg_halfwaves);
}

static size_t
runtime(const emd_opts *o, size_t n, int f64)
{
    return f64 ? emd_workspace_size_f64(n, o) : emd_workspace_size_f32(n, o);
}

/* ---- the N grid ---- */
static size_t grid[2048];
static size_t ngrid;

static void
grid_add(size_t n)
{
    for (size_t i = 0; i < ngrid; i++)
        if (grid[i] == n)
            return;
    ck_assert_uint_lt(ngrid, sizeof grid / sizeof grid[0]);
    grid[ngrid++] = n;
}

static void
grid_build(void)
{
    if (ngrid != 0)
        return;
    for (size_t n = 0; n <= 300; n++)
        grid_add(n);
    for (unsigned k = 2; k <= 20; k++) {
        size_t p = (size_t)1 << k;
        grid_add(p - 1);
        grid_add(p);
        grid_add(p + 1);
    }
    ts_rng r = ts_seed(20240707u);
    for (int i = 0; i < 300; i++)
        grid_add(1u + (size_t)(ts_unif(&r) * (double)((size_t)1 << 24)));
    grid_add(((size_t)1 << 24) - 1);
    grid_add((size_t)1 << 24);
    grid_add(((size_t)1 << 24) + 1); /* f32: 0 */
    grid_add(((size_t)1 << 26) + 12345);
}

/* random VALID options: every field drawn, the size-relevant ones over their
 * whole range (mirror_n 1..16, min_seg_halfwaves 2..huge) */
static emd_opts
random_opts(ts_rng *r)
{
    emd_opts o;
    emd_opts_init(&o);
    o.method = ts_next(r) & 1u ? EMD_METHOD_IEMD : EMD_METHOD_EMD;
    o.mean = ts_next(r) & 1u ? EMD_MEAN_EFM : EMD_MEAN_ENV;
    o.stop = (int32_t)(ts_next(r) % 4u);
    o.mirror_n = 1u + (uint32_t)(ts_next(r) % 16u);
    switch (ts_next(r) % 4u) {
    case 0:
        o.min_seg_halfwaves = 2u + (uint32_t)(ts_next(r) % 4u);
        break;
    case 1:
        o.min_seg_halfwaves = 2u + (uint32_t)(ts_next(r) % 100u);
        break;
    case 2:
        o.min_seg_halfwaves = 2u + (uint32_t)(ts_next(r) % 100000u);
        break;
    default:
        o.min_seg_halfwaves = UINT32_MAX - (uint32_t)(ts_next(r) % 3u);
        break;
    }
    o.ends = (int32_t)(ts_next(r) % 4u);
    o.spline = (int32_t)(ts_next(r) % 2u);
    o.plateau = (int32_t)(ts_next(r) % 3u);
    o.refine = (int32_t)(ts_next(r) % 2u);
    o.merge = (uint32_t)(ts_next(r) % 2u);
    o.flags = (uint32_t)(ts_next(r) % 8u);
    o.max_imfs = (uint32_t)(ts_next(r) % 12u);
    o.fixed_sifts = 1u + (uint32_t)(ts_next(r) % 20u);
    o.max_sifts = 50u + (uint32_t)(ts_next(r) % 200u);
    /* the regrouping in one option set of four (it costs its time under
     * valgrind, and the sizes do not depend on it) */
    o.regroup = ts_next(r) % 4u == 0u ? 1.001 + 2.0 * ts_unif(r) : 0.0;
    ck_assert_int_eq(emd_opts_check(&o), EMD_OK);
    return o;
}

/* a deterministic test signal: three tones and a little noise */
static void
make_signal(double *x, size_t n, uint64_t seed)
{
    ts_rng r = ts_seed(seed);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i;
        x[i] = sin(2 * M_PI * t / 7.3) + 0.6 * sin(2 * M_PI * t / 41.0 + 0.4) +
               0.3 * sin(2 * M_PI * t / 180.0) + 0.05 * ts_gauss(&r);
    }
}

/* A buffer of exactly `bytes` (malloc: aligned for any type, so 8): init
 * must accept it and reject bytes - 1; then one decomposition whose rows
 * must add up to x. */
static void
init_and_decompose(const emd_opts *o, size_t n, int f64, size_t bytes, int decompose)
{
    unsigned char *mem = malloc(bytes);
    ck_assert_ptr_nonnull(mem);
    int rc;
    emd_f32 *s32 = NULL;
    emd_f64 *s64 = NULL;
    if (f64) {
        ck_assert_int_eq(emd_init_f64(&s64, mem, bytes - 1, n, o), EMD_ESPACE);
        rc = emd_init_f64(&s64, mem, bytes, n, o);
    } else {
        ck_assert_int_eq(emd_init_f32(&s32, mem, bytes - 1, n, o), EMD_ESPACE);
        rc = emd_init_f32(&s32, mem, bytes, n, o);
    }
    ck_assert_msg(rc == EMD_OK, "init n=%zu f%d bytes=%zu: %s", n, f64 ? 64 : 32, bytes,
                  emd_strerror(rc));
    if (decompose) {
        size_t cap = emd_max_rows(n, o);
        ck_assert_uint_eq(cap, EMD_MAX_ROWS(n, o->max_imfs));
        double *x = malloc(n * sizeof *x), *rows = malloc(cap * n * sizeof *rows);
        float *x32 = malloc(n * sizeof *x32), *rows32 = malloc(cap * n * sizeof *rows32);
        ck_assert(x && rows && x32 && rows32);
        make_signal(x, n, n * 31u + bytes);
        for (size_t i = 0; i < n; i++)
            x32[i] = (float)x[i];
        size_t nr = cap;
        rc = f64 ? emd_decompose_f64(s64, x, rows, n, &nr, NULL)
                 : emd_decompose_f32(s32, x32, rows32, n, &nr, NULL);
        ck_assert_msg(rc == EMD_OK || rc == EMD_TRUNCATED, "decompose n=%zu f%d: %s", n,
                      f64 ? 64 : 32, emd_strerror(rc));
        ck_assert_uint_ge(nr, 1);
        double err = 0;
        for (size_t i = 0; i < n; i++) {
            double s = 0;
            for (size_t k = 0; k < nr; k++)
                s += f64 ? rows[k * n + i] : (double)rows32[k * n + i];
            double e = fabs(s - (f64 ? x[i] : (double)x32[i]));
            err = e > err ? e : err;
        }
        double xmax = 0; /* the largest |value| of x and the rows (rows may cancel) */
        for (size_t i = 0; i < n; i++)
            xmax = fabs(x[i]) > xmax ? fabs(x[i]) : xmax;
        for (size_t i = 0; i < nr * n; i++) {
            double v = fabs(f64 ? rows[i] : (double)rows32[i]);
            xmax = v > xmax ? v : xmax;
        }
        /* each sample is a sum of at most cap rounded values (the regrouping
         * adds the rows of one scale before the rows are summed here) */
        double tol = 4.0 * (double)(o->regroup > 0.0 ? cap : nr) *
                     (f64 ? DBL_EPSILON : (double)FLT_EPSILON) * xmax;
        ck_assert_msg(err <= tol, "rows do not add up: %g > %g", err, tol);
        free(x);
        free(rows);
        free(x32);
        free(rows32);
    }
    free(mem);
}

START_TEST(test_presets_exact)
{
    grid_build();
    long checked = 0;
    for (size_t p = 0; p < NPRESET; p++) {
        emd_opts o;
        ck_assert_int_eq(emd_opts_preset(&o, presets[p]), EMD_OK);
        for (int f64 = 0; f64 <= 1; f64++)
            for (size_t i = 0; i < ngrid; i++) {
                size_t n = grid[i], rt = runtime(&o, n, f64);
                ck_assert_msg(preset_macro(presets[p], n, f64) == rt,
                              "%s f%d n=%zu: macro %zu, emd_workspace_size %zu", preset_name[p],
                              f64 ? 64 : 32, n, preset_macro(presets[p], n, f64), rt);
                ck_assert_uint_eq(general_macro(&o, n, f64), rt);
                ck_assert_uint_ge(f64 ? EMD_WORKSPACE_MAX_F64(n) : EMD_WORKSPACE_MAX_F32(n), rt);
                checked++;
            }
    }
    REPORT("static sizes: %ld preset/N/type cases exact (%zu N)", checked, ngrid);
}
END_TEST

START_TEST(test_random_options)
{
    grid_build();
    ts_rng r = ts_seed(77u);
    long exact = 0;
    for (int t = 0; t < 400; t++) {
        emd_opts o = random_opts(&r);
        for (int f64 = 0; f64 <= 1; f64++)
            for (size_t i = (size_t)t % 3u; i < ngrid; i += 3) {
                size_t n = grid[i], rt = runtime(&o, n, f64);
                size_t mac = general_macro(&o, n, f64);
                ck_assert_msg(mac == rt,
                              "f%d n=%zu method %d mean %d stop %d mirror %u halfwaves %u: "
                              "macro %zu, emd_workspace_size %zu",
                              f64 ? 64 : 32, n, (int)o.method, (int)o.mean, (int)o.stop,
                              (unsigned)o.mirror_n, (unsigned)o.min_seg_halfwaves, mac, rt);
                size_t mx = f64 ? EMD_WORKSPACE_MAX_F64(n) : EMD_WORKSPACE_MAX_F32(n);
                ck_assert_uint_ge(mx, rt);
                ck_assert(mx != 0 || rt == 0);
                exact++;
            }
    }
    REPORT("static sizes: %ld random-option cases exact", exact);
}
END_TEST

START_TEST(test_max_is_attained_and_limits)
{
    grid_build();
    /* MAX is the layout of IEMD, EFM, mirror_n 16, min_seg_halfwaves 2 */
    emd_opts o;
    emd_opts_preset(&o, EMD_PRESET_IEMD_EFM);
    o.mirror_n = EMD_STATIC_MAX_MIRROR;
    o.min_seg_halfwaves = EMD_STATIC_MIN_SEG_HALFWAVES;
    ck_assert_int_eq(emd_opts_check(&o), EMD_OK);
    for (size_t i = 0; i < ngrid; i++) {
        size_t n = grid[i], m32 = EMD_WORKSPACE_MAX_F32(n), m64 = EMD_WORKSPACE_MAX_F64(n);
        ck_assert_msg(m32 == emd_workspace_size_f32(n, &o), "MAX f32 n=%zu: %zu, run %zu", n, m32,
                      emd_workspace_size_f32(n, &o));
        ck_assert_msg(m64 == emd_workspace_size_f64(n, &o), "MAX f64 n=%zu: %zu, run %zu", n, m64,
                      emd_workspace_size_f64(n, &o));
    }
    /* ... and nothing larger is valid: the limits the bound rests on */
    o.mirror_n = EMD_STATIC_MAX_MIRROR + 1u;
    ck_assert_int_eq(emd_opts_check(&o), EMD_EINVAL);
    ck_assert_uint_eq(emd_workspace_size_f32(1000, &o), 0);
    o.mirror_n = EMD_STATIC_MAX_MIRROR;
    o.min_seg_halfwaves = EMD_STATIC_MIN_SEG_HALFWAVES - 1u;
    ck_assert_int_eq(emd_opts_check(&o), EMD_EINVAL);
    /* the range of n */
    ck_assert_uint_eq(EMD_WORKSPACE_F32_EMD(EMD_MIN_SAMPLES - 1), 0);
    ck_assert_uint_ne(EMD_WORKSPACE_F32_EMD(EMD_MIN_SAMPLES), 0);
    ck_assert_uint_ne(EMD_WORKSPACE_F32_EMD(EMD_STATIC_MAX_N_F32), 0);
    ck_assert_uint_eq(EMD_WORKSPACE_F32_EMD(EMD_STATIC_MAX_N_F32 + 1u), 0);
    ck_assert_uint_ne(EMD_WORKSPACE_F64_EMD(EMD_STATIC_MAX_N_F32 + 1u), 0);
    ck_assert_uint_eq(EMD_WORKSPACE_F64_EMD(SIZE_MAX / 64u + 1u), 0);
    ck_assert_uint_eq(emd_workspace_size_f64(SIZE_MAX / 64u + 1u, &o), 0);
}
END_TEST

START_TEST(test_init_and_decompose_presets)
{
    grid_build();
    long inits = 0, decs = 0;
    for (size_t p = 0; p < NPRESET; p++) {
        emd_opts o;
        ck_assert_int_eq(emd_opts_preset(&o, presets[p]), EMD_OK);
        for (int f64 = 0; f64 <= 1; f64++)
            for (size_t i = 0; i < ngrid; i++) {
                size_t n = grid[i];
                if (n < EMD_MIN_SAMPLES || n > ((size_t)1 << 20) + 1u)
                    continue;
                int dec = n <= 300 || (n <= 4097 && (n & (n - 1)) <= 1) ||
                          (n == ((size_t)1 << 16) + 1u && presets[p] == EMD_PRESET_IEMD_ENV);
                init_and_decompose(&o, n, f64, preset_macro(presets[p], n, f64), dec);
                inits++;
                decs += dec;
            }
    }
    REPORT("static sizes: %ld inits with exactly the macro's bytes, %ld decompositions", inits,
           decs);
}
END_TEST

START_TEST(test_init_and_decompose_random)
{
    ts_rng r = ts_seed(4242u);
    for (int t = 0; t < 120; t++) {
        emd_opts o = random_opts(&r);
        o.max_sifts = 100u;
        o.flags &= ~(uint32_t)EMD_F_STRICT; /* EMD_EMAXSIFT is not the point here */
        size_t n = 4u + (size_t)(ts_next(&r) % 3000u);
        int f64 = (int)(t & 1);
        init_and_decompose(&o, n, f64, general_macro(&o, n, f64), 1);
        /* the bound takes any options: init in MAX bytes */
        size_t mx = f64 ? EMD_WORKSPACE_MAX_F64(n) : EMD_WORKSPACE_MAX_F32(n);
        unsigned char *mem = malloc(mx);
        ck_assert_ptr_nonnull(mem);
        emd_f32 *s32;
        emd_f64 *s64;
        int rc = f64 ? emd_init_f64(&s64, mem, mx, n, &o) : emd_init_f32(&s32, mem, mx, n, &o);
        ck_assert_int_eq(rc, EMD_OK);
        free(mem);
    }
}
END_TEST

START_TEST(test_static_buffers)
{
    /* the file-scope arrays sized by the macros work as workspaces */
    emd_opts o;
    ck_assert_int_eq(emd_opts_preset(&o, EMD_PRESET_IEMD_ENV), EMD_OK);
    emd_f32 *s32;
    ck_assert_int_eq(emd_init_f32(&s32, static_ws32, sizeof static_ws32, NSTATIC, &o), EMD_OK);
    ck_assert_uint_eq(sizeof static_ws32, EMD_WORKSPACE_F32_IEMD_ENV(NSTATIC));
    static float x[NSTATIC];
    double xd[NSTATIC];
    make_signal(xd, NSTATIC, 5u);
    for (size_t i = 0; i < NSTATIC; i++)
        x[i] = (float)xd[i];
    size_t nr = EMD_MAX_ROWS(NSTATIC, 0);
    int rc = emd_decompose_f32(s32, x, static_rows, NSTATIC, &nr, NULL);
    ck_assert(rc == EMD_OK || rc == EMD_TRUNCATED);
    emd_f64 *s64;
    o.mirror_n = 16;
    o.min_seg_halfwaves = 2;
    o.mean = EMD_MEAN_EFM;
    ck_assert_int_eq(emd_init_f64(&s64, static_ws64, sizeof static_ws64, NSTATIC, &o), EMD_OK);
    emd_hht_opts h;
    emd_hht_opts_init(&h);
    static float amp[NSTATIC];
    ck_assert_int_ge(
        emd_hht_f32(&h, static_hht, sizeof static_hht, static_rows, NSTATIC, amp, NULL, NULL),
        EMD_OK);
    emd_ens_opts e;
    emd_ens_opts_init(&e);
    emd_ens_f32 *es;
    ck_assert_int_eq(emd_opts_preset(&o, EMD_PRESET_EEMD), EMD_OK);
    ck_assert_int_eq(emd_ens_init_f32(&es, static_ens, sizeof static_ens, NSTATIC, &o, &e), EMD_OK);
}
END_TEST

START_TEST(test_hht_exact)
{
    grid_build();
    for (size_t i = 0; i < ngrid; i++) {
        size_t n = grid[i];
        ck_assert_uint_eq(EMD_HHT_WORKSPACE_F32(n), emd_hht_workspace_size_f32(n));
        ck_assert_uint_eq(EMD_HHT_WORKSPACE_F64(n), emd_hht_workspace_size_f64(n));
    }
    size_t big = SIZE_MAX / 8u; /* beyond the limit: 0 */
    ck_assert_uint_eq(EMD_HHT_WORKSPACE_F64(big), emd_hht_workspace_size_f64(big));
    big = (SIZE_MAX / 8u - 64u) / 6u - 16u; /* the limit itself */
    ck_assert_uint_eq(EMD_HHT_WORKSPACE_F64(big), emd_hht_workspace_size_f64(big));
    ck_assert_uint_eq(EMD_HHT_WORKSPACE_F64(big + 1u), emd_hht_workspace_size_f64(big + 1u));
    /* exactly the macro's bytes run emd_hht_*; one byte less does not */
    emd_hht_opts h;
    emd_hht_opts_init(&h);
    for (size_t n = 4; n <= 3000; n = n * 3 / 2 + 1) {
        double *x = malloc(n * sizeof *x), *a = malloc(n * sizeof *a);
        float *x32 = malloc(n * sizeof *x32), *a32 = malloc(n * sizeof *a32);
        ck_assert(x && a && x32 && a32);
        for (size_t k = 0; k < n; k++) {
            x[k] = sin(2 * M_PI * (double)k / 9.7);
            x32[k] = (float)x[k];
        }
        size_t b32 = EMD_HHT_WORKSPACE_F32(n), b64 = EMD_HHT_WORKSPACE_F64(n);
        void *m32 = malloc(b32), *m64 = malloc(b64);
        ck_assert(m32 && m64);
        ck_assert_int_eq(emd_hht_f32(&h, m32, b32 - 1, x32, n, a32, NULL, NULL), EMD_ESPACE);
        ck_assert_int_eq(emd_hht_f64(&h, m64, b64 - 1, x, n, a, NULL, NULL), EMD_ESPACE);
        int rc32 = emd_hht_f32(&h, m32, b32, x32, n, a32, NULL, NULL);
        int rc64 = emd_hht_f64(&h, m64, b64, x, n, a, NULL, NULL);
        ck_assert_msg(rc32 >= 0 && rc64 >= 0, "hht n=%zu: %s / %s", n, emd_strerror(rc32),
                      emd_strerror(rc64));
        free(x);
        free(a);
        free(x32);
        free(a32);
        free(m32);
        free(m64);
    }
}
END_TEST

static size_t
ens_macro(const emd_opts *o, size_t n, int f64)
{
    if (f64)
        return EMD_ENS_WORKSPACE_BYTES_F64(n, o->method, o->mean, o->stop, o->mirror_n,
                                           o->min_seg_halfwaves);
    return EMD_ENS_WORKSPACE_BYTES_F32(n, o->method, o->mean, o->stop, o->mirror_n,
                                       o->min_seg_halfwaves);
}

START_TEST(test_ens_exact)
{
    grid_build();
    ts_rng r = ts_seed(99u);
    emd_opts eemd;
    ck_assert_int_eq(emd_opts_preset(&eemd, EMD_PRESET_EEMD), EMD_OK);
    for (int t = 0; t < 60; t++) {
        emd_opts o = t == 0 ? eemd : random_opts(&r);
        o.regroup = 0.0; /* an ensemble's members keep their rows */
        emd_ens_opts e;
        emd_ens_opts_init(&e);
        e.method = (int32_t)(ts_next(&r) % 2u);
        e.members = 1u + (uint32_t)(ts_next(&r) % 1000u);
        e.rows = ts_next(&r) % 2u ? 0u : 2u + (uint32_t)(ts_next(&r) % 20u);
        e.seed = ts_next(&r);
        e.noise = ts_unif(&r);
        ck_assert_int_eq(emd_ens_opts_check(&e), EMD_OK);
        for (int f64 = 0; f64 <= 1; f64++)
            for (size_t i = (size_t)t % 2u; i < ngrid; i += 2) {
                size_t n = grid[i];
                size_t rt = f64 ? emd_ens_workspace_size_f64(n, &o, &e)
                                : emd_ens_workspace_size_f32(n, &o, &e);
                ck_assert_msg(ens_macro(&o, n, f64) == rt, "ens f%d n=%zu: macro %zu, run %zu",
                              f64 ? 64 : 32, n, ens_macro(&o, n, f64), rt);
                ck_assert_uint_ge(f64 ? EMD_ENS_WORKSPACE_MAX_F64(n) : EMD_ENS_WORKSPACE_MAX_F32(n),
                                  rt);
                if (t == 0)
                    ck_assert_uint_eq(
                        f64 ? EMD_ENS_WORKSPACE_F64_EEMD(n) : EMD_ENS_WORKSPACE_F32_EEMD(n), rt);
                if (n >= EMD_MIN_SAMPLES)
                    ck_assert_uint_eq(EMD_ENS_ROWS(n, e.rows), emd_ens_rows(n, &e));
            }
        /* exactly the macro's bytes: init, one byte less: EMD_ESPACE; a small
         * ensemble runs in it */
        size_t n = 16u + (size_t)(ts_next(&r) % 600u);
        int f64 = (int)(t & 1);
        size_t bytes = ens_macro(&o, n, f64);
        unsigned char *mem = malloc(bytes);
        ck_assert_ptr_nonnull(mem);
        emd_ens_f32 *s32;
        emd_ens_f64 *s64;
        e.members = 2;
        o.flags &= ~(uint32_t)EMD_F_STRICT;
        if (f64) {
            ck_assert_int_eq(emd_ens_init_f64(&s64, mem, bytes - 1, n, &o, &e), EMD_ESPACE);
            ck_assert_int_eq(emd_ens_init_f64(&s64, mem, bytes, n, &o, &e), EMD_OK);
        } else {
            ck_assert_int_eq(emd_ens_init_f32(&s32, mem, bytes - 1, n, &o, &e), EMD_ESPACE);
            ck_assert_int_eq(emd_ens_init_f32(&s32, mem, bytes, n, &o, &e), EMD_OK);
        }
        size_t M = EMD_ENS_ROWS(n, e.rows);
        double *x = malloc(n * sizeof *x), *rows = malloc(M * n * sizeof *rows);
        float *x32 = malloc(n * sizeof *x32), *rows32 = malloc(M * n * sizeof *rows32);
        ck_assert(x && rows && x32 && rows32);
        make_signal(x, n, (uint64_t)t);
        for (size_t k = 0; k < n; k++)
            x32[k] = (float)x[k];
        size_t nr = M;
        int rc = f64 ? emd_ens_decompose_f64(s64, x, rows, n, &nr)
                     : emd_ens_decompose_f32(s32, x32, rows32, n, &nr);
        ck_assert_msg(rc == EMD_OK, "ens decompose n=%zu: %s", n, emd_strerror(rc));
        ck_assert_uint_eq(nr, M);
        free(x);
        free(rows);
        free(x32);
        free(rows32);
        free(mem);
    }
}
END_TEST

START_TEST(test_rows_and_log2)
{
    for (unsigned k = 0; k < 48; k++) {
        unsigned long long p = 1ull << k;
        ck_assert_uint_eq(EMD_STATIC_FLOOR_LOG2(p), k);
        if (p > 1)
            ck_assert_uint_eq(EMD_STATIC_FLOOR_LOG2(p - 1), k - 1);
        ck_assert_uint_eq(EMD_STATIC_FLOOR_LOG2(p + 1), k == 0 ? 1 : k);
    }
    grid_build();
    emd_opts o;
    emd_opts_init(&o);
    for (size_t i = 0; i < ngrid; i++) {
        size_t n = grid[i];
        if (n < EMD_MIN_SAMPLES)
            continue;
        for (uint32_t m = 0; m < 40; m += 7) {
            o.max_imfs = m;
            ck_assert_uint_eq(EMD_MAX_ROWS(n, m), emd_max_rows(n, &o));
        }
    }
}
END_TEST

/* bytes = a n + b for the n on which every rounding of the layout is exact
 * (multiples of 12: even, and n / (2 min_seg_halfwaves) exact for 3 and 2);
 * a = (B(n2) - B(n1)) / (n2 - n1) in 1/3 bytes. */
static void
fit(size_t (*size)(const emd_opts *, size_t, int), const emd_opts *o, int f64, const char *name)
{
    size_t n1 = 1200, n2 = 2400;
    size_t b1 = size(o, n1, f64), b2 = size(o, n2, f64);
    ck_assert_uint_gt(b2, b1);
    size_t a3 = 3u * (b2 - b1) / (n2 - n1); /* slope * 3, exact */
    ck_assert_uint_eq(a3 * (n2 - n1), 3u * (b2 - b1));
    ck_assert_uint_eq((3u * b1 - a3 * n1) % 3u, 0);
    size_t b = (3u * b1 - a3 * n1) / 3u;
    for (size_t n = 12; n <= 120000; n += 12)
        ck_assert_uint_eq(3u * size(o, n, f64), a3 * n + 3u * b);
    double lo = 0, hi = 0; /* other n: the roundings, bytes - (a n + b) */
    for (size_t n = EMD_MIN_SAMPLES; n <= 120000; n++) {
        double d = (double)size(o, n, f64) - ((double)a3 * (double)n / 3.0 + (double)b);
        lo = d < lo ? d : lo;
        hi = d > hi ? d : hi;
    }
    REPORT("  %-9s f%d: bytes = %6.3f n + %4zu (other n: %+.1f..%+.1f B); n = 1024: %zu B,"
           " %.2f B/sample",
           name, f64 ? 64 : 32, (double)a3 / 3.0, b, lo, hi, size(o, 1024, f64),
           (double)size(o, 1024, f64) / 1024.0);
}

static size_t
max_size(const emd_opts *o, size_t n, int f64)
{
    (void)o;
    return f64 ? EMD_WORKSPACE_MAX_F64(n) : EMD_WORKSPACE_MAX_F32(n);
}

START_TEST(test_bytes_per_sample)
{
    REPORT("workspace bytes per sample (exact for n a multiple of 12):");
    for (int f64 = 0; f64 <= 1; f64++) {
        for (size_t p = 0; p < NPRESET; p++) {
            emd_opts o;
            ck_assert_int_eq(emd_opts_preset(&o, presets[p]), EMD_OK);
            fit(runtime, &o, f64, preset_name[p]);
        }
        fit(max_size, NULL, f64, "MAX");
    }
}
END_TEST

static Suite *
suite(void)
{
    Suite *s = suite_create("emd_static_sizes");
    TCase *t = tcase_create("sizes");
    tcase_set_timeout(t, 300);
    tcase_add_test(t, test_presets_exact);
    tcase_add_test(t, test_random_options);
    tcase_add_test(t, test_max_is_attained_and_limits);
    tcase_add_test(t, test_init_and_decompose_presets);
    tcase_add_test(t, test_init_and_decompose_random);
    tcase_add_test(t, test_static_buffers);
    tcase_add_test(t, test_hht_exact);
    tcase_add_test(t, test_ens_exact);
    tcase_add_test(t, test_rows_and_log2);
    tcase_add_test(t, test_bytes_per_sample);
    suite_add_tcase(s, t);
    return s;
}

int
main(void)
{
    return ts_run_suite(suite());
}
