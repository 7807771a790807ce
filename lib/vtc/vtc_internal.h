/* libvtc internals shared between the library's files (not installed). */
#ifndef VTC_VTC_INTERNAL_H
#define VTC_VTC_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "vtc/vtc.h"

#define VTCI_MSG 256

int vtci_params_copy(const vtc_params *in, vtc_params *out);

/* ---- sparse matrices (csc.c) ---- */
typedef struct vtci_trip {
    size_t n, cap;
    int64_t *i, *j;
    double *v;
} vtci_trip;

int vtci_trip_add(vtci_trip *t, int64_t i, int64_t j, double v);
void vtci_trip_free(vtci_trip *t);
/* Sum duplicates, drop |v| <= drop; CSC with sorted rows.  0 or VTC_ENOMEM. */
int vtci_csc_from_trip(const vtci_trip *t, int64_t nrows, int64_t ncols, double drop,
                       vtc_csc *out);
void vtci_csc_free(vtc_csc *a);
/* y += alpha A x */
void vtci_csc_gaxpy(const vtc_csc *a, double alpha, const double *x, double *y);

/* Banded SPD matrix (half bandwidth b), Cholesky in place: row-major
 * lower band, L[i*(b+1) + (b - (i-j))] for i-b <= j <= i. */
typedef struct vtci_band {
    size_t n, b;
    double *l;
} vtci_band;
int vtci_band_factor(vtci_band *a); /* 0 or VTC_ESOLVER */
void vtci_band_solve(const vtci_band *a, double *x);

/* ---- irregularities (irreg.c) ---- */
typedef struct vtci_irreg {
    int32_t kind; /* 0 harmonic, 1 cosine, 2 profile */
    double wavelength, depth, from, to, phase;
    size_t n;        /* profile */
    double *x, *z, *z2;
} vtci_irreg;
int vtci_profile_spline(vtci_irreg *r); /* second derivatives; VTC_ENOMEM */
double vtci_irreg_eval(const vtci_irreg *r, double x, size_t *hint);

/* ---- Zhai's method (sim.c) ---- */
/* Largest Omega = omega dt for which Zhai's method (psi, phi) is stable on
 * x'' + 2 zeta omega x' + omega^2 x = 0. */
double vtci_zhai_omega_crit(double zeta, double psi, double phi);
/* One step of Zhai's predictor for x and v given a_n (a) and a_{n-1} (ao). */
void vtci_zhai_predict(double *x, double *v, const double *a, const double *ao, size_t n, double dt,
                       double psi, double phi);
/* Spectral radius of the amplification matrix. */
double vtci_zhai_radius(double Omega, double zeta, double psi, double phi);

/* ---- the model ---- */
enum { VTCI_NV = 10 }; /* zc, bc, zt1, bt1, zt2, bt2, zw1..zw4 */

struct vtc_model {
    vtc_params p;
    int32_t rail;         /* VTC_RAIL_* */
    int32_t nm;           /* modal: modes */
    int32_t e;            /* element: elements per bay */
    size_t nb;            /* element: bays; modal: supports */
    size_t ns;            /* supports (sleepers) */
    size_t nj;            /* element: nodes - 1 (J) */
    size_t nr;            /* rail unknowns */
    size_t n;             /* all unknowns */
    size_t is, ib, iv;    /* first sleeper, ballast, vehicle index */
    double L;             /* rail / section length */
    double h;             /* element length */
    double origin0;       /* track position of the rail start at t = 0 */
    double margin;        /* effective margin (element: shift rule) */
    double G, P0, delta0, kH, Mb, Kb, Kf;
    double Mb_f, Kb_f, Kf_f, h0;
    double woff[4];       /* wheel positions relative to wheelset 1 */
    double *M;            /* diagonal mass (all DOFs; rail block of the element rail unused) */
    vtci_band mband;      /* element rail: consistent mass, factored */
    vtc_csc K, C, Mcsc;
    double *fg;           /* gravity */
    double *minv;         /* 1 / diagonal mass (0 for the banded rail block) */
    size_t *kc_ptr;       /* CSR of K and C on their union pattern: row i is */
    int32_t *kc_col;      /* kc_ptr[i] .. kc_ptr[i+1]-1 */
    double *kc_k, *kc_c;
    size_t *gen_rows;     /* rows evaluated through the CSR (all of them for */
    size_t ngen;          /* the modal rail; the rail's end nodes and the vehicle otherwise) */
    int structured;       /* element rail: interior rail rows, sleepers, ballast by stencil */
    double *sin_kpl;      /* modal: k pi / L */
    double omega_max, zeta_max, dt_limit, dt;
    vtci_irreg *irr;
    size_t nirr, capirr;
    vtc_irreg_fn fn;
    void *fn_user;
    int32_t nsims;
    char **dof_names;
    char msg[VTCI_MSG];
};

