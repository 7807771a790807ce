/* libvtc internals (contact.c): the Hertz wheel-rail contact law and the
 * contact part of the Jacobian, with no model in sight: the callers give
 * the compression and the rail's shape weights under the wheel.  Not
 * installed. */
#ifndef VTC_VTCI_CONTACT_H
#define VTC_VTCI_CONTACT_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "vtc/vtc.h"

/* P = (delta / G)^(3/2) for delta > 0, 0 when the contact is lost */
static inline double
vtci_hertz_force(double delta, double G)
{
    return delta > 0.0 ? (delta / G) * sqrt(delta / G) : 0.0;
}

/* dP / d delta for delta > 0 */
static inline double
vtci_hertz_slope(double delta, double G)
{
    return 1.5 * sqrt(delta) / (G * sqrt(G));
}

/* One wheel's part of dF/dx added into J (n x n, rows sorted), row r scaled
 * by scale[r] (NULL: 1).  The wheel DOF zw carries -2P, the rail DOFs
 * idx[0..c) carry +P w[a], with P = P(delta), delta = x[zw] - sum w[b]
 * x[idx[b]] - z0, and k = dP/d delta:
 *   dF_idx[a]/dx_zw = k w[a],  dF_idx[a]/dx_idx[b] = -k w[a] w[b],
 *   dF_zw/dx_idx[a] = 2 k w[a],  dF_zw/dx_zw = -2 k.
 * VTC_ESPACE when an entry is not in J's pattern (J then partly updated). */
int vtci_contact_block_add(vtc_csc *J, const int64_t *idx, const double *w, size_t c, int64_t zw,
                           double k, const double *scale);

#endif
