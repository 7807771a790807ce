/* libvtc: wheel flats (docs/vtc-model.md §10.5).  A flat of length L on a
 * wheel of radius R rolls into the contact once per revolution, every
 * 2 pi R of travel; its middle reaches the rail when the wheel has turned
 * by the start angle (mod 2 pi).  u is the travel from that instant, the
 * flat acts on |u| <= L/2:
 *   fresh (chord):    z0 = s R - s sqrt(R^2 - (L/2 - |u|)^2), the path of
 *                     a rigid wheel's centre pivoting on the chord's
 *                     corners; s = D / (R - sqrt(R^2 - L^2/4)) scales it
 *                     to a given depth D (s = 1 by default);
 *   rounded:          z0 = D (1 + cos(2 pi u / L)) / 2, D = L^2 / (16 R)
 *                     by default. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_flat.h"

static const double pi = 3.14159265358979323846264338327950;

static double
chord_depth(double R, double L)
{
    /* R - sqrt(R^2 - L^2/4) without the cancellation for small L */
    double q = 0.25 * L * L;
    return q / (R + sqrt(R * R - q));
}

int
vtci_flats_add(vtci_flats *f, double R, int32_t wheelset, double length, double depth,
               int32_t shape, double angle, char *msg, size_t n)
{
    if (!isfinite(length) || !isfinite(depth) || !isfinite(angle)) {
        snprintf(msg, n, "flat: length, depth and angle must be finite");
        return VTC_ENONFINITE;
    }
    if (wheelset < 1 || wheelset > 4) {
        snprintf(msg, n, "flat: wheelset %ld is not 1..4", (long)wheelset);
        return VTC_ERANGE;
    }
    if (shape != VTC_FLAT_FRESH && shape != VTC_FLAT_ROUNDED) {
        snprintf(msg, n, "flat: unknown shape %ld", (long)shape);
        return VTC_EINVAL;
    }
    if (!(length > 0.0) || !(length < 2.0 * R)) {
        snprintf(msg, n, "flat: length %g m is not in (0, 2R = %g m)", length, 2.0 * R);
        return VTC_ERANGE;
    }
    if (depth < 0.0 || !(depth < R)) {
        snprintf(msg, n, "flat: depth %g m is not in [0, R = %g m) (0: from the length)", depth, R);
        return VTC_ERANGE;
    }
    double d0 = shape == VTC_FLAT_FRESH ? chord_depth(R, length) : length * length / (16.0 * R);
    if (f->n == f->cap) {
        size_t cap = f->cap ? 2 * f->cap : 4;
        vtci_flat *ni = realloc(f->item, cap * sizeof *ni);
        if (!ni)
            return VTC_ENOMEM;
        f->item = ni;
        f->cap = cap;
    }
    vtci_flat *r = &f->item[f->n++];
    memset(r, 0, sizeof *r);
    r->wheelset = wheelset - 1;
    r->shape = shape;
    r->length = length;
    r->depth = depth > 0.0 ? depth : d0;
    r->scale = r->depth / d0;
    r->angle = angle;
    r->R = R;
    f->mask |= 1u << (wheelset - 1);
    return VTC_OK;
}

void
vtci_flats_free(vtci_flats *f)
{
    free(f->item);
    f->item = NULL;
    f->n = f->cap = 0;
    f->mask = 0;
}

double
vtci_flat_shape(const vtci_flat *f, double u)
{
    double h = 0.5 * f->length, a = fabs(u);
    if (!(a <= h))
        return 0.0;
    if (f->shape == VTC_FLAT_ROUNDED)
        return 0.5 * f->depth * (1.0 + cos(pi * u / h));
    double e = h - a, R = f->R;
    return f->scale * (e * e / (R + sqrt(R * R - e * e)));
}

void
vtci_flats_add_z0(const vtci_flats *f, int j, double s, double *z0)
{
    if (!(f->mask & (1u << j)))
        return;
    for (size_t i = 0; i < f->n; i++) {
        const vtci_flat *r = &f->item[i];
        if (r->wheelset != j)
            continue;
        double c = 2.0 * pi * r->R;
        /* travel from the nearest passage of the flat's middle */
        double u = fmod(s - r->R * r->angle, c);
        if (u >= 0.5 * c)
            u -= c;
        else if (u < -0.5 * c)
            u += c;
        if (fabs(u) <= 0.5 * r->length)
            *z0 += vtci_flat_shape(r, u);
    }
}