void vtci_model_msg(const vtc_model *m, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* z0 at x (sum of all irregularities); VTC_ECALLBACK from the callback. */
int vtci_model_irreg(const vtc_model *m, double x, size_t *hints, double *z);
/* Rail displacement at track position x (relative to origin) and the
 * generalised force vector of a unit point load: calls back
 * (index, weight) pairs; returns count (<= 4 for elements, nm for modal). */
size_t vtci_rail_shape(const vtc_model *m, double xi, int64_t *idx, double *w, double *work);
/* Static equilibrium state at t = 0 (section at origin0). */
int vtci_model_static(const vtc_model *m, double *x);
double vtci_model_dt(const vtc_model *m);
/* VTC_ESTEP with the message naming the limit when dt is above it. */
int vtci_model_check_dt(const vtc_model *m, double dt);
/* r -= K x + C v: every row through the CSR union (reference) ... */
void vtci_model_kc(const vtc_model *m, const double *x, const double *v, double *r);
/* ... and r = F_gravity - K x - C v with the uniform track by stencils
 * (used by the sim; r is overwritten) */
void vtci_model_kc_fast(const vtc_model *m, const double *x, const double *v, double *r);
/* M^-1 r in place. */
void vtci_model_minv(const vtc_model *m, double *r);

/* ---- a run (sim.c; integ_sundials.c drives the same state) ---- */
struct vtci_sun;
struct vtc_sim {
    vtc_model *m;
    double dt, psi, phi, speed;
    long long step;
    double t;
    double origin; /* track position of the rail / section start */
    double *x, *v, *a, *ao, *work;
    int64_t *ix;
    double *w;
    size_t *hints; /* 4 wheels x irregularities */
    double P[4], zr[4], z0[4];
    int failed;
    int counted; /* holds the model read-only */
    int32_t method; /* enum vtc_method */
    struct vtci_sun *sun; /* SUNDIALS state (integ_sundials.c), NULL for Zhai */
    int64_t n_steps, n_rhs; /* Zhai's counters */
    char msg[VTCI_MSG];
};

void vtci_sim_msg(vtc_sim *s, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
double vtci_wheel_x(const vtc_sim *s, int j, double t);
/* a = M^-1 (F(t, x) - C v - K x); records P, z_r, z0 */
int vtci_sim_accel(vtc_sim *s, double t, const double *x, const double *v, double *a);
/* non-finite state or runaway: VTC_EDIVERGED with the message */
int vtci_sim_check(vtc_sim *s);
/* element rail: shift the section by one bay in y[0..n) */
void vtci_shift_array(const vtc_model *m, double *y);
/* time at which the element section must next move (HUGE_VAL: never) */
double vtci_next_shift_time(const vtc_sim *s);

/* integ_sundials.c (stubs when built without SUNDIALS) */
int vtci_sun_create(vtc_sim *s);
int vtci_sun_advance(vtc_sim *s, double t_out);
void vtci_sun_free(vtc_sim *s);
void vtci_sun_stats(const vtc_sim *s, vtc_sim_stats *st);
int vtci_sun_available(int32_t method);
const char *vtci_sun_version(void);
int vtci_sun_jacobian_dense(vtc_sim *s, double t, const double *x, double *J);

#endif
