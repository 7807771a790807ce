/* libvtc: the public vtc_sim_* functions -- creation from static
 * equilibrium, dispatch to Zhai's method or SUNDIALS, probes and
 * statistics -- and the version and integrator queries. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_dynamics.h"
#include "vtci_integ_sundials.h"
#include "vtci_integ_zhai.h"
#include "vtci_model.h"
#include "vtci_params.h"
#include "vtci_sim.h"
#include "vtci_speed.h"
#include "vtci_start.h"
#include "vtci_stability.h"
#include "vtci_statics.h"

static const char *const probe_names[] = {
    "t_s",       "x_m",       "z_c_m",       "beta_c_rad", "a_c_m_s2",  "z_t1_m",  "beta_t1_rad",
    "a_t1_m_s2", "z_t2_m",    "beta_t2_rad", "a_t2_m_s2",  "z_w1_m",    "z_w2_m",  "z_w3_m",
    "z_w4_m",    "a_w1_m_s2", "a_w2_m_s2",   "a_w3_m_s2",  "a_w4_m_s2", "F_wr1_N", "F_wr2_N",
    "F_wr3_N",   "F_wr4_N",   "z_r1_m",      "z_r2_m",     "z_r3_m",    "z_r4_m",  "z0_w1_m",
    "z0_w2_m",   "z0_w3_m",   "z0_w4_m"};
enum { NPROBE = sizeof probe_names / sizeof probe_names[0] };

int
vtc_sim_create(vtc_sim **out, vtc_model *m)
{
    if (!out)
        return VTC_EINVAL;
    *out = NULL;
    if (!m)
        return VTC_EINVAL;
    int32_t method = m->p.integrator;
    if (method != VTC_METHOD_ZHAI && !vtci_sun_available(method)) {
        vtci_model_msg(m, "integrator %d is not built into this libvtc (SUNDIALS %s)", (int)method,
                       vtci_sun_version());
        return VTC_EUNSUP;
    }
    double dt = vtci_model_dt(m);
    int rc = method == VTC_METHOD_ZHAI ? vtci_model_check_dt(m, dt) : VTC_OK;
    if (rc)
        return rc;
    vtc_sim *s = calloc(1, sizeof *s);
    if (!s)
        return VTC_ENOMEM;
    s->m = m;
    s->method = method;
    s->dt = dt;
    s->psi = m->p.zhai_psi;
    s->phi = m->p.zhai_phi;
    s->speed = m->p.speed_m_s;
    s->origin = m->origin0;
    size_t n = m->n, cap = m->nr > 4 ? m->nr : 4;
    /* x, v, a and ao in one block, each starting on a 64-byte line: the
     * per-step loops' 32-byte loads and stores then never straddle two
     * lines (with malloc's 16-byte alignment half of them may, which costs
     * the predictor and M^-1 up to 1.5x) */
    size_t stride = (n + 7) / 8 * 8;
    s->state = calloc(4 * stride + 8, sizeof(double));
    if (s->state) {
        uintptr_t b = ((uintptr_t)s->state + 63) & ~(uintptr_t)63;
        s->x = (double *)b;
        s->v = s->x + stride;
        s->a = s->v + stride;
        s->ao = s->a + stride;
    }
    s->work = calloc(n, sizeof *s->work);
    s->ix = malloc(cap * sizeof *s->ix);
    s->w = malloc(cap * sizeof *s->w);
    s->hints = calloc(4 * (m->irr.n ? m->irr.n : 1), sizeof *s->hints);
    rc = (s->x && s->v && s->a && s->ao && s->work && s->ix && s->w && s->hints) ? VTC_OK
                                                                                 : VTC_ENOMEM;
    if (!rc) {
        rc = vtci_model_static(m, s->x);
        if (rc == VTC_ESOLVER)
            vtci_model_msg(m, "static equilibrium: the track stiffness matrix is singular");
        else if (rc == VTC_ECALLBACK)
            vtci_model_msg(m, "static equilibrium: the irregularity callback failed");
    }
    if (!rc)
        rc = vtci_sim_accel(s, 0.0, s->x, s->v, s->a);
    if (!rc) {
        rc = vtci_sim_start(s);
        if (rc == VTC_ECALLBACK)
            vtci_model_msg(m, "start state: the irregularity callback failed");
        else if (rc)
            vtci_model_msg(m, "start state on the irregular track: %s", s->msg);
    }
    if (!rc && method != VTC_METHOD_ZHAI) {
        rc = vtci_sun_create(s);
        if (rc)
            vtci_model_msg(m, "%s", s->msg[0] ? s->msg : "cannot set up the SUNDIALS integrator");
    }
    if (rc) {
        vtc_sim_free(s);
        return rc;
    }
    m->nsims++;
    s->counted = 1;
    *out = s;
    return VTC_OK;
}

