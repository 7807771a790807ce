/* Suite emd_block: block processing of streams (emd_block_*).
 *  - a stream of at most one block is exactly the whole decomposition;
 *  - the stitched rows sum to the stream (the cross-fade is a partition of
 *    unity), f64 and f32;
 *  - the output does not depend on how the stream is cut into pushes, nor on
 *    moving the state (memcpy + attach) between pushes;
 *  - with a local sifting operator (fixed sifts) the block rows equal the
 *    whole decomposition away from the joins to rounding, and the overlap
 *    makes the joins 100x better than hard joins;
 *  - every error path. */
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

static double *
sig(size_t n, uint64_t seed)
{
    ts_rng r = ts_seed(seed);
    double *x = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++)
        x[i] = sin(2 * M_PI * (double)i / 97.0) + 0.4 * sin(2 * M_PI * (double)i / 13.3 + 0.3) +
               0.1 * ts_gauss(&r);
    return x;
}

/* Stream x[n] through a block state in pushes of `chunk` samples; returns the
 * rows x n stitched output (row-major).  *rc_out: the worst status (< 0
 * aborts).  move = 1: the state is copied to a fresh buffer and re-attached
 * before every push. */
static double *
stream64(const double *x, size_t n, size_t N, size_t M, size_t rows, const emd_opts *o,
         size_t chunk, int move, int *rc_out)
{
    size_t bytes = emd_block_size_f64(N, M, rows, o);
    ck_assert_uint_gt(bytes, 0);
    void *mem = ws_alloc(bytes);
    double *out = malloc(rows * N * sizeof(double));
    double *res = calloc(rows * n, sizeof(double));
    emd_block_f64 *st;
    ck_assert_int_eq(emd_block_init_f64(&st, mem, bytes, N, M, rows, o), EMD_OK);
    size_t pos = 0, done = 0;
    int worst = EMD_OK;
    for (;;) {
        size_t used = 0, nout = 0;
        int rc;
        if (move) {
            void *m2 = ws_alloc(bytes);
            memcpy(m2, mem, bytes);
            memset(mem, 0xA5, bytes);
            free(mem);
            mem = m2;
            ck_assert_int_eq(emd_block_attach_f64(&st, mem, bytes), EMD_OK);
        }
        int last = pos >= n;
        if (last) {
            rc = emd_block_flush_f64(st, out, N, &nout);
        } else {
            size_t want = n - pos < chunk ? n - pos : chunk;
            rc = emd_block_push_f64(st, x + pos, want, &used, out, N, &nout);
            ck_assert_uint_le(used, want);
        }
        /* a block may stop at its row capacity: what the caller gets back */
        ck_assert(rc == EMD_OK || rc == EMD_TRUNCATED);
        if (rc > worst)
            worst = rc;
        pos += used;
        ck_assert_uint_le(done + nout, n);
        for (size_t k = 0; k < rows; k++)
            memcpy(res + k * n + done, out + k * N, nout * sizeof(double));
        done += nout;
        if (last)
            break;
    }
    ck_assert_uint_eq(done, n);
    free(out);
    free(mem);
    *rc_out = worst;
    return res;
}

/* The whole decomposition with rows - 1 IMFs, padded like the block API. */
static double *
whole64(const double *x, size_t n, size_t rows, const emd_opts *o0)
{
    emd_opts o = *o0;
    o.max_imfs = (uint32_t)(rows - 1);
    ts_dec d = ts_decompose(x, n, &o);
    ck_assert(d.rc == EMD_OK || d.rc == EMD_TRUNCATED); /* max_imfs = rows - 1 */
    ck_assert_uint_le(d.nimf, rows - 1);
    double *w = calloc(rows * n, sizeof(double));
    memcpy(w, d.imf, d.nimf * n * sizeof(double));
    memcpy(w + (rows - 1) * n, d.res, n * sizeof(double));
    ts_free(&d);
    return w;
}

static double
maxabs(const double *x, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        if (fabs(x[i]) > m)
            m = fabs(x[i]);
    return m;
}

