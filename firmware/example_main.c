/* Example firmware: decompose one block of 1024 float samples on a
 * Cortex-M4F with static buffers only (no malloc), sized at compile time
 * with emd/emd_static.h.  This is the part a logger copies: the buffers,
 * the options, one emd_decompose_lean_f32() per block: classic EMD in the
 * lean workspace (EMD_F_LEAN, 8 bytes per sample + 608 bytes at most), which
 * sifts each IMF in its own row of the rows buffer.
 *
 * The block is synthetic and deterministic, shaped like an axle-box
 * acceleration record in the distance domain: a low harmonic of period 128
 * samples (a wheel / track wavelength), a tone of period 16 samples and a
 * little pseudo-noise.  The program checks real values and exits 0 when all
 * pass, 1 otherwise (QEMU's exit status through semihosting):
 *   1. the static sizes equal the library's run-time sizes (a boot check;
 *      also checks emd_static.h against this build of libemd on the target);
 *   2. emd_decompose_lean_f32 succeeds within the static rows buffer, and
 *      the lean workspace is <= 8 bytes per sample + 1 KiB;
 *   3. the rows add up to x: max |sum_k rows[k][i] - x[i]| <= 4 * rows *
 *      FLT_EPSILON * max|x| (float rounding of the running residue);
 *   4. the IMF whose zero-crossing period is nearest 16 samples has a period
 *      within 16 +- 20 % and an energy share sum_i c[i]^2 / sum_i x[i]^2
 *      within 5 % (relative) of the analytic share of the tone, A2^2/2 /
 *      (A1^2/2 + A2^2/2 + noise variance); the same for the period-128
 *      harmonic (the end effects of the envelope mean take 0.2 to 4.4 % of
 *      its energy, depending on its phase at the block ends);
 * and prints the RAM it used.  Run: firmware/run_qemu.sh qemu-system-arm
 * example.elf (CTest fw/qemu_example). */
#include <float.h>
#include <stdint.h>
#include <stdio.h>

#include "emd/emd.h"
#include "emd/emd_static.h"

#define N          1024  /* samples per block */
#define MAX_IMFS   5     /* IMFs per block at most; the residue is the last row */
#define P_LOW      128.0 /* period of the low harmonic, samples */
#define P_HIGH     16.0  /* period of the tone, samples */
#define A_LOW      1.0f  /* amplitudes */
#define A_HIGH     0.4f
#define A_NOISE    0.01f /* uniform pseudo-noise in [-A_NOISE, A_NOISE] */
#define PERIOD_TOL 0.20  /* relative, zero-crossing period */
#define SHARE_TOL  0.05  /* relative, energy share */

/* ---- the static memory: what a logger reserves ---------------------- */
#define N_ROWS   EMD_MAX_ROWS(N, MAX_IMFS) /* MAX_IMFS + 1 */
#define WS_BYTES EMD_WORKSPACE_F32_LEAN(N) /* EMD preset + EMD_F_LEAN */
/* uint64_t elements: EMD_ALIGN (8) aligned without any attribute */
static uint64_t workspace[EMD_WORDS(WS_BYTES)];
static float x[N];
static float rows[N_ROWS * N];

static int fails;

static void
check(int ok, const char *what)
{
    if (!ok) {
        fails++;
        printf("FAIL %s\n", what);
    }
}

static double
dabs(double v)
{
    return v < 0 ? -v : v;
}

/* sin(2 pi t / period) without libm: reduce to [-pi, pi], then an odd
 * polynomial (Taylor to x^11, error < 6e-8 on [-pi/2, pi/2] after folding). */
static float
sin_period(uint32_t t, uint32_t period)
{
    const float pi = 3.14159265358979f;
    float u = (float)(t % period) / (float)period;   /* [0, 1) */
    float a = 2.0f * pi * (u < 0.5f ? u : u - 1.0f); /* [-pi, pi) */
    if (a > 0.5f * pi)
        a = pi - a;
    else if (a < -0.5f * pi)
        a = -pi - a;
    float a2 = a * a;
    return a * (1.0f +
                a2 * (-1.0f / 6 +
                      a2 * (1.0f / 120 +
                            a2 * (-1.0f / 5040 + a2 * (1.0f / 362880 + a2 * (-1.0f / 39916800))))));
}

