/* libvtc: track irregularities (model.md 10): harmonic, cosine dip or bump,
 * measured profile (natural cubic spline, end values held outside). */
#include <math.h>
#include <stdlib.h>

#include "vtc_internal.h"

static const double two_pi = 6.283185307179586476925286766559;

int vtci_profile_spline(vtci_irreg *r)
{
    size_t n = r->n;
    double *c = malloc(n * sizeof *c);
    if (!c)
        return VTC_ENOMEM;
    const double *x = r->x, *z = r->z;
    double *z2 = r->z2;
    /* natural spline: z2[0] = z2[n-1] = 0; tridiagonal by Thomas */
    z2[0] = 0.0;
    c[0] = 0.0;
    for (size_t i = 1; i + 1 < n; i++) {
        double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
        double diag = 2.0 * (hl + hr) - hl * c[i - 1];
        double rhs = 6.0 * ((z[i + 1] - z[i]) / hr - (z[i] - z[i - 1]) / hl) - hl * z2[i - 1];
        c[i] = hr / diag;
        z2[i] = rhs / diag;
    }
    z2[n - 1] = 0.0;
    for (size_t i = n - 1; i-- > 1;)
        z2[i] -= c[i] * z2[i + 1];
    free(c);
    return VTC_OK;
}

static double profile_eval(const vtci_irreg *r, double x, size_t *hint)
{
    size_t n = r->n;
    const double *xs = r->x;
    if (x <= xs[0])
        return r->z[0];
    if (x >= xs[n - 1])
        return r->z[n - 1];
    size_t k = hint ? *hint : 0;
    if (k >= n - 1 || !(xs[k] <= x && x < xs[k + 1])) {
        if (k < n - 2 && xs[k + 1] <= x && x < xs[k + 2]) {
            k++;
        } else {
            size_t lo = 0, hi = n - 1; /* xs[lo] <= x < xs[hi] */
            while (hi - lo > 1) {
                size_t mid = lo + (hi - lo) / 2;
                if (xs[mid] <= x)
                    lo = mid;
                else
                    hi = mid;
            }
            k = lo;
        }
        if (hint)
            *hint = k;
    }
    double h = xs[k + 1] - xs[k];
    double a = (xs[k + 1] - x) / h, b = 1.0 - a;
    return a * r->z[k] + b * r->z[k + 1] +
           ((a * a * a - a) * r->z2[k] + (b * b * b - b) * r->z2[k + 1]) * h * h / 6.0;
}

double vtci_irreg_eval(const vtci_irreg *r, double x, size_t *hint)
{
    switch (r->kind) {
    case 0:
        if (x < r->from || x > r->to)
            return 0.0;
        {
            double s = isfinite(r->from) ? x - r->from : x;
            return 0.5 * r->depth * (1.0 - cos(two_pi * s / r->wavelength + r->phase));
        }
    case 1:
        if (x < r->from || x > r->from + r->wavelength)
            return 0.0;
        return 0.5 * r->depth * (1.0 - cos(two_pi * (x - r->from) / r->wavelength));
    default:
        return profile_eval(r, x, hint);
    }
}
