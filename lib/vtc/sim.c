/* libvtc: a run of Zhai's new explicit method (model.md 7) from static
 * equilibrium, with the element rail's section travelling with the vehicle. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vtc_internal.h"

/* ---- stability of Zhai's method on the scalar test equation ---- */
static void mat3_mul(const double *a, const double *b, double *c)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = 0.0;
            for (int k = 0; k < 3; k++)
                s += a[i * 3 + k] * b[k * 3 + j];
            c[i * 3 + j] = s;
        }
}

double vtci_zhai_radius(double Om, double zeta, double psi, double phi)
{
    /* scaled state (X, V = v dt, A_prev = a dt^2); A_n = -Om^2 X - 2 zeta Om V */
    double k1 = -Om * Om, k2 = -2.0 * zeta * Om;
    double T[9] = {1.0 + (0.5 + psi) * k1, 1.0 + (0.5 + psi) * k2, -psi,
                   (1.0 + phi) * k1,       1.0 + (1.0 + phi) * k2, -phi,
                   k1,                     k2,                     0.0};
    /* spectral radius by repeated squaring: rho = lim ||T^(2^i)||^(2^-i) */
    double Mx[9], S[9], logn = 0.0;
    memcpy(Mx, T, sizeof Mx);
    double scale = 1.0;
    for (int i = 1; i <= 48; i++) {
        mat3_mul(Mx, Mx, S);
        double nrm = 0.0;
        for (int k = 0; k < 9; k++)
            nrm = fmax(nrm, fabs(S[k]));
        if (!(nrm > 0.0))
            return 0.0;
        for (int k = 0; k < 9; k++)
            Mx[k] = S[k] / nrm;
        scale *= 0.5;
        logn = 2.0 * logn + log(nrm);
        (void)scale;
        if (i == 48)
            return exp(ldexp(logn, -i));
    }
    return 0.0;
}

double vtci_zhai_omega_crit(double zeta, double psi, double phi)
{
    double lo = 0.0, hi = 4.0;
    if (vtci_zhai_radius(hi, zeta, psi, phi) <= 1.0 + 1e-9)
        return hi;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi);
        if (vtci_zhai_radius(mid, zeta, psi, phi) <= 1.0 + 1e-9)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

void vtci_zhai_predict(double *x, double *v, const double *a, const double *ao, size_t n, double dt,
                       double psi, double phi)
{
    /* X+ = X + V dt + (1/2 + psi) A dt^2 - psi A- dt^2
     * V+ = V + (1 + phi) A dt - phi A- dt */
    double dt2 = dt * dt, cx = 0.5 + psi, cv = 1.0 + phi;
    for (size_t i = 0; i < n; i++) {
        x[i] += v[i] * dt + (cx * a[i] - psi * ao[i]) * dt2;
        v[i] += (cv * a[i] - phi * ao[i]) * dt;
    }
}

/* ---- the sim ---- */

static const char *const probe_names[] = {
    "t_s",     "x_m",       "z_c_m",     "beta_c_rad", "a_c_m_s2",  "z_t1_m",    "beta_t1_rad",
    "a_t1_m_s2", "z_t2_m",  "beta_t2_rad", "a_t2_m_s2", "z_w1_m",   "z_w2_m",    "z_w3_m",
    "z_w4_m",  "a_w1_m_s2", "a_w2_m_s2", "a_w3_m_s2",  "a_w4_m_s2", "F_wr1_N",   "F_wr2_N",
    "F_wr3_N", "F_wr4_N",   "z_r1_m",    "z_r2_m",     "z_r3_m",    "z_r4_m",    "z0_w1_m",
    "z0_w2_m", "z0_w3_m",   "z0_w4_m"};
enum { NPROBE = sizeof probe_names / sizeof probe_names[0] };

void vtci_sim_msg(vtc_sim *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->msg, sizeof s->msg, fmt, ap);
    va_end(ap);
}

double vtci_wheel_x(const vtc_sim *s, int j, double t)
{
    return s->m->p.x_start_m + s->m->woff[j] + s->speed * t;
}

