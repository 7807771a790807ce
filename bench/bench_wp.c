/* Work-precision of libvtc's integrators: the seed's single
 * harmonic (10 m / 5 mm from 25 m to 125 m, wheelset 1 from x = 0 to
 * 127 m) at 350 km/h with the defaults of vtc_params_init() (element rail,
 * travelling section), read on an output grid of 1e-4 s (31 probes per
 * row, as vtsim does).
 *
 *   bench_wp --ref FILE zhai DT            write the reference a_w1 history
 *   bench_wp FILE METHOD SETTING [REPS]    one CSV row against the reference
 *   bench_wp --version                     libvtc and SUNDIALS versions
 *
 * METHOD: zhai (SETTING = dt in s) or cvode, arkode, arkode-dirk (SETTING =
 * rtol; atol_m = 1e-3 m x rtol, atol_m_s = 1 m/s x rtol, the library's
 * default ratio).  CPU = CLOCK_PROCESS_CPUTIME_ID from vtc_sim_create()
 * (static equilibrium, integrator set-up) to the last row, median of REPS
 * (default 3) runs in this process.  Row:
 *   method,setting,rtol,atol_m,atol_m_s,cpu_s,cpu_min_s,cpu_max_s,steps,rhs,jac,lin_setups,
 *   nonlin_iters,err_fails,restarts,rows,peak_raw,peak_ref,peak_rel_err,rms_rel_err,max_abs_err
 * peak = max |a_w1| over the steady window 35 m <= x_m <= 115 m (raw,
 * on the output grid); rms_rel_err = RMS(a_w1 - ref) / RMS(ref) over every
 * row; max_abs_err in m/s^2. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vtc/vtc.h"

#define OUT_DT 1e-4
#define V_KMH  350.0
#define X_END  127.0

static double
cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

struct run {
    size_t n;
    double *aw, *x;
    double cpu;
    vtc_sim_stats st;
};

static int
method_of(const char *name, int32_t *m)
{
    static const char *const names[] = {"zhai", "cvode", "arkode", "arkode-dirk"};
    for (int32_t i = 0; i < 4; i++)
        if (strcmp(name, names[i]) == 0) {
            *m = i;
            return 0;
        }
    return -1;
}

static size_t
nrows(const vtc_params *p)
{
    return (size_t)llround(X_END / p->speed_m_s / OUT_DT) + 1;
}

static int
run_once(const vtc_params *p, struct run *r)
{
    vtc_model *m;
    vtc_sim *s;
    if (vtc_model_create(&m, p) || vtc_model_add_harmonic(m, 10.0, 0.005, 25.0, 125.0, 0.0)) {
        fprintf(stderr, "bench_wp: model: %s\n", vtc_model_errmsg(m));
        return 1;
    }
    size_t n = nrows(p), np = vtc_sim_probe_count(NULL);
    double row[64];
    if (np > 64)
        return 1;
    double c0 = cpu_now();
    if (vtc_sim_create(&s, m)) {
        fprintf(stderr, "bench_wp: sim: %s\n", vtc_model_errmsg(m));
        return 1;
    }
    int ia = -1, ix = -1;
    for (size_t i = 0; i < np; i++) {
        if (strcmp(vtc_sim_probe_name(s, i), "a_w1_m_s2") == 0)
            ia = (int)i;
        if (strcmp(vtc_sim_probe_name(s, i), "x_m") == 0)
            ix = (int)i;
    }
    for (size_t k = 0; k < n; k++) {
        if (vtc_sim_advance(s, (double)k * OUT_DT)) {
            fprintf(stderr, "bench_wp: %s\n", vtc_sim_errmsg(s));
            return 1;
        }
        vtc_sim_probes(s, row, np);
        r->aw[k] = row[ia];
        r->x[k] = row[ix];
    }
    r->cpu = cpu_now() - c0;
    memset(&r->st, 0, sizeof r->st);
    r->st.size = (uint32_t)sizeof r->st;
    vtc_sim_stats_get(s, &r->st);
    r->n = n;
    vtc_sim_free(s);
    vtc_model_free(m);
    return 0;
}

int
main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        printf("libvtc %s, SUNDIALS %s\n", vtc_version_string(), vtc_sundials_version_string());
        return 0;
    }
    int ref = argc >= 2 && strcmp(argv[1], "--ref") == 0;
    if (argc < 4 + ref) {
        fprintf(stderr,
                "usage: bench_wp --ref FILE zhai DT | bench_wp FILE METHOD SETTING [REPS]\n");
        return 2;
    }
    const char *file = argv[1 + ref];
    int32_t method;
    double setting = atof(argv[3 + ref]);
    int reps = argc > 4 + ref ? atoi(argv[4 + ref]) : 3;
    if (method_of(argv[2 + ref], &method) || !(setting > 0.0) || reps < 1 || reps > 99) {
        fprintf(stderr, "bench_wp: bad method or setting\n");
        return 2;
    }
    vtc_params p;
    vtc_params_init(&p);
    p.speed_m_s = V_KMH / 3.6;
    p.integrator = method;
    if (method == VTC_METHOD_ZHAI) {
        p.dt_s = setting;
    } else {
        p.rtol = setting;
        p.atol_m = 1e-3 * setting;
        p.atol_m_s = setting;
    }
    size_t n = nrows(&p);
    struct run r;
    r.aw = malloc(n * sizeof *r.aw);
    r.x = malloc(n * sizeof *r.x);
    double cpu[99];
    for (int i = 0; i < reps; i++) {
        if (run_once(&p, &r))
            return 1;
        cpu[i] = r.cpu;
    }
    qsort(cpu, (size_t)reps, sizeof *cpu, cmp_double);
    if (ref) {
        FILE *f = fopen(file, "wb");
        if (!f || fwrite(r.aw, sizeof *r.aw, n, f) != n || fclose(f)) {
            fprintf(stderr, "bench_wp: cannot write %s\n", file);
            return 1;
        }
        printf("reference,zhai,%g,%zu rows,cpu %.3f s\n", setting, n, cpu[reps / 2]);
        return 0;
    }
    double *a0 = malloc(n * sizeof *a0);
    FILE *f = fopen(file, "rb");
    if (!f || fread(a0, sizeof *a0, n, f) != n) {
        fprintf(stderr, "bench_wp: cannot read %zu rows of %s\n", n, file);
        return 1;
    }
    fclose(f);
    double se = 0.0, sr = 0.0, pk = 0.0, pk0 = 0.0, emax = 0.0;
    for (size_t k = 0; k < n; k++) {
        double d = r.aw[k] - a0[k];
        se += d * d;
        sr += a0[k] * a0[k];
        emax = fmax(emax, fabs(d));
        if (r.x[k] >= 35.0 && r.x[k] <= 115.0) {
            pk = fmax(pk, fabs(r.aw[k]));
            pk0 = fmax(pk0, fabs(a0[k]));
        }
    }
    printf("%s,%g,%g,%g,%g,%.6g,%.6g,%.6g,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%zu,%.10g,%.10g,%.4g,"
           "%.4g,%.4g\n",
           argv[2], setting, method ? p.rtol : 0.0, method ? p.atol_m : 0.0,
           method ? p.atol_m_s : 0.0, cpu[reps / 2], cpu[0], cpu[reps - 1], (long long)r.st.steps,
           (long long)r.st.rhs_evals, (long long)r.st.jac_evals, (long long)r.st.lin_setups,
           (long long)r.st.nonlin_iters, (long long)r.st.err_fails, (long long)r.st.restarts, n, pk,
           pk0, fabs(pk / pk0 - 1.0), sqrt(se / sr), emax);
    free(a0);
    free(r.aw);
    free(r.x);
    return 0;
}
