/*
 * app_spec_model -- the set-up of a case's libvtc model (vtspec.h): the run
 * length, the model with its irregularities and, for Zhai's method, the
 * step chosen or checked to divide the output interval; the exit statuses
 * and messages of libvtc's failures.
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec_impl.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "util.h"

/* Exit status for a libvtc failure that is not the user's fault. */
int
app_spec_lib_exit(int rc)
{
    switch (rc) {
    case VTC_ENOMEM:
        return EX_OSERR;
    case VTC_ERANGE:
    case VTC_EINVAL:
    case VTC_ESTEP:
    case VTC_EKEY:
    case VTC_ENONFINITE:
    case VTC_EUNSUP: /* a method or combination not built in */
        return EX_USAGE;
    case VTC_EDIVERGED:
    case VTC_ETRACK:
    case VTC_ESOLVER:
        return EX_FAIL; /* the computation failed on valid input */
    default:
        return EX_SOFTWARE;
    }
}

double
app_spec_ceil_tol(double r)
{
    double n = ceil(r - 1e-9 * fabs(r));
    return n < 1.0 ? 1.0 : n;
}

int
app_spec_model_error(const vtc_model *m, int rc, const char *what, char *buf, size_t n)
{
    const char *msg = m != NULL ? vtc_model_errmsg(m) : NULL;
    int code = app_spec_lib_exit(rc);
    if (msg == NULL || *msg == '\0')
        msg = vtc_strerror(rc);
    if (code == EX_SOFTWARE)
        snprintf(buf, n, "%s: %s (status %d)", what, msg, rc);
    else
        snprintf(buf, n, "%s", msg);
    return code;
}

void
app_spec_die(int code, const char *msg)
{
    if (code == EX_USAGE)
        app_die_usage("%s", msg);
    app_diag("%s", msg);
    app_die(code);
}

void
app_spec_length(const app_spec *sp, app_spec_run *r)
{
    double end, length;
    int rc;

    if (sp->length_arg != NULL) {
        length = sp->length;
    } else if (r->run_length_set) {
        length = r->p.run_length_m;
    } else {
        end = spec_irreg_end(sp);
        if (isfinite(end)) {
            length = end + 5.0 - r->p.x_start_m;
            if (!(length > 0.0))
                app_die_usage("the irregularities end before wheelset 1 starts "
                              "(x_start_m = %g m): give --length",
                              r->p.x_start_m);
        } else {
            length = 130.0;
        }
    }
    if ((rc = vtc_params_set(&r->p, "run_length_m", length)) != VTC_OK) {
        char range[160];
        vtc_param_desc pd;
        size_t idx;
        if (vtc_param_index("run_length_m", &idx) == VTC_OK &&
            vtc_param_describe(idx, &pd) == VTC_OK) {
            app_spec_fmt_range(&pd, range, sizeof range);
            app_die_usage("run length %g m: run_length_m out of range %s", length, range);
        }
        app_die_usage("run length %g m: %s", length, vtc_strerror(rc));
    }
    r->length_m = length;
    spec_check_parameters(r);
}

int
app_spec_model(const app_spec *sp, const app_spec_run *r, double delta, vtc_model **out, char *msg,
               size_t msglen)
{
    vtc_model *m = NULL;
    vtc_derived d;
    int rc, code;

    *out = NULL;
    /* the SUNDIALS integrators choose their own steps, so a dt_s of a
     * parameter file is not used (and not checked) with them */
    {
        vtc_params pm = r->p;
        if (app_spec_sundials(r))
            pm.dt_s = 0.0;
        rc = vtc_model_create(&m, &pm);
    }
    if (rc != VTC_OK) {
        code = app_spec_model_error(m, rc, "vtc_model_create", msg, msglen);
        vtc_model_free(m);
        return code;
    }
    code = spec_add_irregularities(sp, m, msg, msglen);
    if (code != 0)
        goto fail;
    if (app_spec_sundials(r)) {
        *out = m; /* any output interval: the output is interpolated */
        return 0;
    }

    /* Zhai's step: divides the output interval */
    memset(&d, 0, sizeof d);
    d.size = (uint32_t)sizeof d;
    if ((rc = vtc_model_derived(m, &d)) != VTC_OK) {
        code = app_spec_model_error(m, rc, "vtc_model_derived", msg, msglen);
        goto fail;
    }
    if (r->p.dt_s == 0.0) {
        double n = app_spec_ceil_tol(delta / d.dt_s);
        rc = vtc_model_set_dt(m, delta / n);
        if (rc != VTC_OK) {
            code = app_spec_model_error(m, rc, "vtc_model_set_dt", msg, msglen);
            goto fail;
        }
    } else {
        double q = delta / r->p.dt_s, n = floor(q + 0.5);
        char a[32], b[32];
        rc = vtc_model_set_dt(m, r->p.dt_s); /* VTC_ESTEP names the limit */
        if (rc != VTC_OK) {
            code = app_spec_model_error(m, rc, "vtc_model_set_dt", msg, msglen);
            goto fail;
        }
        if (n < 1.0 || fabs(q - n) > 1e-9 * q) {
            snprintf(msg, msglen,
                     "the step dt_s = %s s does not divide the output interval %s s "
                     "(choose --dt as the interval / N, or --fs, --dx)",
                     app_fmt_real(a, r->p.dt_s), app_fmt_real(b, delta));
            code = EX_USAGE;
            goto fail;
        }
        rc = vtc_model_set_dt(m, delta / n);
        if (rc != VTC_OK) {
            code = app_spec_model_error(m, rc, "vtc_model_set_dt", msg, msglen);
            goto fail;
        }
    }
    *out = m;
    return 0;
fail:
    vtc_model_free(m);
    return code;
}