/* a = M^-1 (F(t, x) - C v - K x); records P, z_r, z0 under the wheels */
int vtci_sim_accel(vtc_sim *s, double t, const double *x, const double *v, double *a)
{
    const vtc_model *m = s->m;
    vtci_model_kc_fast(m, x, v, a); /* a = F_g - K x - C v */
    for (int j = 0; j < 4; j++) {
        double xw = vtci_wheel_x(s, j, t);
        size_t c = vtci_rail_shape(m, xw - s->origin, s->ix, s->w, NULL);
        double zr = 0.0, z0 = 0.0;
        for (size_t q = 0; q < c; q++)
            zr += s->w[q] * x[s->ix[q]];
        int rc = vtci_model_irreg(m, xw, s->hints + (size_t)j * m->nirr, &z0);
        if (rc)
            return rc;
        double d = x[m->iv + 6 + (size_t)j] - zr - z0;
        double P = d > 0.0 ? (d / m->G) * sqrt(d / m->G) : 0.0;
        for (size_t q = 0; q < c; q++)
            a[s->ix[q]] += P * s->w[q];
        a[m->iv + 6 + (size_t)j] -= 2.0 * P;
        s->P[j] = P;
        s->zr[j] = zr;
        s->z0[j] = z0;
    }
    vtci_model_minv(m, a);
    return VTC_OK;
}

int vtc_sim_create(vtc_sim **out, vtc_model *m)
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
    s->x = calloc(n, sizeof *s->x);
    s->v = calloc(n, sizeof *s->v);
    s->a = calloc(n, sizeof *s->a);
    s->ao = calloc(n, sizeof *s->ao);
    s->work = calloc(n, sizeof *s->work);
    s->ix = malloc(cap * sizeof *s->ix);
    s->w = malloc(cap * sizeof *s->w);
    s->hints = calloc(4 * (m->nirr ? m->nirr : 1), sizeof *s->hints);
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

void vtc_sim_free(vtc_sim *s)
{
    if (!s)
        return;
    if (s->counted && s->m->nsims > 0)
        s->m->nsims--;
    vtci_sun_free(s);
    free(s->x);
    free(s->v);
    free(s->a);
    free(s->ao);
    free(s->work);
    free(s->ix);
    free(s->w);
    free(s->hints);
    free(s);
}

/* Shift the element rail's section by one bay: drop the rear bay, append a
 * bay at rest in front (the mesh is uniform, so M, C, K are unchanged). */
void vtci_shift_array(const vtc_model *m, double *y)
{
    size_t J = m->nj, e = (size_t)m->e;
    /* rail nodes: new node j <- old node j + e */
    for (size_t j = 0; j <= J; j++) {
        size_t o = j + e;
        double wv = 0.0, tv = 0.0;
        if (o <= J) {
            if (o != J)
                wv = y[2 * o - 1];
            tv = (o == J) ? y[2 * J - 1] : y[2 * o];
        }
        if (j != 0 && j != J)
            y[2 * j - 1] = wv;
        if (j == 0)
            y[0] = tv;
        else if (j == J)
            y[2 * J - 1] = tv;
        else
            y[2 * j] = tv;
    }
    size_t ns = m->ns;
    memmove(y + m->is, y + m->is + 1, (ns - 1) * sizeof *y);
    y[m->is + ns - 1] = 0.0;
    memmove(y + m->ib, y + m->ib + 1, (ns - 1) * sizeof *y);
    y[m->ib + ns - 1] = 0.0;
}

int vtci_sim_check(vtc_sim *s)
{
    const vtc_model *m = s->m;
    size_t n = m->n;
    /* the whole state every 32 steps (a non-finite value anywhere reaches
     * the wheels through the coupling within a few steps); the vehicle,
     * the rail under the wheels and the contact forces every step */
    double sum = 0.0;
    size_t i0 = (s->step % 32 == 0) ? 0 : m->iv;
    for (size_t i = i0; i < n; i++)
        sum += s->x[i] * s->x[i] + s->a[i] * s->a[i] * 1e-12;
    for (int j = 0; j < 4; j++)
        sum += s->zr[j] + s->P[j];
    double xw1 = vtci_wheel_x(s, 0, s->t);
    if (!isfinite(sum)) {
        vtci_sim_msg(s, "diverged at t=%.6g s, x=%.6g m: the state is not finite", s->t, xw1);
        return VTC_EDIVERGED;
    }
    double lim = m->p.runaway_m;
    static const char *const nm[VTCI_NV] = {"z_c", "beta_c", "z_t1", "beta_t1", "z_t2",
                                      "beta_t2", "z_w1", "z_w2", "z_w3", "z_w4"};
    for (size_t k = 0; k < VTCI_NV; k++)
        if (fabs(s->x[m->iv + k]) > lim) {
            vtci_sim_msg(s, "diverged at t=%.6g s, x=%.6g m: |%s| = %.4g exceeds runaway_m = %g m", s->t,
                    xw1, nm[k], fabs(s->x[m->iv + k]), lim);
            return VTC_EDIVERGED;
        }
    for (int j = 0; j < 4; j++)
        if (fabs(s->zr[j]) > lim) {
            vtci_sim_msg(s, "diverged at t=%.6g s, x=%.6g m: rail under wheel %d moved %.4g m (runaway_m = %g m)",
                    s->t, xw1, j + 1, fabs(s->zr[j]), lim);
            return VTC_EDIVERGED;
        }
    return VTC_OK;
}

