/* The libemd test vectors on the emulated Cortex-M4F (QEMU mps2-an386).
 *
 * For every signal and preset of emd_vectors.h (generated on the host by
 * gen_vectors.c with the host libemd) this runs emd_decompose_f32 and
 * emd_decompose_f64 on the target (and, for the EMD preset, the lean path
 * emd_decompose_lean_f32/f64, which must give the host's rows bit for bit)
 * and checks
 *   - the status and the number of rows equal the host's (exact);
 *   - every sample of every row equals the host's bit for bit (f32 and f64):
 *     the same code and the same IEEE operations under another compiler,
 *     -Os instead of -O3, the M4F's single-precision FPU and libgcc's soft
 *     double instead of SSE2.  C99 does not promise this; the build makes it
 *     hold (-ffp-contract=off: no fused multiply-adds, which the M4F has), and
 *     this test is what says it still does;
 *   - the rows add up to the input within float / double rounding
 *     (rows * 4 eps * max|x|), on the target's own result.
 * Prints one line per case with the largest deviation from the host
 * (relative to max|x|: 0 when bit-identical), and the totals; returns 0 when
 * everything passed (QEMU's exit status through semihosting).
 *
 * Built a second time as test_vectors_logger.elf with FW_LOGGER=1, against
 * the logger library (build-fw/logger/libemd_f32.a: float only, the
 * EMD_WITH_* options of EMD_LOGGER_OFF at 0): the f32 half of the same
 * checks for the presets that library carries (the default EMD_PRESET_IEMD
 * and EMD_PRESET_EMD, against the FULL host library's rows); for each preset
 * it left out, emd_opts_preset, emd_opts_check and emd_init_f32 must return
 * EMD_ENOTBUILT and emd_workspace_size_f32 0. */
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "emd/emd.h"
#include "emd_vectors.h"

#define NMAX 1024
#define RMAX 40

#ifndef FW_LOGGER
#define FW_LOGGER 0
#endif
#define FW_F64 (!FW_LOGGER) /* the logger library is float only */

#if FW_F64
static double ws64[NMAX * 16 + 1024], rows64[RMAX * NMAX];
#endif
/* workspaces must be EMD_ALIGN (8) aligned: double storage for both */
static double ws32[NMAX * 8 + 512];
static float rows32[RMAX * NMAX], x32[NMAX];
static int fails;

#if FW_LOGGER
/* the EMD_WITH_* options of the logger library (the same -D as it) */
#ifndef EMD_WITH_EFM
#define EMD_WITH_EFM 1
#endif
#ifndef EMD_WITH_SEGMENTS
#define EMD_WITH_SEGMENTS 1
#endif
#ifndef EMD_WITH_COUNT_STOPS
#define EMD_WITH_COUNT_STOPS 1
#endif
#ifndef EMD_WITH_SIMPLE_ENDS
#define EMD_WITH_SIMPLE_ENDS 1
#endif
#ifndef EMD_WITH_PYEMD
#define EMD_WITH_PYEMD 1
#endif

/* One option changed from the EMD preset at a time: emd_opts_check and
 * emd_init_f32 must give EMD_OK where the logger library has it and
 * EMD_ENOTBUILT where it was left out; an invalid value stays EMD_EINVAL. */