START_TEST(test_short_stream_is_the_whole_decomposition)
{
    /* n <= N: one block, flushed: bit for bit emd_decompose_f64 (padded) */
    const int32_t presets[] = {EMD_PRESET_EMD, EMD_PRESET_IEMD_EFM, EMD_PRESET_IEMD_ENV};
    const size_t ns[] = {1024, 700, 5};
    const size_t chunks[] = {1, 37, 5000};
    for (int p = 0; p < 3; p++)
        for (int a = 0; a < 3; a++)
            for (int c = 0; c < 3; c++) {
                emd_opts o = ts_preset(presets[p]);
                size_t n = ns[a], rows = 7;
                double *x = sig(n, 3);
                double *w = whole64(x, n, rows, &o);
                int rc;
                double *b = stream64(x, n, 1024, 256, rows, &o, chunks[c], 0, &rc);
                ck_assert_mem_eq(b, w, rows * n * sizeof(double));
                free(x);
                free(w);
                free(b);
            }
}
END_TEST

START_TEST(test_rows_sum_to_the_stream)
{
    /* the cross-fade weights w and 1 - w are a partition of unity and every
     * block's rows sum to its input: the stitched rows sum to x */
    const size_t Ms[] = {0, 1, 3, 100, 256, 512};
    size_t n = 10007, N = 1024, rows = 8;
    double *x = sig(n, 11);
    double mx = maxabs(x, n);
    emd_opts o = ts_preset(EMD_PRESET_IEMD_EFM);
    for (int m = 0; m < 6; m++) {
        int rc;
        double *b = stream64(x, n, N, Ms[m], rows, &o, 1000, 0, &rc);
        double e = 0;
        for (size_t i = 0; i < n; i++) {
            double s = 0;
            for (size_t k = 0; k < rows; k++)
                s += b[k * n + i];
            if (fabs(s - x[i]) > e)
                e = fabs(s - x[i]);
        }
        ck_assert_msg(e <= 1e-12 * mx, "M=%zu: reconstruction %g", Ms[m], e / mx);
        free(b);
    }
    /* f32: the same within float rounding of 8 rows */
    float *xf = malloc(n * sizeof(float)), *out = malloc(rows * N * sizeof(float));
    for (size_t i = 0; i < n; i++)
        xf[i] = (float)x[i];
    size_t bytes = emd_block_size_f32(N, 256, rows, &o);
    void *mem = ws_alloc(bytes);
    emd_block_f32 *st;
    ck_assert_int_eq(emd_block_init_f32(&st, mem, bytes, N, 256, rows, &o), EMD_OK);
    size_t pos = 0, done = 0;
    double e = 0;
    for (int last = 0; !last;) {
        size_t used = 0, nout = 0;
        last = pos >= n;
        int rc = last ? emd_block_flush_f32(st, out, N, &nout)
                      : emd_block_push_f32(st, xf + pos, n - pos, &used, out, N, &nout);
        ck_assert(rc == EMD_OK || rc == EMD_TRUNCATED); /* row capacity */
        for (size_t i = 0; i < nout; i++) {
            double s = 0;
            for (size_t k = 0; k < rows; k++)
                s += (double)out[k * N + i];
            if (fabs(s - (double)xf[done + i]) > e)
                e = fabs(s - (double)xf[done + i]);
        }
        pos += used;
        done += nout;
    }
    ck_assert_uint_eq(done, n);
    ck_assert_msg(e <= 2e-6 * mx, "f32 reconstruction %g", e / mx);
    ck_assert_uint_eq(emd_block_count_f32(st), 0); /* reset by the flush */
    free(mem);
    free(out);
    free(xf);
    free(x);
}
END_TEST

START_TEST(test_pushes_and_moves_do_not_matter)
{
    size_t n = 6000, N = 1000, M = 200, rows = 6;
    double *x = sig(n, 5);
    emd_opts o = ts_preset(EMD_PRESET_IEMD_ENV);
    int rc;
    double *ref = stream64(x, n, N, M, rows, &o, n, 0, &rc);
    const size_t chunks[] = {1, 13, 800, 801};
    for (int c = 0; c < 4; c++) {
        double *b = stream64(x, n, N, M, rows, &o, chunks[c], 0, &rc);
        ck_assert_mem_eq(b, ref, rows * n * sizeof(double));
        free(b);
    }
    double *b = stream64(x, n, N, M, rows, &o, 333, 1, &rc);
    ck_assert_mem_eq(b, ref, rows * n * sizeof(double));
    free(b);
    free(ref);
    free(x);
}
END_TEST

/* relative RMS of b - w over the samples inside (join = 1) or outside
 * (join = 0) the overlaps [jH, jH + M), j >= 1 */
