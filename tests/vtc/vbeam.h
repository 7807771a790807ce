/* tests/vtc: an independent model of the track for the checks of wheel
 * flats and support defects (docs/vtc-model.md §10.5, §10.6): one rail as
 * an Euler beam by central finite differences (node spacing h, two nodes
 * at each end held at 0; not the library's Hermite elements or modes) on
 * discrete supports at the sleepers (pad, sleeper, ballast with shear
 * coupling to the neighbours, subgrade), each support with its own pad
 * scale and ballast state (intact, lost, or unilateral behind a gap).
 * Loads and the contact read and load the rail by linear interpolation
 * between nodes.  vb_static: the static deflection under point loads (the
 * unilateral supports by an active set); vb_wheel: one wheel rolling over
 * it (see there).  Dense linear algebra: a few hundred unknowns. */
#ifndef VTC_TESTS_VBEAM_H
#define VTC_TESTS_VBEAM_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vtc/vtc.h"

enum { VB_INTACT = 0, VB_LOST = 1, VB_GAP = 2 };

typedef struct vbeam {
    const vtc_params *p;
    const vtc_derived *d;
    size_t nn, ns, n; /* rail nodes, supports, unknowns */
    double h, x0;     /* node spacing, track position of node 0 (a sleeper) */
    size_t per;       /* nodes per bay */
    double *pad;      /* per support: pad scale */
    int *bal;         /* VB_* */
    double *gap;
    int *active; /* VB_GAP: in contact (statics) */
    double *mass;
} vbeam;

/* Rail from track position xa to xb (rounded out to sleepers), node
 * spacing h (dividing l_s); every support intact. */
static inline vbeam
vb_create(const vtc_params *p, const vtc_derived *d, double xa, double xb, double h)
{
    vbeam b;
    memset(&b, 0, sizeof b);
    b.p = p;
    b.d = d;
    b.h = h;
    double ls = p->sleeper_spacing_m;
    b.x0 = floor((xa - p->sleeper_x_m) / ls) * ls + p->sleeper_x_m;
    b.per = (size_t)lround(ls / h);
    b.ns = (size_t)ceil((xb - b.x0) / ls) + 1;
    b.nn = (b.ns - 1) * b.per + 1;
    b.n = b.nn + 2 * b.ns;
    b.pad = malloc(b.ns * sizeof *b.pad);
    b.bal = calloc(b.ns, sizeof *b.bal);
    b.gap = calloc(b.ns, sizeof *b.gap);
    b.active = calloc(b.ns, sizeof *b.active);
    b.mass = malloc(b.n * sizeof *b.mass);
    for (size_t k = 0; k < b.ns; k++) {
        b.pad[k] = 1.0;
        b.active[k] = 1;
        b.mass[b.nn + k] = p->sleeper_mass_kg;
        b.mass[b.nn + b.ns + k] = d->ballast_mass_kg;
    }
    for (size_t i = 0; i < b.nn; i++)
        b.mass[i] = p->rail_mass_kg_m * h;
    return b;
}

static inline void
vb_free(vbeam *b)
{
    free(b->pad);
    free(b->bal);
    free(b->gap);
    free(b->active);
    free(b->mass);
}

/* the support at track position x (nearest sleeper) */
static inline size_t
vb_support(const vbeam *b, double x)
{
    return (size_t)lround((x - b->x0) / b->p->sleeper_spacing_m);
}

/* rail displacement at track position x, or (f non-NULL) the load P there */
static inline double
vb_point(const vbeam *b, double x, const double *u, double P, double *f)
{
    double q = (x - b->x0) / b->h;
    size_t i = (size_t)floor(q);
    double xi = q - (double)i;
    if (f) {
        f[i] += (1.0 - xi) * P;
        f[i + 1] += xi * P;
        return 0.0;
    }
    return (1.0 - xi) * u[i] + xi * u[i + 1];
}

/* f = the track's forces at displacements x, velocities v (NULL: 0);
 * statics: the gap supports as their active flags say */
