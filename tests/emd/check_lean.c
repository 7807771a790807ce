/* Suite emd_lean: the lean workspace (EMD_F_LEAN, docs/libemd.md §6).
 *  - its emd_decompose_* rows, statuses and IMF infos equal the full
 *    workspace's bit for bit over the options a classic EMD can take (end
 *    conditions, stopping rules, plateaus, refinement, splines, mirror
 *    counts, classic/small-natural flags, row capacities) and over signals
 *    with tones, noise, plateaus, trends, very short records; f64 and f32;
 *  - its size is <= 8 bytes per sample + 1 KiB in f32 (the target) for the
 *    default mirror count, the full workspace is >= 3x larger, and
 *    emd_static.h's EMD_WORKSPACE_LEAN gives the same bytes;
 *  - what it cannot do is refused: the step API, IEMD, the EFM mean,
 *    ensembles, x overlapping the rows; the block API takes it. */
#include <check.h>
#include <float.h>
#include <stdio.h>

#include "emd/emd_static.h"

#include "../support/trun.h"
#include "../support/tsupport.h"

static void *
ws_alloc(size_t bytes)
{
    return aligned_alloc(EMD_ALIGN, (bytes + EMD_ALIGN - 1) / EMD_ALIGN * EMD_ALIGN + EMD_ALIGN);
}

enum { NSIG = 7 };

/* signal s of length n */
static double *
signal(int s, size_t n, uint64_t seed)
{
    ts_rng r = ts_seed(seed);
    double *x = malloc(n * sizeof(double));
    double acc = 0;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i;
        switch (s) {
        case 0: /* three tones */
            x[i] = sin(2 * M_PI * t / 211.0) + 0.5 * sin(2 * M_PI * t / 37.0 + 0.3) +
                   0.2 * sin(2 * M_PI * t / 7.3 + 1.1);
            break;
        case 1: /* white noise */
            x[i] = ts_gauss(&r);
            break;
        case 2: /* quantized tones: plateaus everywhere */
            x[i] = floor(4 * (sin(2 * M_PI * t / 50.0) + 0.4 * sin(2 * M_PI * t / 9.0)));
            break;
        case 3: /* random walk + tone (trend residue) */
            acc += 0.1 * ts_gauss(&r);
            x[i] = acc + sin(2 * M_PI * t / 23.0);
            break;
        case 4: /* chirp with an intermittent burst */
            x[i] = sin(2 * M_PI * t * t / (8.0 * (double)n)) +
                   ((i / 64) % 3 == 0 ? 0.3 * sin(2 * M_PI * t / 5.0) : 0.0);
            break;
        case 5: /* constant with a step */
            x[i] = i < n / 2 ? 1.0 : 2.0;
            break;
        default: /* alternating: every sample an extremum */
            x[i] = (i & 1 ? 1.0 : -1.0) * (1.0 + 0.01 * (double)(i % 7));
            break;
        }
    }
    return x;
}

typedef struct res {
    int rc;
    size_t nr;
    void *rows;
    emd_imf_info info[64];
} res;

static res
run(const void *x, size_t n, const emd_opts *o, size_t cap, int f32)
{
    res r;
    memset(&r, 0, sizeof r);
    size_t el = f32 ? sizeof(float) : sizeof(double);
    size_t bytes = f32 ? emd_workspace_size_f32(n, o) : emd_workspace_size_f64(n, o);
    ck_assert_uint_gt(bytes, 0);
    void *ws = ws_alloc(bytes);
    r.rows = calloc(cap * n, el);
    r.nr = cap;
    r.info[0].size = sizeof(emd_imf_info);
    if (f32) {
        emd_f32 *st;
        ck_assert_int_eq(emd_init_f32(&st, ws, bytes, n, o), EMD_OK);
        r.rc = (o->flags & EMD_F_LEAN) ? emd_decompose_lean_f32(st, x, r.rows, n, &r.nr, r.info)
                                       : emd_decompose_f32(st, x, r.rows, n, &r.nr, r.info);
    } else {
        emd_f64 *st;
        ck_assert_int_eq(emd_init_f64(&st, ws, bytes, n, o), EMD_OK);
        r.rc = (o->flags & EMD_F_LEAN) ? emd_decompose_lean_f64(st, x, r.rows, n, &r.nr, r.info)
                                       : emd_decompose_f64(st, x, r.rows, n, &r.nr, r.info);
    }
    free(ws);
    return r;
}