static int
check_options(void)
{
    static const char *const what[] = {
        "method IEMD",         "mean EFM",   "stop SD",           "stop S-number", "ends Wu-Huang",
        "ends end points",     "ends none",  "plateau ROUND",     "plateau DROP",  "natural spline",
        "EMD_F_SMALL_NATURAL", "stop FIXED", "ends MIRROR_TREND", "regroup 1.8",   "method 7"};
    const int built[] = {EMD_WITH_SEGMENTS,
                         EMD_WITH_EFM,
                         EMD_WITH_COUNT_STOPS,
                         EMD_WITH_COUNT_STOPS,
                         EMD_WITH_SIMPLE_ENDS,
                         EMD_WITH_SIMPLE_ENDS,
                         EMD_WITH_SIMPLE_ENDS,
                         EMD_WITH_PYEMD,
                         EMD_WITH_PYEMD,
                         EMD_WITH_PYEMD,
                         EMD_WITH_PYEMD,
                         1,
                         1,
                         1,
                         -1};
    int bad = 0, refused = 0;
    for (int k = 0; k < (int)(sizeof built / sizeof built[0]); k++) {
        emd_opts o;
        emd_f32 *st;
        (void)emd_opts_preset(&o, EMD_PRESET_EMD);
        switch (k) {
        case 0:
            o.method = EMD_METHOD_IEMD;
            break;
        case 1:
            o.mean = EMD_MEAN_EFM;
            break;
        case 2:
            o.stop = EMD_STOP_SD;
            break;
        case 3:
            o.stop = EMD_STOP_SNUMBER;
            break;
        case 4:
            o.ends = EMD_ENDS_WU_HUANG;
            break;
        case 5:
            o.ends = EMD_ENDS_ENDPOINTS;
            break;
        case 6:
            o.ends = EMD_ENDS_NONE;
            break;
        case 7:
            o.plateau = EMD_PLATEAU_ROUND;
            break;
        case 8:
            o.plateau = EMD_PLATEAU_DROP;
            break;
        case 9:
            o.spline = EMD_SPLINE_NATURAL;
            break;
        case 10:
            o.flags |= EMD_F_SMALL_NATURAL;
            break;
        case 11:
            o.stop = EMD_STOP_FIXED;
            break;
        case 12:
            o.ends = EMD_ENDS_MIRROR_TREND;
            break;
        case 13:
            o.regroup = 1.8;
            break;
        default:
            o.method = 7;
            break;
        }
        int want = built[k] > 0 ? EMD_OK : built[k] == 0 ? EMD_ENOTBUILT : EMD_EINVAL;
        int c = emd_opts_check(&o), i = emd_init_f32(&st, ws32, sizeof ws32, 512, &o);
        refused += want == EMD_ENOTBUILT;
        if (c != want || i != want) {
            printf("FAIL option %s: emd_opts_check %d, emd_init_f32 %d, expected %d\n", what[k], c,
                   i, want);
            bad++;
        }
    }
    printf("options: %d of %d single changes refused with EMD_ENOTBUILT, the others as"
           " expected\n",
           refused, (int)(sizeof built / sizeof built[0]));
    return bad;
}
#endif

static double
dabs(double v)
{
    return v < 0 ? -v : v;
}

static void
check(int ok, const char *what, int s, int p)
{
    if (!ok) {
        fails++;
        printf("FAIL %s %s: %s\n", fw_sig_name[s], fw_preset_name[p], what);
    }
}

