/* libvtc: the stability limit of Zhai's method on the model:
 * omega_max by power iteration on M^-1 (K + K_H), the damping ratio
 * along that mode, and the automatic time step below the limit. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_assemble.h"
#include "vtci_csc.h"
#include "vtci_model.h"
#include "vtci_rail.h"
#include "vtci_stability.h"
#include "vtci_zhai_coef.h"

/* ---- linearised contact and the stability limit ---- */
static void
kc_apply(const vtc_model *m, const double *x, double *y, int64_t *ix, double *w)
{
    for (int j = 0; j < 4; j++) {
        double xi = m->p.x_start_m + m->woff[j] - m->origin0;
        size_t c = vtci_rail_shape(m, xi, ix, w, NULL);
        size_t zw = m->iv + 6 + (size_t)j;
        double d = x[zw];
        for (size_t q = 0; q < c; q++)
            d -= w[q] * x[ix[q]];
        d *= m->kH;
        for (size_t q = 0; q < c; q++)
            y[ix[q]] -= d * w[q];
        y[zw] += 2.0 * d;
    }
}

static double
dot(const double *a, const double *b, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

int
vtci_stability(vtc_model *m)
{
    size_t n = m->n, cap = m->nr > 4 ? m->nr : 4;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *mx = malloc(n * sizeof *mx);
    int64_t *ix = malloc(cap * sizeof *ix);
    double *w = malloc(cap * sizeof *w);
    if (!x || !y || !mx || !ix || !w) {
        free(x);
        free(y);
        free(mx);
        free(ix);
        free(w);
        return VTC_ENOMEM;
    }
    /* deterministic start vector with every component */
    uint32_t h = 2463534242u;
    for (size_t i = 0; i < n; i++) {
        h ^= h << 13;
        h ^= h >> 17;
        h ^= h << 5;
        x[i] = (double)(h >> 8) / 16777216.0 - 0.5;
    }
    double lam = 0.0;
    for (int it = 0; it < 400; it++) {
        memset(y, 0, n * sizeof *y);
        vtci_csc_gaxpy(&m->K, 1.0, x, y);
        kc_apply(m, x, y, ix, w);
        memset(mx, 0, n * sizeof *mx);
        vtci_csc_gaxpy(&m->Mcsc, 1.0, x, mx);
        double l = dot(x, y, n) / dot(x, mx, n);
        if (l > lam)
            lam = l;
        vtci_model_minv(m, y);
        double nn = sqrt(dot(y, y, n));
        if (!(nn > 0.0) || !isfinite(nn))
            break;
        for (size_t i = 0; i < n; i++)
            x[i] = y[i] / nn;
    }
    memset(y, 0, n * sizeof *y);
    vtci_csc_gaxpy(&m->C, 1.0, x, y);
    memset(mx, 0, n * sizeof *mx);
    vtci_csc_gaxpy(&m->Mcsc, 1.0, x, mx);
    double om = sqrt(lam);
    m->omega_max = om;
    m->zeta_max = om > 0.0 ? dot(x, y, n) / (2.0 * om * dot(x, mx, n)) : 0.0;
    if (m->zeta_max < 0.0)
        m->zeta_max = 0.0;
    free(x);
    free(y);
    free(mx);
    free(ix);
    free(w);
    if (!(om > 0.0) || !isfinite(om))
        return VTC_ESOLVER;
    double oc = vtci_zhai_omega_crit(m->zeta_max, m->p.zhai_psi, m->p.zhai_phi);
    /* Refuse above 0.8 of the linear limit Omega_crit(zeta)/omega_max: the
     * Hertz spring stiffens with load (kH ~ P^(1/3)), so the linear limit is
     * not safe.  Seed track, modal rail, NM = 300 over 180 m: linear limit
     * 1.56e-4 s, 1.5e-4 s diverged (docs/vtc-model.md §8.3), 1e-4 s is accepted. */
    m->dt_limit = 0.8 * oc / om;
    return VTC_OK;
}

static double
nice_floor(double x)
{
    double e = pow(10.0, floor(log10(x)));
    static const double steps[] = {5.0, 2.5, 2.0, 1.0};
    for (int i = 0; i < 4; i++)
        if (steps[i] * e <= x * (1.0 + 1e-12))
            return steps[i] * e;
    return e / 2.0;
}

static double
auto_dt(const vtc_model *m)
{
    return nice_floor(fmin(m->dt_limit, 1e-4));
}
double
vtci_model_dt(const vtc_model *m)
{
    return m->dt > 0.0 ? m->dt : auto_dt(m);
}

int
vtci_model_check_dt(const vtc_model *m, double dt)
{
    if (dt <= m->dt_limit)
        return VTC_OK;
    vtci_model_msg(m,
                   "time step %.6g s is above the stability limit %.4g s of Zhai's method "
                   "(0.8 Omega_crit/omega_max with omega_max = %.6g rad/s, zeta = %.3g)",
                   dt, m->dt_limit, m->omega_max, m->zeta_max);
    return VTC_ESTEP;
}