/* full and lean workspaces give the same everything */
static int
same(const void *x, size_t n, emd_opts o, size_t cap, int f32, char *why, size_t wl)
{
    o.flags &= ~(uint32_t)EMD_F_LEAN;
    res a = run(x, n, &o, cap, f32);
    o.flags |= EMD_F_LEAN;
    res b = run(x, n, &o, cap, f32);
    size_t el = f32 ? sizeof(float) : sizeof(double);
    int ok = a.rc == b.rc && a.nr == b.nr;
    int wrote = a.rc == EMD_OK || a.rc == EMD_TRUNCATED; /* rows written */
    if (ok && wrote)
        ok = memcmp(a.rows, b.rows, a.nr * n * el) == 0;
    for (size_t k = 0; ok && wrote && k + 1 < a.nr && k < 64; k++)
        ok = a.info[k].sifts == b.info[k].sifts && a.info[k].max_sift_hit == b.info[k].max_sift_hit;
    if (!ok)
        snprintf(why, wl, "rc %d/%d rows %zu/%zu", a.rc, b.rc, a.nr, b.nr);
    free(a.rows);
    free(b.rows);
    return ok;
}

static float *
tof(const double *x, size_t n)
{
    float *f = malloc(n * sizeof(float));
    for (size_t i = 0; i < n; i++)
        f[i] = (float)x[i];
    return f;
}

START_TEST(test_lean_equals_full_presets_and_signals)
{
    const int32_t presets[] = {EMD_PRESET_EMD, EMD_PRESET_PYEMD, EMD_PRESET_EEMD};
    const size_t ns[] = {4, 5, 7, 16, 101, 1000, 4099};
    size_t cases = 0;
    for (int p = 0; p < 3; p++)
        for (int s = 0; s < NSIG; s++)
            for (int a = 0; a < 7; a++) {
                double *x = signal(s, ns[a], 17u + (uint64_t)s);
                float *xf = tof(x, ns[a]);
                emd_opts o = ts_preset(presets[p]);
                char why[96];
                size_t cap = emd_max_rows(ns[a], &o);
                for (int f32 = 0; f32 < 2; f32++) {
                    ck_assert_msg(
                        same(f32 ? (void *)xf : (void *)x, ns[a], o, cap, f32, why, sizeof why),
                        "preset %d signal %d n %zu f32 %d: %s", p, s, ns[a], f32, why);
                    cases++;
                }
                free(x);
                free(xf);
            }
    if (getenv("VTC_TEST_VERBOSE"))
        printf("lean = full: %zu preset cases\n", cases);
}
END_TEST

