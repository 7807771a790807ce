/*
 * A downstream program built against an *installed* libvtc (tests/install,
 * run_vtc.sh): the seed vehicle on the default track with the seed harmonic
 * irregularity, 0.05 s of Zhai's method from static equilibrium; the
 * wheel-rail force of wheelset 1 must still be near the static wheel load
 * (the wheel reaches the irregularity at x = 25 m only after 0.3 s).
 */
#include <vtc/vtc.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STATIC_WHEEL_LOAD_N 78480.0 /* g (Mc/8 + Mt/4 + Mw/2) of the defaults */

int
main(void)
{
    vtc_params p;
    vtc_derived d;
    vtc_model *m = NULL;
    vtc_sim *s = NULL;
    double *row = NULL, f = 0.0;
    size_t i, n, k = (size_t)-1;
    int rc;

    if (vtc_version_number() / 10000 != VTC_VERSION_MAJOR) {
        fprintf(stderr, "consumer: header %s but library %s\n", VTC_VERSION_STRING,
                vtc_version_string());
        return 1;
    }
    vtc_params_init(&p);
    rc = vtc_model_create(&m, &p);
    if (rc != VTC_OK) {
        fprintf(stderr, "consumer: vtc_model_create: %s\n", vtc_strerror(rc));
        return 1;
    }
    rc = vtc_model_add_harmonic(m, 10.0, 0.005, 25.0, 125.0, 0.0);
    if (rc == VTC_OK)
        rc = vtc_sim_create(&s, m);
    if (rc != VTC_OK) {
        fprintf(stderr, "consumer: %s: %s\n", vtc_strerror(rc), vtc_model_errmsg(m));
        vtc_model_free(m);
        return 1;
    }
    rc = vtc_sim_advance(s, 0.05);
    if (rc != VTC_OK) {
        fprintf(stderr, "consumer: vtc_sim_advance: %s: %s\n", vtc_strerror(rc), vtc_sim_errmsg(s));
        vtc_sim_free(s);
        vtc_model_free(m);
        return 1;
    }
    n = vtc_sim_probe_count(s);
    row = malloc(n * sizeof *row);
    for (i = 0; i < n; i++)
        if (strcmp(vtc_sim_probe_name(s, i), "F_wr1_N") == 0)
            k = i;
    rc = row && k < n ? vtc_sim_probes(s, row, n) : VTC_EINVAL;
    if (rc == VTC_OK)
        f = row[k];
    memset(&d, 0, sizeof d);
    d.size = sizeof d;
    if (rc == VTC_OK)
        rc = vtc_model_derived(m, &d);
    printf("consumer: libvtc %s, %zu DOFs, dt %g s, t = %g s: F_wr1_N = %.1f N "
           "(static wheel load %.1f N)\n",
           vtc_version_string(), vtc_model_ndof(m), vtc_sim_dt(s), vtc_sim_time(s), f,
           d.static_wheel_load_N);
    free(row);
    vtc_sim_free(s);
    vtc_model_free(m);
    if (rc != VTC_OK) {
        fprintf(stderr, "consumer: probes: %s\n", vtc_strerror(rc));
        return 1;
    }
    if (fabs(d.static_wheel_load_N - STATIC_WHEEL_LOAD_N) > 1e-6 * STATIC_WHEEL_LOAD_N ||
        !(fabs(f - STATIC_WHEEL_LOAD_N) <= 0.3 * STATIC_WHEEL_LOAD_N)) {
        fprintf(stderr, "consumer: F_wr1_N not within 30 %% of %.0f N\n", STATIC_WHEEL_LOAD_N);
        return 1;
    }
    return 0;
}
