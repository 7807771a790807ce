/* libvtc: the vehicle's speed along the track (docs/vtc-model.md §6.3):
 * a table of (x, v) with v^2 linear in x between rows, as the motion of
 * wheelset 1 in time, piece by piece of constant acceleration. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vtc/vtc.h"
#include "vtci_speed.h"

void
vtci_speed_free(vtci_speed *sp)
{
    free(sp->t);
    free(sp->s);
    free(sp->v);
    free(sp->a);
    memset(sp, 0, sizeof *sp);
}

/* speed at track position x from the table (v^2 linear, ends held) */
static double
table_speed(const double *x, const double *v, size_t n, double at, size_t *k)
{
    if (at <= x[0]) {
        *k = 0;
        return v[0];
    }
    if (at >= x[n - 1]) {
        *k = n - 1;
        return v[n - 1];
    }
    size_t i = 0;
    while (x[i + 1] <= at)
        i++;
    *k = i;
    double f = (at - x[i]) / (x[i + 1] - x[i]);
    double q = v[i] * v[i] + f * (v[i + 1] * v[i + 1] - v[i] * v[i]);
    return sqrt(q > 0.0 ? q : 0.0);
}

int
vtci_speed_build(vtci_speed *sp, const double *x, const double *v, size_t n, double x0, size_t *bad)
{
    if (bad)
        *bad = 0;
    if (!sp || !x || !v || n < 2)
        return VTC_EINVAL;
    for (size_t i = 0; i < n; i++) {
        if (bad)
            *bad = i;
        if (!isfinite(x[i]) || !isfinite(v[i]))
            return VTC_ENONFINITE;
        if (v[i] < 0.0 || (i > 0 && !(x[i] > x[i - 1])))
            return VTC_ERANGE;
    }
    size_t k0;
    double v0 = table_speed(x, v, n, x0, &k0);
    if (bad)
        *bad = n;
    if (!(v0 > 0.0))
        return VTC_ERANGE;
    /* at most one piece per table interval ahead of x0, one after the last row */
    size_t cap = n + 1;
    vtci_speed o;
    memset(&o, 0, sizeof o);
    o.t = malloc(cap * sizeof *o.t);
    o.s = malloc(cap * sizeof *o.s);
    o.v = malloc(cap * sizeof *o.v);
    o.a = malloc(cap * sizeof *o.a);
    if (!o.t || !o.s || !o.v || !o.a) {
        vtci_speed_free(&o);
        return VTC_ENOMEM;
    }
    o.stop_s = HUGE_VAL;
    o.stop_t = HUGE_VAL;
    double t = 0.0, s = 0.0, vk = v0, xc = x0;
    /* the node after x0: k0 + 1 if x0 lies inside the table, else none */
    size_t next = x0 < x[0] ? 0 : k0 + 1;
    for (;;) {
        double a = 0.0, ds = HUGE_VAL, vn = vk;
        if (next < n) {
            ds = x[next] - xc; /* before the table: v[0] = v0 held, a = 0 */
            vn = v[next];
            a = (vn * vn - vk * vk) / (2.0 * ds);
        }
        if (o.n > 0 && a == 0.0 && o.a[o.n - 1] == 0.0 && o.v[o.n - 1] == vk) {
            /* the same constant speed: the piece goes on */
        } else {
            o.t[o.n] = t;
            o.s[o.n] = s;
            o.v[o.n] = vk;
            o.a[o.n] = a;
            o.n++;
        }
        if (next >= n)
            break;
        double dt = a == 0.0 ? ds / vk : (vn - vk) / a;
        t += dt;
        s = x[next] - x0;
        xc = x[next];
        vk = vn;
        next++;
        if (vk == 0.0) {
            /* stopped: rests there */
            o.stop_s = s;
            o.stop_t = t;
            o.t[o.n] = t;
            o.s[o.n] = s;
            o.v[o.n] = 0.0;
            o.a[o.n] = 0.0;
            o.n++;
            break;
        }
    }
    vtci_speed_free(sp);
    *sp = o;
    return VTC_OK;
}

static size_t
piece_at_time(const vtci_speed *sp, double t)
{
    size_t lo = 0, hi = sp->n;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (sp->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

void
vtci_speed_eval(const vtci_speed *sp, double t, double *dist, double *v, double *a)
{
    size_t k = piece_at_time(sp, t);
    double tau = t - sp->t[k], ak = sp->a[k];
    if (dist)
        *dist = sp->s[k] + (sp->v[k] * tau + 0.5 * ak * tau * tau);
    if (v)
        *v = sp->v[k] + ak * tau;
    if (a)
        *a = ak;
}

double
vtci_speed_time(const vtci_speed *sp, double d)
{
    if (d >= sp->stop_s)
        return d == sp->stop_s ? sp->stop_t : HUGE_VAL;
    size_t lo = 0, hi = sp->n;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (sp->s[mid] <= d)
            lo = mid;
        else
            hi = mid;
    }
    double dd = d - sp->s[lo], vk = sp->v[lo], ak = sp->a[lo];
    if (ak == 0.0)
        return sp->t[lo] + dd / vk;
    /* tau = 2 dd / (v + sqrt(v^2 + 2 a dd)), without cancellation */
    double q = vk * vk + 2.0 * ak * dd;
    return sp->t[lo] + 2.0 * dd / (vk + sqrt(q > 0.0 ? q : 0.0));
}