static inline void
vb_force(const vbeam *b, const double *x, const double *v, int statics, double *f)
{
    const vtc_params *p = b->p;
    const vtc_derived *d = b->d;
    size_t nn = b->nn, ns = b->ns;
    double e = p->rail_EI_N_m2 / (b->h * b->h * b->h);
#define VB_V(i) (v ? v[i] : 0.0)
    memset(f, 0, b->n * sizeof *f);
    for (size_t i = 2; i + 2 < nn; i++)
        f[i] = -e * (x[i - 2] - 4.0 * x[i - 1] + 6.0 * x[i] - 4.0 * x[i + 1] + x[i + 2]);
    for (size_t k = 0; k < ns; k++) {
        size_t r = k * b->per, sl = nn + k, ba = nn + ns + k;
        double fp = b->pad[k] * (p->pad_stiffness_N_m * (x[r] - x[sl]) +
                                 p->pad_damping_N_s_m * (VB_V(r) - VB_V(sl)));
        double u = x[sl] - x[ba], fb = 0.0;
        if (b->bal[k] == VB_INTACT)
            fb = d->ballast_stiffness_N_m * u + p->ballast_damping_N_s_m * (VB_V(sl) - VB_V(ba));
        else if (b->bal[k] == VB_GAP && (statics ? b->active[k] : u >= b->gap[k]))
            fb = d->ballast_stiffness_N_m * (u - b->gap[k]) +
                 p->ballast_damping_N_s_m * (VB_V(sl) - VB_V(ba));
        double ff = d->subgrade_stiffness_N_m * x[ba] + p->subgrade_damping_N_s_m * VB_V(ba);
        double xl = k ? x[ba - 1] : 0.0, xr = k + 1 < ns ? x[ba + 1] : 0.0;
        double vl = k ? VB_V(ba - 1) : 0.0, vr = k + 1 < ns ? VB_V(ba + 1) : 0.0;
        double fw = p->ballast_shear_stiffness_N_m * (2.0 * x[ba] - xl - xr) +
                    p->ballast_shear_damping_N_s_m * (2.0 * VB_V(ba) - vl - vr);
        f[r] -= fp;
        f[sl] += fp - fb;
        f[ba] += fb - ff - fw;
    }
#undef VB_V
}

static inline void
vb_solve(double *A, double *bv, size_t n)
{
    for (size_t c = 0; c < n; c++) {
        size_t piv = c;
        for (size_t r = c + 1; r < n; r++)
            if (fabs(A[r * n + c]) > fabs(A[piv * n + c]))
                piv = r;
        if (piv != c) {
            for (size_t j = 0; j < n; j++) {
                double t = A[c * n + j];
                A[c * n + j] = A[piv * n + j];
                A[piv * n + j] = t;
            }
            double t = bv[c];
            bv[c] = bv[piv];
            bv[piv] = t;
        }
        for (size_t r = c + 1; r < n; r++) {
            double l = A[r * n + c] / A[c * n + c];
            if (l == 0.0)
                continue;
            for (size_t j = c; j < n; j++)
                A[r * n + j] -= l * A[c * n + j];
            bv[r] -= l * bv[c];
        }
    }
    for (size_t c = n; c-- > 0;) {
        double s = bv[c];
        for (size_t j = c + 1; j < n; j++)
            s -= A[c * n + j] * bv[j];
        bv[c] = s / A[c * n + c];
    }
}

/* The static state x (b->n) under loads P[q] at track positions xq[q]; the
 * gap supports by an active set (at most 20 passes).  Returns the passes. */
static inline int
vb_static(vbeam *b, const double *xq, const double *P, size_t nq, double *x)
{
    size_t n = b->n;
    double *A = malloc(n * n * sizeof *A), *f = malloc(n * sizeof *f);
    double *f0 = malloc(n * sizeof *f0), *e = calloc(n, sizeof *e);
    int pass;
    for (pass = 1; pass <= 20; pass++) {
        /* f(x) = f0 - K x (piecewise linear: fixed active set) */
        memset(e, 0, n * sizeof *e);
        vb_force(b, e, NULL, 1, f0);
        for (size_t j = 0; j < n; j++) {
            e[j] = 1.0;
            vb_force(b, e, NULL, 1, f);
            for (size_t i = 0; i < n; i++)
                A[i * n + j] = f0[i] - f[i];
            e[j] = 0.0;
        }
        for (size_t i = 0; i < n; i++)
            x[i] = f0[i];
        for (size_t q = 0; q < nq; q++)
            vb_point(b, xq[q], NULL, P[q], x);
        for (size_t i = 0; i < b->nn; i++)
            if (i < 2 || i + 2 >= b->nn) { /* the held end nodes */
                for (size_t j = 0; j < n; j++)
                    A[i * n + j] = A[j * n + i] = 0.0;
                A[i * n + i] = 1.0;
                x[i] = 0.0;
            }
        vb_solve(A, x, n);
        int changed = 0;
        for (size_t k = 0; k < b->ns; k++)
            if (b->bal[k] == VB_GAP) {
                int a = x[b->nn + k] - x[b->nn + b->ns + k] >= b->gap[k];
                changed |= a != b->active[k];
                b->active[k] = a;
            }
        if (!changed)
            break;
    }
    free(A);
    free(f);
    free(f0);
    free(e);
    return pass;
}