static double
rel_err(const double *b, const double *w, size_t n, size_t N, size_t M, int join)
{
    double e = 0, ww = 0;
    size_t H = N - M;
    for (size_t i = 0; i < n; i++) {
        int j = M > 0 && i >= H && (i % H) < M;
        ww += w[i] * w[i];
        if (j == join)
            e += (b[i] - w[i]) * (b[i] - w[i]);
    }
    return sqrt(e / ww);
}

START_TEST(test_local_operator_stitches_exactly_away_from_joins)
{
    /* EMD with exactly 10 sifts per IMF is a local operator (spline
     * influence decays like 0.27 per knot): away from the joins the block
     * rows are the whole decomposition to rounding; at the joins the
     * cross-fade keeps IMF 1 within 1e-4 (measured 2e-6), and the overlap
     * is >= 100x better than hard joins (M = 0) */
    size_t n = 16384, N = 4096, rows = 7;
    double *x = malloc(n * sizeof(double));
    emd_noise_f64(1, 0, x, n);
    emd_opts o = ts_preset(EMD_PRESET_EEMD); /* EMD, fixed 10 sifts */
    double *w = whole64(x, n, rows, &o);
    int rc;
    double *b = stream64(x, n, N, 1024, rows, &o, 3072, 0, &rc);
    double *h = stream64(x, n, N, 0, rows, &o, 4096, 0, &rc);
    for (size_t k = 0; k < 2; k++) {
        double ei = rel_err(b + k * n, w + k * n, n, N, 1024, 0);
        double ej = rel_err(b + k * n, w + k * n, n, N, 1024, 1);
        double eh = rel_err(h + k * n, w + k * n, n, N, 0, 0);
        if (getenv("VTC_TEST_VERBOSE"))
            printf("IMF%zu: interior %.3g, joins %.3g, hard joins %.3g\n", k + 1, ei, ej, eh);
        ck_assert_msg(ei <= 1e-9, "IMF%zu interior %g", k + 1, ei);
        ck_assert_msg(ej <= (k == 0 ? 1e-4 : 1e-3), "IMF%zu joins %g", k + 1, ej);
        ck_assert_msg(ej * 100 <= eh, "IMF%zu: overlap %g vs hard joins %g", k + 1, ej, eh);
    }
    free(x);
    free(w);
    free(b);
    free(h);
}
END_TEST

START_TEST(test_rows_are_fixed_and_padded)
{
    /* one sine + a ramp: one IMF, then zero rows, the residue last */
    size_t n = 5000, N = 1000, rows = 6;
    double *x = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++)
        x[i] = sin(2 * M_PI * (double)i / 50.0) + 1e-3 * (double)i;
    emd_opts o = ts_preset(EMD_PRESET_EMD);
    int rc;
    double *b = stream64(x, n, N, 250, rows, &o, 750, 0, &rc);
    for (size_t k = 1; k + 1 < rows; k++)
        ck_assert_double_le(maxabs(b + k * n, n), 0.02);
    /* IMF 1 is the sine within 1 % away from the stream ends */
    double e = 0;
    for (size_t i = 200; i < n - 200; i++) {
        double d = b[i] - sin(2 * M_PI * (double)i / 50.0);
        if (fabs(d) > e)
            e = fabs(d);
    }
    ck_assert_double_le(e, 0.01);
    free(b);
    free(x);
}
END_TEST