/* deterministic pseudo-noise: a 32-bit LCG, uniform in [-1, 1) */
static float
noise(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (float)(*s >> 8) * (2.0f / 16777216.0f) - 1.0f;
}

/* 2 n / (zero crossings): the mean period of an oscillation, samples */
static double
zc_period(const float *c, size_t n)
{
    size_t zc = 0;
    for (size_t i = 1; i < n; i++)
        zc += (c[i - 1] < 0.0f) != (c[i] < 0.0f);
    return zc == 0 ? 0.0 : 2.0 * (double)n / (double)zc;
}

/* boot check: emd_static.h agrees with the library linked (not needed in a
 * logger beyond the size of its own workspace) */
static void
check_static_sizes(void)
{
    static const int32_t presets[5] = {EMD_PRESET_IEMD_EFM, EMD_PRESET_IEMD_ENV, EMD_PRESET_EMD,
                                       EMD_PRESET_PYEMD, EMD_PRESET_EEMD};
    const size_t mac[5] = {EMD_WORKSPACE_F32_IEMD_EFM(N), EMD_WORKSPACE_F32_IEMD_ENV(N),
                           EMD_WORKSPACE_F32_EMD(N), EMD_WORKSPACE_F32_PYEMD(N),
                           EMD_WORKSPACE_F32_EEMD(N)};
    emd_opts o;
    emd_ens_opts e;
    emd_ens_opts_init(&e);
    for (int p = 0; p < 5; p++) {
        check(emd_opts_preset(&o, presets[p]) == EMD_OK, "preset");
        check(emd_workspace_size_f32(N, &o) == mac[p], "preset size != emd_static.h");
        check(emd_workspace_size_f32(N, &o) <= EMD_WORKSPACE_MAX_F32(N), "size > MAX");
    }
    o.mirror_n = EMD_STATIC_MAX_MIRROR;
    o.min_seg_halfwaves = EMD_STATIC_MIN_SEG_HALFWAVES;
    o.method = EMD_METHOD_IEMD;
    o.mean = EMD_MEAN_EFM;
    check(emd_workspace_size_f32(N, &o) == EMD_WORKSPACE_MAX_F32(N), "MAX != largest layout");
    check(emd_hht_workspace_size_f32(N) == EMD_HHT_WORKSPACE_F32(N), "hht size != emd_static.h");
    check(emd_opts_preset(&o, EMD_PRESET_EEMD) == EMD_OK, "preset");
    check(emd_ens_workspace_size_f32(N, &o, &e) == EMD_ENS_WORKSPACE_F32_EEMD(N),
          "ensemble size != emd_static.h");
    for (int p = 2; p < 5; p++) { /* EMD, PYEMD, EEMD: the lean layout */
        check(emd_opts_preset(&o, presets[p]) == EMD_OK, "preset");
        o.flags |= EMD_F_LEAN;
        check(emd_workspace_size_f32(N, &o) == EMD_WORKSPACE_F32_LEAN(N),
              "lean size != emd_static.h");
    }
}

