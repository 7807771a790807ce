/* libvtc benchmark: the seed's case (10 m / 5 mm harmonic, continuous from
 * 25 m on) at 350 km/h over LENGTH metres with the default (converged)
 * model; one process per measurement.  Prints one CSV row:
 *   length_m,rail,dt_s,steps,sim_s,cpu_s,wall_s,rtf,ns_per_step,maxrss_kib
 * usage: bench_vtc LENGTH_M [psd | defects | flat] [KEY=VALUE ...]
 * psd: a German low-interference random profile (vtc_model_add_psd,
 * defaults: 1-80 m, 256 cosines, whole track) instead of the harmonic;
 * defects: the harmonic with 20 hanging sleepers (one sleeper each, no gap)
 * at 50 + 95 k m and 20 fasteners at scale 0.3 at 97.5 + 95 k m, k = 0..19
 * (those within LENGTH are reached); flat: the harmonic with a fresh 50 mm
 * flat on wheelset 1 (on top at t = 0). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "vtc/vtc.h"

static double
now(clockid_t c)
{
    struct timespec ts;
    clock_gettime(c, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int
main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    double length = atof(argv[1]);
    vtc_params p;
    vtc_params_init(&p);
    p.speed_m_s = 350.0 / 3.6;
    p.run_length_m = length;
    int psd = 0, defects = 0, flat = 0;
    for (int i = 2; i < argc; i++) {
        char key[64];
        if (strcmp(argv[i], "psd") == 0) {
            psd = 1;
            continue;
        }
        if (strcmp(argv[i], "defects") == 0) {
            defects = 1;
            continue;
        }
        if (strcmp(argv[i], "flat") == 0) {
            flat = 1;
            continue;
        }
        double v;
        if (sscanf(argv[i], "%63[^=]=%lf", key, &v) != 2 || vtc_params_set(&p, key, v)) {
            fprintf(stderr, "bench_vtc: bad setting %s\n", argv[i]);
            return 2;
        }
    }
    vtc_model *m;
    vtc_sim *s;
    vtc_psd_spec ps;
    vtc_psd_spec_init(&ps);
    if (vtc_model_create(&m, &p) ||
        (psd ? vtc_model_add_psd(m, &ps)
             : vtc_model_add_harmonic(m, 10.0, 0.005, 25.0, HUGE_VAL, 0.0))) {
        fprintf(stderr, "bench_vtc: set-up failed\n");
        return 1;
    }
    for (int k = 0; defects && k < 20; k++)
        if (vtc_model_add_void(m, 50.0 + 95.0 * k, 1, -1.0) ||
            vtc_model_add_fastener(m, 97.5 + 95.0 * k, 0.3)) {
            fprintf(stderr, "bench_vtc: set-up failed\n");
            return 1;
        }
    if ((flat && vtc_model_add_flat(m, 1, 0.05, 0.0, VTC_FLAT_FRESH, 3.14159265358979323846)) ||
        vtc_sim_create(&s, m)) {
        fprintf(stderr, "bench_vtc: set-up failed\n");
        return 1;
    }
    double dt = vtc_sim_dt(s), row[64], peak = 0.0;
    long steps = lround(length / p.speed_m_s / dt);
    double c0 = now(CLOCK_PROCESS_CPUTIME_ID), w0 = now(CLOCK_MONOTONIC);
    for (long k = 1; k <= steps; k++) {
        if (vtc_sim_advance(s, (double)k * dt)) {
            fprintf(stderr, "bench_vtc: %s\n", vtc_sim_errmsg(s));
            return 1;
        }
        vtc_sim_probes(s, row, 64); /* one output row per step, as vtsim */
        peak = fmax(peak, fabs(row[15]));
    }
    double cpu = now(CLOCK_PROCESS_CPUTIME_ID) - c0, wall = now(CLOCK_MONOTONIC) - w0;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    double sim = (double)steps * dt;
    printf("%g,%s,%g,%ld,%.6g,%.6g,%.6g,%.4g,%.4g,%ld\n", length,
           p.rail_model == VTC_RAIL_MODAL ? "modal" : "element", dt, steps, sim, cpu, wall,
           sim / cpu, 1e9 * cpu / (double)steps, (long)ru.ru_maxrss);
    if (!(peak > 0.0))
        return 1;
    vtc_sim_free(s);
    vtc_model_free(m);
    return 0;
}
