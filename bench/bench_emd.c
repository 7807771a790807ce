/*
 * bench_emd -- time one libemd decomposition setting on one input signal.
 *
 *   bench_emd --input FILE.f64 --signal NAME --preset SETTING
 *             [--reps R] [--warmup W] [--f32]
 *
 * FILE holds native float64 samples.  Settings (docs/emd-peers.md §2 "fixed10"):
 *   emd       EMD_PRESET_EMD, stop FIXED, 10 sifts per IMF, max_imfs 10
 *   pyemd     EMD_PRESET_PYEMD (fixed 10 sifts), max_imfs 10
 *   iemd-efm  EMD_PRESET_IEMD_EFM as shipped (Rilling stop, max_imfs 0)
 *   iemd-env  EMD_PRESET_IEMD_ENV as shipped (Rilling stop, max_imfs 0)
 *   emd-lean  emd in the lean workspace (EMD_F_LEAN, emd_decompose_lean_*):
 *             the same rows bit for bit, about 2 reals per sample
 *   emd-rilling, emd-rilling-lean  EMD_PRESET_EMD as shipped (Rilling
 *             stop, max_imfs 10), full and lean
 * The fixed-sift settings decompose into caller rows (11 x N, like the peers'
 * M x N output); the IEMD settings stream with emd_begin/emd_next into one
 * IMF buffer (their IMF count is not bounded by max_imfs).
 *
 * One process per (signal, N, setting), so that ru_maxrss (getrusage) is the
 * peak RSS of that setting alone.  Prints one line of key=value fields:
 * median CPU seconds (CLOCK_PROCESS_CPUTIME_ID) and wall seconds over the
 * reps (after the warm-up calls), IMFs, total sifts and IMFs that hit
 * max_sifts (emd_imf_info) of the last rep, ns per sample per sift = CPU / (N x total sifts), workspace bytes
 * and workspace reals per sample, peak RSS in KiB.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "emd/emd.h"

static const char *prog = "bench_emd";

static double
now(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double
median(double *v, size_t n)
{
    qsort(v, n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double *
read_f64(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    long len;
    double *x;
    if (!f) {
        fprintf(stderr, "%s: %s: %s\n", prog, path, strerror(errno));
        return NULL;
    }
    if (fseek(f, 0, SEEK_END) || (len = ftell(f)) < 0 || fseek(f, 0, SEEK_SET)) {
        fclose(f);
        return NULL;
    }
    *n = (size_t)len / sizeof(double);
    x = malloc(*n * sizeof *x + 1);
    if (!x || fread(x, sizeof *x, *n, f) != *n) {
        fprintf(stderr, "%s: %s: read error\n", prog, path);
        free(x);
        fclose(f);
        return NULL;
    }
    fclose(f);
    return x;
}

struct setting {
    const char *name;
    int32_t preset;
    int fixed10; /* stop FIXED 10, max_imfs 10, rows output */
    int lean;    /* 1: EMD_F_LEAN + emd_decompose_lean_*; 2: rows output with the
                    preset's own stop (max_imfs 10), 3: both */
};

static const struct setting settings[] = {
    {"emd", EMD_PRESET_EMD, 1, 0},
    {"pyemd", EMD_PRESET_PYEMD, 1, 0},
    {"iemd-efm", EMD_PRESET_IEMD_EFM, 0, 0},
    {"iemd-env", EMD_PRESET_IEMD_ENV, 0, 0},
    {"emd-lean", EMD_PRESET_EMD, 1, 1},
    {"emd-rilling", EMD_PRESET_EMD, 0, 2},
    {"emd-rilling-lean", EMD_PRESET_EMD, 0, 3},
};

/* ---- one run: generic over the real type via two copies ---- */

struct result {
    int status;
    size_t imfs;
    unsigned long sifts, maxhit; /* maxhit: IMFs with a candidate at max_sifts */
};

#define DEFINE_RUN(SUF, REAL)                                                                      \
    static struct result run_##SUF(emd_##SUF *ws, const REAL *x, size_t n, REAL *rows, size_t cap, \
                                   emd_imf_info *info, int fixed10, int lean) {                    \
        struct result r = {0, 0, 0, 0};                                                            \
        size_t k;                                                                                  \
        if (fixed10 || lean) {                                                                     \
            size_t nrows = cap;                                                                    \
            r.status = (lean & 1) ? emd_decompose_lean_##SUF(ws, x, rows, n, &nrows, info)         \
                                  : emd_decompose_##SUF(ws, x, rows, n, &nrows, info);             \
            r.imfs = nrows ? nrows - 1 : 0;                                                        \
            for (k = 0; k < r.imfs; k++) {                                                         \
                r.sifts += info[k].sifts;                                                          \
                r.maxhit += info[k].max_sift_hit;                                                  \
            }                                                                                      \
        } else {                                                                                   \
            int st = emd_begin_##SUF(ws, x);                                                       \
            while (st == EMD_OK) {                                                                 \
                st = emd_next_##SUF(ws, rows, info);                                               \
                if (st == EMD_OK) {                                                                \
                    r.imfs++;                                                                      \
                    r.sifts += info[0].sifts;                                                      \
                    r.maxhit += info[0].max_sift_hit;                                              \
                }                                                                                  \
            }                                                                                      \
            if (st == EMD_DONE)                                                                    \
                st = emd_residual_##SUF(ws, rows);                                                 \
            r.status = st;                                                                         \
        }                                                                                          \
        return r;                                                                                  \
    }
DEFINE_RUN(f64, double)
DEFINE_RUN(f32, float)

