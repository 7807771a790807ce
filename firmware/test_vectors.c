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
 * everything passed (QEMU's exit status through semihosting). */
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "emd/emd.h"
#include "emd_vectors.h"

#define NMAX 1024
#define RMAX 40

static double ws64[NMAX * 16 + 1024], rows64[RMAX * NMAX];
/* workspaces must be EMD_ALIGN (8) aligned: double storage for both */
static double ws32[NMAX * 8 + 512];
static float rows32[RMAX * NMAX], x32[NMAX];
static int fails;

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
            emd_f64 *s64;
            int before = fails;
            check(emd_opts_preset(&o, fw_presets[p]) == EMD_OK, "preset", s, p);
            check(emd_init_f32(&s32, ws32, sizeof ws32, n, &o) == EMD_OK, "init f32", s, p);
            check(emd_init_f64(&s64, ws64, sizeof ws64, n, &o) == EMD_OK, "init f64", s, p);
            if (fails != before)
                continue;
            size_t r32 = RMAX, r64 = RMAX;
            int rc32 = emd_decompose_f32(s32, x32, rows32, n, &r32, NULL);
            int rc64 = emd_decompose_f64(s64, x, rows64, n, &r64, NULL);
            check(rc32 == fw_expect[s][p].rc32, "f32 status differs from the host", s, p);
            check(rc64 == fw_expect[s][p].rc64, "f64 status differs from the host", s, p);
            check(r32 == fw_expect[s][p].nr32, "f32 IMF count differs from the host", s, p);
            check(r64 == fw_expect[s][p].nr64, "f64 IMF count differs from the host", s, p);
            if (r32 != fw_expect[s][p].nr32 || r64 != fw_expect[s][p].nr64)
                continue;
            double d32 = 0, d64 = 0, e32 = 0, e64 = 0;
            long same32 = 0, same64 = 0;
            for (size_t k = 0; k < r32 * n; k++) {
                double d = dabs((double)rows32[k] - (double)fw_expect[s][p].r32[k]);
                same32 += memcmp(&rows32[k], &fw_expect[s][p].r32[k], sizeof(float)) == 0;
                d32 = d > d32 ? d : d32;
            }
            for (size_t k = 0; k < r64 * n; k++) {
                double d = dabs(rows64[k] - fw_expect[s][p].r64[k]);
                same64 += memcmp(&rows64[k], &fw_expect[s][p].r64[k], sizeof(double)) == 0;
                d64 = d > d64 ? d : d64;
            }
            bitexact32 += same32;
            bitexact64 += same64;
            total32 += (long)(r32 * n);
            total64 += (long)(r64 * n);
            for (size_t i = 0; i < n; i++) {
                float a = 0;
                double b = 0;
                for (size_t k = 0; k < r32; k++)
                    a += rows32[k * n + i];
                for (size_t k = 0; k < r64; k++)
                    b += rows64[k * n + i];
                double ea = dabs((double)a - (double)x32[i]), eb = dabs(b - x[i]);
                e32 = ea > e32 ? ea : e32;
                e64 = eb > e64 ? eb : e64;
            }
            d32 /= xmax;
            d64 /= xmax;
            e32 /= xmax;
            e64 /= xmax;
            check(same32 == (long)(r32 * n), "f32 rows not bit-identical to the host's", s, p);
            check(same64 == (long)(r64 * n), "f64 rows not bit-identical to the host's", s, p);
            check(e32 <= 4.0 * (double)r32 * (double)FLT_EPSILON, "f32 rows do not add up", s, p);
            check(e64 <= 4.0 * (double)r64 * DBL_EPSILON, "f64 rows do not add up", s, p);
            printf("%-8s %-8s n=%4u rows f32 %2u f64 %2u | vs host f32 %.2e f64 %.2e |"
                   " sum f32 %.2e f64 %.2e\n",
                   fw_sig_name[s], fw_preset_name[p], (unsigned)n, (unsigned)r32, (unsigned)r64,
                   d32, d64, e32, e64);
            if (fw_presets[p] == EMD_PRESET_EMD) {
                /* the lean path on the target: the host's full-engine rows,
                 * bit for bit (they are identical on the host) */
                o.flags |= EMD_F_LEAN;
                check(emd_init_f32(&s32, ws32, sizeof ws32, n, &o) == EMD_OK, "lean init f32", s,
                      p);
                check(emd_init_f64(&s64, ws64, sizeof ws64, n, &o) == EMD_OK, "lean init f64", s,
                      p);
                size_t l32 = RMAX, l64 = RMAX;
                int lc32 = emd_decompose_lean_f32(s32, x32, rows32, n, &l32, NULL);
                int lc64 = emd_decompose_lean_f64(s64, x, rows64, n, &l64, NULL);
                same32 = same64 = 0;
                for (size_t k = 0; l32 == r32 && k < l32 * n; k++)
                    same32 += memcmp(&rows32[k], &fw_expect[s][p].r32[k], sizeof(float)) == 0;
                for (size_t k = 0; l64 == r64 && k < l64 * n; k++)
                    same64 += memcmp(&rows64[k], &fw_expect[s][p].r64[k], sizeof(double)) == 0;
                check(lc32 == rc32 && l32 == r32 && same32 == (long)(r32 * n),
                      "lean f32 rows differ from the host's full engine", s, p);
                check(lc64 == rc64 && l64 == r64 && same64 == (long)(r64 * n),
                      "lean f64 rows differ from the host's full engine", s, p);
                printf("%-8s lean     n=%4u: %ld of %u f32 and %ld of %u f64 samples"
                       " bit-identical to the host\n",
                       fw_sig_name[s], (unsigned)n, same32, (unsigned)(r32 * n), same64,
                       (unsigned)(r64 * n));
            }
            worst32 = d32 > worst32 ? d32 : worst32;
            worst64 = d64 > worst64 ? d64 : worst64;
            worst_sum32 = e32 > worst_sum32 ? e32 : worst_sum32;
            worst_sum64 = e64 > worst_sum64 ? e64 : worst_sum64;
        }
    }
    printf("largest deviation from the host (relative to max|x|): f32 %.3e, f64 %.3e\n", worst32,
           worst64);
    printf("bit-identical samples (all required): f32 %ld of %ld, f64 %ld of %ld\n", bitexact32,
           total32, bitexact64, total64);
    printf("largest |sum of rows - x| / max|x|: f32 %.3e, f64 %.3e\n", worst_sum32, worst_sum64);
    printf("%s\n", fails ? "FAIL" : "PASS");
    return fails ? 1 : 0;
}
