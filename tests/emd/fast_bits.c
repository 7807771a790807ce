/* fast_bits: prints one FNV-1a hash of the output bits per decomposition,
 * for a set of signals (dense noise, three sines, a chirp, a quantised
 * signal with plateaus, a short noise), every preset with its own stop rule
 * and with 10 fixed sifts, f32 and f64, the lean workspace, EEMD and CEEMDAN
 * (with and without the noise-mode cache).  Built three times (tests/emd/
 * CMakeLists.txt): against libemd as shipped, against libemd built with
 * -DEMDI_SIMD_OFF and against libemd compiled with -DEMDI_HOST_FAST=0 (the
 * small code of the firmware, without the host-only speed-ups); the test
 * compares the outputs, which must be equal line for line: the speed-ups
 * keep every bit.
 *
 * fast_bits --sweep prints the wider sweep instead (not in CTest, about 30 s
 * of CPU): five signals (the four above and bursts with gaps that IEMD
 * segments) at n = 1200 and 41, every preset x every end rule x every stop
 * rule x {as is, plateau DROP, the other spline, the other mean}, f32 and
 * f64, the full and (classic EMD) the lean workspace: 13 200 lines.
 * bench/bits_sweep.sh builds it against the lib/emd of a revision and of the
 * working tree (host code and -DEMDI_HOST_FAST=0, the firmware's code) and
 * compares the outputs: a change meant to keep every bit must print the same
 * lines. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "emd/emd.h"

static uint64_t
fnv(uint64_t h, const void *p, size_t b)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < b; i++)
        h = (h ^ c[i]) * 1099511628211ull;
    return h;
}

static uint64_t rng = 88172645463325252ull;

static double
unif(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

static void
signal(int kind, double *x, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / (double)n;
        switch (kind) {
        case 0: /* dense noise (sum of uniforms) */
            x[i] = unif() + unif() + unif() - 1.5;
            break;
        case 1:
            x[i] = sin(2 * M_PI * 5 * t) + 0.5 * sin(2 * M_PI * 40 * t) +
                   0.2 * sin(2 * M_PI * 200 * t);
            break;
        case 2: { /* chirp, 1/200 to 1/4 cycles per sample */
            double f0 = 1.0 / 200, f1 = 0.25, ii = (double)i;
            x[i] = sin(2 * M_PI * (f0 * ii + 0.5 * (f1 - f0) * ii * ii / (double)(n - 1)));
            break;
        }
        case 4: /* intermittent bursts (IEMD segments) */
            x[i] = 0.3 * sin(2 * M_PI * 9 * t) +
                   (((i / 97) % 3) == 0 ? sin(2 * M_PI * (double)i / 7.0) : 0.0) + 0.01 * unif();
            break;
        default: /* quantised: plateaus of every length */
            x[i] = floor(8 * sin(2 * M_PI * 7 * t) + 3 * unif());
            break;
        }
    }
}

static void *
amem(size_t b)
{
    void *p = NULL;
    if (posix_memalign(&p, 64, b ? b : 8) != 0)
        exit(70);
    return p;
}

static void
emd64(const char *tag, const double *x, size_t n, const emd_opts *o, int lean)
{
    size_t b = emd_workspace_size_f64(n, o), M = emd_max_rows(n, o);
    void *mem = amem(b);
    double *rows = calloc(M * n, sizeof(double));
    emd_f64 *st;
    size_t got = M;
    int rc = emd_init_f64(&st, mem, b, n, o);
    if (rc == EMD_OK)
        rc = lean ? emd_decompose_lean_f64(st, x, rows, n, &got, NULL)
                  : emd_decompose_f64(st, x, rows, n, &got, NULL);
    printf("%s f64%s rc=%d rows=%zu %016llx\n", tag, lean ? " lean" : "", rc, got,
           (unsigned long long)fnv(1469598103934665603ull, rows, got * n * sizeof(double)));
    free(rows);
    free(mem);
}

static void
emd32(const char *tag, const double *xd, size_t n, const emd_opts *o, int lean)
{
    size_t b = emd_workspace_size_f32(n, o), M = emd_max_rows(n, o);
    void *mem = amem(b);
    float *x = malloc(n * sizeof(float)), *rows = calloc(M * n, sizeof(float));
    for (size_t i = 0; i < n; i++)
        x[i] = (float)xd[i];
    emd_f32 *st;
    size_t got = M;
    int rc = emd_init_f32(&st, mem, b, n, o);
    if (rc == EMD_OK)
        rc = lean ? emd_decompose_lean_f32(st, x, rows, n, &got, NULL)
                  : emd_decompose_f32(st, x, rows, n, &got, NULL);
    printf("%s f32%s rc=%d rows=%zu %016llx\n", tag, lean ? " lean" : "", rc, got,
           (unsigned long long)fnv(1469598103934665603ull, rows, got * n * sizeof(float)));
    free(rows);
    free(x);
    free(mem);
}

