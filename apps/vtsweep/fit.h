/*
 * fit -- the power law y = c x^b + d by nonlinear least squares
 * (gsl_multifit_nlinear, trust region with Levenberg-Marquardt steps and
 * the analytic Jacobian), for vtsweep(1) --fit power.  Not installed.
 */
#ifndef VTSWEEP_FIT_H
#define VTSWEEP_FIT_H

#include <stddef.h>

typedef struct vts_fit {
    size_t n;                /* points used */
    double c, b, d;          /* y = c x^b + d */
    double c_se, b_se, d_se; /* sqrt(diag(cov)) sqrt(chi2 / (n - 3)) */
    double rms_resid;        /* sqrt(chi2 / n) */
    double r2;               /* 1 - chi2 / sum (y - mean y)^2 */
    size_t iterations;
} vts_fit;

enum {
    VTS_FIT_OK = 0,
    VTS_FIT_EFEW = -1,    /* fewer than 4 distinct x */
    VTS_FIT_EDOMAIN = -2, /* an x <= 0 or a non-finite value */
    VTS_FIT_ENOMEM = -3,
    VTS_FIT_ECONVERGE = -4 /* GSL did not converge or the result is not finite */
};

/** Fit n points (x[i], y[i]).  Returns VTS_FIT_OK with *out filled, or a
 *  VTS_FIT_E* status with a one-line reason in msg (msglen bytes). */
int vts_fit_power(const double *x, const double *y, size_t n, vts_fit *out, char *msg,
                  size_t msglen);

/** The fitted curve at x. */
double vts_fit_eval(const vts_fit *f, double x);

#endif /* VTSWEEP_FIT_H */
