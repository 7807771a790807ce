/*
 * fit -- y = c x^b + d by gsl_multifit_nlinear (fit.h).
 *
 * The abscissae are scaled, u = x / xs with xs = max x, so that the
 * unknowns C = c xs^b, b and d are of the size of the data; c and its
 * standard error follow from C, b and their covariance.  Starting values:
 * for b on a grid over [-4, 8] (step 0.01), C and d by linear least squares
 * on u^b and 1; the b of the smallest residual sum starts the trust region.
 * Standard errors: sqrt(diag((J^T J)^-1)) sqrt(chi2 / (n - 3)).
 */
#include "fit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

struct data {
    const double *u, *y;
    size_t n;
};

static int
f_res(const gsl_vector *p, void *user, gsl_vector *f)
{
    const struct data *D = user;
    double C = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1), d = gsl_vector_get(p, 2);
    size_t i;
    for (i = 0; i < D->n; i++)
        gsl_vector_set(f, i, C * pow(D->u[i], b) + d - D->y[i]);
    return GSL_SUCCESS;
}

static int
f_jac(const gsl_vector *p, void *user, gsl_matrix *J)
{
    const struct data *D = user;
    double C = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1);
    size_t i;
    for (i = 0; i < D->n; i++) {
        double ub = pow(D->u[i], b);
        gsl_matrix_set(J, i, 0, ub);
        gsl_matrix_set(J, i, 1, C * ub * log(D->u[i]));
        gsl_matrix_set(J, i, 2, 1.0);
    }
    return GSL_SUCCESS;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Linear least squares of y on (u^b, 1): C, d and the residual sum. */
static double
linear_cd(const double *u, const double *y, size_t n, double b, double *C, double *d)
{
    double mt = 0.0, my = 0.0, stt = 0.0, sty = 0.0, sse = 0.0;
    size_t i;
    for (i = 0; i < n; i++) {
        mt += pow(u[i], b);
        my += y[i];
    }
    mt /= (double)n;
    my /= (double)n;
    for (i = 0; i < n; i++) {
        double t = pow(u[i], b) - mt;
        stt += t * t;
        sty += t * (y[i] - my);
    }
    if (!(stt > 0.0))
        return HUGE_VAL;
    *C = sty / stt;
    *d = my - *C * mt;
    for (i = 0; i < n; i++) {
        double r = *C * pow(u[i], b) + *d - y[i];
        sse += r * r;
    }
    return sse;
}

double
vts_fit_eval(const vts_fit *f, double x)
{
    return f->c * pow(x, f->b) + f->d;
}