START_TEST(test_lean_equals_full_every_option)
{
    /* random option sets of classic EMD (ENV mean) on the signals */
    ts_rng r = ts_seed(2026);
    size_t cases = 0;
    for (int trial = 0; trial < 400; trial++) {
        emd_opts o = ts_preset(EMD_PRESET_EMD);
        o.ends = (int32_t)(ts_next(&r) % 4);
        o.mirror_n = 1u + (uint32_t)(ts_next(&r) % 16);
        o.spline = (int32_t)(ts_next(&r) % 2);
        o.plateau = (int32_t)(ts_next(&r) % 3);
        o.refine = (int32_t)(ts_next(&r) % 2);
        o.stop = (int32_t)(ts_next(&r) % 4);
        o.s_number = 1u + (uint32_t)(ts_next(&r) % 5);
        o.fixed_sifts = 1u + (uint32_t)(ts_next(&r) % 12);
        o.max_sifts = (ts_next(&r) % 4 == 0) ? 3u : 200u;
        o.max_imfs = (uint32_t)(ts_next(&r) % 5);
        o.flags = (uint32_t)(ts_next(&r) % 8) & ~(uint32_t)EMD_F_STRICT;
        if (ts_next(&r) % 8 == 0)
            o.flags |= EMD_F_STRICT;
        o.rilling_t1 = 0.02 + 0.1 * ts_unif(&r);
        o.rilling_t2 = 0.3 + 0.5 * ts_unif(&r);
        o.sd_tol = 0.05 + 0.3 * ts_unif(&r);
        ck_assert_int_eq(emd_opts_check(&o), EMD_OK);
        int s = (int)(ts_next(&r) % NSIG);
        size_t n = 4 + (size_t)(ts_next(&r) % 3000);
        size_t cap = 1 + (size_t)(ts_next(&r) % 12);
        double *x = signal(s, n, ts_next(&r));
        float *xf = tof(x, n);
        char why[96];
        for (int f32 = 0; f32 < 2; f32++) {
            ck_assert_msg(same(f32 ? (void *)xf : (void *)x, n, o, cap, f32, why, sizeof why),
                          "trial %d (signal %d n %zu cap %zu ends %d mirror %u stop %d plateau "
                          "%d refine %d flags %u) f32 %d: %s",
                          trial, s, n, cap, o.ends, o.mirror_n, o.stop, o.plateau, o.refine,
                          o.flags, f32, why);
            cases++;
        }
        free(x);
        free(xf);
    }
    if (getenv("VTC_TEST_VERBOSE"))
        printf("lean = full: %zu random option cases\n", cases);
}
END_TEST

START_TEST(test_lean_size_target)
{
    /* f32, default mirror count (2): <= 8 B per sample + 1 KiB, for every n */
    emd_opts o = ts_preset(EMD_PRESET_EMD);
    o.flags |= EMD_F_LEAN;
    emd_opts full = ts_preset(EMD_PRESET_EMD);
    size_t worst_c = 0;
    for (size_t n = EMD_MIN_SAMPLES; n <= 70000; n += (n < 300 ? 1 : 997)) {
        size_t b = emd_workspace_size_f32(n, &o);
        ck_assert_uint_gt(b, 0);
        ck_assert_msg(b <= 8 * n + 1024, "n %zu: %zu bytes", n, b);
        /* emd_static.h: the same bytes at compile time, any mirror count */
        ck_assert_uint_eq(b, EMD_WORKSPACE_F32_LEAN(n));
        ck_assert_uint_eq(emd_workspace_size_f64(n, &o), EMD_WORKSPACE_F64_LEAN(n));
        for (uint32_t m = 1; m <= 16; m += 5) {
            emd_opts om = o;
            om.mirror_n = m;
            ck_assert_uint_eq(emd_workspace_size_f32(n, &om), EMD_WORKSPACE_LEAN(n, 4u, m));
            ck_assert_uint_eq(emd_workspace_size_f64(n, &om), EMD_WORKSPACE_LEAN(n, 8u, m));
        }
        if (b > 8 * n && b - 8 * n > worst_c)
            worst_c = b - 8 * n;
        if (n >= 1000)
            ck_assert_uint_ge(emd_workspace_size_f32(n, &full), 3 * b);
        ck_assert_uint_le(emd_workspace_size_f64(n, &o), 16 * n + 2048);
    }
    if (getenv("VTC_TEST_VERBOSE"))
        printf("lean f32: <= 8 n + %zu bytes; n = 1024: %zu B (full %zu B)\n", worst_c,
               emd_workspace_size_f32(1024, &o), emd_workspace_size_f32(1024, &full));
}
END_TEST