START_TEST(test_errors)
{
    emd_opts o = ts_preset(EMD_PRESET_EMD);
    ck_assert_uint_eq(emd_block_size_f64(1024, 513, 6, &o), 0); /* overlap > N/2 */
    ck_assert_uint_eq(emd_block_size_f64(1024, 512, 1, &o), 0); /* rows < 2 */
    ck_assert_uint_eq(emd_block_size_f64(3, 0, 6, &o), 0);      /* too short */
    ck_assert_uint_eq(emd_block_size_f64(1024, 0, 6, NULL), 0);
    emd_opts bad = o;
    bad.mirror_n = 99;
    ck_assert_uint_eq(emd_block_size_f32(1024, 0, 6, &bad), 0);
    size_t bytes = emd_block_size_f64(64, 16, 4, &o);
    ck_assert_uint_gt(bytes, emd_workspace_size_f64(64, &o));
    unsigned char *mem = ws_alloc(bytes + 8);
    memset(mem, 0, bytes + 8); /* "never initialised": zeros, not indeterminate bytes */
    emd_block_f64 *st = NULL;
    ck_assert_int_eq(emd_block_init_f64(&st, mem, bytes - 1, 64, 16, 4, &o), EMD_ESPACE);
    ck_assert_int_eq(emd_block_init_f64(&st, mem + 4, bytes, 64, 16, 4, &o), EMD_EALIGN);
    ck_assert_int_eq(emd_block_init_f64(&st, mem, bytes, 3, 0, 4, &o), EMD_ESHORT);
    ck_assert_int_eq(emd_block_init_f64(&st, mem, bytes, 64, 33, 4, &o), EMD_EINVAL);
    ck_assert_int_eq(emd_block_init_f64(NULL, mem, bytes, 64, 16, 4, &o), EMD_EINVAL);
    ck_assert_int_eq(emd_block_attach_f64(&st, mem, bytes), EMD_ESTATE); /* never initialised */
    ck_assert_int_eq(emd_block_init_f64(&st, mem, bytes, 64, 16, 4, &o), EMD_OK);
    double x[100], out[4 * 64];
    for (int i = 0; i < 100; i++)
        x[i] = sin(0.7 * i);
    size_t used, nout;
    ck_assert_int_eq(emd_block_push_f64(st, x, 10, &used, out, 63, &nout), EMD_EINVAL);
    ck_assert_int_eq(emd_block_push_f64(st, NULL, 10, &used, out, 64, &nout), EMD_EINVAL);
    ck_assert_int_eq(emd_block_push_f64(st, x, 10, NULL, out, 64, &nout), EMD_EINVAL);
    ck_assert_int_eq(emd_block_push_f64(NULL, x, 10, &used, out, 64, &nout), EMD_EINVAL);
    ck_assert_int_eq(emd_block_push_f64(st, NULL, 0, &used, out, 64, &nout), EMD_OK);
    /* a NaN: the samples before it are kept, *used points at it */
    x[30] = NAN;
    ck_assert_int_eq(emd_block_push_f64(st, x, 100, &used, out, 64, &nout), EMD_ENONFINITE);
    ck_assert_uint_eq(used, 30);
    ck_assert_uint_eq(nout, 0);
    x[30] = sin(0.7 * 30);
    ck_assert_int_ge(emd_block_push_f64(st, x + 30, 70, &used, out, 64, &nout), 0);
    ck_assert_uint_eq(used, 34); /* the block of 64 is full */
    ck_assert_uint_eq(nout, 48);
    ck_assert_uint_eq(emd_block_count_f64(st), 1);
    ck_assert_uint_eq(emd_block_count_f64(NULL), 0);
    /* a corrupted header is refused, nothing written */
    mem[0] ^= 1;
    memset(out, 0, sizeof out);
    ck_assert_int_eq(emd_block_flush_f64(st, out, 64, &nout), EMD_ESTATE);
    ck_assert_double_eq(maxabs(out, 4 * 64), 0);
    ck_assert_int_eq(emd_block_attach_f64(&st, mem, bytes), EMD_ESTATE);
    mem[0] ^= 1;
    ck_assert_int_eq(emd_block_attach_f64(&st, mem, bytes - 1), EMD_ESPACE);
    ck_assert_int_eq(emd_block_attach_f64(&st, mem, bytes), EMD_OK);
    ck_assert_int_ge(emd_block_flush_f64(st, out, 64, &nout), 0);
    ck_assert_uint_eq(nout, 16); /* the tail: no new sample after the block */
    free(mem);
}
END_TEST

START_TEST(test_f32_agrees_with_f64)
{
    size_t n = 5000, N = 1024, M = 256, rows = 6;
    double *x = sig(n, 2);
    emd_opts o = ts_preset(EMD_PRESET_EMD);
    int rc;
    double *b = stream64(x, n, N, M, rows, &o, 500, 0, &rc);
    float *xf = malloc(n * sizeof(float)), *out = malloc(rows * N * sizeof(float));
    float *bf = malloc(rows * n * sizeof(float));
    for (size_t i = 0; i < n; i++)
        xf[i] = (float)x[i];
    size_t bytes = emd_block_size_f32(N, M, rows, &o);
    ck_assert_uint_lt(bytes, emd_block_size_f64(N, M, rows, &o));
    void *mem = ws_alloc(bytes);
    emd_block_f32 *st;
    ck_assert_int_eq(emd_block_init_f32(&st, mem, bytes, N, M, rows, &o), EMD_OK);
    size_t pos = 0, done = 0;
    for (int last = 0; !last;) {
        size_t used = 0, nout = 0;
        last = pos >= n;
        rc = last ? emd_block_flush_f32(st, out, N, &nout)
                  : emd_block_push_f32(st, xf + pos, 500 < n - pos ? 500 : n - pos, &used, out, N,
                                       &nout);
        ck_assert(rc == EMD_OK || rc == EMD_TRUNCATED); /* row capacity */
        for (size_t k = 0; k < rows; k++)
            memcpy(bf + k * n + done, out + k * N, nout * sizeof(float));
        pos += used;
        done += nout;
    }
    /* the two leading IMFs (the two tones) within 1e-3 of max|x| */
    double mx = maxabs(x, n), e = 0;
    for (size_t k = 0; k < 2; k++)
        for (size_t i = 0; i < n; i++)
            if (fabs((double)bf[k * n + i] - b[k * n + i]) > e)
                e = fabs((double)bf[k * n + i] - b[k * n + i]);
    ck_assert_msg(e <= 1e-3 * mx, "f32 vs f64: %g", e / mx);
    free(mem);
    free(out);
    free(bf);
    free(xf);
    free(b);
    free(x);
}
END_TEST