/* One wheel (half a wheelset, M_w/2) rolling at the speed of p from track
 * position s0 to s1, pressed on the rail by the static load P0 through the
 * primary spring and damper from the end of the bogie above it (a point
 * mass 1/(1/M_t + l_t^2/J_t)/2 for one side), Hertz contact with z0 =
 * z0fn(user, x) (the position of the wheel on the track), from the static
 * state, by velocity Verlet at step hs.  The largest and the smallest
 * contact force between track positions w0 and w1 into *pmax, *pmin. */
typedef double (*vb_z0fn)(void *user, double x);

static inline void
vb_wheel(vbeam *b, double s0, double s1, double hs, vb_z0fn z0fn, void *user, double w0, double w1,
         double *pmax, double *pmin)
{
    const vtc_params *p = b->p;
    const vtc_derived *d = b->d;
    size_t n = b->n;
    double *x = calloc(n, sizeof *x), *v = calloc(n, sizeof *v), *f = calloc(n, sizeof *f);
    double P0 = d->static_wheel_load_N, G = d->hertz_G_m_N23;
    vb_static(b, &s0, &P0, 1, x);
    double z0 = z0fn ? z0fn(user, s0) : 0.0;
    double zw = vb_point(b, s0, x, 0.0, NULL) + z0 + G * pow(P0, 2.0 / 3.0), vw = 0.0;
    double zw_s = zw, mw = 0.5 * p->wheelset_mass_kg, V = p->speed_m_s;
    double lt = p->half_wheelbase_m;
    double mt = 0.5 / (1.0 / p->bogie_mass_kg + lt * lt / p->bogie_pitch_inertia_kg_m2);
    double zt = 0.0, vt = 0.0, at = 0.0, aw, P = P0;
    vb_force(b, x, v, 0, f);
    vb_point(b, s0, NULL, P0, f);
    aw = 0.0;
    *pmax = -HUGE_VAL;
    *pmin = HUGE_VAL;
    long nst = lround((s1 - s0) / V / hs);
    for (long k = 1; k <= nst; k++) {
        for (size_t i = 0; i < n; i++) {
            v[i] += 0.5 * hs * f[i] / b->mass[i];
            x[i] += hs * v[i];
        }
        vw += 0.5 * hs * aw;
        zw += hs * vw;
        vt += 0.5 * hs * at;
        zt += hs * vt;
        x[0] = x[1] = x[b->nn - 1] = x[b->nn - 2] = 0.0;
        double xw = s0 + V * (double)k * hs;
        z0 = z0fn ? z0fn(user, xw) : 0.0;
        vb_force(b, x, v, 0, f);
        double dl = zw - vb_point(b, xw, x, 0.0, NULL) - z0;
        P = dl > 0.0 ? pow(dl / G, 1.5) : 0.0;
        vb_point(b, xw, NULL, P, f);
        double fprim =
            p->primary_stiffness_N_m * (zw - zw_s - zt) + p->primary_damping_N_s_m * (vw - vt);
        aw = (P0 - fprim - P) / mw;
        at = fprim / mt;
        for (size_t i = 0; i < n; i++)
            v[i] += 0.5 * hs * f[i] / b->mass[i];
        vw += 0.5 * hs * aw;
        vt += 0.5 * hs * at;
        if (xw >= w0 && xw <= w1) {
            *pmax = fmax(*pmax, P);
            *pmin = fmin(*pmin, P);
        }
    }
    free(x);
    free(v);
    free(f);
}