START_TEST(test_lean_refusals)
{
    emd_opts o = ts_preset(EMD_PRESET_EMD);
    o.flags |= EMD_F_LEAN;
    ck_assert_int_eq(emd_opts_check(&o), EMD_OK);
    emd_opts bad = ts_preset(EMD_PRESET_IEMD_ENV);
    bad.flags |= EMD_F_LEAN;
    ck_assert_int_eq(emd_opts_check(&bad), EMD_EINVAL);
    ck_assert_uint_eq(emd_workspace_size_f64(100, &bad), 0);
    bad = ts_preset(EMD_PRESET_EMD);
    bad.mean = EMD_MEAN_EFM;
    bad.flags |= EMD_F_LEAN;
    ck_assert_int_eq(emd_opts_check(&bad), EMD_EINVAL);
    emd_ens_opts e;
    emd_ens_opts_init(&e);
    ck_assert_uint_eq(emd_ens_workspace_size_f64(100, &o, &e), 0);
    size_t n = 200, bytes = emd_workspace_size_f64(n, &o);
    void *ws = ws_alloc(bytes);
    emd_f64 *st;
    ck_assert_int_eq(emd_init_f64(&st, ws, bytes, n, &o), EMD_OK);
    double *x = signal(0, n, 1), *rows = malloc(8 * n * sizeof(double)), imf[200];
    ck_assert_int_eq(emd_begin_f64(st, x), EMD_OK);
    ck_assert_int_eq(emd_next_f64(st, imf, NULL), EMD_ESTATE);
    ck_assert_int_eq(emd_residual_f64(st, imf), EMD_ESTATE);
    size_t nr = 8;
    ck_assert_int_eq(emd_decompose_f64(st, x, rows, n, &nr, NULL), EMD_ESTATE);
    ck_assert_int_eq(emd_decompose_lean_f64(st, rows + n, rows, n, &nr, NULL), EMD_EINVAL);
    memcpy(rows + 7 * n, x, n * sizeof(double));
    nr = 7;
    ck_assert_int_ge(emd_decompose_lean_f64(st, rows + 7 * n, rows, n, &nr, NULL), 0);
    ck_assert_int_eq(emd_next_f64(st, imf, NULL), EMD_ESTATE);
    /* a full workspace is not lean */
    emd_opts f0 = ts_preset(EMD_PRESET_EMD);
    size_t fb = emd_workspace_size_f64(n, &f0);
    void *fw = ws_alloc(fb);
    emd_f64 *fst;
    ck_assert_int_eq(emd_init_f64(&fst, fw, fb, n, &f0), EMD_OK);
    nr = 7;
    ck_assert_int_eq(emd_decompose_lean_f64(fst, x, rows, n, &nr, NULL), EMD_ESTATE);
    free(fw);
    /* the block API on a lean workspace: the same stream as the full one */
    emd_opts f = ts_preset(EMD_PRESET_EMD);
    size_t N = 128, M = 32, R = 5, nb = emd_block_size_f64(N, M, R, &o);
    ck_assert_uint_lt(nb, emd_block_size_f64(N, M, R, &f));
    double out[2][5 * 128];
    size_t got[2] = {0, 0};
    for (int v = 0; v < 2; v++) {
        const emd_opts *oo = v ? &o : &f;
        size_t b = emd_block_size_f64(N, M, R, oo);
        void *mem = ws_alloc(b);
        emd_block_f64 *bs;
        ck_assert_int_eq(emd_block_init_f64(&bs, mem, b, N, M, R, oo), EMD_OK);
        size_t used, nout;
        ck_assert_int_ge(emd_block_push_f64(bs, x, n, &used, out[v], N, &nout), 0);
        got[v] = nout;
        free(mem);
    }
    ck_assert_uint_eq(got[0], N - M);
    ck_assert_uint_eq(got[1], N - M);
    ck_assert_mem_eq(out[0], out[1], sizeof out[0]);
    free(ws);
    free(x);
    free(rows);
}
END_TEST

static Suite *
suite(void)
{
    Suite *s = suite_create("emd_lean");
    TCase *t = tcase_create("lean");
    tcase_set_timeout(t, 600);
    tcase_add_test(t, test_lean_equals_full_presets_and_signals);
    tcase_add_test(t, test_lean_equals_full_every_option);
    tcase_add_test(t, test_lean_size_target);
    tcase_add_test(t, test_lean_refusals);
    suite_add_tcase(s, t);
    return s;
}

int
main(void)
{
    return ts_run_suite(suite());
}