int
main(int argc, char **argv)
{
    const char *input = NULL, *signal = "?", *sname = "emd";
    const struct setting *s = NULL;
    long reps = -1, warmup = 1;
    int use_f32 = 0, i;
    size_t n = 0, k, cap, bytes, bytes32, bytes_preset;
    double *x;
    void *xin, *mem, *rows;
    emd_imf_info *info;
    emd_opts o;
    double *cpu, *wall;
    struct result res = {0, 0, 0, 0};
    struct rusage ru;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--input") == 0 && i + 1 < argc)
            input = argv[++i];
        else if (strcmp(argv[i], "--signal") == 0 && i + 1 < argc)
            signal = argv[++i];
        else if (strcmp(argv[i], "--preset") == 0 && i + 1 < argc)
            sname = argv[++i];
        else if (strcmp(argv[i], "--reps") == 0 && i + 1 < argc)
            reps = strtol(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--warmup") == 0 && i + 1 < argc)
            warmup = strtol(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--f32") == 0)
            use_f32 = 1;
        else {
            fprintf(
                stderr,
                "usage: %s --input FILE.f64 --signal NAME --preset emd|pyemd|iemd-efm|iemd-env|emd-lean|emd-rilling|emd-rilling-lean"
                " [--reps R] [--warmup W] [--f32]\n",
                prog);
            return 64;
        }
    }
    for (k = 0; k < sizeof settings / sizeof settings[0]; k++)
        if (strcmp(sname, settings[k].name) == 0)
            s = &settings[k];
    if (!input || !s) {
        fprintf(stderr, "%s: --input and a known --preset are required\n", prog);
        return 64;
    }
    x = read_f64(input, &n);
    if (!x)
        return 66;
    if (reps < 1)
        reps = n <= 1000 ? 21 : n <= 10000 ? 11 : n <= 100000 ? 5 : 3;
    if (warmup < 0)
        warmup = 0;

    emd_opts_preset(&o, s->preset);
    bytes_preset = emd_workspace_size_f64(n, &o); /* the preset as shipped */
    if (s->fixed10) {
        o.stop = EMD_STOP_FIXED;
        o.fixed_sifts = 10;
        o.max_imfs = 10;
    }
    if (s->lean)
        o.max_imfs = 10;
    if (s->lean & 1)
        o.flags |= EMD_F_LEAN;
    bytes = use_f32 ? emd_workspace_size_f32(n, &o) : emd_workspace_size_f64(n, &o);
    bytes32 = emd_workspace_size_f32(n, &o);
    cap = (s->fixed10 || s->lean) ? emd_max_rows(n, &o) : 1;
    if (bytes == 0 || cap == 0) {
        fprintf(stderr, "%s: workspace size 0 (n = %zu)\n", prog, n);
        return 70;
    }
    mem = malloc(bytes);
    rows = malloc(cap * n * (use_f32 ? sizeof(float) : sizeof(double)));
    info = calloc(cap, sizeof *info);
    cpu = malloc((size_t)reps * sizeof *cpu);
    wall = malloc((size_t)reps * sizeof *wall);
    xin = use_f32 ? malloc(n * sizeof(float)) : (void *)x;
    if (!mem || !rows || !info || !cpu || !wall || !xin) {
        fprintf(stderr, "%s: out of memory\n", prog);
        return 71;
    }
    for (k = 0; k < cap; k++)
        info[k].size = (uint32_t)sizeof info[k];
    if (use_f32)
        for (k = 0; k < n; k++)
            ((float *)xin)[k] = (float)x[k];

    {
        emd_f64 *w64 = NULL;
        emd_f32 *w32 = NULL;
        int st =
            use_f32 ? emd_init_f32(&w32, mem, bytes, n, &o) : emd_init_f64(&w64, mem, bytes, n, &o);
        long r;
        if (st != EMD_OK) {
            fprintf(stderr, "%s: emd_init: %s\n", prog, emd_strerror(st));
            return 70;
        }
        for (r = -warmup; r < reps; r++) {
            double c0 = now(CLOCK_PROCESS_CPUTIME_ID), w0 = now(CLOCK_MONOTONIC), c1, w1;
            res = use_f32 ? run_f32(w32, xin, n, rows, cap, info, s->fixed10, s->lean)
                          : run_f64(w64, xin, n, rows, cap, info, s->fixed10, s->lean);
            c1 = now(CLOCK_PROCESS_CPUTIME_ID);
            w1 = now(CLOCK_MONOTONIC);
            if (res.status < 0) {
                fprintf(stderr, "%s: decomposition failed: %s\n", prog, emd_strerror(res.status));
                return 70;
            }
            if (r >= 0) {
                cpu[r] = c1 - c0;
                wall[r] = w1 - w0;
            }
        }
    }
    getrusage(RUSAGE_SELF, &ru);
    {
        double cm = median(cpu, (size_t)reps), wm = median(wall, (size_t)reps);
        printf(
            "impl=libemd setting=%s real=%s signal=%s n=%zu reps=%ld cpu_s=%.6g wall_s=%.6g "
            "imfs=%zu sifts=%lu max_sift_hits=%lu ns_sample_sift=%.4g ws_bytes=%zu ws_reals_sample=%.3f "
            "ws_reals_sample_f32=%.3f ws_reals_sample_preset=%.3f maxrss_kib=%ld status=%d\n",
            s->name, use_f32 ? "f32" : "f64", signal, n, reps, cm, wm, res.imfs, res.sifts,
            res.maxhit, res.sifts ? 1e9 * cm / ((double)n * (double)res.sifts) : 0.0, bytes,
            (double)bytes / (double)n / (use_f32 ? sizeof(float) : sizeof(double)),
            (double)bytes32 / (double)n / sizeof(float),
            (double)bytes_preset / (double)n / sizeof(double), (long)ru.ru_maxrss, res.status);
    }
    return 0;
}