/* Half a bogie (one side: M_t/2, J_t/2) with its two wheels (M_w/2 each,
 * 2 l_t apart, the front one at xw) rolling from s0 for nh samples of per
 * steps each, under the car
 * body held still through the secondary spring and damper of one side;
 * primary spring and damper per axle box; Hertz contact on a smooth rail;
 * from the static state (P0 on each wheel), by velocity Verlet at step
 * hs.  hist[i] (i < nh): the front wheel's force after i per steps
 * (hist[0] = P0). */
static inline void
vb_bogie(vbeam *b, double s0, double hs, long per, double *hist, size_t nh)
{
    const vtc_params *p = b->p;
    const vtc_derived *d = b->d;
    size_t n = b->n;
    double *x = calloc(n, sizeof *x), *v = calloc(n, sizeof *v), *f = calloc(n, sizeof *f);
    double P0 = d->static_wheel_load_N, G = d->hertz_G_m_N23, lt = p->half_wheelbase_m;
    double a[2] = {lt, -lt}, xq[2] = {s0, s0 - 2.0 * lt}, Pq[2] = {P0, P0};
    vb_static(b, xq, Pq, 2, x);
    double zw[2], vw[2] = {0, 0}, aw[2] = {0, 0}, P[2];
    for (int j = 0; j < 2; j++)
        zw[j] = vb_point(b, xq[j], x, 0.0, NULL) + G * pow(P0, 2.0 / 3.0);
    double zs[2] = {zw[0], zw[1]}; /* static wheel positions: deviations from them */
    double mw = 0.5 * p->wheelset_mass_kg, mt = 0.5 * p->bogie_mass_kg;
    double jt = 0.5 * p->bogie_pitch_inertia_kg_m2, V = p->speed_m_s;
    double zt = 0.0, vt = 0.0, at = 0.0, bt = 0.0, wt = 0.0, bb = 0.0;
    vb_force(b, x, v, 0, f);
    for (int j = 0; j < 2; j++)
        vb_point(b, xq[j], NULL, P0, f);
    long nst = per * (long)nh, every = per;
    hist[0] = P0;
    for (long k = 1; k <= nst; k++) {
        for (size_t i = 0; i < n; i++) {
            v[i] += 0.5 * hs * f[i] / b->mass[i];
            x[i] += hs * v[i];
        }
        for (int j = 0; j < 2; j++) {
            vw[j] += 0.5 * hs * aw[j];
            zw[j] += hs * vw[j];
        }
        vt += 0.5 * hs * at;
        zt += hs * vt;
        wt += 0.5 * hs * bb;
        bt += hs * wt;
        x[0] = x[1] = x[b->nn - 1] = x[b->nn - 2] = 0.0;
        double xw = s0 + V * (double)k * hs;
        vb_force(b, x, v, 0, f);
        double ft = -p->secondary_stiffness_N_m * zt - p->secondary_damping_N_s_m * vt, mb = 0.0;
        for (int j = 0; j < 2; j++) {
            double xj = xw - 2.0 * lt * (double)j;
            double dl = zw[j] - vb_point(b, xj, x, 0.0, NULL);
            P[j] = dl > 0.0 ? pow(dl / G, 1.5) : 0.0;
            vb_point(b, xj, NULL, P[j], f);
            double fp = p->primary_stiffness_N_m * (zw[j] - zs[j] - (zt - a[j] * bt)) +
                        p->primary_damping_N_s_m * (vw[j] - (vt - a[j] * wt));
            aw[j] = (P0 - fp - P[j]) / mw;
            ft += fp;
            mb += -a[j] * fp;
        }
        at = ft / mt;
        bb = mb / jt;
        for (size_t i = 0; i < n; i++)
            v[i] += 0.5 * hs * f[i] / b->mass[i];
        for (int j = 0; j < 2; j++)
            vw[j] += 0.5 * hs * aw[j];
        vt += 0.5 * hs * at;
        wt += 0.5 * hs * bb;
        if (k % every == 0 && (size_t)(k / every) < nh)
            hist[k / every] = P[0];
    }
    free(x);
    free(v);
    free(f);
}

#endif