static void
ens64(const char *tag, const double *x, size_t n, int method, int cached)
{
    emd_opts o;
    emd_opts_preset(&o, EMD_PRESET_EEMD);
    emd_ens_opts e;
    emd_ens_opts_init(&e);
    e.method = method;
    e.members = 4;
    e.seed = 5;
    size_t b = emd_ens_workspace_size_f64(n, &o, &e), M = emd_ens_rows(n, &e);
    size_t cb = cached ? emd_ceemdan_cache_size_f64(n, e.members) : 0;
    void *mem = amem(b), *cache = amem(cb);
    double *rows = calloc(M * n, sizeof(double));
    emd_ens_f64 *st;
    size_t got = M;
    int rc = emd_ens_init_f64(&st, mem, b, n, &o, &e);
    if (rc == EMD_OK)
        rc = emd_ens_decompose_cached_f64(st, x, rows, n, &got, cb ? cache : NULL, cb);
    printf("%s %s%s rc=%d rows=%zu %016llx\n", tag, method ? "ceemdan" : "eemd",
           cached ? " cached" : "", rc, got,
           (unsigned long long)fnv(1469598103934665603ull, rows, got * n * sizeof(double)));
    free(rows);
    free(cache);
    free(mem);
}

/* the sweep of bench/bits_sweep.sh: its rows print the tag, so that a
 * changed line names its case */
static void
sweep(void)
{
    const size_t sizes[2] = {1200, 41};
    for (int kind = 0; kind < 5; kind++)
        for (int s = 0; s < 2; s++) {
            size_t n = sizes[s];
            double *x = malloc(n * sizeof(double));
            signal(kind, x, n);
            for (int p = 0; p < 6; p++)
                for (int e = 0; e < 5; e++)
                    for (int st = 0; st < 4; st++)
                        for (int v = 0; v < 4; v++) {
                            char tag[96];
                            emd_opts o;
                            emd_opts_preset(&o, p);
                            o.ends = e;
                            o.stop = st;
                            if (st == EMD_STOP_FIXED)
                                o.fixed_sifts = 7;
                            if (v == 1)
                                o.plateau = EMD_PLATEAU_DROP;
                            if (v == 2)
                                o.spline = 1 - o.spline;
                            if (v == 3) {
                                o.mean = 1 - o.mean;
                                o.mirror_n = 3;
                            }
                            if (emd_opts_check(&o) != EMD_OK)
                                continue;
                            snprintf(tag, sizeof tag, "k=%d n=%zu p=%d e=%d s=%d v=%d", kind, n, p,
                                     e, st, v);
                            emd64(tag, x, n, &o, 0);
                            emd32(tag, x, n, &o, 0);
                            if (o.method == EMD_METHOD_EMD && o.mean == EMD_MEAN_ENV &&
                                o.regroup == 0.0) {
                                o.flags |= EMD_F_LEAN;
                                emd64(tag, x, n, &o, 1);
                                emd32(tag, x, n, &o, 1);
                            }
                        }
            free(x);
        }
}

int
main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "--sweep") == 0) {
        sweep();
        return 0;
    }
    if (argc != 1) {
        fprintf(stderr, "usage: fast_bits [--sweep]\n");
        return 64;
    }
    const size_t sizes[2] = {2500, 37};
    const int presets[6] = {EMD_PRESET_IEMD_EFM, EMD_PRESET_IEMD_ENV, EMD_PRESET_EMD,
                            EMD_PRESET_PYEMD,    EMD_PRESET_EEMD,     EMD_PRESET_IEMD};
    for (int kind = 0; kind < 4; kind++) {
        for (int s = 0; s < 2; s++) {
            size_t n = sizes[s];
            double *x = malloc(n * sizeof(double));
            signal(kind, x, n);
            for (int p = 0; p < 6; p++) {
                for (int fixed = 0; fixed < 2; fixed++) {
                    char tag[64];
                    snprintf(tag, sizeof tag, "signal=%d n=%zu preset=%d fixed=%d", kind, n,
                             presets[p], fixed);
                    emd_opts o;
                    emd_opts_preset(&o, presets[p]);
                    if (fixed) {
                        o.stop = EMD_STOP_FIXED;
                        o.fixed_sifts = 10;
                    }
                    emd64(tag, x, n, &o, 0);
                    emd32(tag, x, n, &o, 0);
                    if (o.method == EMD_METHOD_EMD && o.mean == EMD_MEAN_ENV && o.regroup == 0.0) {
                        o.flags |= EMD_F_LEAN;
                        emd64(tag, x, n, &o, 1);
                        emd32(tag, x, n, &o, 1);
                    }
                }
            }
            if (s == 0 && kind < 2) {
                char tag[64];
                snprintf(tag, sizeof tag, "signal=%d n=%zu", kind, n / 4);
                ens64(tag, x, n / 4, EMD_ENS_EEMD, 0);
                ens64(tag, x, n / 4, EMD_ENS_CEEMDAN, 0);
                ens64(tag, x, n / 4, EMD_ENS_CEEMDAN, 1);
            }
            free(x);
        }
    }
    return 0;
}
