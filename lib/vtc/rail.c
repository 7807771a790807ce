/* libvtc: the rail's shape functions: cubic Hermite
 * elements between the pinned section ends, or the modes of a simply
 * supported rail. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "vtci_model.h"
#include "vtci_rail.h"

static const double pi = 3.14159265358979323846264338327950288;

int64_t
vtci_rail_w(const vtc_model *m, size_t j)
{
    return (j == 0 || j >= m->nj) ? -1 : (int64_t)(2 * j - 1);
}

int64_t
vtci_rail_theta(const vtc_model *m, size_t j)
{
    return j == 0 ? 0 : (j >= m->nj ? (int64_t)(2 * m->nj - 1) : (int64_t)(2 * j));
}

size_t
vtci_rail_shape(const vtc_model *m, double xi, int64_t *idx, double *w, double *work)
{
    (void)work;
    if (m->rail == VTC_RAIL_MODAL) {
        double c = sqrt(2.0 / (m->p.rail_mass_kg_m * m->L));
        double th = pi * xi / m->L;
        double s1 = sin(th), cc = 2.0 * cos(th), sm = 0.0, sk = s1;
        for (int32_t k = 0; k < m->nm; k++) {
            idx[k] = k;
            w[k] = c * sk;
            double sn = cc * sk - sm;
            sm = sk;
            sk = sn;
        }
        return (size_t)m->nm;
    }
    double u = xi / m->h;
    if (u < 0.0)
        u = 0.0;
    size_t k = (size_t)u;
    if (k >= m->nj)
        k = m->nj - 1;
    double s = u - (double)k, h = m->h;
    double s2 = s * s, s3 = s2 * s;
    double N[4] = {1.0 - 3.0 * s2 + 2.0 * s3, h * (s - 2.0 * s2 + s3), 3.0 * s2 - 2.0 * s3,
                   h * (s3 - s2)};
    int64_t g[4] = {vtci_rail_w(m, k), vtci_rail_theta(m, k), vtci_rail_w(m, k + 1),
                    vtci_rail_theta(m, k + 1)};
    size_t c = 0;
    for (int q = 0; q < 4; q++) {
        if (g[q] < 0)
            continue;
        idx[c] = g[q];
        w[c] = N[q];
        c++;
    }
    return c;
}

double
vtci_rail_point(const vtc_model *m, double xi, const double *x, double P, double *f)
{
    double zr = 0.0;
    if (m->rail == VTC_RAIL_MODAL) {
        double c = sqrt(2.0 / (m->p.rail_mass_kg_m * m->L)), th = pi * xi / m->L;
        double cc = 2.0 * cos(th), sm = 0.0, sk = sin(th);
        for (int32_t k = 0; k < m->nm; k++) {
            if (f)
                f[k] += P * c * sk;
            else
                zr += c * sk * x[k];
            double sn = cc * sk - sm;
            sm = sk;
            sk = sn;
        }
        return zr;
    }
    int64_t ix[4];
    double w[4];
    size_t n = vtci_rail_shape(m, xi, ix, w, NULL);
    for (size_t q = 0; q < n; q++) {
        if (f)
            f[ix[q]] += P * w[q];
        else
            zr += w[q] * x[ix[q]];
    }
    return zr;
}