int
main(void)
{
    check_static_sizes();

    /* the block */
    uint32_t seed = 12345u;
    float xmax = 0.0f;
    for (uint32_t i = 0; i < N; i++) {
        x[i] = A_LOW * sin_period(i, (uint32_t)P_LOW) +
               A_HIGH * sin_period(i + 3u, (uint32_t)P_HIGH) + A_NOISE * noise(&seed);
        float a = x[i] < 0.0f ? -x[i] : x[i];
        xmax = a > xmax ? a : xmax;
    }

    /* the decomposition: classic EMD (envelope mean, Rilling stop) in the
     * lean workspace; the rows are the same as emd_decompose_f32's in the
     * full one, bit for bit */
    emd_opts o;
    emd_f32 *st;
    check(emd_opts_preset(&o, EMD_PRESET_EMD) == EMD_OK, "preset");
    o.max_imfs = MAX_IMFS;
    o.flags |= EMD_F_LEAN;
    check(WS_BYTES <= 8u * N + 1024u, "lean workspace > 8 B per sample + 1 KiB");
    check(emd_workspace_size_f32(N, &o) == WS_BYTES, "workspace size != emd_static.h");
    int rc = emd_init_f32(&st, workspace, sizeof workspace, N, &o);
    check(rc == EMD_OK, "emd_init_f32");
    if (rc != EMD_OK) {
        printf("emd_init_f32: %s\nFAIL\n", emd_strerror(rc));
        return 1;
    }
    size_t nr = N_ROWS;
    rc = emd_decompose_lean_f32(st, x, rows, N, &nr, NULL);
    check(rc == EMD_OK || rc == EMD_TRUNCATED, "emd_decompose_lean_f32");
    printf("emd_decompose_lean_f32: %s, %u rows (%u IMFs + residue)\n", emd_strerror(rc),
           (unsigned)nr, (unsigned)(nr - 1u));
    if (rc < 0 || nr < 3) {
        printf("FAIL\n");
        return 1;
    }

    /* 3. reconstruction, in float as the logger would */
    float err = 0.0f;
    for (size_t i = 0; i < N; i++) {
        float s = 0.0f;
        for (size_t k = 0; k < nr; k++)
            s += rows[k * N + i];
        float d = s - x[i] < 0.0f ? x[i] - s : s - x[i];
        err = d > err ? d : err;
    }
    double rec = (double)err / (double)xmax, rec_tol = 4.0 * (double)nr * (double)FLT_EPSILON;
    check(rec <= rec_tol, "rows do not add up to x");

    /* 4. the two components: the IMF nearest each period, its energy share */
    double pct[N_ROWS], per[N_ROWS];
    float ex = 0.0f;
    for (size_t i = 0; i < N; i++)
        ex += x[i] * x[i];
    for (size_t k = 0; k < nr; k++) {
        float e = 0.0f;
        for (size_t i = 0; i < N; i++)
            e += rows[k * N + i] * rows[k * N + i];
        pct[k] = 100.0 * (double)e / (double)ex; /* share of the block's energy */
    }
    double sl = (double)A_LOW * (double)A_LOW / 2, sh = (double)A_HIGH * (double)A_HIGH / 2;
    double sn = (double)A_NOISE * (double)A_NOISE / 3; /* variance of U(-a, a) */
    double want[2] = {100.0 * sh / (sl + sh + sn), 100.0 * sl / (sl + sh + sn)};
    const double period[2] = {P_HIGH, P_LOW};
    size_t best[2] = {0, 0};
    for (size_t k = 0; k + 1 < nr; k++) {
        per[k] = zc_period(rows + k * N, N);
        printf("  IMF %u: zero-crossing period %7.2f samples, energy %6.2f %%\n", (unsigned)(k + 1),
               per[k], pct[k]);
        for (int c = 0; c < 2; c++) {
            double r = per[k] / period[c], rb = per[best[c]] / period[c];
            if (r > 0 && (rb <= 0 || (r < 1 ? 1 / r : r) < (rb < 1 ? 1 / rb : rb)))
                best[c] = k;
        }
    }
    printf("  residue: energy %6.2f %%\n", pct[nr - 1]);
    for (int c = 0; c < 2; c++) {
        size_t k = best[c];
        double dp = dabs(per[k] - period[c]) / period[c], ds = dabs(pct[k] - want[c]) / want[c];
        printf("period %5.1f: IMF %u, period %.2f (%+.1f %%), energy share %.2f %% vs analytic"
               " %.2f %% (%+.2f %% relative)\n",
               period[c], (unsigned)(k + 1), per[k], 100.0 * (per[k] / period[c] - 1.0), pct[k],
               want[c], 100.0 * (pct[k] / want[c] - 1.0));
        check(dp <= PERIOD_TOL, "IMF period off");
        check(ds <= SHARE_TOL, "IMF energy share off");
    }
    check(best[0] != best[1], "the two tones in one IMF");

    /* the RAM report */
    size_t ws_b = sizeof workspace, rows_b = sizeof rows, x_b = sizeof x;
    printf("RAM: workspace %u B (%.2f B/sample, EMD_WORKSPACE_F32_LEAN(%d)), rows %u B"
           " (%u rows x %d x 4), input %u B; total %u B = %.2f B/sample\n",
           (unsigned)ws_b, (double)ws_b / N, N, (unsigned)rows_b, (unsigned)N_ROWS, N,
           (unsigned)x_b, (unsigned)(ws_b + rows_b + x_b), (double)(ws_b + rows_b + x_b) / N);
    printf("reconstruction: max|sum rows - x| / max|x| = %.3e (tolerance %.3e)\n", rec, rec_tol);
    printf("%s\n", fails ? "FAIL" : "PASS");
    return fails ? 1 : 0;
}