START_TEST(test_static_sizes)
{
    /* EMD_BLOCK_BYTES / EMD_BLOCK_F32_LEAN (emd_static.h) == emd_block_size_* */
    const int32_t presets[] = {EMD_PRESET_IEMD_EFM, EMD_PRESET_EMD, EMD_PRESET_PYEMD};
    size_t cases = 0;
    for (size_t N = EMD_MIN_SAMPLES; N <= 70000; N += (N < 200 ? 1 : 1237))
        for (size_t M = 0; M <= N / 2; M += (N / 2) / 3 + 1)
            for (size_t rows = 2; rows <= 12; rows += 5) {
                for (int p = 0; p < 3; p++) {
                    emd_opts o = ts_preset(presets[p]);
                    ck_assert_uint_eq(
                        emd_block_size_f32(N, M, rows, &o),
                        EMD_BLOCK_BYTES(N, M, rows, 4u, emd_workspace_size_f32(N, &o)));
                    ck_assert_uint_eq(
                        emd_block_size_f64(N, M, rows, &o),
                        EMD_BLOCK_BYTES(N, M, rows, 8u, emd_workspace_size_f64(N, &o)));
                    cases += 2;
                }
                emd_opts l = ts_preset(EMD_PRESET_EMD);
                l.flags |= EMD_F_LEAN;
                ck_assert_uint_eq(emd_block_size_f32(N, M, rows, &l),
                                  EMD_BLOCK_F32_LEAN(N, M, rows));
                ck_assert_uint_eq(emd_block_size_f64(N, M, rows, &l),
                                  EMD_BLOCK_F64_LEAN(N, M, rows));
                cases += 2;
            }
    /* a static state of exactly that size works */
    enum { SN = 1024, SM = 256, SR = 6 };
    static uint64_t mem[EMD_WORDS(EMD_BLOCK_F32_LEAN(SN, SM, SR))];
    emd_opts l = ts_preset(EMD_PRESET_EMD);
    l.flags |= EMD_F_LEAN;
    emd_block_f32 *st;
    ck_assert_int_eq(emd_block_init_f32(&st, mem, EMD_BLOCK_F32_LEAN(SN, SM, SR), SN, SM, SR, &l),
                     EMD_OK);
    ck_assert_int_eq(
        emd_block_init_f32(&st, mem, EMD_BLOCK_F32_LEAN(SN, SM, SR) - 1, SN, SM, SR, &l),
        EMD_ESPACE);
    if (getenv("VTC_TEST_VERBOSE"))
        printf("block sizes: %zu cases; lean f32 state for 1024/256/6: %zu B\n", cases,
               (size_t)EMD_BLOCK_F32_LEAN(SN, SM, SR));
}
END_TEST

static Suite *
suite(void)
{
    Suite *s = suite_create("emd_block");
    TCase *t = tcase_create("block");
    tcase_set_timeout(t, 300);
    tcase_add_test(t, test_short_stream_is_the_whole_decomposition);
    tcase_add_test(t, test_rows_sum_to_the_stream);
    tcase_add_test(t, test_pushes_and_moves_do_not_matter);
    tcase_add_test(t, test_local_operator_stitches_exactly_away_from_joins);
    tcase_add_test(t, test_rows_are_fixed_and_padded);
    tcase_add_test(t, test_errors);
    tcase_add_test(t, test_f32_agrees_with_f64);
    tcase_add_test(t, test_static_sizes);
    suite_add_tcase(s, t);
    return s;
}

int
main(void)
{
    return ts_run_suite(suite());
}