static int step(vtc_sim *s)
{
    const vtc_model *m = s->m;
    size_t n = m->n;
    double dt = s->dt;
    double ps = s->step == 0 ? 0.0 : s->psi, ph = s->step == 0 ? 0.0 : s->phi;
    double *x = s->x, *v = s->v, *a = s->a, *ao = s->ao;
    vtci_zhai_predict(x, v, a, ao, n, dt, ps, ph);
    s->step++;
    s->n_steps++;
    s->n_rhs++;
    s->t = (double)s->step * dt;
    /* new acceleration into the old buffer */
    s->ao = a;
    s->a = ao;
    if (m->rail == VTC_RAIL_MODAL) {
        double end = s->origin + m->L - m->p.sleeper_spacing_m;
        double xw1 = vtci_wheel_x(s, 0, s->t);
        if (xw1 > end) {
            vtci_sim_msg(s, "at t=%.6g s wheelset 1 (x=%.6g m) reached the end of the modal rail "
                       "(%.6g m long, ending at x=%.6g m): raise rail_length_m or run_length_m",
                    s->t, xw1, m->L, s->origin + m->L);
            return VTC_ETRACK;
        }
    }
    int rc = vtci_sim_accel(s, s->t, x, v, s->a);
    if (rc) {
        vtci_sim_msg(s, "at t=%.6g s, x=%.6g m: the irregularity callback failed", s->t, vtci_wheel_x(s, 0, s->t));
        return rc;
    }
    rc = vtci_sim_check(s);
    if (rc)
        return rc;
    if (m->rail == VTC_RAIL_ELEMENT) {
        double ls = m->p.sleeper_spacing_m;
        while (vtci_wheel_x(s, 3, s->t) - s->origin >= m->margin + ls) {
            vtci_shift_array(m, s->x);
            vtci_shift_array(m, s->v);
            vtci_shift_array(m, s->a);
            vtci_shift_array(m, s->ao);
            s->origin += ls;
        }
    }
    return VTC_OK;
}

int vtc_sim_advance(vtc_sim *s, double t_out)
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
    double k = (t_out - s->t) / s->dt;
    if (k < -0.5)
        return VTC_EINVAL;
    long long steps = llround(k);
    for (long long i = 0; i < steps; i++) {
        int rc = step(s);
        if (rc) {
            s->failed = 1;
            return rc;
        }
    }
    return VTC_OK;
}

double vtc_sim_time(const vtc_sim *s)
{
    return s ? s->t : 0.0;
}

double vtc_sim_dt(const vtc_sim *s)
{
    return s ? s->dt : 0.0;
}

const char *vtc_sim_errmsg(const vtc_sim *s)
{
    return s ? s->msg : "no simulation";
}

size_t vtc_sim_probe_count(const vtc_sim *s)
{
    (void)s;
    return NPROBE;
}

const char *vtc_sim_probe_name(const vtc_sim *s, size_t i)
{
    (void)s;
    return i < NPROBE ? probe_names[i] : NULL;
}

int vtc_sim_probes(const vtc_sim *s, double *row, size_t n)
{
    if (!s || !row)
        return VTC_EINVAL;
    if (n < NPROBE)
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
    return VTC_OK;
}

int vtc_sim_state(const vtc_sim *s, double *x, double *v, double *a, size_t n)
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

double vtci_next_shift_time(const vtc_sim *s)
{
    const vtc_model *m = s->m;
    if (m->rail != VTC_RAIL_ELEMENT)
        return HUGE_VAL;
    /* x_w4(t) - origin = margin + l_s */
    return (s->origin + m->margin + m->p.sleeper_spacing_m - m->p.x_start_m - m->woff[3]) / s->speed;
}

int vtc_sim_stats_get(const vtc_sim *s, vtc_sim_stats *out)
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

double vtc_sim_track_origin(const vtc_sim *s)
{
    return s ? s->origin : 0.0;
}