void
vtc_sim_free(vtc_sim *s)
{
    if (!s)
        return;
    if (s->counted && s->m->nsims > 0)
        s->m->nsims--;
    vtci_sun_free(s);
    free(s->state);
    free(s->work);
    free(s->ix);
    free(s->w);
    free(s->hints);
    free(s);
}

int
vtc_sim_advance(vtc_sim *s, double t_out)
{
    if (!s || !isfinite(t_out))
        return VTC_EINVAL;
    if (s->failed)
        return VTC_ESTATE;
    if (s->method != VTC_METHOD_ZHAI) {
        if (t_out < s->t)
            return VTC_EINVAL;
        int rc = vtci_sun_advance(s, t_out);
        if (rc)
            s->failed = 1;
        return rc;
    }
    return vtci_zhai_advance(s, t_out);
}

double
vtc_sim_time(const vtc_sim *s)
{
    return s ? s->t : 0.0;
}

double
vtc_sim_dt(const vtc_sim *s)
{
    return s ? s->dt : 0.0;
}

const char *
vtc_sim_errmsg(const vtc_sim *s)
{
    return s ? s->msg : "no simulation";
}

size_t
vtc_sim_probe_count(const vtc_sim *s)
{
    /* "v_m_s" with a speed table */
    return NPROBE + (s && s->m->spd.n ? 1 : 0);
}

const char *
vtc_sim_probe_name(const vtc_sim *s, size_t i)
{
    if (i == NPROBE && s && s->m->spd.n)
        return "v_m_s";
    return i < NPROBE ? probe_names[i] : NULL;
}

int
vtc_sim_probes(const vtc_sim *s, double *row, size_t n)
{
    if (!s || !row)
        return VTC_EINVAL;
    if (n < vtc_sim_probe_count(s))
        return VTC_ESPACE;
    const vtc_model *m = s->m;
    const double *x = s->x, *a = s->a;
    size_t iv = m->iv, k = 0;
    row[k++] = s->t;
    row[k++] = vtci_wheel_x(s, 0, s->t);
    row[k++] = x[iv];
    row[k++] = x[iv + 1];
    row[k++] = a[iv];
    for (int b = 0; b < 2; b++) {
        row[k++] = x[iv + 2 + 2 * (size_t)b];
        row[k++] = x[iv + 3 + 2 * (size_t)b];
        row[k++] = a[iv + 2 + 2 * (size_t)b];
    }
    for (int j = 0; j < 4; j++)
        row[k++] = x[iv + 6 + (size_t)j];
    for (int j = 0; j < 4; j++)
        row[k++] = a[iv + 6 + (size_t)j];
    for (int j = 0; j < 4; j++)
        row[k++] = s->P[j];
    for (int j = 0; j < 4; j++)
        row[k++] = s->zr[j];
    for (int j = 0; j < 4; j++)
        row[k++] = s->z0[j];
    if (m->spd.n)
        vtci_speed_eval(&m->spd, s->t, NULL, &row[k++], NULL);
    return VTC_OK;
}

int
vtc_sim_state(const vtc_sim *s, double *x, double *v, double *a, size_t n)
{
    if (!s)
        return VTC_EINVAL;
    if (n < s->m->n)
        return VTC_ESPACE;
    size_t b = s->m->n * sizeof(double);
    if (x)
        memcpy(x, s->x, b);
    if (v)
        memcpy(v, s->v, b);
    if (a)
        memcpy(a, s->a, b);
    return VTC_OK;
}

int
vtc_sim_stats_get(const vtc_sim *s, vtc_sim_stats *out)
{
    if (!s || !out || out->size < 8 || out->size > sizeof(vtc_sim_stats))
        return VTC_EINVAL;
    vtc_sim_stats st;
    memset(&st, 0, sizeof st);
    st.size = out->size;
    if (s->method == VTC_METHOD_ZHAI) {
        st.steps = s->n_steps;
        st.rhs_evals = s->n_rhs;
    } else {
        vtci_sun_stats(s, &st);
    }
    memcpy(out, &st, out->size);
    return VTC_OK;
}

double
vtc_sim_track_origin(const vtc_sim *s)
{
    return s ? s->origin : 0.0;
}

const char *
vtc_version_string(void)
{
    return VTC_VERSION_STRING;
}

uint32_t
vtc_version_number(void)
{
    return (uint32_t)VTC_VERSION_NUMBER;
}

const char *
vtc_sundials_version_string(void)
{
    return vtci_sun_version();
}

int
vtc_method_available(int32_t method)
{
    return method == VTC_METHOD_ZHAI ? 1 : vtci_sun_available(method);
}