int
main(void)
{
    double worst32 = 0, worst64 = 0, worst_sum32 = 0, worst_sum64 = 0;
    long bitexact32 = 0, bitexact64 = 0, total32 = 0, total64 = 0;
    int ran = 0, notbuilt = 0;
    for (int s = 0; s < FW_NSIG; s++) {
        size_t n = fw_sig_n[s];
        const double *x = fw_x[s];
        double xmax = 0;
        for (size_t i = 0; i < n; i++) {
            x32[i] = (float)x[i];
            if (dabs(x[i]) > xmax)
                xmax = dabs(x[i]);
        }
        for (int p = 0; p < FW_NPRESET; p++) {
            emd_opts o;
            emd_f32 *s32;
            int before = fails;
            int pr = emd_opts_preset(&o, fw_presets[p]);
#if FW_LOGGER
            if (pr == EMD_ENOTBUILT) {
                /* left out of the logger library: refused, never run */
                check(emd_opts_check(&o) == EMD_ENOTBUILT, "opts_check: not EMD_ENOTBUILT", s, p);
                check(emd_workspace_size_f32(n, &o) == 0, "workspace size not 0", s, p);
                check(emd_init_f32(&s32, ws32, sizeof ws32, n, &o) == EMD_ENOTBUILT,
                      "init f32: not EMD_ENOTBUILT", s, p);
                if (s == 0)
                    printf("%-8s not built in: emd_opts_preset, emd_opts_check, emd_init_f32"
                           " return %d (%s)\n",
                           fw_preset_name[p], EMD_ENOTBUILT, emd_strerror(EMD_ENOTBUILT));
                notbuilt++;
                continue;
            }
#endif
            check(pr == EMD_OK, "preset", s, p);
            check(emd_init_f32(&s32, ws32, sizeof ws32, n, &o) == EMD_OK, "init f32", s, p);
#if FW_F64
            emd_f64 *s64;
            check(emd_init_f64(&s64, ws64, sizeof ws64, n, &o) == EMD_OK, "init f64", s, p);
#endif
            if (fails != before)
                continue;
            ran++;
            size_t r32 = RMAX, r64 = 0;
            int rc32 = emd_decompose_f32(s32, x32, rows32, n, &r32, NULL);
            check(rc32 == fw_expect[s][p].rc32, "f32 status differs from the host", s, p);
            check(r32 == fw_expect[s][p].nr32, "f32 IMF count differs from the host", s, p);
#if FW_F64
            r64 = RMAX;
            int rc64 = emd_decompose_f64(s64, x, rows64, n, &r64, NULL);
            check(rc64 == fw_expect[s][p].rc64, "f64 status differs from the host", s, p);
            check(r64 == fw_expect[s][p].nr64, "f64 IMF count differs from the host", s, p);
            if (r64 != fw_expect[s][p].nr64)
                continue;
#endif
            if (r32 != fw_expect[s][p].nr32)
                continue;
            double d32 = 0, d64 = 0, e32 = 0, e64 = 0;
            long same32 = 0, same64 = 0;
            for (size_t k = 0; k < r32 * n; k++) {
                double d = dabs((double)rows32[k] - (double)fw_expect[s][p].r32[k]);
                same32 += memcmp(&rows32[k], &fw_expect[s][p].r32[k], sizeof(float)) == 0;
                d32 = d > d32 ? d : d32;
            }
#if FW_F64
            for (size_t k = 0; k < r64 * n; k++) {
                double d = dabs(rows64[k] - fw_expect[s][p].r64[k]);
                same64 += memcmp(&rows64[k], &fw_expect[s][p].r64[k], sizeof(double)) == 0;
                d64 = d > d64 ? d : d64;
            }
#endif
            bitexact32 += same32;
            bitexact64 += same64;
            total32 += (long)(r32 * n);
            total64 += (long)(r64 * n);
            for (size_t i = 0; i < n; i++) {
                float a = 0;
                double b = 0;
                for (size_t k = 0; k < r32; k++)
                    a += rows32[k * n + i];
#if FW_F64
                for (size_t k = 0; k < r64; k++)
                    b += rows64[k * n + i];
#else
                b = x[i];
#endif
                double ea = dabs((double)a - (double)x32[i]), eb = dabs(b - x[i]);
                e32 = ea > e32 ? ea : e32;
                e64 = eb > e64 ? eb : e64;
            }
            d32 /= xmax;
            d64 /= xmax;
            e32 /= xmax;
            e64 /= xmax;
            check(same32 == (long)(r32 * n), "f32 rows not bit-identical to the host's", s, p);
            check(e32 <= 4.0 * (double)r32 * (double)FLT_EPSILON, "f32 rows do not add up", s, p);
#if FW_F64
            check(same64 == (long)(r64 * n), "f64 rows not bit-identical to the host's", s, p);
            check(e64 <= 4.0 * (double)r64 * DBL_EPSILON, "f64 rows do not add up", s, p);
#endif
#if FW_F64
            printf("%-8s %-8s n=%4u rows f32 %2u f64 %2u | vs host f32 %.2e f64 %.2e |"
                   " sum f32 %.2e f64 %.2e\n",
                   fw_sig_name[s], fw_preset_name[p], (unsigned)n, (unsigned)r32, (unsigned)r64,
                   d32, d64, e32, e64);
#else
            printf("%-8s %-8s n=%4u rows f32 %2u | vs host f32 %.2e | sum f32 %.2e\n",
                   fw_sig_name[s], fw_preset_name[p], (unsigned)n, (unsigned)r32, d32, e32);
#endif
            if (fw_presets[p] == EMD_PRESET_EMD) {
                /* the lean path on the target: the host's full-engine rows,
                 * bit for bit (they are identical on the host) */
                o.flags |= EMD_F_LEAN;
                check(emd_init_f32(&s32, ws32, sizeof ws32, n, &o) == EMD_OK, "lean init f32", s,
                      p);
                size_t l32 = RMAX;
                int lc32 = emd_decompose_lean_f32(s32, x32, rows32, n, &l32, NULL);
                same32 = same64 = 0;
                for (size_t k = 0; l32 == r32 && k < l32 * n; k++)
                    same32 += memcmp(&rows32[k], &fw_expect[s][p].r32[k], sizeof(float)) == 0;
                check(lc32 == rc32 && l32 == r32 && same32 == (long)(r32 * n),
                      "lean f32 rows differ from the host's full engine", s, p);
#if FW_F64
                check(emd_init_f64(&s64, ws64, sizeof ws64, n, &o) == EMD_OK, "lean init f64", s,
                      p);
                size_t l64 = RMAX;
                int lc64 = emd_decompose_lean_f64(s64, x, rows64, n, &l64, NULL);
                for (size_t k = 0; l64 == r64 && k < l64 * n; k++)
                    same64 += memcmp(&rows64[k], &fw_expect[s][p].r64[k], sizeof(double)) == 0;
                check(lc64 == rc64 && l64 == r64 && same64 == (long)(r64 * n),
                      "lean f64 rows differ from the host's full engine", s, p);
#endif
#if FW_F64
                printf("%-8s lean     n=%4u: %ld of %u f32 and %ld of %u f64 samples"
                       " bit-identical to the host\n",
                       fw_sig_name[s], (unsigned)n, same32, (unsigned)(r32 * n), same64,
                       (unsigned)(r64 * n));
#else
                printf("%-8s lean     n=%4u: %ld of %u f32 samples bit-identical to the host\n",
                       fw_sig_name[s], (unsigned)n, same32, (unsigned)(r32 * n));
#endif
            }
            worst32 = d32 > worst32 ? d32 : worst32;
            worst64 = d64 > worst64 ? d64 : worst64;
            worst_sum32 = e32 > worst_sum32 ? e32 : worst_sum32;
            worst_sum64 = e64 > worst_sum64 ? e64 : worst_sum64;
        }
    }
#if FW_F64
    printf("largest deviation from the host (relative to max|x|): f32 %.3e, f64 %.3e\n", worst32,
           worst64);
    printf("bit-identical samples (all required): f32 %ld of %ld, f64 %ld of %ld\n", bitexact32,
           total32, bitexact64, total64);
    printf("largest |sum of rows - x| / max|x|: f32 %.3e, f64 %.3e\n", worst_sum32, worst_sum64);
#else
    (void)worst64, (void)worst_sum64, (void)bitexact64, (void)total64;
    printf("largest deviation from the host (relative to max|x|): f32 %.3e\n", worst32);
    printf("bit-identical samples (all required): f32 %ld of %ld\n", bitexact32, total32);
    printf("largest |sum of rows - x| / max|x|: f32 %.3e\n", worst_sum32);
#endif
    printf("cases run: %d, presets not built in (refused with EMD_ENOTBUILT): %d\n", ran, notbuilt);
#if FW_LOGGER
    fails += check_options();
    /* the logger library carries the default (EMD_PRESET_IEMD) and EMD */
    for (int p = 0; p < FW_NPRESET; p++)
        if (fw_presets[p] == EMD_PRESET_IEMD || fw_presets[p] == EMD_PRESET_EMD) {
            emd_opts o;
            check(emd_opts_preset(&o, fw_presets[p]) == EMD_OK, "carried preset refused", 0, p);
        }
    if (ran < 2 * FW_NSIG) {
        fails++;
        printf("FAIL: only %d cases ran\n", ran);
    }
#endif
    printf("%s\n", fails ? "FAIL" : "PASS");
    return fails ? 1 : 0;
}
