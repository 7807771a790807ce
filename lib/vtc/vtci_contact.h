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

/* The Hertz spring in series with a compliance g (m/N) of the rail at the
 * load point (the Timoshenko rail's local shear deflection, rail.c): P with
 * d = delta + g P, P = (delta / G)^(3/2), by Newton on delta from d (the
 * residual is convex and increasing, so the iterates decrease to the
 * root); *slope = dP/dd.  g = 0: vtci_hertz_force and vtci_hertz_slope. */
static inline double
vtci_hertz_series(double d, double G, double g, double *slope)
{
    if (!(d > 0.0)) {
        *slope = 0.0;
        return 0.0;
    }
    if (g == 0.0) {
        *slope = vtci_hertz_slope(d, G);
        return vtci_hertz_force(d, G);
    }
    double del = d;
    for (int it = 0; it < 60; it++) {
        double f = del + g * vtci_hertz_force(del, G) - d;
        double step = f / (1.0 + g * vtci_hertz_slope(del, G));
        del -= step;
        if (!(del > 0.0)) {
            del = 0.0;
            break;
        }
        if (step <= 1e-15 * d)
            break;
    }
    double k = del > 0.0 ? vtci_hertz_slope(del, G) : 0.0;
    *slope = k / (1.0 + g * k);
    return vtci_hertz_force(del, G);
}

/* P[j] = vtci_hertz_series(d[j], G, g[j], .) for j < n <= 4, bit for bit
 * (the same operations on each wheel), with the wheels' Newton iterations
 * interleaved: their chains of divisions and square roots overlap. */
static inline void
vtci_hertz_series_n(size_t n, const double *d, double G, const double *g, double *P)
{
    double del[4] = {0.0, 0.0, 0.0, 0.0}, gs = G * sqrt(G);
    int on[4], any = 0;
    for (size_t j = 0; j < n && j < 4; j++) {
        on[j] = 0;
        if (!(d[j] > 0.0)) {
            P[j] = 0.0;
        } else if (g[j] == 0.0) {
            P[j] = vtci_hertz_force(d[j], G);
        } else {
            del[j] = d[j];
            on[j] = any = 1;
        }
    }
    int done[4] = {0, 0, 0, 0};
    for (int it = 0; it < 60 && any; it++) {
        any = 0;
        for (size_t j = 0; j < n && j < 4; j++) {
            if (!on[j] || done[j])
                continue;
            double f = del[j] + g[j] * vtci_hertz_force(del[j], G) - d[j];
            double step = f / (1.0 + g[j] * (1.5 * sqrt(del[j]) / gs));
            del[j] -= step;
            if (!(del[j] > 0.0)) {
                del[j] = 0.0;
                done[j] = 1;
            } else if (step <= 1e-15 * d[j]) {
                done[j] = 1;
            } else {
                any = 1;
            }
        }
    }
    for (size_t j = 0; j < n && j < 4; j++)
        if (on[j])
            P[j] = vtci_hertz_force(del[j], G);
}

/* vtci_hertz_series_n(4, d, G, g, P) bit for bit with the four wheels in
 * the lanes of AVX2 vectors (vtci_simd.h: only where VTCI_SIMD and the
 * processor runs AVX2). */
void vtci_hertz_series4_avx2(const double *d, double G, const double *g, double *P);
/* The same in pieces, so that the iterations' long chains of divisions and
 * square roots can run beside other work: start, then any number of
 * steps (one iteration of the lanes still active each, none after 60;
 * a hook for vtci_model_kc_fast_hook), then finish (the iterations still
 * needed, then the forces).  Any number of steps gives the same P. */
typedef struct vtci_hertz4 {
    double d0[4], pos[4], on[4], act[4], del[4], d[4], g[4], td[4], G, gs;
    int it;
} vtci_hertz4;
void vtci_hertz4_start_avx2(vtci_hertz4 *h, const double *d, double G, const double *g);
void vtci_hertz4_step_avx2(void *h);
void vtci_hertz4_finish_avx2(vtci_hertz4 *h, double *P);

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
