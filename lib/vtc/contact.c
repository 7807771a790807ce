/* libvtc: the Hertz wheel-rail contact: the contact constant
 * of the tread and the contact part of the Jacobian, one wheel at a time,
 * into a plain CSC matrix. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "vtci_contact.h"
#include "vtci_csc.h"

double
vtc_hertz_constant(double R, int32_t tread)
{
    if (!(R > 0.0) || !isfinite(R))
        return 0.0;
    return tread == VTC_TREAD_CONICAL ? 3.86e-8 * pow(R, -0.115) : 4.57e-8 * pow(R, -0.149);
}

int
vtci_contact_block_add(vtc_csc *J, const int64_t *idx, const double *w, size_t c, int64_t zw,
                       double k, const double *scale)
{
    /* the order of the operations is the SUNDIALS Jacobian's (bit for bit) */
    double *v = J->val;
    double sw = scale ? scale[zw] : 1.0;
    for (size_t a = 0; a < c; a++) {
        double fa = w[a] * (scale ? scale[idx[a]] : 1.0);
        int64_t q = vtci_csc_find(J, idx[a], zw);
        if (q < 0)
            return VTC_ESPACE;
        v[q] += k * fa;
        for (size_t b = 0; b < c; b++) {
            q = vtci_csc_find(J, idx[a], idx[b]);
            if (q < 0)
                return VTC_ESPACE;
            v[q] -= k * fa * w[b];
        }
        q = vtci_csc_find(J, zw, idx[a]);
        if (q < 0)
            return VTC_ESPACE;
        v[q] += 2.0 * k * w[a] * sw;
    }
    int64_t q = vtci_csc_find(J, zw, zw);
    if (q < 0)
        return VTC_ESPACE;
    v[q] -= 2.0 * k * sw;
    return VTC_OK;
}