int
vts_fit_power(const double *x, const double *y, size_t n, vts_fit *out, char *msg, size_t msglen)
{
    double *u = NULL, *s = NULL, xs = 0.0, best = HUGE_VAL, C0 = 0.0, b0 = 0.0, d0 = 0.0;
    double C, b, d, chi2, scale, my = 0.0, sst = 0.0;
    size_t i, distinct, k;
    int rc = VTS_FIT_OK, status, info;
    gsl_multifit_nlinear_workspace *w = NULL;
    gsl_multifit_nlinear_parameters par;
    gsl_multifit_nlinear_fdf fdf;
    gsl_matrix *cov = NULL;
    gsl_vector_view p0;
    double start[3];
    struct data D;
    gsl_error_handler_t *old;

    memset(out, 0, sizeof *out);
    for (i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]) || !(x[i] > 0.0)) {
            snprintf(msg, msglen, "abscissa %.17g: the power law needs finite x > 0", x[i]);
            return VTS_FIT_EDOMAIN;
        }
    }
    s = malloc((n != 0 ? n : 1) * sizeof *s);
    u = malloc((n != 0 ? n : 1) * sizeof *u);
    if (s == NULL || u == NULL) {
        free(s);
        free(u);
        snprintf(msg, msglen, "out of memory");
        return VTS_FIT_ENOMEM;
    }
    if (n > 0)
        memcpy(s, x, n * sizeof *s);
    qsort(s, n, sizeof *s, cmp_double);
    for (i = 0, distinct = 0; i < n; i++)
        if (i == 0 || s[i] != s[i - 1])
            distinct++;
    free(s);
    if (distinct < 4) {
        free(u);
        snprintf(msg, msglen, "%zu distinct abscissa%s, at least 4 needed for c, b and d", distinct,
                 distinct == 1 ? "" : "e");
        return VTS_FIT_EFEW;
    }
    for (i = 0; i < n; i++)
        if (x[i] > xs)
            xs = x[i];
    for (i = 0; i < n; i++)
        u[i] = x[i] / xs;

    /* starting values */
    for (k = 0; k <= 1200; k++) {
        double bk = -4.0 + 0.01 * (double)k, Ck = 0.0, dk = 0.0, sse;
        if (k == 400)
            continue; /* b = 0: u^b is the constant */
        sse = linear_cd(u, y, n, bk, &Ck, &dk);
        if (sse < best) {
            best = sse;
            C0 = Ck;
            b0 = bk;
            d0 = dk;
        }
    }
    start[0] = C0;
    start[1] = b0;
    start[2] = d0;

    D.u = u;
    D.y = y;
    D.n = n;
    memset(&fdf, 0, sizeof fdf);
    fdf.f = f_res;
    fdf.df = f_jac;
    fdf.fvv = NULL;
    fdf.n = n;
    fdf.p = 3;
    fdf.params = &D;
    par = gsl_multifit_nlinear_default_parameters();
    par.trs = gsl_multifit_nlinear_trs_lm;
    old = gsl_set_error_handler_off();
    w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, 3);
    cov = gsl_matrix_alloc(3, 3);
    if (w == NULL || cov == NULL) {
        snprintf(msg, msglen, "out of memory");
        rc = VTS_FIT_ENOMEM;
        goto done;
    }
    p0 = gsl_vector_view_array(start, 3);
    gsl_multifit_nlinear_init(&p0.vector, &fdf, w);
    info = 0;
    status = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 0.0, NULL, NULL, &info, w);
    /* GSL_ENOPROG: no step lowers the cost any more, i.e. converged to
     * rounding */
    if (status != GSL_SUCCESS && status != GSL_ENOPROG) {
        snprintf(msg, msglen, "the least-squares fit did not converge: %s", gsl_strerror(status));
        rc = VTS_FIT_ECONVERGE;
        goto done;
    }
    C = gsl_vector_get(w->x, 0);
    b = gsl_vector_get(w->x, 1);
    d = gsl_vector_get(w->x, 2);
    gsl_blas_ddot(w->f, w->f, &chi2);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov);
    scale = n > 3 ? chi2 / (double)(n - 3) : 0.0;
    {
        double ls = log(xs), xb = pow(xs, -b);
        double g0 = xb, g1 = -C * xb * ls; /* dc/dC, dc/db */
        double vC = gsl_matrix_get(cov, 0, 0), vb = gsl_matrix_get(cov, 1, 1);
        double cCb = gsl_matrix_get(cov, 0, 1);
        double vc = g0 * g0 * vC + 2.0 * g0 * g1 * cCb + g1 * g1 * vb;
        out->c = C * xb;
        out->b = b;
        out->d = d;
        out->c_se = sqrt(fabs(vc) * scale);
        out->b_se = sqrt(fabs(vb) * scale);
        out->d_se = sqrt(fabs(gsl_matrix_get(cov, 2, 2)) * scale);
    }
    for (i = 0; i < n; i++)
        my += y[i];
    my /= (double)n;
    for (i = 0; i < n; i++)
        sst += (y[i] - my) * (y[i] - my);
    out->n = n;
    out->rms_resid = sqrt(chi2 / (double)n);
    out->r2 = sst > 0.0 ? 1.0 - chi2 / sst : 1.0;
    out->iterations = gsl_multifit_nlinear_niter(w);
    if (!isfinite(out->c) || !isfinite(out->b) || !isfinite(out->d) || !isfinite(out->c_se) ||
        !isfinite(out->b_se) || !isfinite(out->d_se)) {
        snprintf(msg, msglen, "the least-squares fit gave a non-finite result");
        rc = VTS_FIT_ECONVERGE;
    }
done:
    if (w != NULL)
        gsl_multifit_nlinear_free(w);
    gsl_matrix_free(cov);
    gsl_set_error_handler(old);
    free(u);
    return rc;
}
